#pragma once
// Formatting for the case-file code: TOML text of stored values (to_toml writes it, messages
// echo it) and the word lists and "did you mean" hints of error messages.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "io/case_schema.hpp"

namespace houle::case_detail {

/// Shortest text that reads back to the same double, always with a '.' or an exponent so that
/// TOML reads it as a float.
std::string format_float(double v);

/// A TOML basic string, with quotes, backslashes and control characters escaped.
std::string quote(std::string_view s);

/// A TOML array of floats.
std::string format_vector(const std::vector<double>& v);

/// TOML text of a stored value; empty for an absent one.
std::string format_value(const KeyValue& value);

/// A length in millimetres, 3 significant digits, for messages.
std::string format_mm(double metres);

std::string join(const std::vector<std::string>& items, std::string_view sep);

/// The choices quoted and separated by commas.
std::string quoted_choices(const std::vector<std::string_view>& choices);

/// Number of edits turning `a` into `b` (Levenshtein), for "did you mean" suggestions.
std::size_t edit_distance(std::string_view a, std::string_view b);

/// " did you mean 'x'?" for the closest candidate within 2 edits, else "".
std::string suggestion(std::string_view word, const std::vector<std::string>& candidates);

} // namespace houle::case_detail
