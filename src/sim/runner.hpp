#pragma once
// Runs a case from t = 0 (or a checkpoint) to t_end: time stepping, particle snapshots (VTU +
// PVD), probe and gauge series, diagnostics, checkpoints, and the final run.json. Output times are
// hit exactly (the time step is shortened to land on them), so series are sampled at their
// nominal instants.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "io/case_config.hpp"
#include "probes/run_health.hpp"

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
  /// Restart (docs/running.md): a checkpoint file, or a folder (an output folder, or a folder of
  /// checkpoints) whose last usable checkpoint is taken. Empty: start at t = 0.
  std::filesystem::path restart_from;
  /// --resume: restart_from is out_dir, and only the checkpoints of the run its manifest names
  /// (io/run_manifest.hpp) may be used.
  bool resume = false;
  /// --overwrite: a folder that holds another run is emptied of that run's files (those its
  /// manifest lists) first; without, such a folder is refused (RunFolderError).
  bool overwrite = false;
  /// Files of the folder that belong to this run although houle does not write them (a log, a
  /// note of the command; a name ending in '/': a whole folder), relative to out_dir: listed in
  /// the manifest, accepted in a new folder, kept by --overwrite.
  std::vector<std::string> own;
  /// Polled before every step: true ends the run there with a checkpoint (interrupts).
  std::function<bool()> stop_requested;
  /// Write checkpoints (on several processes too: the root writes the one file).
  bool checkpoints = true;
  /// Messages for the user: which checkpoint a restart uses, a damaged one passed over.
  std::function<void(const std::string&)> on_note;
};

struct RunSummary {
  std::size_t fluid_particles = 0, max_ghosts = 0;
  std::uint64_t steps = 0, rhs_evaluations = 0, pair_interactions = 0, wall_crossings = 0;
  double simulated_time = 0.0, wall_seconds = 0.0;
  int threads = 1;
  std::filesystem::path out_dir;
  bool interrupted = false;         ///< stopped by stop_requested before t_end
  std::string failure;              ///< the blow-up's message (run.json's "failed" status)
  std::filesystem::path checkpoint; ///< the last checkpoint written
  /// The energy budget at the end (probes/energy_budget.hpp; J, or J/m in 2D): the last row of
  /// diagnostics.csv and the check "the scheme never creates energy" over all its rows. Set on
  /// the first process only.
  struct Energy {
    bool available = false; ///< false without diagnostics rows
    double energy_change = 0.0, wall_work = 0.0, damping_removed = 0.0, scheme_change = 0.0;
    double scheme_change_max = 0.0, scheme_change_max_time = 0.0, scheme_change_min = 0.0;
    double energy_scale = 0.0, allowance = 0.0;
    /// The potential and elastic energy the particle shift moved (Solver::shift_energy), inside
    /// and in the band on and within R of the free surface: part of scheme_change.
    double shift_inside = 0.0, shift_band = 0.0;
    bool creates_energy = false; ///< scheme_change_max above the allowance
  } energy;
  /// The health verdict (probes/run_health.hpp, docs/running.md); set on the first process only.
  RunHealth health;
  bool health_known = false;
  bool suspect = false; ///< the verdict is "suspect" (on every process)
};

/// Runs the case, from t = 0 or from a checkpoint. Throws BlowUp (sim/solver.hpp) on a numerical
/// blow-up, after flushing every series written so far; IoError on output failures;
/// CheckpointError (io/checkpoint_file.hpp) when the restart checkpoint is refused (a checkpoint
/// past t_end included), RunFolderError (io/run_manifest.hpp) when the output folder is refused;
/// both before anything is written.
RunSummary run_case(const CaseConfig& config, const RunOptions& options);

} // namespace houle
