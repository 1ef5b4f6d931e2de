#pragma once
// Analysis of a numerical wave flume run (scheme.md 5 and 8, docs/validation/wave-flume.md):
// gauge records -> steady windows -> per-gauge harmonic fits -> wavelength (phase slope and
// zero crossings of the reconstructed profile), reflection coefficient (Goda & Suzuki, Mansard &
// Funke), wave-height decay, compared with linear and third-order Stokes dispersion.
// Used by `houle analyze-waves`; pure functions except the two readers and the JSON writer.
//
// Window rule (per gauge at x, paddle at x_p, ramp t_r = ramp_periods T, margin m = margin_periods
// T, c_g the linear group velocity of (T, h), x_d the start of the first damping zone, x_e the
// end wall):
//   incident window   [t_r + (x - x_p) / c_g + m,  (2 x_d - x_p - x) / c_g]
//     after the end of the ramp has travelled to the gauge, before the earliest energy of the wave
//     train (which leaves the paddle at t = 0) could come back from the start of the damping zone;
//   reflected window  [t_r + (2 x_e - x_p - x) / c_g + m,  end of record]
//     once the fully developed wave has come back from the end wall, the farthest reflector.
// Both are clipped to the record and fits use whole periods from the window start (harmonic_fit).
// A gauge is used for the incident analysis if it lies at least `evanescent_distance` from the
// paddle (2 h by default: the paddle's evanescent modes decay like exp(-k_n x) with
// k_1 h > pi/2, so at 2 h they are below exp(-pi) = 4 % of their size at the paddle), before the
// damping zone, and its window holds at least `min_window_periods`.

#include <complex>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "waves/wave_analysis.hpp"

namespace houle::waves {

/// The content of a gauges.csv: `time`, then one column per gauge (the free-surface height above
/// the bottom, NaN when dry), plus the gauges' positions along the flume.
struct GaugeRecord {
  std::vector<double> time;
  std::vector<std::string> names;
  std::vector<double> x;                ///< one per gauge (NaN until known)
  std::vector<std::vector<double>> eta; ///< eta[gauge][sample]
};

/// Reads a gauges.csv (header `time,name1,...`, numbers as written by CsvSeries, `nan` allowed).
/// Positions are left NaN. Throws std::runtime_error naming the file and line on malformed input.
GaugeRecord read_gauges_csv(const std::filesystem::path& csv);

/// What the analysis needs from a run's used-parameters.toml.
struct FlumeLayout {
  std::vector<std::string> gauge_names;
  std::vector<double> gauge_x;   ///< first coordinate of each [[gauge]] position
  double paddle_x = 0.0;         ///< point of the first wall whose motion is piston_regular
  double ramp_periods = 3.0;     ///< of that motion
  double paddle_period = std::numeric_limits<double>::quiet_NaN();
  double paddle_amplitude = std::numeric_limits<double>::quiet_NaN();
  double damping_start = std::numeric_limits<double>::infinity(); ///< smallest start, axis 0
  double damping_length = 0.0;
  double end_wall_x = std::numeric_limits<double>::infinity(); ///< wall facing -x beyond paddle
  double gravity = kDefaultGravity;
  static constexpr double kDefaultGravity = 9.81;
};

/// Parses used-parameters.toml (or any case file). Throws std::runtime_error on a parse error.
FlumeLayout read_flume_layout(const std::filesystem::path& toml_file);

struct FlumeAnalysisOptions {
  double period = 0.0;    ///< T (s)
  double depth = 0.0;     ///< h (m)
  double amplitude = 0.0; ///< target a (m), for Stokes-3 and a / L
  double gravity = 9.81;
  double paddle_x = 0.0;
  double ramp_periods = 3.0;
  double damping_start = std::numeric_limits<double>::infinity();
  double end_wall_x = std::numeric_limits<double>::infinity();
  double margin_periods = 1.0;
  double min_window_periods = 2.0;
  double evanescent_distance = std::numeric_limits<double>::quiet_NaN(); ///< NaN: 2 h
  /// Reflection gauges: the used gauges within this many (linear) wavelengths before the
  /// damping zone (or before the last used gauge when there is no damping zone).
  double reflection_span_wavelengths = 1.0;
};

struct GaugeWindow {
  double t_begin;
  double t_end;
};

struct GaugeAnalysis {
  std::string name;
  double x;
  GaugeWindow incident;                   ///< the rule's window, clipped to the record
  GaugeWindow reflected;
  std::optional<HarmonicFit> incident_fit; ///< when the gauge is used
  std::optional<HarmonicFit> reflected_fit;
  std::string note;                        ///< why the gauge is not used (empty if used)
};

struct ReflectionEstimate {
  std::string window;  ///< "reflected" or "incident"
  std::vector<std::string> gauges;
  std::optional<ReflectionResult> mansard_funke;
  std::size_t goda_suzuki_pairs = 0;
  double goda_suzuki_median = std::numeric_limits<double>::quiet_NaN();
  double goda_suzuki_min = std::numeric_limits<double>::quiet_NaN();
  double goda_suzuki_max = std::numeric_limits<double>::quiet_NaN();
  std::string note;
};

struct CrossingWavelength {
  double mean = std::numeric_limits<double>::quiet_NaN();
  double stddev = std::numeric_limits<double>::quiet_NaN();
  std::size_t profiles = 0;   ///< fixed times at which >= 3 crossings were found
  double t_begin = 0.0, t_end = 0.0;
  double level = 0.0;         ///< crossing level: mean of the profile gauges' fitted means
  double max_spacing = 0.0;   ///< largest gap between profile gauges
  std::string note;
};

struct FlumeAnalysis {
  FlumeAnalysisOptions options;
  double omega, k_linear, L_linear, L_stokes3, c_group;
  std::vector<GaugeAnalysis> gauges;
  std::size_t used_gauges = 0;
  std::optional<WavenumberFit> phase_fit; ///< over the used gauges, incident windows
  double L_phase_stderr = std::numeric_limits<double>::quiet_NaN();
  CrossingWavelength crossings;
  double L_s = std::numeric_limits<double>::quiet_NaN(); ///< the phase-slope wavelength
  double mean_amplitude = std::numeric_limits<double>::quiet_NaN();
  /// Third-order wavelength at the measured mean amplitude (the target a may not be reached).
  double L_stokes3_measured = std::numeric_limits<double>::quiet_NaN();
  std::optional<DecayFit> decay;
  std::optional<ReflectionEstimate> reflection_reflected; ///< steady incident + reflected waves
  std::optional<ReflectionEstimate> reflection_incident;  ///< pre-reflection window: noise floor
  std::vector<std::string> warnings;
};

/// The per-gauge windows of the rule above (unclipped).
GaugeWindow incident_window(double x, const FlumeAnalysisOptions& o, double c_group);
GaugeWindow reflected_window(double x, const FlumeAnalysisOptions& o, double c_group);

/// Runs the whole analysis. Throws std::invalid_argument on inconsistent input (positions
/// missing, non-positive period/depth/amplitude).
FlumeAnalysis analyze_flume(const GaugeRecord& record, const FlumeAnalysisOptions& options);

/// The analysis as JSON text (wave-analysis.json), indented, with the window rule spelt out.
std::string flume_analysis_json(const FlumeAnalysis& a);

} // namespace houle::waves
