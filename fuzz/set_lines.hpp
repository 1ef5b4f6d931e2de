#pragma once
// The --set overrides of a fuzz input (fuzz/case_file_fuzz.cpp) and of a kept regression
// (tests/test_case_file_regressions.cpp): its lines starting with "#--set ", TOML comments, so
// that every input stays a valid case file.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace houle::fuzz {

/// The text after "#--set " of every line that starts with it, in order.
inline std::vector<std::string> set_lines(std::string_view text) {
  std::vector<std::string> out;
  static constexpr std::string_view kSet = "#--set ";
  for (std::size_t at = 0; at < text.size();) {
    std::size_t end = text.find('\n', at);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(at, end - at);
    if (line.substr(0, kSet.size()) == kSet) out.emplace_back(line.substr(kSet.size()));
    at = end + 1;
  }
  return out;
}

} // namespace houle::fuzz
