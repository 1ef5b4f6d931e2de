#pragma once
// Runs a case from t = 0 to t_end: time stepping, particle snapshots (VTU + PVD), probe and gauge
// series, diagnostics, and the final run.json. Output times are hit exactly (the time step is
// shortened to land on them), so series are sampled at their nominal instants.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "io/case_config.hpp"

namespace houle {

struct RunProgress {
  double time = 0.0, t_end = 0.0;
  std::uint64_t steps = 0;
  std::uint64_t pair_interactions = 0;
  double wall_seconds = 0.0;
  std::size_t particles = 0;
};

struct RunOptions {
  std::filesystem::path out_dir;
  /// Called after every step; the callee decides how often to print.
  std::function<void(const RunProgress&)> on_progress;
  /// The case file text (or its path), recorded in the outputs.
  std::string case_path;
};

struct RunSummary {
  std::size_t fluid_particles = 0, max_ghosts = 0;
  std::uint64_t steps = 0, rhs_evaluations = 0, pair_interactions = 0, wall_crossings = 0;
  double simulated_time = 0.0, wall_seconds = 0.0;
  int threads = 1;
  std::filesystem::path out_dir;
};

/// Runs the case. Throws BlowUp (sim/solver.hpp) on a numerical blow-up, after flushing every
/// series written so far; IoError on output failures.
RunSummary run_case(const CaseConfig& config, const RunOptions& options);

} // namespace houle
