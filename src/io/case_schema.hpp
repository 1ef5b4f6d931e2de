#pragma once
// The one table that describes every key of a case file: its section, type, default, units,
// description, valid range or choices, and where it lives in CaseConfig. The parser, the
// unknown-key check, the used-parameters writer and docs/case-file.md are all driven by it, so a
// key documented there is exactly a key the parser knows.
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "io/case_config.hpp"

namespace houle {

/// How a key's TOML value must look.
enum class KeyKind {
  Float,      ///< a number (integers accepted)
  Int,        ///< an integer
  Bool,       ///< true or false
  String,     ///< any string
  Choice,     ///< one string of `choices`
  ChoiceList, ///< an array of distinct strings of `choices`
  Vector,     ///< `dimension` numbers
  Horizontal, ///< `dimension - 1` numbers (a position along the horizontal axes)
  Points2,    ///< an array of [x, z] pairs
  Numbers,    ///< a non-empty array of numbers, each in `range`
};

/// Whether a key must be given, and what happens when it is not.
enum class Presence {
  Required, ///< must be given
  Literal,  ///< `default_text` is a TOML literal applied when the key is absent
  Computed, ///< optional; when absent the parser derives the value (`default_text` says how)
};

/// The parsed value of a key, before it is stored. monostate = absent (an unset optional).
using KeyValue =
    std::variant<std::monostate, double, std::int64_t, bool, std::string, std::vector<double>,
                 std::vector<std::vector<double>>, std::vector<std::string>>;

/// The struct a section's keys are stored into; the variant makes a schema entry pointing at the
/// wrong struct fail loudly (bad_variant_access) instead of corrupting memory.
using KeyTarget =
    std::variant<SimulationSpec*, SchemeSpec*, DomainSpec*, OutputSpec*, FluidSpec*, WallSpec*,
                 MotionSpec*, SolidSpec*, ProbeSpec*, GaugeSpec*, DampingSpec*, ParallelSpec*>;
using ConstKeyTarget =
    std::variant<const SimulationSpec*, const SchemeSpec*, const DomainSpec*, const OutputSpec*,
                 const FluidSpec*, const WallSpec*, const MotionSpec*, const SolidSpec*,
                 const ProbeSpec*, const GaugeSpec*, const DampingSpec*, const ParallelSpec*>;

/// A numeric range a Float or Int key must lie in, with the reason shown when it does not.
struct KeyRange {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false; ///< lo itself excluded
  bool hi_open = false; ///< hi itself excluded
  std::string_view why; ///< a sentence fragment: why values outside are meaningless

  [[nodiscard]] bool contains(double v) const;
  [[nodiscard]] bool unbounded() const;
  /// "> 0", "0.5 to 3", "(0, 1]", ">= 0"...
  [[nodiscard]] std::string describe() const;
};

struct KeySpec {
  std::string_view section; ///< "simulation", "fluid", "wall.motion", ...
  std::string_view key;
  KeyKind kind = KeyKind::Float;
  Presence presence = Presence::Literal;
  std::string_view default_text; ///< TOML literal (Literal) or a phrase (Required/Computed)
  std::string_view units;        ///< SI units, empty for dimensionless
  std::string_view description;
  std::vector<std::string_view> choices; ///< Choice / ChoiceList only
  KeyRange range;                        ///< Float / Int only
  void (*set)(KeyTarget, const KeyValue&) = nullptr;
  KeyValue (*get)(ConstKeyTarget) = nullptr;
};

/// A table of the case file.
struct SectionSpec {
  std::string_view name; ///< "simulation", "wall.motion", ...
  bool array = false;    ///< an array of tables ([[fluid]]) rather than one table
  bool required = false; ///< must appear (at least once for arrays)
  std::string_view description;
};

/// Every section, in file order. "wall.motion" is the optional sub-table of each [[wall]].
const std::vector<SectionSpec>& case_sections();
/// Every key, grouped by section in the order of case_sections().
const std::vector<KeySpec>& case_keys();
/// The section named `name`, or nullptr.
const SectionSpec* find_section(std::string_view name);
/// The key `key` of `section`, or nullptr.
const KeySpec* find_key(std::string_view section, std::string_view key);
/// The keys of one section, in table order.
std::vector<const KeySpec*> section_keys(std::string_view section);

/// A named set of [scheme] defaults (`scheme.preset`): the TOML literals that replace the schema's
/// defaults of the keys a case does not give. A key the case gives always wins.
struct SchemePreset {
  std::string_view name;
  std::string_view description;
  std::vector<std::pair<std::string_view, std::string_view>> values; ///< key -> TOML literal
};
/// Every preset; the first is the default (its values are the schema's own defaults).
const std::vector<SchemePreset>& scheme_presets();
/// The preset named `name`, or nullptr.
const SchemePreset* find_scheme_preset(std::string_view name);

/// Human-readable type of a key ("number", "array of 2 or 3 numbers", ...), for docs and errors.
std::string describe_kind(const KeySpec& key);

} // namespace houle
