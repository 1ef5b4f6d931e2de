// houle: the command-line front end. Exit codes (docs/running.md): 0 done, 2 bad input (a refused
// restart checkpoint included), 3 numerical blow-up, 4 input/output failure, 5 interrupted with a
// checkpoint written; 130 / 143 a second SIGINT / SIGTERM quit at once.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <new>
#include <omp.h>
#include <unistd.h>

#include "app/analyze_solitary.hpp"
#include "app/analyze_waves.hpp"
#include "app/check.hpp"
#include "app/interrupts.hpp"
#include "app/progress.hpp"
#include "app/render.hpp"
#include "app/validate.hpp"
#include "houle/version.hpp"
#include "io/atomic_file.hpp"
#include "io/case_file.hpp"
#include "io/checkpoint_file.hpp"
#include "io/checkpoint_store.hpp"
#include "io/run_manifest.hpp"
#include "parallel/communicator.hpp"
#include "sim/case_setup.hpp"
#include "sim/runner.hpp"

namespace {

constexpr int kExitBadInput = 2;
constexpr int kExitBlowUp = 3;
constexpr int kExitIo = 4;
constexpr int kExitInterrupted = 5;
constexpr int kExitSuspect = 6; ///< --strict: done, but the health verdict is "suspect"
constexpr int kExitMemory = 7;  ///< the run needs more memory than this machine has free

/// `arg` quoted for a POSIX shell when it needs to be.
std::string shell_quote(const std::string& arg) {
  if (!arg.empty() && arg.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                            "0123456789_-+=/.,:@%") == std::string::npos)
    return arg;
  std::string q = "'";
  for (char c : arg)
    q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// The health verdict of a run (docs/running.md, "Health verdict"): a line per figure, and a
/// warning when it is suspect.
void print_health(const houle::RunSummary& s, bool strict) {
  if (!s.health_known) return;
  fmt::print("health{}: {} (docs/running.md, \"Health verdict\")\n", s.interrupted ? " so far" : "",
             s.health.ok() ? "healthy" : "SUSPECT");
  for (const houle::RunHealth::Figure& f : s.health.figures)
    fmt::print("  {:<33} {:>10}  ({} {:.3g}) {}: {}\n", f.name,
               f.known ? fmt::format("{:.3g}", f.value) : std::string("-"),
               f.upper ? "at most" : "at least", f.limit, f.ok() ? "ok" : "PAST THE LIMIT",
               f.meaning);
  if (s.suspect) {
    std::fflush(stdout); // the warning after the figures it points to
    fmt::print(stderr,
               "warning: the run is suspect: a figure of its health verdict is past its limit "
               "(above); read its results with care{}\n",
               strict ? fmt::format(" (--strict: exit code {})", kExitSuspect) : "");
  }
}

/// The command line that resumes this run: the same arguments, --resume instead of --restart
/// (and without --overwrite: a resume continues the folder's run, it replaces nothing).
std::string resume_command(int argc, char** argv) {
  std::string cmd = shell_quote(argv[0]);
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--resume" || a == "--overwrite" || a.starts_with("--restart=")) continue;
    if (a == "--restart") {
      ++i;
      continue;
    }
    cmd += " " + shell_quote(a);
  }
  return cmd + " --resume";
}

void print_warnings(const houle::CaseConfig& c) {
  for (const auto& w : houle::case_warnings(c))
    fmt::print(stderr, "warning: {}\n", w);
}

} // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "houle: weakly compressible SPH for free-surface flows and wave impacts.\n"
      "Run `houle run CASE.toml` to simulate a case, `houle check CASE.toml` to validate one."};
  app.set_version_flag("--version",
                       std::string("houle ") + houle::kVersion + " (" + houle::kGitRevision + ")");
  app.require_subcommand(1);

  std::string case_path, out_dir;
  std::vector<std::string> overrides;
  int threads = 0;
  std::string restart_from;
  bool resume = false, overwrite = false, strict = false;
  std::vector<std::string> own;

  auto* run = app.add_subcommand("run", "Run a case and write its results");
  run->add_option("case", case_path, "Case file (TOML)")->required()->check(CLI::ExistingFile);
  run->add_option("--out,-o", out_dir, "Output folder (default: [output] dir of the case)");
  // At most 4 threads per core (64 on a small machine): more is a typo, not a configuration.
  const int max_threads = std::max(64, 4 * omp_get_num_procs());
  run->add_option("--threads,-j", threads, "OpenMP threads (default: all cores)")
      ->check(CLI::Range(1, max_threads));
  run->add_option("--set", overrides, "Override a case key: section.key=value (repeatable)")
      ->take_all();
  auto* restart_opt = run->add_option(
      "--restart", restart_from,
      "Continue from a checkpoint file, or from the last usable checkpoint of a folder");
  auto* resume_opt =
      run->add_flag("--resume", resume,
                    "Continue the run of the output folder (its manifest) from its last usable "
                    "checkpoint")
          ->excludes(restart_opt);
  run->add_flag("--overwrite", overwrite,
                "Replace the run the output folder holds: remove the files its manifest lists "
                "first (never other files)")
      ->excludes(resume_opt);
  run->add_flag("--strict", strict,
                "Exit with code 6 when the run's health verdict is suspect (docs/running.md, "
                "\"Health verdict\"); without, the verdict is a warning");
  run->add_option("--own", own,
                  "A file (or, ending in /, a folder) of the output folder that belongs to this "
                  "run although houle does not write it, e.g. a log (repeatable)")
      ->expected(1) // one name per --own: the case file after it stays the case
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);

  auto* check = app.add_subcommand("check", "Validate a case and estimate its cost");
  check->add_option("case", case_path, "Case file (TOML)")->required()->check(CLI::ExistingFile);
  check->add_option("--set", overrides, "Override a case key: section.key=value")->take_all();
  bool check_json = false;
  check->add_flag("--json", check_json,
                  "Print one JSON object (docs/running.md) instead of the text, for scripts");

  const auto analyze_waves = houle::app::add_analyze_waves(app);
  const auto render = houle::app::add_render(app);
  const auto analyze_solitary = houle::app::add_analyze_solitary(app);
  const auto validate = houle::app::add_validate(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }
  // `houle validate` becomes its driver, which may start mpirun: MPI must not be started here,
  // or that mpirun inherits this process's MPI environment (a singleton's) and fails.
  if (const auto code = validate()) return *code;
  // parallel: MPI start-up under mpirun (docs/cluster.md); nothing in a serial build.
  const houle::parallel::Environment mpi(argc, argv);
  const auto& world = houle::parallel::Communicator::world();
  if (const auto code = analyze_waves()) return *code;
  if (const auto code = render()) return *code;
  if (const auto code = analyze_solitary()) return *code;
  if (threads > 0) {
    omp_set_num_threads(threads);
    if (threads > omp_get_num_procs() && world.is_root())
      fmt::print(stderr,
                 "warning: --threads {} is more than the {} cores of this machine: the threads "
                 "share cores and the run is slower than on {}\n",
                 threads, omp_get_num_procs(), omp_get_num_procs());
  }

  houle::CaseConfig config;
  try {
    config = houle::load_case(case_path, overrides);
  } catch (const houle::CaseError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  }
  if (world.size() > 1 && config.simulation.integrator == "kdk") {
    if (world.is_root())
      fmt::print(stderr,
                 "error: {}: [simulation] integrator = \"kdk\" runs on one process so far (the "
                 "rates it carries from step to step do not migrate between processes); on {} "
                 "processes valid integrators are \"rk3\" and \"rk2\"\n",
                 config.source, world.size());
    return kExitBadInput;
  }
  print_warnings(config);

  try {
    if (check->parsed()) {
      const auto estimate = houle::app::estimate_case(config);
      if (check_json)
        fmt::print("{}\n", houle::app::check_json(estimate).dump(2));
      else
        fmt::print("{}", houle::app::check_text(estimate));
      return 0;
    }
    // The memory the run needs, before anything is allocated or written (docs/running.md,
    // "Memory and disk"); on several processes each checks its own share.
    // Processes on one machine share its memory: each needs its share times their number there
    // (mpirun's OMPI_COMM_WORLD_LOCAL_SIZE). Every process agrees on the refusal.
    const houle::MemoryEstimate need = houle::estimate_memory(config, world.size());
    const char* local = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE");
    const double here = local ? std::max(1.0, std::atof(local)) : 1.0;
    const auto free = houle::memory_available();
    if (world.any(free && here * need.run_bytes > *free)) {
      if (world.is_root())
        fmt::print(stderr,
                   "error: {}: the run needs about {} of memory{} ({} fluid particles at dx = {} "
                   "m){} and this machine has {} free: nothing was run or written. A larger "
                   "simulation.dx (memory falls as dx^{}), more processes under mpirun, or a "
                   "machine with more memory (houle check shows the figure)\n",
                   case_path, houle::format_bytes(need.run_bytes),
                   world.size() > 1 ? " per process" : "", need.fluid_particles,
                   config.simulation.dx,
                   here > 1 ? fmt::format(", {:.0f} processes on this machine", here) : "",
                   free ? houle::format_bytes(*free) : std::string("too little"),
                   config.simulation.dimension);
      return kExitMemory;
    }
    houle::RunOptions opt;
    opt.out_dir = out_dir.empty() ? config.output.dir : out_dir;
    opt.case_path = case_path;
    opt.restart_from = resume ? opt.out_dir : std::filesystem::path(restart_from);
    opt.resume = resume;
    opt.overwrite = overwrite;
    opt.own = own;
    // parallel: every process polls its own flag; the run loop agrees on stopping (any of them).
    opt.stop_requested = [] { return houle::app::interrupt_signal() != 0; };
    houle::app::install_interrupt_handlers();
    if (world.is_root()) { // parallel: the root process reports
      opt.on_progress = houle::app::ProgressReporter(isatty(STDERR_FILENO) != 0);
      opt.on_note = [](const std::string& m) { fmt::print(stderr, "{}\n", m); };
      fmt::print(stderr, "houle {}: running {} into {}/ on {} thread{}{}\n", houle::kVersion,
                 case_path, opt.out_dir.string(), omp_get_max_threads(),
                 omp_get_max_threads() == 1 ? "" : "s",
                 world.size() > 1 ? fmt::format(" x {} processes", world.size()) : "");
    }
    const houle::RunSummary s = houle::run_case(config, opt);
    if (!world.is_root()) // the same code on all
      return s.interrupted ? kExitInterrupted : strict && s.suspect ? kExitSuspect : 0;
    if (s.interrupted) {
      print_health(s, false); // of the run so far
      fmt::print(stderr,
                 "\ninterrupted at t = {:.6g} s, step {}; outputs and checkpoint {} written\n"
                 "resume with{}:\n  {}\n",
                 s.simulated_time, s.steps, s.checkpoint.string(),
                 world.size() > 1 ? " (under mpirun, on any number of processes)" : "",
                 resume_command(argc, argv));
      return kExitInterrupted;
    }
    fmt::print("done: {} particles, {} steps, t = {:.4g} s in {} ({:.2f} Mparticle-steps/s); "
               "wall crossings {}\nresults in {}/ (scene.pvd opens in ParaView: the particles in "
               "their tank)\n",
               s.fluid_particles, s.steps, s.simulated_time,
               houle::app::ProgressReporter::format_seconds(s.wall_seconds),
               1e-6 * static_cast<double>(s.fluid_particles * s.steps) /
                   std::max(s.wall_seconds, 1e-9),
               s.wall_crossings, s.out_dir.string());
    if (s.energy.available) {
      // The energy budget (docs/running.md): J in 3D, J/m in 2D.
      const houle::RunSummary::Energy& e = s.energy;
      const char* unit = config.simulation.dimension == 2 ? "J/m" : "J";
      fmt::print("energy ({}): change {:.4g} = wall work {:.4g} - damping {:.4g} + scheme {:.4g}; "
                 "scheme's largest gain {:.3g} at t = {:.4g} s, allowance {:.3g}: {}\n",
                 unit, e.energy_change, e.wall_work, e.damping_removed, e.scheme_change,
                 e.scheme_change_max, e.scheme_change_max_time, e.allowance,
                 e.creates_energy ? "the scheme CREATED energy" : "the scheme created no energy");
      if (config.scheme.shifting > 0.0)
        fmt::print("of the scheme's change, the particle shift moved {:.4g} inside and {:.4g} in "
                   "the surface band\n",
                   e.shift_inside, e.shift_band);
    }
    print_health(s, strict);
    return strict && s.suspect ? kExitSuspect : 0;
  } catch (const houle::BlowUp& e) {
    const std::filesystem::path out = out_dir.empty() ? config.output.dir : out_dir;
    fmt::print(stderr, "\nerror: {}\nthe outputs written before the blow-up are intact in {}/\n",
               e.what(), out.string());
    if (world.size() == 1 && std::filesystem::exists(out / "blow-up-failing.vtu")) {
      const auto last = houle::list_checkpoints(houle::checkpoint_dir(out));
      fmt::print(stderr,
                 "the failing state and the last good one (its step's start): {}, {} (the field "
                 "blow_up is 1 on the particles that failed); the last good step's checkpoint: "
                 "{}; run.json: status \"failed\" (docs/running.md, \"Blow-ups\")\n",
                 (out / "blow-up-failing.vtu").string(), (out / "blow-up-last-good.vtu").string(),
                 last.empty() ? std::string("none") : last.front().string());
    }
    world.abort(kExitBlowUp); // parallel: the other processes wait in a collective
    return kExitBlowUp;
  } catch (const std::bad_alloc&) {
    // parallel: a process without memory ends the run of all of them
    const auto free = houle::memory_available();
    fmt::print(stderr,
               "\nerror: out of memory: {} needs about {} (houle check estimates it) and this "
               "machine had {} free; whatever was written before is intact\n",
               case_path,
               houle::format_bytes(houle::estimate_memory(config, world.size()).run_bytes),
               free ? houle::format_bytes(*free) : std::string("an unknown amount"));
    world.abort(kExitMemory);
    return kExitMemory;
  } catch (const houle::CheckpointError& e) {
    // parallel: every process refuses the same checkpoint (src/parallel/global_checkpoint.hpp)
    if (world.is_root()) fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  } catch (const houle::RunFolderError& e) {
    // parallel: the root decides for every process (src/io/run_manifest.hpp)
    if (world.is_root()) fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  } catch (const houle::IoError& e) {
    fmt::print(stderr, "\nerror: {}\nthe run stopped; the outputs written before are intact\n",
               e.what());
    const auto last = houle::list_checkpoints(
        houle::checkpoint_dir(out_dir.empty() ? std::filesystem::path(config.output.dir)
                                              : std::filesystem::path(out_dir)));
    if (!last.empty())
      fmt::print(stderr, "once the cause is fixed, resume from {} with:\n  {}\n",
                 last.front().string(), resume_command(argc, argv));
    world.abort(kExitIo);
    return kExitIo;
  }
}
