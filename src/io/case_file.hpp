#pragma once
// Reading a TOML case file into a CaseConfig: syntax, unknown keys, types, required keys,
// meaningless values and geometric consistency (blocks behind walls, overlapping blocks, sound
// speed too low) are all reported before any particle exists, with the file, the line, the key
// and what would be valid. The keys are described by the one table of io/case_schema.hpp;
// docs/case-file.md is generated from it.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "io/case_config.hpp"

namespace houle {

/// Bad input: the message names the file, the line, the key and what would be valid.
class CaseError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// Parses and validates a case file. `overrides` are "section.key=value" strings (value in TOML
/// syntax, e.g. "simulation.t_end=0.05", "output.dir=\"x\"", "simulation.gravity=[0,-9.81]";
/// for arrays of tables the index follows the table name: "fluid.0.velocity=[1,0]",
/// "wall.1.motion.amplitude=0.02"). They are applied to the TOML tree before validation; an
/// override naming an unknown key is an error too. Throws CaseError (also if unreadable).
CaseConfig load_case(const std::filesystem::path& path,
                     const std::vector<std::string>& overrides = {});

/// Same from a string; `source_name` stands for the file name in messages.
CaseConfig parse_case(std::string_view toml_text, const std::string& source_name,
                      const std::vector<std::string>& overrides = {});

/// Advice that does not stop a run (a lattice that does not fit a wall, a low sound speed),
/// one message per item, each naming the file and, where known, the line.
std::vector<std::string> case_warnings(const CaseConfig& config);

/// The case with every default filled in, as TOML text that parse_case reads back to the same
/// configuration (written to the output folder as the used parameters).
std::string to_toml(const CaseConfig& config);

/// The key reference of docs/case-file.md, generated from the schema table.
std::string case_file_reference_markdown();

} // namespace houle
