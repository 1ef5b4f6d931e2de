// Wave analysis on synthetic signals (scheme.md 8): harmonic fit, Goda & Suzuki and Mansard & Funke
// reflection analysis, wavelength from phases and from zero crossings, amplitude decay.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "waves/dispersion.hpp"
#include "waves/stokes.hpp"
#include "waves/wave_analysis.hpp"

using namespace houle::waves;

namespace {
constexpr double kPi = std::numbers::pi;

struct Synthetic {
  double a_i, phi_i, a_r, phi_r, k, omega;
  // scheme.md 8 test signal: eta = a_I cos(kx - wt + phi_I) + a_R cos(kx + wt + phi_R).
  double eta(double x, double t) const {
    return a_i * std::cos(k * x - omega * t + phi_i) + a_r * std::cos(k * x + omega * t + phi_r);
  }
};

// Samples gauge x over [0, t_max) at dt, optionally with Gaussian noise, plus a mean offset and a
// second harmonic that the fit must reject.
void sample(const Synthetic& s, double x, double dt, int n, std::vector<double>& t,
            std::vector<double>& eta, double noise = 0.0, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> nd(0.0, 1.0);
  t.resize(n);
  eta.resize(n);
  for (int i = 0; i < n; ++i) {
    t[i] = dt * i;
    eta[i] =
        s.eta(x, t[i]) + 0.001 + 0.002 * std::cos(2 * (s.k * x - s.omega * t[i])) + noise * nd(rng);
  }
}

const Synthetic kWave{0.02, 0.4, 0.005, -1.1, 2 * kPi / 0.9626, 2 * kPi * 1.25};
} // namespace

TEST(WaveAnalysis, HarmonicFitRecoversCoefficientsOverWholePeriods) {
  const double omega = 2 * kPi * 1.25, period = 1 / 1.25;
  std::vector<double> t, eta;
  const int per = 50; // samples per period
  for (int i = 0; i < 40 * per; ++i) {
    t.push_back(period * i / per);
    eta.push_back(0.003 + 0.02 * std::cos(omega * t.back()) - 0.01 * std::sin(omega * t.back()) +
                  0.004 * std::cos(2 * omega * t.back() + 0.3) +
                  0.001 * std::sin(3 * omega * t.back()));
  }
  // [3.1 T, 13.8 T]: 10 whole periods are used, starting at t_start.
  const HarmonicFit f = harmonic_fit(t, eta, omega, 3.1 * period, 13.8 * period);
  EXPECT_NEAR(f.t_end - f.t_begin, 10 * period, 1e-12);
  EXPECT_EQ(f.samples, 10u * per);
  EXPECT_NEAR(f.mean, 0.003, 1e-14);
  EXPECT_NEAR(f.A, 0.02, 1e-14);
  EXPECT_NEAR(f.B, -0.01, 1e-14);
  EXPECT_NEAR(f.amplitude, std::hypot(0.02, 0.01), 1e-14);
  EXPECT_NEAR(f.phase, std::atan2(-0.01, 0.02), 1e-12);
  EXPECT_GT(f.rms_residual, 0.0);
  EXPECT_THROW(harmonic_fit(t, eta, omega, 0.0, 0.5 * period), std::invalid_argument);
  EXPECT_THROW(harmonic_fit(t, std::vector<double>(3), omega, 0.0, 10.0), std::invalid_argument);
}

TEST(WaveAnalysis, HarmonicFitWithNoise) {
  // White noise sigma on N samples: each coefficient has standard error sigma sqrt(2/N).
  const double omega = 2 * kPi, sigma = 0.002;
  std::mt19937 rng(42);
  std::normal_distribution<double> nd(0.0, sigma);
  std::vector<double> t, eta;
  for (int i = 0; i < 20000; ++i) {
    t.push_back(i * 1e-3 * 1.0123); // not commensurate with the period
    eta.push_back(0.01 * std::cos(omega * t.back() - 0.7) + nd(rng));
  }
  const HarmonicFit f = harmonic_fit(t, eta, omega, 0.0, 20.0);
  const double se = sigma * std::sqrt(2.0 / static_cast<double>(f.samples));
  EXPECT_NEAR(f.amplitude, 0.01, 4 * se);
  EXPECT_NEAR(f.phase, 0.7, 4 * se / 0.01);
  EXPECT_NEAR(f.rms_residual, sigma, 0.05 * sigma);
}

TEST(ReflectionAnalysis, ConventionOfComplexAmplitudes) {
  // C = A + i B: incident a cos(kx - wt + phi) -> a e^{i(kx + phi)}, reflected -> a e^{-i(kx+phi)}.
  const Synthetic inc{0.02, 0.4, 0.0, 0.0, 3.0, 5.0}, refl{0.0, 0.0, 0.02, 0.4, 3.0, 5.0};
  std::vector<double> t, e;
  for (int which = 0; which < 2; ++which) {
    const Synthetic& s = which == 0 ? inc : refl;
    t.clear();
    e.clear();
    for (int i = 0; i < 1000; ++i) {
      t.push_back(i * 2 * kPi / 5.0 / 100);
      e.push_back(s.eta(0.3, t.back()));
    }
    const auto c = harmonic_fit(t, e, 5.0, 0.0, 20 * kPi / 5.0).complex_amplitude();
    const double sign = which == 0 ? 1.0 : -1.0;
    EXPECT_NEAR(std::abs(c - std::polar(0.02, sign * (3.0 * 0.3 + 0.4))), 0.0, 1e-14);
  }
}

TEST(ReflectionAnalysis, GodaSuzukiRecoversAmplitudesExactly) {
  const double dt = 0.8 / 40, dl = 0.25 * 0.9626; // dl / L = 0.25
  ASSERT_TRUE(goda_suzuki_spacing_ok(kWave.k, dl));
  std::vector<double> t, e1, e2;
  sample(kWave, 1.3, dt, 1200, t, e1);
  sample(kWave, 1.3 + dl, dt, 1200, t, e2);
  const HarmonicFit f1 = harmonic_fit(t, e1, kWave.omega, 2.0, 22.0);
  const HarmonicFit f2 = harmonic_fit(t, e2, kWave.omega, 2.0, 22.0);
  const ReflectionResult r = goda_suzuki(f1, f2, kWave.k, dl);
  EXPECT_NEAR(r.a_I, 0.02, 1e-12);
  EXPECT_NEAR(r.a_R, 0.005, 1e-12);
  EXPECT_NEAR(r.K_r, 0.25, 1e-10);
  // Phases referred to gauge 1: Z_I = a_I e^{i(k x1 + phi_I)}, Z_R = a_R e^{-i(k x1 + phi_R)}.
  EXPECT_NEAR(std::abs(r.Z_I - std::polar(0.02, kWave.k * 1.3 + 0.4)), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(r.Z_R - std::polar(0.005, -(kWave.k * 1.3 - 1.1))), 0.0, 1e-12);
  // scheme.md 8's explicit real formulas give the same numbers.
  const double kd = kWave.k * dl, cs = std::cos(kd), sn = std::sin(kd);
  const double ai =
      std::hypot(f2.A - f1.A * cs - f1.B * sn, f2.B + f1.A * sn - f1.B * cs) / (2 * std::abs(sn));
  const double ar =
      std::hypot(f2.A - f1.A * cs + f1.B * sn, f2.B - f1.A * sn - f1.B * cs) / (2 * std::abs(sn));
  EXPECT_NEAR(ai, r.a_I, 1e-15);
  EXPECT_NEAR(ar, r.a_R, 1e-15);
  // The swapped convention C = A - i B exchanges the roles of I and R.
  const ReflectionResult sw = goda_suzuki(std::conj(f1.complex_amplitude()),
                                          std::conj(f2.complex_amplitude()), kWave.k, dl);
  EXPECT_NEAR(sw.a_I, 0.005, 1e-12);
  EXPECT_NEAR(sw.a_R, 0.02, 1e-12);
  EXPECT_FALSE(goda_suzuki_spacing_ok(kWave.k, 0.5 * 0.9626));
  EXPECT_THROW(goda_suzuki(f1, f2, kWave.k, 0.9626), std::invalid_argument);
}

TEST(ReflectionAnalysis, MansardFunkeThreeGaugesExactAndNoisy) {
  const double dt = 0.8 / 40;
  const std::vector<double> x{1.3, 1.3 + 0.11, 1.3 + 0.31};
  std::vector<double> t, e;
  std::vector<HarmonicFit> fits, noisy;
  for (std::size_t p = 0; p < x.size(); ++p) {
    sample(kWave, x[p], dt, 1200, t, e);
    fits.push_back(harmonic_fit(t, e, kWave.omega, 2.0, 22.0));
    sample(kWave, x[p], dt, 1200, t, e, 0.002, 7 + static_cast<unsigned>(p));
    noisy.push_back(harmonic_fit(t, e, kWave.omega, 2.0, 22.0));
  }
  const ReflectionResult r = mansard_funke(x, fits, kWave.k);
  EXPECT_NEAR(r.a_I, 0.02, 1e-12);
  EXPECT_NEAR(r.a_R, 0.005, 1e-12);
  EXPECT_NEAR(r.K_r, 0.25, 1e-10);
  EXPECT_NEAR(r.rms_residual, 0.0, 1e-13);
  EXPECT_NEAR(std::abs(r.Z_I - std::polar(0.02, kWave.k * 1.3 + 0.4)), 0.0, 1e-12);
  // Two gauges: the least squares is Goda & Suzuki.
  const ReflectionResult two =
      mansard_funke(std::span(x).first(2), std::span(fits).first(2), kWave.k);
  const ReflectionResult gs = goda_suzuki(fits[0], fits[1], kWave.k, x[1] - x[0]);
  EXPECT_NEAR(std::abs(two.Z_I - gs.Z_I), 0.0, 1e-15);
  EXPECT_NEAR(std::abs(two.Z_R - gs.Z_R), 0.0, 1e-15);
  // Noise sigma = 2 mm per sample, 1000 samples: coefficient errors ~ 1e-4; amplitudes within 1 mm.
  const ReflectionResult rn = mansard_funke(x, noisy, kWave.k);
  EXPECT_NEAR(rn.a_I, 0.02, 1e-3);
  EXPECT_NEAR(rn.a_R, 0.005, 1e-3);
  EXPECT_NEAR(rn.K_r, 0.25, 0.06);
  const std::vector<double> bad{0.0, 0.9626 / 2, 0.9626};
  EXPECT_THROW(mansard_funke(bad, fits, kWave.k), std::invalid_argument);
}

TEST(WaveAnalysis, WavenumberFromGaugePhases) {
  // Progressive wave a cos(kx - wt + phi): fitted phase = kx + phi; 8 gauges, spacing 0.3 L.
  const double l = linear_wavelength(0.8, 0.305), k = 2 * kPi / l, omega = 2 * kPi / 0.8;
  std::vector<double> x, ph;
  for (int p = 7; p >= 0; --p) { // unsorted on purpose
    const double xp = 0.5 + 0.3 * l * p;
    std::vector<double> t, e;
    for (int i = 0; i < 800; ++i) {
      t.push_back(0.8 * i / 40);
      e.push_back(0.02 * std::cos(k * xp - omega * t.back() + 2.5));
    }
    x.push_back(xp);
    ph.push_back(harmonic_fit(t, e, omega, 0.0, 16.0).phase);
  }
  const WavenumberFit f = wavenumber_from_phases(x, ph);
  EXPECT_NEAR(f.k / k, 1.0, 1e-12);
  EXPECT_NEAR(f.wavelength, l, 1e-12);
  EXPECT_NEAR(f.rms_residual, 0.0, 1e-12);
  const std::vector<double> wrapped{3.0, -3.0, -2.8};
  const auto u = unwrap_phase(wrapped);
  EXPECT_NEAR(u[1], 2 * kPi - 3.0, 1e-15);
  EXPECT_NEAR(u[2], 2 * kPi - 2.8, 1e-15);
}

TEST(WaveAnalysis, WavelengthFromZeroCrossingsOfAStokesProfile) {
  // Second-order profile (crests sharp, troughs flat) at a fixed time, dx = L / 100, 6 wavelengths.
  // Linear interpolation puts each crossing within dx^2 max|eta''| / (8 min|eta'|) of the truth,
  // about 3e-5 L here; the profile is periodic, so every up-crossing spacing is L up to twice that.
  const RegularWave w = make_linear_wave(0.06, 0.6, 0.305, 0.9);
  const double l = 2 * kPi / w.k;
  std::vector<double> x, e;
  for (int i = 0; i <= 600; ++i) {
    x.push_back(0.013 + l * i / 100.3);
    e.push_back(stokes2_eta(w, x.back(), 0.37));
  }
  EXPECT_NEAR(wavelength_from_crossings(x, e) / l, 1.0, 1e-4);
  EXPECT_NEAR(wavelength_from_crossings(x, e, 0.0, Crossing::down) / l, 1.0, 1e-4);
  EXPECT_NEAR(wavelength_from_crossings(x, e, 0.0, Crossing::any) / l, 1.0, 1e-4);
  const auto up = level_crossings(x, e);
  EXPECT_GE(up.size(), 5u);
  for (double xc : up)
    EXPECT_NEAR(stokes2_eta(w, xc, 0.37), 0.0, 1e-5 * w.a * 100);
  EXPECT_THROW(wavelength_from_crossings(std::span(x).first(10), std::span(e).first(10)),
               std::invalid_argument);
}

TEST(WaveAnalysis, ExponentialDecayFit) {
  std::vector<double> x, a;
  for (int p = 0; p < 10; ++p) {
    x.push_back(1.0 + 0.5 * p);
    a.push_back(0.02 * std::exp(-0.035 * x.back()));
  }
  DecayFit f = exponential_decay_fit(x, a);
  EXPECT_NEAR(f.a0, 0.02, 1e-15);
  EXPECT_NEAR(f.rate, 0.035, 1e-13);
  EXPECT_NEAR(f.rms_log_residual, 0.0, 1e-14);
  // 1 % multiplicative noise on 10 gauges spread over 4.5 m: rate standard error
  // 0.01 / sqrt(sum (x - xm)^2) = 0.01 / 4.54 ~ 2.2e-3; allow 4 of them.
  std::mt19937 rng(3);
  std::normal_distribution<double> nd(0.0, 0.01);
  for (auto& v : a)
    v *= std::exp(nd(rng));
  f = exponential_decay_fit(x, a);
  EXPECT_NEAR(f.rate, 0.035, 9e-3);
  EXPECT_THROW(exponential_decay_fit(std::vector<double>{1.0, 2.0}, std::vector<double>{1.0, 0.0}),
               std::invalid_argument);
}
