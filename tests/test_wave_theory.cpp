// Wave theory: dispersion (scheme.md 5), Stokes second-order profile and linear kinematics,
// Biesel piston transfer function.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "waves/dispersion.hpp"
#include "waves/piston_transfer.hpp"
#include "waves/stokes.hpp"

using namespace houle::waves;

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kG = 9.81;
} // namespace

// --- dispersion -------------------------------------------------------------------------------

TEST(WaveDispersion, SatisfiesLinearRelationToRoundOff) {
  // kh from ~1e-4 (very shallow) to ~1e4 (very deep).
  for (double h : {1e-3, 0.05, 0.305, 2.0, 50.0, 4000.0}) {
    for (double period : {0.2, 0.5, 1.0, 3.0, 10.0, 100.0}) {
      const double w = 2 * kPi / period;
      const double k = linear_wavenumber(w, h);
      EXPECT_NEAR(kG * k * std::tanh(k * h) / (w * w), 1.0, 1e-14) << h << " " << period;
      EXPECT_NEAR(linear_omega(k, h) / w, 1.0, 1e-14);
    }
  }
}

TEST(WaveDispersion, EckartGuessWithinFivePercent) {
  for (double y = 1e-4; y < 1e4; y *= 1.1) {
    const double h = 1.0, w = std::sqrt(y * kG / h);
    EXPECT_NEAR(eckart_wavenumber(w, h) / linear_wavenumber(w, h), 1.0, 0.05) << y;
  }
}

TEST(WaveDispersion, DeepWaterLimit) {
  // kh ~ 4000: tanh(kh) = 1 in double, so L = g T^2 / (2 pi) to round-off; h = inf is accepted.
  for (double period : {0.5, 1.0, 2.0}) {
    const double l0 = kG * period * period / (2 * kPi);
    EXPECT_NEAR(linear_wavelength(period, 1000.0) / l0, 1.0, 1e-14);
    EXPECT_NEAR(linear_wavelength(period, INFINITY) / l0, 1.0, 1e-15);
    const double k = 2 * kPi / l0;
    EXPECT_NEAR(linear_group_velocity(k, INFINITY) / linear_phase_speed(k, INFINITY), 0.5, 1e-15);
  }
}

TEST(WaveDispersion, ShallowWaterLimit) {
  // c = sqrt(gh) sqrt(tanh(kh)/kh) = sqrt(gh) (1 - (kh)^2/6 + ...), so |c/sqrt(gh) - 1| <=
  // (kh)^2/6.
  for (double h : {0.01, 0.1, 0.305}) {
    const double period = 200.0;
    const double k = linear_wavenumber(2 * kPi / period, h);
    const double kh = k * h;
    ASSERT_LT(kh, 0.02);
    const double c = linear_phase_speed(k, h);
    EXPECT_NEAR(c / std::sqrt(kG * h), 1.0, kh * kh / 6 * 1.01);
    EXPECT_LT(c, std::sqrt(kG * h));
    EXPECT_NEAR(linear_group_velocity(k, h) / c, 1.0, kh * kh / 3 * 1.01); // 1 - (kh)^2/3 + ...
  }
}

TEST(WaveDispersion, SeedTableLinear) {
  // scheme.md 5: h = 0.305 m reproduces the seed's L_t column.
  const double f[] = {1.25, 1.5, 1.75, 2.0};
  const double lt[] = {0.9626, 0.6886, 0.5093, 0.3903};
  // The four-digit values of scheme.md are good to 1e-4 m (half a unit of the last digit is 5e-5).
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(linear_wavelength(1.0 / f[i], 0.305), lt[i], 1e-4);
}

TEST(WaveDispersion, SeedTableThirdOrder) {
  // scheme.md 5: third order with a = 0.02 m, h = 0.305 m gives 0.978, 0.710, 0.537, 0.425 m.
  const double f[] = {1.25, 1.5, 1.75, 2.0};
  const double l3[] = {0.978, 0.710, 0.537, 0.425};
  for (int i = 0; i < 4; ++i) {
    const double l = stokes3_wavelength(1.0 / f[i], 0.305, 0.02);
    EXPECT_NEAR(l, l3[i], 1.5e-3) << f[i];
    const double k = 2 * kPi / l, w = 2 * kPi * f[i];
    const double rhs = kG * k * std::tanh(k * 0.305) *
                       (1 + std::pow(k * 0.02, 2) * stokes3_dispersion_factor(k * 0.305));
    EXPECT_NEAR(rhs / (w * w), 1.0, 1e-14);
    EXPECT_GT(l, linear_wavelength(1.0 / f[i], 0.305)); // amplitude dispersion lengthens waves
  }
}

TEST(WaveDispersion, ThirdOrderFactorMatchesSchemeForm) {
  for (double kh = 0.05; kh < 6.0; kh += 0.05) {
    const double c = std::cosh(kh), s = std::sinh(kh);
    const double ref = (9 + 8 * std::pow(c, 4) - 8 * c * c) / (8 * std::pow(s, 4));
    EXPECT_NEAR(stokes3_dispersion_factor(kh) / ref, 1.0, 1e-13) << kh;
  }
  EXPECT_DOUBLE_EQ(stokes3_dispersion_factor(800.0), 1.0); // no overflow in deep water
}

TEST(WaveDispersion, ThirdOrderLimits) {
  // a -> 0: the linear root; deep water: omega^2 = g k (1 + (ka)^2), the classical Stokes result.
  EXPECT_DOUBLE_EQ(stokes3_wavenumber(6.0, 0.5, 0.0), linear_wavenumber(6.0, 0.5));
  EXPECT_NEAR(stokes3_wavenumber(6.0, 0.5, 1e-9) / linear_wavenumber(6.0, 0.5), 1.0, 1e-14);
  for (double h : {200.0, static_cast<double>(INFINITY)}) {
    const double w = 2 * kPi, a = 0.05;
    const double k = stokes3_wavenumber(w, h, a);
    EXPECT_NEAR(kG * k * (1 + k * k * a * a) / (w * w), 1.0, 1e-14) << h;
  }
  // Steep wave in shallow water: P(kh) -> 9 (a/h)^2 / 8 > omega^2 h / g, no root.
  EXPECT_THROW(stokes3_wavenumber(2 * kPi / 10.0, 0.1, 0.05), std::domain_error);
  EXPECT_THROW(linear_wavenumber(-1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(linear_wavenumber(1.0, 0.0), std::invalid_argument);
}

// --- Stokes second order ----------------------------------------------------------------------

TEST(WaveStokes, SecondHarmonicCoefficientMatchesSchemeForm) {
  const double a = 0.02;
  for (double kh = 0.2; kh < 5.0; kh += 0.1) {
    const double h = 0.305, k = kh / h;
    const double ref =
        k * a * a / 4 * std::cosh(kh) * (2 + std::cosh(2 * kh)) / std::pow(std::sinh(kh), 3);
    EXPECT_NEAR(stokes2_second_harmonic_amplitude(a, k, h) / ref, 1.0, 1e-13) << kh;
  }
}

TEST(WaveStokes, DeepWaterSecondOrderCoefficient) {
  // (2 + 3/sinh^2)/tanh -> 2: a2 -> k a^2 / 2, relative deviation 3/(2 sinh^2) + (1/tanh - 1)
  // ~ 2 / sinh^2 kh.
  const double a = 0.1, k = 2.0;
  EXPECT_NEAR(stokes2_second_harmonic_amplitude(a, k, 20.0) / (k * a * a / 2), 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(stokes2_second_harmonic_amplitude(a, k, INFINITY), k * a * a / 2);
  const double kh = 5.0;
  EXPECT_NEAR(stokes2_second_harmonic_amplitude(a, k, kh / k) / (k * a * a / 2), 1.0,
              2.01 / std::pow(std::sinh(kh), 2));
}

TEST(WaveStokes, MeanLevelIsZeroOverAPeriodAndAWavelength) {
  const RegularWave w = make_linear_wave(0.04, 0.8, 0.305, 0.3);
  const int n = 64; // uniform sampling integrates cos and cos 2theta exactly (n > 2)
  const double period = 2 * kPi / w.omega, l = 2 * kPi / w.k;
  double mt = 0.0, mx = 0.0;
  for (int i = 0; i < n; ++i) {
    mt += stokes2_eta(w, 0.37, period * i / n) / n;
    mx += stokes2_eta(w, l * i / n, 1.1) / n;
  }
  EXPECT_NEAR(mt, 0.0, 1e-16);
  EXPECT_NEAR(mx, 0.0, 1e-16);
  // Crests sharpen, troughs flatten by a2.
  const double a2 = stokes2_second_harmonic_amplitude(w.a, w.k, w.h);
  const double x_crest = (w.omega * 2.0 - w.phase) / w.k;
  EXPECT_NEAR(stokes2_eta(w, x_crest, 2.0), w.a + a2, 1e-15);
  EXPECT_NEAR(stokes2_eta(w, x_crest + l / 2, 2.0), -w.a + a2, 1e-15);
}

TEST(WaveStokes, LinearKinematicsSatisfyLaplaceAndBoundaryConditions) {
  const RegularWave w = make_linear_wave(0.04, 0.8, 0.305, 0.3);
  const double d = 1e-5;
  for (double x : {0.1, 0.4}) {
    for (double z : {-0.3, -0.15, -0.02}) {
      const double t = 0.77;
      // Continuity du/dx + dw/dz = 0 (central differences, error ~ d^2 k^3 a omega).
      const double div = (linear_velocity(w, x + d, z, t).u - linear_velocity(w, x - d, z, t).u +
                          linear_velocity(w, x, z + d, t).w - linear_velocity(w, x, z - d, t).w) /
                         (2 * d);
      EXPECT_NEAR(div, 0.0, 1e-7);
    }
    // Bottom: w = 0; linear kinematic condition at z = 0: w = d eta / dt.
    EXPECT_NEAR(linear_velocity(w, x, -w.h, 0.5).w, 0.0, 1e-17);
    const double detadt = (linear_eta(w, x, 0.5 + d) - linear_eta(w, x, 0.5 - d)) / (2 * d);
    EXPECT_NEAR(linear_velocity(w, x, 0.0, 0.5).w, detadt, 1e-9);
  }
  // Deep water: finite, decays like e^{kz}.
  const RegularWave deep{0.01, 10.0, std::sqrt(kG * 10.0), 1000.0};
  const Velocity v0 = linear_velocity(deep, 0.0, 0.0, 0.0);
  const Velocity v1 = linear_velocity(deep, 0.0, -0.3, 0.0);
  EXPECT_NEAR(v0.u, deep.a * deep.omega, 1e-15);
  EXPECT_NEAR(v1.u / v0.u, std::exp(-3.0), 1e-14);
}

// --- piston transfer --------------------------------------------------------------------------

TEST(WavePiston, BieselMatchesSchemeForm) {
  for (double kh = 0.05; kh < 8.0; kh += 0.05) {
    const double ref = 2 * (std::cosh(2 * kh) - 1) / (std::sinh(2 * kh) + 2 * kh);
    EXPECT_NEAR(biesel_height_to_stroke(kh) / ref, 1.0, 1e-13) << kh;
  }
}

TEST(WavePiston, ShallowAndDeepLimits) {
  // Expansion: H/S = kh (1 - 2 (kh)^4 / 9 + ...), so the relative deviation is below (kh)^4 / 4.
  for (double kh : {1e-6, 1e-3, 1e-2, 0.1}) {
    EXPECT_NEAR(biesel_height_to_stroke(kh) / kh, 1.0, std::pow(kh, 4) / 4 + 1e-15) << kh;
  }
  EXPECT_NEAR(biesel_height_to_stroke(20.0), 2.0, 1e-15);
  EXPECT_DOUBLE_EQ(biesel_height_to_stroke(1e4), 2.0);
  double prev = 0.0;
  for (double kh = 0.01; kh < 10.0; kh += 0.01) { // monotone between the limits
    const double r = biesel_height_to_stroke(kh);
    EXPECT_GT(r, prev);
    EXPECT_LT(r, 2.0);
    prev = r;
  }
}

TEST(WavePiston, StrokeForSeedWaves) {
  for (double f : {1.25, 1.5, 1.75, 2.0}) {
    const double h = 0.305, height = 0.04;
    const double s = piston_stroke(height, 1.0 / f, h);
    const double k = linear_wavenumber(2 * kPi * f, h);
    // Biesel's piston transfer function written out here, independently of piston_transfer.cpp:
    // H/S = 2 (cosh 2kh - 1) / (sinh 2kh + 2kh) (Biesel & Suquet 1951, docs/waves.md).
    const double kh2 = 2 * k * h;
    const double h_over_s = 2 * (std::cosh(kh2) - 1) / (std::sinh(kh2) + kh2);
    // Tolerance 1e-12 relative: the same expression up to rounding and its arrangement.
    EXPECT_NEAR(s, height / h_over_s, 1e-12 * s) << f;
  }
}
