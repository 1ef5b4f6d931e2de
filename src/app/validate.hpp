#pragma once
// `houle validate [--tools DIR] NAME [ARGS...]`: runs the validation driver NAME of the Python
// tools, the module houle_tools.validation.NAME (NAME with '-' read as '_': `houle validate
// wave-flume` runs houle_tools.validation.wave_flume), with /usr/bin/python3, PYTHONPATH set to the
// tools' folder, `--houle` this executable and ARGS; its exit status is the driver's. The tools'
// folder (the one holding houle_tools/) is --tools, else $HOULE_TOOLS, else
// PREFIX/share/houle/python of an install, else the link `python` next to the executable in a build
// folder (docs/running.md).
#include <CLI/CLI.hpp>
#include <functional>
#include <optional>

namespace houle::app {

/// Adds the subcommand to `app`. The returned function, called after app.parse(), replaces the
/// process by the driver (or returns 2 when the tools or the driver are not found) if the
/// subcommand was given, and returns std::nullopt otherwise.
std::function<std::optional<int>()> add_validate(CLI::App& app);

} // namespace houle::app
