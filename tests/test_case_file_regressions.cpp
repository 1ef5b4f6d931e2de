// Inputs that once crashed or misled the case-file parser (found by `make fuzz`, fuzz/, or by
// hand), kept in tests/case-file-regressions/: each must now end in a clean CaseError naming the
// file, or parse into a case whose used parameters (to_toml) parse back. As in the fuzz target,
// the lines starting with "#--set " are applied as --set overrides. A crash here kills the test.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "../fuzz/set_lines.hpp"
#include "io/case_file.hpp"
#include "temp_dir.hpp"

namespace {

namespace fs = std::filesystem;

TEST(CaseFileRegressions, EveryKeptInputIsACleanErrorOrARoundTrippingCase) {
  const fs::path dir = fs::path(HOULE_SOURCE_DIR) / "tests" / "case-file-regressions";
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    const std::string text = houle::test::read_all(e.path());
    ++files;
    try {
      const houle::CaseConfig c = houle::parse_case(text, name, houle::fuzz::set_lines(text));
      EXPECT_NO_THROW(houle::parse_case(houle::to_toml(c), name + " (to_toml)")) << name;
    } catch (const houle::CaseError& err) {
      EXPECT_NE(std::string(err.what()).find(name), std::string::npos) << err.what();
    } catch (const std::exception& err) {
      ADD_FAILURE() << name << ": not a CaseError: " << err.what();
    }
  }
  EXPECT_GT(files, 0);
}

} // namespace
