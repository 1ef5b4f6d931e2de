#pragma once
// `houle analyze-waves OUT_DIR --period T --depth h --amplitude a`: the wave-flume analysis of a
// finished run (src/waves/flume_analysis.hpp), written to OUT_DIR/wave-analysis.json.
#include <CLI/CLI.hpp>
#include <functional>
#include <optional>

namespace houle::app {

/// Adds the subcommand to `app`. The returned function, called after app.parse(), runs the
/// analysis and returns its exit code if the subcommand was given, std::nullopt otherwise.
std::function<std::optional<int>()> add_analyze_waves(CLI::App& app);

} // namespace houle::app
