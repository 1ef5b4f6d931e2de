// libFuzzer target of the case-file parser (`make fuzz`, docs/development.md). The input is a
// case file; its lines starting with "#--set " (TOML comments, so every seed stays a valid case)
// are also applied as --set overrides. Bad input must end in a CaseError and nothing else: any
// other exception, a crash, a sanitizer report or a hang is a bug. A case that parses must also
// survive its own round trip: to_toml() writes the used parameters of every run, and a restart
// or `houle render` reads them back.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "io/case_file.hpp"
#include "set_lines.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::vector<std::string> overrides = houle::fuzz::set_lines(text);
  houle::CaseConfig config;
  try {
    config = houle::parse_case(text, "fuzz.toml", overrides);
  } catch (const houle::CaseError&) {
    return 0; // the expected outcome of bad input
  }
  (void)houle::case_warnings(config);
  const std::string used = houle::to_toml(config);
  try {
    (void)houle::parse_case(used, "used-parameters.toml");
  } catch (const houle::CaseError& e) {
    std::fprintf(stderr, "to_toml output does not parse back: %s\n--- to_toml ---\n%s\n", e.what(),
                 used.c_str());
    std::abort();
  }
  return 0;
}
