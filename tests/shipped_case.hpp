#pragma once
// Shared helpers of the regression tests: load a shipped case with overrides.
#include <filesystem>
#include <string>
#include <vector>

#include "io/case_file.hpp"

namespace houle::test {

inline std::filesystem::path source_dir() { return HOULE_SOURCE_DIR; }

inline CaseConfig shipped_case(const std::string& name, const std::vector<std::string>& overrides = {}) {
  return load_case(source_dir() / "cases" / name, overrides);
}

} // namespace houle::test
