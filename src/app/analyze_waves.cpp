#include "app/analyze_waves.hpp"

#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/run_manifest.hpp"
#include "waves/flume_analysis.hpp"

namespace houle::app {

namespace {

constexpr int kExitBadInput = 2;
constexpr int kExitIo = 4;

struct Args {
  std::string out_dir, output;
  double period = 0, depth = 0, amplitude = 0;
  std::vector<double> x_gauges;
  double margin_periods = 1.0, min_window_periods = 2.0;
  double evanescent_distance = std::nan("");
  std::optional<double> ramp_periods, paddle_x, damping_start, end_wall_x;
};

int run(const Args& a) {
  namespace fs = std::filesystem;
  const fs::path dir = a.out_dir;
  waves::GaugeRecord rec;
  waves::FlumeLayout layout;
  try {
    rec = waves::read_gauges_csv(dir / "gauges.csv");
    const fs::path used = dir / "used-parameters.toml";
    if (fs::exists(used)) {
      layout = waves::read_flume_layout(used);
    } else if (a.x_gauges.empty()) {
      fmt::print(stderr, "error: {} not found: give the gauge positions with --x-gauges\n",
                 used.string());
      return kExitBadInput;
    }
  } catch (const std::runtime_error& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  }
  if (!a.x_gauges.empty()) {
    if (a.x_gauges.size() != rec.names.size()) {
      fmt::print(stderr, "error: --x-gauges has {} positions, gauges.csv has {} gauges\n",
                 a.x_gauges.size(), rec.names.size());
      return kExitBadInput;
    }
    rec.x = a.x_gauges;
  } else {
    for (std::size_t g = 0; g < rec.names.size(); ++g) {
      for (std::size_t i = 0; i < layout.gauge_names.size(); ++i)
        if (layout.gauge_names[i] == rec.names[g]) rec.x[g] = layout.gauge_x[i];
      if (!std::isfinite(rec.x[g])) {
        fmt::print(stderr,
                   "error: gauge {} of gauges.csv has no [[gauge]] position in "
                   "used-parameters.toml (give --x-gauges)\n",
                   rec.names[g]);
        return kExitBadInput;
      }
    }
  }
  waves::FlumeAnalysisOptions o;
  o.period = a.period;
  o.depth = a.depth;
  o.amplitude = a.amplitude;
  o.gravity = layout.gravity;
  o.paddle_x = a.paddle_x.value_or(layout.paddle_x);
  o.ramp_periods = a.ramp_periods.value_or(layout.ramp_periods);
  o.damping_start = a.damping_start.value_or(layout.damping_start);
  o.end_wall_x = a.end_wall_x.value_or(layout.end_wall_x);
  o.margin_periods = a.margin_periods;
  o.min_window_periods = a.min_window_periods;
  o.evanescent_distance = a.evanescent_distance;

  waves::FlumeAnalysis res;
  try {
    res = waves::analyze_flume(rec, o);
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  }
  // Nothing to analyse is an error, not a file of NaN: a run without a steady incident wave train
  // at any gauge (a dam break, a run too short for the waves to reach the gauges).
  if (res.used_gauges == 0) {
    fmt::print(stderr,
               "error: {}: no gauge of gauges.csv sees a steady incident wave train of at least "
               "{} periods of {} s (after the ramp, the travel from the paddle at x = {} m at the "
               "group speed, and before the reflections): nothing to analyse, nothing written. "
               "analyze-waves measures the regular waves of a wave flume (docs/wave-flume.md)\n",
               dir.string(), a.min_window_periods, a.period, o.paddle_x);
    return kExitBadInput;
  }
  if (std::isfinite(layout.paddle_period) &&
      std::abs(layout.paddle_period - a.period) > 1e-6 * a.period)
    res.warnings.push_back(fmt::format("--period {} differs from the paddle's period {}", a.period,
                                       layout.paddle_period));
  if (std::isfinite(layout.paddle_amplitude) &&
      std::abs(layout.paddle_amplitude - a.amplitude) > 1e-6 * a.amplitude)
    res.warnings.push_back(fmt::format("--amplitude {} differs from the paddle's amplitude {}",
                                       a.amplitude, layout.paddle_amplitude));
  const fs::path out = a.output.empty() ? dir / "wave-analysis.json" : fs::path(a.output);
  try {
    claim_in_run_folder(dir, out); // listed in the run's manifest first: --overwrite removes it
    write_file_atomic(out, waves::flume_analysis_json(res));
  } catch (const IoError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitIo;
  }
  fmt::print(
      "f = {:.4g} Hz, h = {} m, a = {} m: L_t = {:.4f} m, L_t3 = {:.4f} m, c_g = {:.4f} m/s\n",
      1.0 / a.period, a.depth, a.amplitude, res.L_linear, res.L_stokes3, res.c_group);
  fmt::print("  {} of {} gauges in a steady incident window\n", res.used_gauges, rec.names.size());
  fmt::print(
      "  L_s (phase slope) = {:.4f} +- {:.4f} m: {:+.2f} % vs linear, {:+.2f} % vs Stokes-3\n",
      res.L_s, res.L_phase_stderr, 100 * (res.L_s / res.L_linear - 1),
      100 * (res.L_s / res.L_stokes3 - 1));
  fmt::print("  L (crossings)     = {:.4f} +- {:.4f} m over {} profiles{}\n", res.crossings.mean,
             res.crossings.stddev, res.crossings.profiles,
             res.crossings.note.empty() ? "" : " (" + res.crossings.note + ")");
  fmt::print("  mean amplitude {:.4f} m ({:.3f} a)", res.mean_amplitude,
             res.mean_amplitude / a.amplitude);
  if (res.decay) fmt::print(", decay rate {:.4f} 1/m", res.decay->rate);
  fmt::print("\n");
  auto kr = [](const std::optional<waves::ReflectionEstimate>& r) {
    if (!r) return std::string("not measured");
    return fmt::format("Mansard-Funke {:.3f}, Goda-Suzuki median {:.3f} ({} pairs)",
                       r->mansard_funke ? r->mansard_funke->K_r : std::nan(""),
                       r->goda_suzuki_median, r->goda_suzuki_pairs);
  };
  fmt::print("  K_r (steady reflected window) {}\n", kr(res.reflection_reflected));
  fmt::print("  K_r (pre-reflection noise floor) {}\n", kr(res.reflection_incident));
  for (const auto& w : res.warnings)
    fmt::print(stderr, "warning: {}\n", w);
  fmt::print("written {}\n", out.string());
  return 0;
}

} // namespace

std::function<std::optional<int>()> add_analyze_waves(CLI::App& app) {
  auto args = std::make_shared<Args>();
  auto* sub = app.add_subcommand(
      "analyze-waves",
      "Analyse the gauges of a wave-flume run: amplitudes, wavelength, reflection, decay "
      "(writes OUT_DIR/wave-analysis.json)");
  sub->add_option("out_dir", args->out_dir,
                  "Output folder of the run (gauges.csv, used-parameters.toml)")
      ->required()
      ->check(CLI::ExistingDirectory);
  sub->add_option("--period,-T", args->period, "Wave period T (s)")
      ->required()
      ->check(CLI::PositiveNumber);
  sub->add_option("--depth", args->depth, "Still-water depth h (m)")
      ->required()
      ->check(CLI::PositiveNumber);
  sub->add_option("--amplitude,-a", args->amplitude, "Target wave amplitude a = H/2 (m)")
      ->required()
      ->check(CLI::PositiveNumber);
  sub->add_option("--x-gauges", args->x_gauges,
                  "Gauge positions along x, in the column order of gauges.csv (default: "
                  "used-parameters.toml [[gauge]] position)")
      ->take_all();
  sub->add_option("--margin-periods", args->margin_periods,
                  "Margin after the ramp's arrival, in periods")
      ->capture_default_str();
  sub->add_option("--min-window-periods", args->min_window_periods,
                  "Shortest steady window for a gauge to be used, in periods")
      ->capture_default_str();
  sub->add_option("--evanescent-distance", args->evanescent_distance,
                  "Gauges closer than this to the paddle are not used (m; default 2 h)");
  sub->add_option("--ramp-periods", args->ramp_periods, "Override the paddle's ramp (periods)");
  sub->add_option("--paddle-x", args->paddle_x, "Override the paddle's rest position (m)");
  sub->add_option("--damping-start", args->damping_start, "Override the damping zone start (m)");
  sub->add_option("--end-wall", args->end_wall_x, "Override the end wall position (m)");
  sub->add_option("--output", args->output, "JSON file (default OUT_DIR/wave-analysis.json)");
  return [sub, args]() -> std::optional<int> {
    if (!sub->parsed()) return std::nullopt;
    return run(*args);
  };
}

} // namespace houle::app
