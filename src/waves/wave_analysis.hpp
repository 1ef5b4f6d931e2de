#pragma once
// Analysis of sampled wave signals (scheme.md 8): harmonic fits, incident/reflected separation,
// wavelength and decay estimates. Pure functions on std containers; SI units.
//
// Sign conventions (scheme.md 8): a gauge signal is fitted as
//   eta(t) = A cos(omega t) + B sin(omega t),  complex amplitude C = A + i B.
// A wave travelling towards +x, a cos(k x - omega t + phi), then has C = a e^{+i(k x + phi)}; one
// travelling towards -x, a cos(k x + omega t + phi), has C = a e^{-i(k x + phi)}.
// (With C = A - i B the roles of incident and reflected swap.)

#include <complex>
#include <cstddef>
#include <span>
#include <vector>

namespace houle::waves {

/// Least-squares fit eta ~ mean + A cos(omega t) + B sin(omega t),
/// i.e. eta ~ mean + amplitude cos(omega t - phase).
struct HarmonicFit {
  double mean;
  double A;
  double B;
  double amplitude; ///< sqrt(A^2 + B^2)
  double phase;     ///< atan2(B, A), in (-pi, pi]
  double t_begin;   ///< window actually used: [t_begin, t_end)
  double t_end;
  std::size_t samples;
  double rms_residual;
  std::complex<double> complex_amplitude() const { return {A, B}; }
};

/// Fits over the largest whole number of periods 2 pi / omega that fits in [t_start, t_end],
/// starting at t_start; samples with t_begin <= t < t_begin + n T are used (any sampling; exact
/// separation of the other harmonics needs uniform sampling, which the fit does not require).
/// Throws std::invalid_argument if t and eta differ in size, omega <= 0, the window holds less than
/// one period or fewer than 3 samples, or the normal equations are singular.
HarmonicFit harmonic_fit(std::span<const double> t, std::span<const double> eta, double omega,
                         double t_start, double t_end);

/// Incident and reflected complex amplitudes referred to x_ref (the first gauge):
/// eta = Re(Z_I e^{i k (x - x_ref)} e^{-i omega t}) + Re(Z_R e^{-i k (x - x_ref)} e^{-i omega t})
/// in the convention above; a_I = |Z_I|, a_R = |Z_R|, K_r = a_R / a_I.
struct ReflectionResult {
  std::complex<double> Z_I;
  std::complex<double> Z_R;
  double a_I;
  double a_R;
  double K_r;
  double rms_residual; ///< |C_p - model| rms over the gauges (0 for two gauges)
};

/// Goda & Suzuki (1976), two gauges dl apart along +x (scheme.md 8):
/// Z_I = (C_2 - C_1 e^{-i k dl}) / (2 i sin k dl), Z_R = (C_1 e^{i k dl} - C_2) / (2 i sin k dl),
/// whose moduli are scheme.md 8's a_I, a_R. Throws std::invalid_argument if |sin k dl| < 1e-6;
/// check the spacing with goda_suzuki_spacing_ok.
ReflectionResult goda_suzuki(std::complex<double> c1, std::complex<double> c2, double k, double dl);
ReflectionResult goda_suzuki(const HarmonicFit& g1, const HarmonicFit& g2, double k, double dl);

/// Goda & Suzuki's recommended spacing 0.05 < dl / L < 0.45.
bool goda_suzuki_spacing_ok(double k, double dl);

/// Mansard & Funke (1980) least squares over n >= 2 gauges at x_p (scheme.md 8): minimises
/// sum_p |C_p - Z_I e^{i k (x_p - x_1)} - Z_R e^{-i k (x_p - x_1)}|^2 (2x2 complex normal
/// equations). Throws std::invalid_argument on mismatched sizes, fewer than 2 gauges or a singular
/// system (all spacings multiples of L/2).
ReflectionResult mansard_funke(std::span<const double> x, std::span<const std::complex<double>> c,
                               double k);
ReflectionResult mansard_funke(std::span<const double> x, std::span<const HarmonicFit> fits,
                               double k);

/// Unwraps a phase sequence so that successive differences lie in (-pi, pi].
std::vector<double> unwrap_phase(std::span<const double> phase);

/// Wave number from gauge phases: for a progressive wave a cos(k x - omega t + phi), the fitted
/// phase atan2(B, A) is k x + phi, so the slope of the unwrapped phase against x (sorted along x)
/// is k. Needs spacings below L/2. L = 2 pi / |k|.
struct WavenumberFit {
  double k;
  double wavelength;
  double phase0;       ///< intercept of phase(x) at x = 0
  double rms_residual; ///< of the phase, rad
};
WavenumberFit wavenumber_from_phases(std::span<const double> x, std::span<const double> phase);

enum class Crossing { up, down, any };

/// Positions where a sampled profile eta(x) (x increasing) crosses `level`, by linear interpolation
/// between samples. An up-crossing goes from below to at-or-above the level along +x.
std::vector<double> level_crossings(std::span<const double> x, std::span<const double> eta,
                                    double level = 0.0, Crossing kind = Crossing::up);

/// Wavelength of a profile eta(x) at a fixed time: the mean distance between successive
/// up- (or down-) crossings, or for Crossing::any between every other crossing (x_{i+2} - x_i).
/// Throws std::invalid_argument if fewer than two (three for any) crossings are found.
double wavelength_from_crossings(std::span<const double> x, std::span<const double> eta,
                                 double level = 0.0, Crossing kind = Crossing::up);

/// Exponential decay a(x) = a0 exp(-rate x) fitted by least squares on ln a (amplitudes > 0).
struct DecayFit {
  double a0;
  double rate; ///< 1/m, positive for decay along +x
  double rms_log_residual;
};
DecayFit exponential_decay_fit(std::span<const double> x, std::span<const double> amplitude);

} // namespace houle::waves
