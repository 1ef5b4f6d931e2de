// Writing a case back as TOML: every key of the schema, defaults filled in (the used
// parameters of a run).
#include <fmt/format.h>

#include <cstddef>
#include <string>
#include <string_view>

#include "io/case_file.hpp"
#include "io/case_format.hpp"
#include "io/case_schema.hpp"

namespace houle {

namespace {

using case_detail::format_value;

ConstKeyTarget const_target(const CaseConfig& c, std::string_view section, std::size_t i) {
  if (section == "simulation") {
    return &c.simulation;
  }
  if (section == "scheme") {
    return &c.scheme;
  }
  if (section == "domain") {
    return &c.domain;
  }
  if (section == "output") {
    return &c.output;
  }
  if (section == "parallel") {
    return &c.parallel;
  }
  if (section == "fluid") {
    return &c.fluids[i];
  }
  if (section == "wall") {
    return &c.walls[i];
  }
  if (section == "wall.motion") {
    return &c.walls[i].motion;
  }
  if (section == "solid.motion") {
    return &c.solids[i].motion;
  }
  if (section == "solid") {
    return &c.solids[i];
  }
  if (section == "probe") {
    return &c.probes[i];
  }
  if (section == "damping") {
    return &c.dampings[i];
  }
  return &c.gauges[i];
}

void write_keys(std::string& out, const CaseConfig& c, std::string_view section, std::size_t i) {
  for (const auto* key : section_keys(section)) {
    const std::string value = format_value(key->get(const_target(c, section, i)));
    const bool absent =
        value.empty() || value == "[]" || (value == "\"\"" && key->presence == Presence::Computed);
    const std::string units = key->units.empty() ? "" : fmt::format(" ({})", key->units);
    if (absent) {
      out += fmt::format("# {}: {}{}\n", key->key, key->default_text, units);
    } else {
      out += fmt::format("{} = {}{}\n", key->key, value,
                         units.empty() ? "" : fmt::format("  # {}", key->units));
    }
  }
}

} // namespace

std::string to_toml(const CaseConfig& c) {
  std::string out =
      fmt::format("# Parameters of {}, every default filled in (docs/case-file.md).\n", c.source);
  for (const auto& section : case_sections()) {
    if (section.name == "wall.motion" || section.name == "solid.motion") {
      continue; // written inside each [[wall]] and [[solid]]
    }
    std::size_t count = 1;
    if (section.name == "fluid") {
      count = c.fluids.size();
    } else if (section.name == "wall") {
      count = c.walls.size();
    } else if (section.name == "solid") {
      count = c.solids.size();
    } else if (section.name == "probe") {
      count = c.probes.size();
    } else if (section.name == "damping") {
      count = c.dampings.size();
    } else if (section.name == "gauge") {
      count = c.gauges.size();
    }
    for (std::size_t i = 0; i < count; ++i) {
      out += section.array ? fmt::format("\n[[{}]]\n", section.name)
                           : fmt::format("\n[{}]\n", section.name);
      write_keys(out, c, section.name, i);
      if (section.name == "wall" || section.name == "solid") {
        out += fmt::format("\n[{}.motion]\n", section.name);
        write_keys(out, c, fmt::format("{}.motion", section.name), i);
      }
    }
  }
  return out;
}

} // namespace houle
