#include "io/case_file.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <system_error>

#include "core/fluid_lattice.hpp"
#include "io/case_format.hpp"
#include "io/case_geometry.hpp"
#include "io/case_schema.hpp"
#include "io/case_solids.hpp"
#include "waves/piston_wavemaker.hpp"
#include "waves/time_series_motion.hpp"

namespace houle {

namespace {

using namespace case_detail;

// Particle ids are 32-bit (core/particles.hpp), so no block may hold more lattice points. The
// count is estimated in double before any lattice is counted or built: a tiny dx or a huge block
// would otherwise overflow the integer counts or loop for hours.
constexpr double kMaxBlockParticles = 4294967295.0;
double lattice_points_estimate(const std::vector<double>& lo, const std::vector<double>& hi,
                               double dx) {
  double n = 1.0;
  for (std::size_t a = 0; a < lo.size() && a < hi.size(); ++a)
    n *= std::max(1.0, (hi[a] - lo[a]) / dx);
  return n;
}

// ---------------------------------------------------------------------------------------------
// Echoing the TOML tree in messages.

/// The node as the user wrote it (near enough), to echo it in messages.
std::string format_node(const toml::node& node) {
  if (const auto* a = node.as_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < a->size(); ++i) {
      out += (i ? ", " : "") + format_node(*a->get(i));
    }
    return out + "]";
  }
  if (node.is_table()) {
    return "{...}";
  }
  if (const auto* s = node.as_string()) {
    return quote(s->get());
  }
  if (const auto* i = node.as_integer()) {
    return std::to_string(i->get());
  }
  if (const auto* f = node.as_floating_point()) {
    return fmt::format("{}", f->get());
  }
  if (const auto* b = node.as_boolean()) {
    return b->get() ? "true" : "false";
  }
  return "<date or time>";
}

std::string type_name(const toml::node& node) {
  switch (node.type()) {
  case toml::node_type::table:
    return "a table";
  case toml::node_type::array:
    return "an array";
  case toml::node_type::string:
    return "a string";
  case toml::node_type::integer:
    return "an integer";
  case toml::node_type::floating_point:
    return "a float";
  case toml::node_type::boolean:
    return "a boolean";
  default:
    return "a date or time";
  }
}

// ---------------------------------------------------------------------------------------------
// Where a key sits in the file.

/// A table of the file: a section, and the entry index for arrays of tables.
struct Place {
  std::string_view section;
  int index = -1;
};

std::string label(const Place& p) {
  if (p.section == "wall.motion" || p.section == "solid.motion") {
    return fmt::format("[[{}]] #{} [motion]", p.section.substr(0, p.section.find('.')), p.index);
  }
  if (p.index >= 0) {
    return fmt::format("[[{}]] #{}", p.section, p.index);
  }
  return fmt::format("[{}]", p.section);
}

std::string label(const Place& p, std::string_view key) {
  return fmt::format("{} {}", label(p), key);
}

/// Builds the CaseConfig from the TOML tree, checking as it goes. Every failure throws a
/// CaseError whose message starts with where().
class CaseReader {
public:
  CaseReader(std::string source, std::vector<std::string> overrides)
      : source_(std::move(source)), override_texts_(std::move(overrides)) {}

  CaseConfig read(std::string_view text);

private:
  std::string source_;
  std::vector<std::string> override_texts_;
  toml::table root_;
  std::map<const toml::node*, std::string> overridden_; ///< node -> the override that set it
  CaseConfig config_;
  int dim_ = 2;

  // --- locations and failures
  [[nodiscard]] std::string where(const toml::node* node) const {
    if (node == nullptr) {
      return source_;
    }
    if (auto it = overridden_.find(node); it != overridden_.end()) {
      return fmt::format("{} (override '{}')", source_, it->second);
    }
    const auto line = node->source().begin.line;
    return line > 0 ? fmt::format("{}:{}", source_, line) : source_;
  }
  [[noreturn]] void fail(const toml::node* node, const std::string& what) const {
    throw CaseError(fmt::format("{}: {}", where(node), what));
  }
  const toml::table* table_of(const Place& p) const;
  const toml::node* node_of(const Place& p, std::string_view key) const {
    const auto* t = table_of(p);
    return t ? t->get(key) : nullptr;
  }
  /// "file:line: [section] key = value: problem", at the key if given, else at its table.
  [[noreturn]] void fail_key(const Place& p, std::string_view key,
                             const std::string& problem) const {
    if (const auto* node = node_of(p, key)) {
      fail(node, fmt::format("{} = {}: {}", label(p, key), format_node(*node), problem));
    }
    fail(table_of(p), fmt::format("{}: {}", label(p, key), problem));
  }

  // --- stages
  void parse_text(std::string_view text);
  void apply_override(const std::string& text);
  void check_structure() const;
  void check_table_keys(const toml::table& table, const Place& p) const;
  void read_sections();
  void read_section(const Place& p, KeyTarget target);
  KeyValue read_value(const toml::node& node, const KeySpec& key, const Place& p) const;
  KeyValue read_vector(const toml::node& node, const KeySpec& key, const Place& p,
                       std::size_t n) const;
  void check_range(const toml::node& node, const KeySpec& key, const Place& p, double v) const;
  void fill_and_check_fluid(std::size_t i);
  void check_block_size(const Place& p, const char* key, double particles);
  void check_box(const Place& p, FluidSpec& f);
  void check_polygon(const Place& p, FluidSpec& f);
  void fill_and_check_walls();
  void fill_and_check_motion(MotionSpec& m, const Place& p, const std::vector<double>& point);
  [[nodiscard]] std::optional<double> depth_at(const std::vector<double>& point) const;
  void fill_and_check_dampings();
  void fill_and_check_solids();
  template <int D> void check_blocks_against_solids() const;
  void fill_names();
  void check_domain();
  void fill_output();
  void check_probes() const;
  void check_blocks_against_walls() const;
  void check_probes_and_gauges() const;
  void check_blocks_overlap() const;
  void fill_and_check_c0();
};

const toml::table* CaseReader::table_of(const Place& p) const {
  if (p.section == "wall.motion" || p.section == "solid.motion") {
    const auto* owner = table_of({p.section.substr(0, p.section.find('.')), p.index});
    return owner ? owner->get_as<toml::table>("motion") : nullptr;
  }
  const toml::node* node = root_.get(p.section);
  if (node == nullptr) {
    return nullptr;
  }
  if (p.index < 0) {
    return node->as_table();
  }
  const auto* array = node->as_array();
  return array ? array->get_as<toml::table>(static_cast<std::size_t>(p.index)) : nullptr;
}

void CaseReader::parse_text(std::string_view text) {
  try {
    root_ = toml::parse(text, std::string_view{source_});
  } catch (const toml::parse_error& e) {
    throw CaseError(fmt::format("{}:{}:{}: TOML syntax error: {}", source_, e.source().begin.line,
                                e.source().begin.column, e.description()));
  }
}

// --- overrides: "a.b.c=value", applied to the tree before anything is read.

void CaseReader::apply_override(const std::string& text) {
  const auto bad = [&](const std::string& why) {
    throw CaseError(fmt::format("{}: override '{}': {}", source_, text, why));
  };
  const auto eq = text.find('=');
  if (eq == std::string::npos) {
    bad("expected section.key=value");
  }
  const auto trim = [](std::string s) {
    const auto b = s.find_first_not_of(" \t");
    const auto e = s.find_last_not_of(" \t");
    return b == std::string::npos ? std::string{} : s.substr(b, e - b + 1);
  };
  const std::string path = trim(text.substr(0, eq));
  const std::string value_text = trim(text.substr(eq + 1));
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const auto dot_pos = path.find('.', start);
    parts.push_back(path.substr(start, dot_pos - start));
    if (dot_pos == std::string::npos) {
      break;
    }
    start = dot_pos + 1;
  }
  // "probe=[]": no [[probe]] at all (a case derived from another whose probes it does not want).
  if (parts.size() == 1 && value_text == "[]") {
    const auto* s = find_section(parts[0]);
    if (s == nullptr || !s->array)
      bad(fmt::format("only an array of tables ([[probe]], [[gauge]], ...) can be emptied with "
                      "name=[]; '{}' is not one",
                      parts[0]));
    root_.erase(parts[0]);
    return;
  }
  if (parts.size() < 2 ||
      std::any_of(parts.begin(), parts.end(), [](const std::string& s) { return s.empty(); })) {
    bad("expected section.key=value (or table.index.key=value for [[tables]], or name=[] to "
        "remove every [[name]])");
  }
  toml::table value_doc;
  try {
    value_doc = toml::parse("v = " + value_text);
  } catch (const toml::parse_error& e) {
    bad(fmt::format("the value '{}' is not TOML ({}); strings need quotes, e.g. "
                    "output.dir=\"results\"",
                    value_text, e.description()));
  }
  // Walk down to the table holding the key, creating plain tables that are missing (an
  // override may set a key of a section the file leaves out) but never entries of [[arrays]].
  toml::table* table = &root_;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    const std::string& name = parts[i];
    toml::node* next = table->get(name);
    if (next == nullptr) {
      if (const auto* s = find_section(name); s != nullptr && s->array && table == &root_) {
        bad(fmt::format("the case has no [[{}]] to override", name));
      }
      table->insert(name, toml::table{});
      next = table->get(name);
      overridden_[next] = text;
    }
    if (auto* array = next->as_array()) {
      const std::string index = i + 2 < parts.size() ? parts[i + 1] : std::string{};
      const bool numeric =
          !index.empty() && index.size() < 10 &&
          std::all_of(index.begin(), index.end(), [](char c) { return c >= '0' && c <= '9'; });
      if (!numeric || std::stoul(index) >= array->size()) {
        bad(fmt::format("the case has {1} [[{0}]] table{3}: name one by its index (0 to {2}), "
                        "as in {0}.0.key=value",
                        name, array->size(), array->size() - 1, array->size() == 1 ? "" : "s"));
      }
      next = array->get(std::stoul(index));
      ++i;
    }
    table = next->as_table();
    if (table == nullptr) {
      bad(fmt::format("'{}' is a value, not a table", name));
    }
  }
  value_doc.get("v")->visit([&](auto&& v) { table->insert_or_assign(parts.back(), std::move(v)); });
  overridden_[table->get(parts.back())] = text;
}

// --- structure: every table and key must be known, before any value is read.

void CaseReader::check_structure() const {
  std::vector<std::string> top_names;
  for (const auto& s : case_sections()) {
    if (s.name.find('.') == std::string_view::npos) {
      top_names.emplace_back(s.name);
    }
  }
  for (auto&& [key, node] : root_) {
    const std::string name(key.str());
    const SectionSpec* section = name.find('.') == std::string::npos ? find_section(name) : nullptr;
    if (section == nullptr && !node.is_table() && !node.is_array_of_tables()) {
      std::vector<std::string> homes;
      for (const auto& k : case_keys()) {
        if (k.key == name && k.section.find('.') == std::string_view::npos) {
          homes.push_back(fmt::format("[{}]", k.section));
        }
      }
      fail(&node,
           fmt::format("key '{}' is outside any table; {}", name,
                       homes.empty() ? "keys belong under a table header such as [simulation]"
                                     : "it belongs under " + join(homes, " or ")));
    }
    if (section == nullptr) {
      fail(&node, fmt::format("unknown table [{}];{} valid tables: {}", name,
                              suggestion(name, top_names), join(top_names, ", ")));
    }
    if (section->array) {
      if (!node.is_array_of_tables()) {
        fail(&node,
             fmt::format("'{0}' must be an array of tables: write [[{0}]], once per {0}", name));
      }
      const auto& array = *node.as_array();
      for (std::size_t i = 0; i < array.size(); ++i) {
        check_table_keys(*array.get_as<toml::table>(i), {section->name, static_cast<int>(i)});
      }
    } else {
      if (!node.is_table()) {
        fail(&node, fmt::format("'{0}' must be a single table: write [{0}]", name));
      }
      check_table_keys(*node.as_table(), {section->name, -1});
    }
  }
}

void CaseReader::check_table_keys(const toml::table& table, const Place& p) const {
  const auto keys = section_keys(p.section);
  std::vector<std::string> names;
  for (const auto* k : keys) {
    names.emplace_back(k->key);
  }
  const bool moves = p.section == "wall" || p.section == "solid";
  if (moves) {
    names.emplace_back("motion");
  }
  for (auto&& [key, node] : table) {
    const std::string name(key.str());
    if (moves && name == "motion") {
      if (!node.is_table()) {
        fail(&node, fmt::format("{0}: must be a table: write [{1}.motion] after the [[{1}]] keys",
                                label(p, name), p.section));
      }
      check_table_keys(*node.as_table(),
                       {p.section == "wall" ? "wall.motion" : "solid.motion", p.index});
      continue;
    }
    if (find_key(p.section, name) != nullptr) {
      continue;
    }
    std::vector<std::string> elsewhere;
    for (const auto& k : case_keys()) {
      if (k.key == name) {
        elsewhere.push_back(fmt::format("[{}]", k.section));
      }
    }
    const std::string hint =
        elsewhere.empty() ? "" : fmt::format(" ('{}' is a key of {})", name, join(elsewhere, ", "));
    fail(&node, fmt::format("{}: unknown key '{}' in {};{}{} valid keys: {}", label(p, name), name,
                            label(p), suggestion(name, names), hint, join(names, ", ")));
  }
}

// --- values

void CaseReader::check_range(const toml::node& node, const KeySpec& key, const Place& p,
                             double v) const {
  if (!std::isfinite(v)) {
    fail(&node,
         fmt::format("{} = {}: must be a finite number", label(p, key.key), format_node(node)));
  }
  if (!key.range.contains(v)) {
    fail(&node, fmt::format("{} = {}: must be {} ({})", label(p, key.key), format_node(node),
                            key.range.describe(), key.range.why));
  }
}

KeyValue CaseReader::read_vector(const toml::node& node, const KeySpec& key, const Place& p,
                                 std::size_t n) const {
  const auto wrong = [&]() {
    fail(&node, fmt::format("{} = {}: must be an array of {} number{} ({}, dimension = {})",
                            label(p, key.key), format_node(node), n, n == 1 ? "" : "s",
                            key.description, dim_));
  };
  // A 2D horizontal position has one component; accept it without brackets too.
  if (key.kind == KeyKind::Horizontal && n == 1 && node.is_number()) {
    return std::vector<double>{node.value<double>().value()};
  }
  const auto* array = node.as_array();
  if (array == nullptr || array->size() != n) {
    wrong();
  }
  std::vector<double> out;
  for (const auto& item : *array) {
    if (!item.is_number()) {
      wrong();
    }
    out.push_back(item.value<double>().value());
    if (!std::isfinite(out.back())) {
      fail(&node,
           fmt::format("{} = {}: components must be finite", label(p, key.key), format_node(node)));
    }
  }
  return out;
}

KeyValue CaseReader::read_value(const toml::node& node, const KeySpec& key, const Place& p) const {
  const auto wrong_type = [&](const std::string& expected) {
    fail(&node, fmt::format("{} = {}: must be {}, not {} ({})", label(p, key.key),
                            format_node(node), expected, type_name(node), key.description));
  };
  switch (key.kind) {
  case KeyKind::Float: {
    if (!node.is_number()) {
      wrong_type("a number");
    }
    const double v = node.value<double>().value();
    check_range(node, key, p, v);
    return v;
  }
  case KeyKind::Int: {
    if (!node.is_integer()) {
      wrong_type("an integer");
    }
    const auto v = node.as_integer()->get();
    check_range(node, key, p, static_cast<double>(v));
    return v;
  }
  case KeyKind::Bool:
    if (!node.is_boolean()) {
      wrong_type("true or false");
    }
    return node.as_boolean()->get();
  case KeyKind::String:
    if (!node.is_string()) {
      wrong_type("a string");
    }
    return node.as_string()->get();
  case KeyKind::Choice: {
    if (!node.is_string()) {
      wrong_type("one of " + quoted_choices(key.choices));
    }
    const std::string v = node.as_string()->get();
    if (std::find(key.choices.begin(), key.choices.end(), v) == key.choices.end()) {
      fail(&node, fmt::format("{} = {}: must be one of {}", label(p, key.key), quote(v),
                              quoted_choices(key.choices)));
    }
    return v;
  }
  case KeyKind::ChoiceList: {
    const auto* array = node.as_array();
    if (array == nullptr) {
      wrong_type("an array of strings among " + quoted_choices(key.choices));
    }
    std::vector<std::string> out;
    for (const auto& item : *array) {
      const auto* s = item.as_string();
      const std::string v = s ? s->get() : std::string{};
      if (s == nullptr ||
          std::find(key.choices.begin(), key.choices.end(), v) == key.choices.end()) {
        const std::string note =
            v == "position" ? " (the position is always written)" : std::string{};
        fail(&node,
             fmt::format("{} = {}: {} is not a valid entry{}; valid: {}", label(p, key.key),
                         format_node(node), format_node(item), note, quoted_choices(key.choices)));
      }
      if (std::find(out.begin(), out.end(), v) != out.end()) {
        fail(&node, fmt::format("{} = {}: {} is listed twice", label(p, key.key), format_node(node),
                                quote(v)));
      }
      out.push_back(v);
    }
    return out;
  }
  case KeyKind::Vector:
    return read_vector(node, key, p, static_cast<std::size_t>(dim_));
  case KeyKind::Horizontal:
    return read_vector(node, key, p, static_cast<std::size_t>(dim_ - 1));
  case KeyKind::Numbers: {
    const auto* array = node.as_array();
    if (array == nullptr || array->empty()) {
      wrong_type("a non-empty array of numbers");
    }
    std::vector<double> out;
    for (const auto& item : *array) {
      if (!item.is_number()) {
        fail(&node, fmt::format("{} = {}: {} is not a number ({})", label(p, key.key),
                                format_node(node), format_node(item), key.description));
      }
      const double v = item.value<double>().value();
      if (!std::isfinite(v) || !key.range.contains(v)) {
        fail(&node,
             fmt::format("{} = {}: every entry must be {} ({}); {} is not", label(p, key.key),
                         format_node(node), key.range.unbounded() ? "finite" : key.range.describe(),
                         key.range.why, format_node(item)));
      }
      out.push_back(v);
    }
    return out;
  }
  case KeyKind::Points2: {
    const auto* array = node.as_array();
    if (array == nullptr) {
      wrong_type("an array of [x, z] pairs");
    }
    std::vector<std::vector<double>> out;
    for (const auto& item : *array) {
      out.push_back(std::get<std::vector<double>>(read_vector(item, key, p, 2)));
    }
    return out;
  }
  }
  return std::monostate{};
}

/// The value of a Literal default, read exactly like a value written in the file so that the
/// schema's text is the single source of the default.
KeyValue literal_default(const KeySpec& key) {
  const toml::table doc = toml::parse("v = " + std::string(key.default_text));
  const toml::node& node = *doc.get("v");
  switch (key.kind) {
  case KeyKind::Float:
    return node.value<double>().value();
  case KeyKind::Int:
    return node.as_integer()->get();
  case KeyKind::Bool:
    return node.as_boolean()->get();
  default:
    return node.as_string()->get();
  }
}

/// The preset's literal for `key`, or nullptr.
const std::string_view* preset_literal(const SchemePreset* preset, std::string_view key) {
  if (preset == nullptr) return nullptr;
  for (const auto& [k, v] : preset->values)
    if (k == key) return &v;
  return nullptr;
}

void CaseReader::read_section(const Place& p, KeyTarget target) {
  const toml::table* table = table_of(p);
  // [scheme]: the preset, read first, gives the defaults of the keys the case leaves out.
  const SchemePreset* preset = nullptr;
  if (p.section == "scheme") {
    const KeySpec* key = find_key("scheme", "preset");
    const toml::node* node = table ? table->get("preset") : nullptr;
    const KeyValue v = node ? read_value(*node, *key, p) : literal_default(*key);
    preset = find_scheme_preset(std::get<std::string>(v));
  }
  for (const auto* key : section_keys(p.section)) {
    const toml::node* node = table ? table->get(key->key) : nullptr;
    if (node != nullptr) {
      key->set(target, read_value(*node, *key, p));
    } else if (const std::string_view* literal = preset_literal(preset, key->key)) {
      KeySpec with_preset = *key;
      with_preset.default_text = *literal;
      key->set(target, literal_default(with_preset));
    } else if (key->presence == Presence::Literal) {
      key->set(target, literal_default(*key));
    } else if (key->presence == Presence::Required) {
      fail(table, fmt::format("{}: missing key '{}' ({}{}); it is required", label(p), key->key,
                              key->description,
                              key->units.empty() ? "" : ", in " + std::string(key->units)));
    }
  }
}

int table_line(const toml::table* t) {
  return t ? static_cast<int>(t->source().begin.line) : 0;
}

void CaseReader::read_sections() {
  const toml::table* sim = root_.get_as<toml::table>("simulation");
  if (sim == nullptr) {
    fail(nullptr, "missing table [simulation]: it must give at least dx (the particle spacing, "
                  "m) and t_end (the simulated duration, s)");
  }
  // The dimension decides how many components every vector has, so it is read first.
  if (const auto* node = sim->get("dimension")) {
    dim_ = static_cast<int>(std::get<std::int64_t>(
        read_value(*node, *find_key("simulation", "dimension"), {"simulation", -1})));
  }
  read_section({"simulation", -1}, &config_.simulation);
  read_section({"scheme", -1}, &config_.scheme);
  read_section({"domain", -1}, &config_.domain);
  read_section({"output", -1}, &config_.output);
  read_section({"parallel", -1}, &config_.parallel);
  const auto entries = [&](std::string_view name) {
    const auto* a = root_.get_as<toml::array>(name);
    return a ? static_cast<int>(a->size()) : 0;
  };
  config_.fluids.resize(static_cast<std::size_t>(entries("fluid")));
  for (int i = 0; i < entries("fluid"); ++i) {
    auto& f = config_.fluids[static_cast<std::size_t>(i)];
    read_section({"fluid", i}, &f);
    f.line = table_line(table_of({"fluid", i}));
  }
  config_.walls.resize(static_cast<std::size_t>(entries("wall")));
  for (int i = 0; i < entries("wall"); ++i) {
    auto& w = config_.walls[static_cast<std::size_t>(i)];
    read_section({"wall", i}, &w);
    read_section({"wall.motion", i}, &w.motion);
    w.line = table_line(table_of({"wall", i}));
  }
  config_.solids.resize(static_cast<std::size_t>(entries("solid")));
  for (int i = 0; i < entries("solid"); ++i) {
    auto& s = config_.solids[static_cast<std::size_t>(i)];
    read_section({"solid", i}, &s);
    read_section({"solid.motion", i}, &s.motion);
    s.line = table_line(table_of({"solid", i}));
  }
  config_.probes.resize(static_cast<std::size_t>(entries("probe")));
  for (int i = 0; i < entries("probe"); ++i) {
    auto& pr = config_.probes[static_cast<std::size_t>(i)];
    read_section({"probe", i}, &pr);
    pr.line = table_line(table_of({"probe", i}));
  }
  config_.dampings.resize(static_cast<std::size_t>(entries("damping")));
  for (int i = 0; i < entries("damping"); ++i) {
    auto& d = config_.dampings[static_cast<std::size_t>(i)];
    read_section({"damping", i}, &d);
    d.line = table_line(table_of({"damping", i}));
  }
  config_.gauges.resize(static_cast<std::size_t>(entries("gauge")));
  for (int i = 0; i < entries("gauge"); ++i) {
    auto& g = config_.gauges[static_cast<std::size_t>(i)];
    read_section({"gauge", i}, &g);
    g.line = table_line(table_of({"gauge", i}));
  }
}

// --- consistency of the whole case

void CaseReader::check_block_size(const Place& p, const char* key, double particles) {
  if (!(particles <= kMaxBlockParticles)) {
    fail_key(p, key,
             fmt::format("the block would hold about {:.3g} particles at dx = {} m, more than the "
                         "{:.0f} houle can number; increase simulation.dx or shrink the block",
                         particles, config_.simulation.dx, kMaxBlockParticles));
  }
}

void CaseReader::check_box(const Place& p, FluidSpec& f) {
  if (!f.vertices.empty()) {
    fail_key(p, "vertices",
             "only a polygon block has vertices; a box takes min and max "
             "(or set type = \"polygon\")");
  }
  for (const char* key : {"min", "max"}) {
    if (node_of(p, key) == nullptr) {
      fail_key(p, key,
               fmt::format("missing: a box needs min and max (its corners, m, {} "
                           "components each)",
                           dim_));
    }
  }
  check_block_size(p, "max", lattice_points_estimate(f.min, f.max, config_.simulation.dx));
  for (std::size_t a = 0; a < f.min.size(); ++a) {
    if (f.min[a] >= f.max[a]) {
      fail_key(p, "max",
               fmt::format("must exceed min = {} in every component (component {}: "
                           "{} <= {}); the box would be empty",
                           format_vector(f.min), a, f.max[a], f.min[a]));
    }
    if (lattice_count(f.min[a], f.max[a], config_.simulation.dx) == 0) {
      fail_key(p, "max",
               fmt::format("the box is thinner than dx/2 = {} m along axis {}, so "
                           "it holds no particle; make it at least dx thick",
                           0.5 * config_.simulation.dx, a));
    }
  }
}

void CaseReader::check_polygon(const Place& p, FluidSpec& f) {
  if (dim_ != 2) {
    fail_key(p, "type", "polygon blocks exist in 2D only (dimension = 3 here); use a box");
  }
  for (const char* key : {"min", "max"}) {
    if (node_of(p, key) != nullptr) {
      fail_key(p, key, "only a box has min and max; a polygon takes vertices");
    }
  }
  if (f.vertices.size() < 3) {
    fail_key(p, "vertices",
             fmt::format("a polygon needs at least 3 vertices, not {}", f.vertices.size()));
  }
  const Polygon poly{f.vertices};
  const auto n = f.vertices.size();
  const auto intersects = [&](std::pair<std::size_t, std::size_t> edges) {
    fail_key(p, "vertices",
             fmt::format("the polygon intersects itself: edge {} -> {} meets edge {} -> {}; "
                         "list the vertices in order along the boundary",
                         format_vector(f.vertices[edges.first]),
                         format_vector(f.vertices[(edges.first + 1) % n]),
                         format_vector(f.vertices[edges.second]),
                         format_vector(f.vertices[(edges.second + 1) % n])));
  };
  // Crossing edges first: a symmetric bow tie also has zero signed area, and "intersects
  // itself" is the useful message for it.
  if (const auto edges = self_intersection(poly, false)) {
    intersects(*edges);
  }
  const auto lo = poly.lo();
  const auto hi = poly.hi();
  check_block_size(p, "vertices", lattice_points_estimate(lo, hi, config_.simulation.dx));
  const double size = std::hypot(hi[0] - lo[0], hi[1] - lo[1]);
  if (std::abs(poly.signed_area()) <= 1e-12 * size * size) {
    fail_key(p, "vertices", "the polygon has zero area (its vertices are aligned or repeated)");
  }
  if (const auto edges = self_intersection(poly, true)) {
    intersects(*edges);
  }
  if (make_lattice(f, config_.simulation.dx).empty()) {
    fail_key(p, "vertices", "the polygon holds no particle at this dx; enlarge it");
  }
}

void CaseReader::fill_and_check_fluid(std::size_t i) {
  const Place p{"fluid", static_cast<int>(i)};
  auto& f = config_.fluids[i];
  if (f.type == "box") {
    check_box(p, f);
  } else {
    check_polygon(p, f);
  }
  if (f.velocity.empty()) {
    f.velocity.assign(static_cast<std::size_t>(dim_), 0.0);
  }
}

void CaseReader::fill_and_check_walls() {
  for (std::size_t i = 0; i < config_.walls.size(); ++i) {
    auto& w = config_.walls[i];
    const Place p{"wall", static_cast<int>(i)};
    const double n = norm(w.normal);
    if (n == 0.0) {
      fail_key(p, "normal",
               "a zero vector has no direction; give the normal pointing into "
               "the fluid, e.g. [0, 1] for a bottom");
    }
    for (auto& c : w.normal) {
      c /= n;
    }
    const Place m{"wall.motion", static_cast<int>(i)};
    if (w.motion.direction.empty()) {
      w.motion.direction = w.normal;
    }
    const double d = norm(w.motion.direction);
    if (d == 0.0) {
      fail_key(m, "direction",
               "a zero vector has no direction; leave it out to move along "
               "the normal");
    }
    for (auto& c : w.motion.direction) {
      c /= d;
    }
  }
}

/// Still-water depth at a wall: from the lowest bottom to the highest top of the blocks whose
/// horizontal extent reaches the wall's point (within dx).
std::optional<double> CaseReader::depth_at(const std::vector<double>& point) const {
  const double dx = config_.simulation.dx;
  std::optional<double> bottom, top;
  for (const auto& f : config_.fluids) {
    std::vector<double> lo = f.min, hi = f.max;
    if (f.type == "polygon") {
      const Polygon poly{f.vertices};
      lo = poly.lo();
      hi = poly.hi();
    }
    bool reaches = true;
    for (std::size_t a = 0; a + 1 < point.size(); ++a) {
      reaches = reaches && point[a] >= lo[a] - dx && point[a] <= hi[a] + dx;
    }
    if (!reaches) {
      continue;
    }
    const auto [b, t] = vertical_extent(f);
    bottom = bottom ? std::min(*bottom, b) : b;
    top = top ? std::max(*top, t) : t;
  }
  if (!bottom) {
    return std::nullopt;
  }
  return *top - *bottom;
}

/// The keys of each motion law, their defaults, and the law's own consistency (the wave-maker is
/// built once here so that an impossible one is reported with the case's file and line).
void CaseReader::fill_and_check_motion(MotionSpec& m, const Place& p,
                                       const std::vector<double>& point) {
  const std::string& type = m.type;
  const auto given = [&](const char* key) { return node_of(p, key) != nullptr; };
  // The keys each law takes (besides type and direction). Optional keys are checked by presence;
  // keys with a literal default (always written to used-parameters.toml) by value.
  static const std::map<std::string, std::vector<std::string>> takes = {
      {"fixed", {}},
      {"sinusoidal", {"amplitude", "period", "ramp_periods"}},
      {"piston_regular", {"height", "amplitude", "period", "depth", "ramp_periods"}},
      {"piston_solitary", {"height", "depth", "start_time"}},
      {"piston_focused", {"heights", "depth", "focus_distance", "focus_time"}},
      {"time_series", {"file"}},
  };
  const auto& own = takes.at(type);
  const auto uses = [&](std::string_view key) {
    return std::find(own.begin(), own.end(), key) != own.end();
  };
  const std::string own_list =
      own.empty() ? std::string("no other key than direction") : "the keys " + join(own, ", ");
  const auto not_used = [&](const char* key) {
    fail_key(p, key, fmt::format("not a key of type {}, which takes {}", quote(type), own_list));
  };
  for (const char* key : {"height", "heights", "depth", "focus_distance", "focus_time"}) {
    if (given(key) && !uses(key)) {
      not_used(key);
    }
  }
  if (!m.file.empty() && !uses("file")) {
    not_used("file"); // by value: used-parameters.toml writes file = "" for every motion
  }
  if (type != "sinusoidal" && type != "piston_regular") {
    if (m.amplitude != 0.0) {
      not_used("amplitude");
    }
    if (m.ramp_periods != 0.0) {
      not_used("ramp_periods");
    }
  }
  if (type != "piston_solitary" && m.start_time != 0.0) {
    not_used("start_time");
  }
  const auto missing = [&](const char* key, const std::string& what) {
    fail_key(p, key, fmt::format("missing: type {} needs {}", quote(type), what));
  };
  const double g = norm(config_.simulation.gravity);
  const bool piston = type.rfind("piston_", 0) == 0;
  if (piston) {
    if (g == 0.0) {
      fail_key(p, "type",
               "a wave-maker needs gravity: the stroke and the trajectory follow from the "
               "dispersion of gravity waves");
    }
    if (!m.depth) {
      m.depth = depth_at(point);
      if (!m.depth) {
        missing("depth",
                fmt::format("the water depth at the paddle (m), and no [[fluid]] block reaches "
                            "the point {} to take it from",
                            format_vector(point)));
      }
    }
  }
  const auto build = [&](const char* key, auto&& make) {
    try {
      make();
    } catch (const std::invalid_argument& e) {
      fail_key(p, key, e.what());
    } catch (const std::domain_error& e) {
      fail_key(p, key, e.what());
    }
  };
  if (type == "piston_regular") {
    if (!given("ramp_periods")) {
      m.ramp_periods = 3.0;
    }
    if (m.height && given("amplitude") &&
        std::abs(*m.height - 2.0 * m.amplitude) > 1e-12 * std::abs(*m.height)) {
      fail_key(p, "amplitude",
               fmt::format("conflicts with height = {} m: give the wave height H or the "
                           "amplitude a = H/2, not both",
                           format_float(*m.height)));
    }
    if (!m.height) {
      if (!given("amplitude")) {
        missing("height", "the wave height H (m), or amplitude = H/2");
      }
      if (!(m.amplitude > 0.0)) {
        fail_key(p, "amplitude", "must be > 0 (the wave amplitude H/2 of piston_regular)");
      }
      m.height = 2.0 * m.amplitude;
    }
    m.amplitude = 0.5 * *m.height;
    build("height",
          [&] { waves::PistonRegularMotion(*m.height, m.period, *m.depth, m.ramp_periods, g); });
  } else if (type == "piston_solitary") {
    if (!m.height) {
      missing("height", "the solitary wave height A above still water (m)");
    }
    if (*m.height >= 0.78 * *m.depth) {
      fail_key(p, "height",
               fmt::format("A/h = {:.3g} with depth = {} m: a solitary wave breaks beyond "
                           "A/h ~ 0.78",
                           *m.height / *m.depth, format_float(*m.depth)));
    }
    build("height", [&] { waves::PistonSolitaryMotion(*m.height, *m.depth, m.start_time, g); });
  } else if (type == "piston_focused") {
    if (m.heights.empty()) {
      missing("heights", "the solitary wave heights A_n (m), e.g. heights = [0.02, 0.03]");
    }
    if (!m.focus_distance) {
      missing("focus_distance", "the distance x_f from the paddle where the crests meet (m)");
    }
    if (!m.focus_time) {
      missing("focus_time", "the time t_f at which the crests meet (s)");
    }
    build("focus_time", [&] {
      waves::PistonFocusedMotion(m.heights, *m.depth, *m.focus_distance, *m.focus_time, g);
    });
  } else if (type == "time_series") {
    if (!given("file") && m.file.empty()) {
      missing("file", "the two-column file 'time, displacement' (s, m)");
    }
    if (m.file.empty()) {
      fail_key(p, "file", "must name a file");
    }
    const std::filesystem::path full =
        std::filesystem::absolute(std::filesystem::path(source_).parent_path() / m.file)
            .lexically_normal();
    try {
      const waves::TimeSeries series = waves::read_time_series(full, full.string());
      waves::TimeSeriesMotion check(series);
      m.series_time = series.time;
      m.series_displacement = series.value;
    } catch (const waves::TimeSeriesError& e) {
      fail_key(p, "file", fmt::format("{} (path relative to the case file's folder)", e.what()));
    }
    m.file = full.string();
  }
}

void CaseReader::fill_and_check_solids() {
  // The force meter and the ghosts mark their walls with one bit of a 64-bit word.
  constexpr std::size_t kMaxBoundaries = 64;
  if (config_.walls.size() + config_.solids.size() > kMaxBoundaries) {
    fail(table_of({config_.solids.empty() ? "wall" : "solid", 0}),
         fmt::format("{} walls and {} solids: houle takes at most {} in all", config_.walls.size(),
                     config_.solids.size(), kMaxBoundaries));
  }
  for (std::size_t i = 0; i < config_.solids.size(); ++i) {
    auto& s = config_.solids[i];
    const Place p{"solid", static_cast<int>(i)};
    const auto given = [&](const char* key) { return node_of(p, key) != nullptr; };
    if (config_.scheme.wall_model != "particles") {
      fail(table_of(p),
           fmt::format("[[solid]] #{}: a solid acts on the fluid through wall particles; set "
                       "wall_model = \"particles\" in [scheme] (the mirror ghosts know only "
                       "planes)",
                       i));
    }
    // The keys each type takes.
    static const std::map<std::string, std::vector<std::string>> takes = {
        {"box", {"min", "max"}}, {"polygon", {"vertices"}}, {"stl", {"file", "scale", "offset"}}};
    for (const char* key : {"min", "max", "vertices", "file", "scale", "offset"}) {
      const auto& keys = takes.at(s.type);
      // scale has a literal default, written to used-parameters.toml: checked by value.
      const bool set = std::string_view(key) == "scale" ? s.scale != 1.0 : given(key);
      if (set && std::find(keys.begin(), keys.end(), key) == keys.end()) {
        fail_key(p, key,
                 fmt::format("a solid of type \"{}\" does not take this key (it takes {})", s.type,
                             fmt::join(keys, ", ")));
      }
    }
    std::string key = "type";
    if (s.type == "box") {
      if (s.min.empty() || s.max.empty()) {
        fail_key(p, s.min.empty() ? "min" : "max", "required for a box: its two corners");
      }
      for (std::size_t a = 0; a < s.min.size(); ++a) {
        if (!(s.min[a] < s.max[a])) {
          fail_key(p, "max",
                   fmt::format("must exceed min = {} in every component (component {})",
                               format_vector(s.min), a));
        }
      }
    } else if (s.type == "polygon") {
      if (dim_ != 2) {
        fail_key(p, "type", "a polygon is a 2D solid; in 3D give a \"box\" or an \"stl\" file");
      }
      if (s.vertices.size() < 3) {
        fail_key(p, "vertices", "a polygon needs at least 3 [x, z] vertices");
      }
      key = "vertices";
    } else {
      if (dim_ != 3) {
        fail_key(p, "type",
                 "an STL surface is a 3D solid; in 2D give a \"box\" or a "
                 "\"polygon\"");
      }
      if (s.file.empty()) {
        fail_key(p, "file", "required for an stl solid: the STL file (binary or ASCII)");
      }
      s.file = std::filesystem::absolute(std::filesystem::path(source_).parent_path() / s.file)
                   .lexically_normal()
                   .string();
      if (s.offset.empty()) {
        s.offset.assign(3, 0.0);
      }
      key = "file";
    }
    // The lower corner of its bounding box: where a wave-maker built as a solid takes its depth.
    std::vector<double> corner;
    try {
      if (dim_ == 2) {
        const Solid<2> solid = make_solid<2>(s);
        corner = {solid.lo()[0], solid.lo()[1]};
      } else {
        const Solid<3> solid = make_solid<3>(s);
        corner = {solid.lo()[0], solid.lo()[1], solid.lo()[2]};
      }
    } catch (const SolidError& e) {
      fail_key(p, key, e.what());
    }
    // A solid has no normal to move along: a moving one names its direction.
    const Place m{"solid.motion", static_cast<int>(i)};
    if (s.motion.type != "fixed" && s.motion.direction.empty()) {
      fail_key(m, "direction",
               fmt::format("missing: a moving solid needs the direction of its motion, e.g. [1, "
                           "0{}] along x",
                           dim_ == 3 ? ", 0" : ""));
    }
    if (!s.motion.direction.empty()) {
      const double d = norm(s.motion.direction);
      if (d == 0.0) {
        fail_key(m, "direction", "a zero vector has no direction");
      }
      for (auto& c : s.motion.direction) {
        c /= d;
      }
    }
    fill_and_check_motion(s.motion, m, corner);
  }
}

/// No fluid particle may start inside a solid.
template <int D> void CaseReader::check_blocks_against_solids() const {
  const double dx = config_.simulation.dx;
  for (std::size_t k = 0; k < config_.solids.size(); ++k) {
    const Solid<D> solid = make_solid<D>(config_.solids[k]);
    for (std::size_t i = 0; i < config_.fluids.size(); ++i) {
      const Lattice lattice = make_lattice(config_.fluids[i], dx);
      std::vector<double> inside;
      lattice.any_point([&](const std::vector<double>& q) {
        Vec<D> x;
        for (int a = 0; a < D; ++a) {
          x[a] = q[static_cast<std::size_t>(a)];
        }
        if (solid.near_box(x, 0.0) && solid.contains(x)) {
          inside = q;
          return true;
        }
        return false;
      });
      if (!inside.empty()) {
        fail(table_of({"fluid", static_cast<int>(i)}),
             fmt::format("[[fluid]] #{}: its particle at {} lies inside [[solid]] '{}' (line "
                         "{}); a block must leave the solids out (several blocks, or a polygon "
                         "block, around them)",
                         i, format_vector(inside), config_.solids[k].name, config_.solids[k].line));
      }
    }
  }
}

void CaseReader::fill_and_check_dampings() {
  const VelocityScales v = velocity_scales(config_);
  for (std::size_t i = 0; i < config_.dampings.size(); ++i) {
    auto& d = config_.dampings[i];
    const Place p{"damping", static_cast<int>(i)};
    if (d.axis > dim_ - 2) {
      fail_key(p, "axis",
               fmt::format("must be 0 in 2D (the zone runs along the horizontal axis x; axis 1 "
                           "is vertical here)"));
    }
    if (!d.relaxation) {
      d.relaxation = v.height > 0.0 ? std::sqrt(norm(config_.simulation.gravity) / v.height) : 0.0;
    }
  }
}

/// Default names, then their validity and uniqueness: names label CSV columns and messages.
void CaseReader::fill_names() {
  const auto check = [&](std::string_view section, std::vector<std::string*> names) {
    std::map<std::string, int> seen;
    for (std::size_t i = 0; i < names.size(); ++i) {
      const Place p{section, static_cast<int>(i)};
      std::string& name = *names[i];
      if (node_of(p, "name") == nullptr) {
        name = fmt::format("{}{}", section, i);
      }
      const bool valid = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
      });
      if (!valid) {
        fail_key(p, "name",
                 "a name is made of letters, digits, '_', '-' and '.' (it labels "
                 "output columns)");
      }
      if (auto [it, inserted] = seen.emplace(name, static_cast<int>(i)); !inserted) {
        fail_key(p, "name",
                 fmt::format("duplicate name: [[{}]] #{} is already called {}; "
                             "names must be unique",
                             section, it->second, quote(name)));
      }
    }
  };
  std::vector<std::string*> names;
  for (auto& w : config_.walls) {
    names.push_back(&w.name);
  }
  check("wall", names);
  names.clear();
  for (auto& s : config_.solids) {
    names.push_back(&s.name);
  }
  check("solid", names);
  // Walls and solids share the columns of forces.csv.
  for (std::size_t i = 0; i < config_.solids.size(); ++i) {
    for (const auto& w : config_.walls) {
      if (w.name == config_.solids[i].name) {
        fail_key({"solid", static_cast<int>(i)}, "name",
                 fmt::format("[[wall]] '{}' (line {}) has this name already; walls and solids "
                             "share the columns of forces.csv, so their names must differ",
                             w.name, w.line));
      }
    }
  }
  names.clear();
  for (auto& pr : config_.probes) {
    names.push_back(&pr.name);
  }
  check("probe", names);
  names.clear();
  for (auto& g : config_.gauges) {
    names.push_back(&g.name);
  }
  check("gauge", names);
}

void CaseReader::check_domain() {
  const auto& d = config_.domain;
  const Place p{"domain", -1};
  if (d.min.empty() != d.max.empty()) {
    fail_key(p, d.min.empty() ? "min" : "max",
             "give both min and max of the domain, or neither (automatic)");
  }
  for (std::size_t a = 0; a < d.min.size(); ++a) {
    if (d.min[a] >= d.max[a]) {
      fail_key(p, "max",
               fmt::format("must exceed min = {} in every component (component {})",
                           format_vector(d.min), a));
    }
  }
}

void CaseReader::fill_output() {
  auto& o = config_.output;
  if (o.fields.empty()) {
    for (auto f : find_key("output", "fields")->choices) {
      o.fields.emplace_back(f);
    }
  }
  // The defaults chain: particle outputs from t_end, samples from the output interval.
  if (o.interval == 0.0) {
    o.interval = config_.simulation.t_end / 20.0;
  }
  if (o.probe_interval == 0.0) {
    o.probe_interval = o.interval / 10.0;
  }
  if (o.gauge_interval == 0.0) {
    o.gauge_interval = o.probe_interval;
  }
  if (o.diagnostics_interval == 0.0) {
    o.diagnostics_interval = o.probe_interval;
  }
  if (o.force_interval == 0.0) {
    o.force_interval = o.probe_interval;
  }
}

/// A probe's sensing area lies on a wall and in front of the others (docs/wall-forces.md,
/// "Pressure probes"). A filter window of fewer than 2 samples is a warning (case_warnings.cpp).
void CaseReader::check_probes() const {
  const double dx = config_.simulation.dx;
  for (std::size_t i = 0; i < config_.probes.size(); ++i) {
    const ProbeSpec& pr = config_.probes[i];
    const Place p{"probe", static_cast<int>(i)};
    if (pr.diameter > 0.0) {
      double nearest = 0.0;
      const auto on = probe_wall(config_, pr, &nearest);
      if (!on) {
        fail_key(p, "diameter",
                 config_.walls.empty()
                     ? std::string("a sensing area lies on a wall, and the case has none")
                     : fmt::format("a sensing area lies on a wall: `point` must be within dx/2 = "
                                   "{} m of a wall's plane, the nearest is {} m away; use "
                                   "diameter = 0 for a probe inside the fluid",
                                   0.5 * dx, nearest));
      }
      const WallSpec& wall = config_.walls[*on];
      for (std::size_t w = 0; w < config_.walls.size(); ++w) {
        if (w == *on) continue;
        const WallSpec& other = config_.walls[w];
        double d = 0.0;
        for (std::size_t k = 0; k < pr.point.size() && k < other.point.size(); ++k)
          d += (pr.point[k] - other.point[k]) * other.normal[k];
        d /= norm(other.normal);
        const double reach = sensing_reach(wall, other, 0.5 * pr.diameter);
        if (d < reach - lattice_tolerance * dx) {
          fail_key(p, "diameter",
                   fmt::format("the sensing area on wall {} reaches behind wall {}: its centre is "
                               "{} m in front of it, the area reaches {} m towards it; move the "
                               "probe or make it at most {} m across",
                               quote(wall.name), quote(other.name), d, reach,
                               d > 0.0 ? 2.0 * d * pr.diameter / (2.0 * reach) : 0.0));
        }
      }
    }
  }
}

void CaseReader::check_blocks_against_walls() const {
  const double dx = config_.simulation.dx;
  for (std::size_t i = 0; i < config_.fluids.size(); ++i) {
    const Lattice lattice = make_lattice(config_.fluids[i], dx);
    for (const auto& w : config_.walls) {
      const auto [distance, particle] = nearest_to_plane(lattice, w.point, w.normal);
      if (distance < -lattice_tolerance * dx) {
        fail(table_of({"fluid", static_cast<int>(i)}),
             fmt::format("[[fluid]] #{}: has particles behind wall '{}' (line {}): the particle "
                         "at {} is {} m on the wrong side of the plane through {} with normal "
                         "{}; the fluid must be on the side the normal points to",
                         i, w.name, w.line, format_vector(particle), -distance,
                         format_vector(w.point), format_vector(w.normal)));
      }
    }
  }
}

// A probe behind a fixed wall, or a gauge line behind a fixed vertical wall, can never see water;
// so can neither outside an explicit [domain]: both are input errors, not a series of zeros or
// NaN. Moving walls are left out (a piston moving back uncovers the space behind its start).
void CaseReader::check_probes_and_gauges() const {
  const double tol = lattice_tolerance * config_.simulation.dx;
  const std::size_t dim = static_cast<std::size_t>(config_.simulation.dimension);
  const auto& d = config_.domain;
  auto behind = [&](const WallSpec& w, const std::vector<double>& x, std::size_t n) {
    double distance = 0.0;
    for (std::size_t a = 0; a < n; ++a)
      distance += (x[a] - w.point[a]) * w.normal[a];
    return distance < -tol ? -distance : 0.0;
  };
  for (std::size_t i = 0; i < config_.probes.size(); ++i) {
    const auto& pr = config_.probes[i];
    const auto* t = table_of({"probe", static_cast<int>(i)});
    for (const auto& w : config_.walls) {
      if (w.motion.type != "fixed") continue;
      if (const double depth = behind(w, pr.point, dim); depth > 0.0)
        fail(t,
             fmt::format("[[probe]] '{}': point {} is {:.3g} m behind wall '{}' (line {}), where "
                         "no fluid can reach; put it on the side the wall's normal {} points to",
                         pr.name, format_vector(pr.point), depth, w.name, w.line,
                         format_vector(w.normal)));
    }
    for (std::size_t a = 0; a < d.min.size(); ++a)
      if (pr.point[a] < d.min[a] - tol || pr.point[a] > d.max[a] + tol)
        fail(t, fmt::format("[[probe]] '{}': point {} is outside the [domain] {} .. {}", pr.name,
                            format_vector(pr.point), format_vector(d.min), format_vector(d.max)));
  }
  for (std::size_t i = 0; i < config_.gauges.size(); ++i) {
    const auto& g = config_.gauges[i];
    const auto* t = table_of({"gauge", static_cast<int>(i)});
    for (const auto& w : config_.walls) {
      // Only a vertical wall has the whole vertical line of the gauge on one side.
      if (w.motion.type != "fixed" || std::abs(w.normal[dim - 1]) > 1e-12) continue;
      if (const double depth = behind(w, g.position, dim - 1); depth > 0.0)
        fail(t, fmt::format("[[gauge]] '{}': position {} is {:.3g} m behind wall '{}' (line {}), "
                            "where no fluid can reach; put it on the side the wall's normal {} "
                            "points to",
                            g.name, format_vector(g.position), depth, w.name, w.line,
                            format_vector(w.normal)));
    }
    for (std::size_t a = 0; a + 1 < d.min.size(); ++a)
      if (g.position[a] < d.min[a] - tol || g.position[a] > d.max[a] + tol)
        fail(t, fmt::format("[[gauge]] '{}': position {} is outside the [domain] {} .. {}", g.name,
                            format_vector(g.position), format_vector(d.min), format_vector(d.max)));
  }
}

void CaseReader::check_blocks_overlap() const {
  const double dx = config_.simulation.dx;
  for (std::size_t i = 0; i < config_.fluids.size(); ++i) {
    const Lattice lattice = make_lattice(config_.fluids[i], dx);
    for (std::size_t j = 0; j < config_.fluids.size(); ++j) {
      if (i == j) {
        continue;
      }
      if (const auto p = particle_inside(lattice, config_.fluids[j], dx)) {
        const std::size_t later = std::max(i, j);
        fail(table_of({"fluid", static_cast<int>(later)}),
             fmt::format("[[fluid]] #{} overlaps [[fluid]] #{} (line {}): the particle at {} "
                         "belongs to both; blocks must not overlap, or particles would be "
                         "doubled",
                         later, std::min(i, j), config_.fluids[std::min(i, j)].line,
                         format_vector(*p)));
      }
    }
  }
}

void CaseReader::fill_and_check_c0() {
  auto& sim = config_.simulation;
  const Place p{"simulation", -1};
  const VelocityScales v = velocity_scales(config_);
  const std::string why =
      "weakly compressible SPH needs c0 of at least 10 times the largest flow speed, since "
      "density errors grow like (u/c0)^2";
  const bool derived = !sim.c0.has_value();
  if (derived) {
    if (v.gravity_wave == 0.0) {
      fail_key(p, "c0",
               "missing: with zero gravity there is no velocity scale to derive it "
               "from; give c0 (m/s), at least 10 times the largest expected speed");
    }
    sim.c0 = sim.c0_factor * v.gravity_wave;
  }
  const double floor_c0 = 3.0 * std::max(v.gravity_wave, v.initial_speed);
  if (*sim.c0 < floor_c0) {
    const std::string scale =
        v.gravity_wave >= v.initial_speed
            ? fmt::format("3 sqrt(g H) = {:.3g} m/s with H = {:.3g} m", floor_c0, v.height)
            : fmt::format("3 times the initial speed {:.3g} m/s = {:.3g} m/s", v.initial_speed,
                          floor_c0);
    const std::string derived_c0 =
        derived ? fmt::format("gives c0 = c0_factor sqrt(g H) = {:.3g} m/s, which is ", *sim.c0)
                : std::string{};
    const std::string problem =
        fmt::format("{}far too small: c0 must be at least {}; {}", derived_c0, scale, why);
    fail_key(p, derived ? "c0_factor" : "c0", problem);
  }
}

CaseConfig CaseReader::read(std::string_view text) {
  parse_text(text);
  for (const auto& o : override_texts_) {
    apply_override(o);
  }
  check_structure();
  config_.source = source_;
  read_sections();
  auto& sim = config_.simulation;
  sim.dimension = dim_;
  if (sim.gravity.empty()) {
    sim.gravity.assign(static_cast<std::size_t>(dim_), 0.0);
    sim.gravity.back() = -9.81;
  }
  if (config_.fluids.empty()) {
    fail(nullptr, "no [[fluid]] block: a case needs at least one, e.g.\n  [[fluid]]\n  "
                  "min = [0.0, 0.0]\n  max = [0.6, 0.3]");
  }
  for (std::size_t i = 0; i < config_.fluids.size(); ++i) {
    fill_and_check_fluid(i);
  }
  fill_and_check_walls();
  for (std::size_t i = 0; i < config_.walls.size(); ++i) {
    fill_and_check_motion(config_.walls[i].motion, {"wall.motion", static_cast<int>(i)},
                          config_.walls[i].point);
  }
  fill_and_check_dampings();
  fill_names();
  check_domain();
  fill_output();
  check_probes();
  check_blocks_against_walls();
  check_probes_and_gauges();
  check_blocks_overlap();
  fill_and_check_solids();
  if (dim_ == 2) {
    check_blocks_against_solids<2>();
  } else {
    check_blocks_against_solids<3>();
  }
  fill_and_check_c0();
  return config_;
}

} // namespace

CaseConfig parse_case(std::string_view toml_text, const std::string& source_name,
                      const std::vector<std::string>& overrides) {
  return CaseReader(source_name, overrides).read(toml_text);
}

CaseConfig load_case(const std::filesystem::path& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw CaseError(fmt::format("{}: cannot open the case file: {}", path.string(),
                                std::error_code(errno, std::generic_category()).message()));
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse_case(text.str(), path.string(), overrides);
}

} // namespace houle
