// Solitary waves, Goring's piston law, Su & Mirie run-up and focused solitary waves (scheme.md 6).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "waves/solitary.hpp"

using namespace houle::waves;

namespace {
constexpr double kG = 9.81;
constexpr double kH = 0.305;

std::string sci(double v) { // for RecordProperty: the measured errors land in --gtest_output
  std::ostringstream o;
  o.precision(3);
  o << std::scientific << v;
  return o.str();
}
} // namespace

TEST(SolitaryWave, ProfileCelerityAndMassFlux) {
  const SolitaryWave w(0.1, kH, kG, 0.5, 1.0);
  EXPECT_NEAR(w.kappa(), std::sqrt(3 * 0.1 / (4 * std::pow(kH, 3))), 1e-15);
  EXPECT_NEAR(w.celerity(), std::sqrt(kG * (kH + 0.1)), 1e-15);
  EXPECT_DOUBLE_EQ(w.eta(0.5, 1.0), 0.1);
  EXPECT_NEAR(w.eta(0.5 + w.celerity() * 0.3, 1.3), 0.1, 1e-15); // translates at c
  EXPECT_NEAR(w.eta(3.0, 1.0), w.eta(-2.0, 1.0), 1e-15);         // symmetric about its crest
  EXPECT_EQ(w.eta(1e6, 0.0), 0.0);                               // no overflow far away
  // u (h + eta) = c eta, so d eta/dt + d(u (h+eta))/dx = d eta/dt + c d eta/dx = 0.
  const double d = 1e-6, x = 0.9, t = 1.05;
  const double flux_p = w.depth_averaged_velocity(x + d, t) * (kH + w.eta(x + d, t));
  const double flux_m = w.depth_averaged_velocity(x - d, t) * (kH + w.eta(x - d, t));
  const double detadt = (w.eta(x, t + d) - w.eta(x, t - d)) / (2 * d);
  EXPECT_NEAR(detadt + (flux_p - flux_m) / (2 * d), 0.0, 1e-7);
  EXPECT_THROW(SolitaryWave(0.0, kH), std::invalid_argument);
  EXPECT_THROW(SolitaryWave(0.1, -1.0), std::invalid_argument);
}

TEST(SolitaryWave, SuMirieRunup) {
  EXPECT_DOUBLE_EQ(su_mirie_runup_ratio(0.0), 0.0);
  EXPECT_NEAR(su_mirie_runup_ratio(0.1), 0.2 + 0.005 + 0.00075, 1e-16);
  EXPECT_NEAR(su_mirie_runup_ratio(0.4), 0.8 + 0.08 + 0.048, 1e-15);
  EXPECT_NEAR(su_mirie_runup(0.1, 0.5), 0.5 * su_mirie_runup_ratio(0.2), 1e-16);
  EXPECT_NEAR(su_mirie_runup_ratio(1e-6) / 2e-6, 1.0, 1e-6); // linear limit R = 2A
}

class SolitaryGoring : public ::testing::TestWithParam<double> {}; // parameter: A/h

TEST_P(SolitaryGoring, StrokeDurationAndEndPoints) {
  const double a = GetParam() * kH;
  const GoringPiston p(a, kH);
  const double k = p.wave().kappa(), c = p.wave().celerity(), e = a / kH;
  EXPECT_NEAR(p.stroke(), std::sqrt(16 * a * kH / 3), 1e-15);
  EXPECT_NEAR(p.stroke(), 2 * a / (k * kH), 1e-15);
  EXPECT_NEAR(p.duration(), 2 * (3.8 + e) / (k * c), 1e-15);
  // X = S sigma(y), sigma(y) = (1 + tanh y)/2 <= e^{2y}; at t = 0, y <= -(3.8 + A/h); at t = T,
  // y >= 3.8 + A/h - kappa S = 3.8 - A/h. Hence the bounds below (they are also nearly attained).
  const double s = p.stroke();
  const double x0 = p.position(0.0), xt = p.position(p.duration());
  EXPECT_GE(x0, 0.0);
  EXPECT_LE(x0, s * std::exp(-2 * (3.8 + e)));
  EXPECT_GT(x0, 0.5 * s * std::exp(-2 * (3.8 + e)));
  EXPECT_LE(s - xt, s * std::exp(-2 * (3.8 - e)));
  EXPECT_GE(s - xt, 0.0);
}

TEST_P(SolitaryGoring, SolvesTheImplicitEquationAndIsMonotone) {
  const double a = GetParam() * kH;
  const GoringPiston p(a, kH);
  const double k = p.wave().kappa(), c = p.wave().celerity(), s = p.stroke();
  double prev = -1.0;
  for (int i = -200; i <= 1200; ++i) {
    const double t = p.duration() * i / 1000.0;
    const double x = p.position(t);
    const double res = x - (a / (k * kH)) * std::tanh(k * (c * (t - p.duration() / 2) - x)) - s / 2;
    EXPECT_NEAR(res, 0.0, 4e-16 * s) << t;
    EXPECT_GE(x, prev);
    prev = x;
  }
}

TEST_P(SolitaryGoring, VelocityAndAccelerationMatchFiniteDifferences) {
  const double a = GetParam() * kH;
  const GoringPiston p(a, kH);
  const double vmax = p.wave().celerity() * a / (kH + a);
  const double d = 1e-5; // central-difference error ~ d^2 (kappa c)^2 / 6 ~ 1e-10 relative
  double worst_rel = 0.0;
  for (int i = 1; i < 400; ++i) {
    const double t = p.duration() * i / 400.0;
    const double v = p.velocity(t);
    const double fd = (p.position(t + d) - p.position(t - d)) / (2 * d);
    EXPECT_NEAR(fd, v, 1e-8 * vmax) << t;
    if (v > 1e-3 * vmax) worst_rel = std::max(worst_rel, std::abs(fd / v - 1));
    const double acc = p.acceleration(t);
    const double fda = (p.velocity(t + d) - p.velocity(t - d)) / (2 * d);
    EXPECT_NEAR(fda, acc, 1e-7 * vmax * p.wave().kappa() * p.wave().celerity()) << t;
    EXPECT_DOUBLE_EQ(p.state(t).velocity, v);
  }
  RecordProperty("max_relative_fd_velocity_error", sci(worst_rel));
  EXPECT_LT(worst_rel, 1e-6);
}

TEST_P(SolitaryGoring, VelocityPeak) {
  // The paddle meets the crest at X = S/2, i.e. at t' = S / (2c): there eta = A and
  // dX/dt = c A / (h + A), the maximum. (At t = T/2 exactly the paddle is still short of S/2.)
  const double a = GetParam() * kH;
  const GoringPiston p(a, kH);
  const double c = p.wave().celerity(), vmax = c * a / (kH + a);
  const double t_peak = p.duration() / 2 + p.stroke() / (2 * c);
  EXPECT_NEAR(p.position(t_peak), p.stroke() / 2, 1e-15);
  EXPECT_NEAR(p.velocity(t_peak), vmax, 1e-15 * vmax);
  EXPECT_NEAR(p.acceleration(t_peak), 0.0, 1e-12 * vmax * p.wave().kappa() * c);
  double best = 0.0, t_best = 0.0;
  for (int i = 0; i <= 20000; ++i) {
    const double t = p.duration() * i / 20000.0;
    if (p.velocity(t) > best) {
      best = p.velocity(t);
      t_best = t;
    }
  }
  EXPECT_NEAR(best, vmax, 1e-6 * vmax);
  EXPECT_NEAR(t_best, t_peak, p.duration() / 20000.0);
  EXPECT_LT(p.velocity(p.duration() / 2), vmax);
}

INSTANTIATE_TEST_SUITE_P(SolitaryAmplitudes, SolitaryGoring, ::testing::Values(0.05, 0.2, 0.5));

TEST(SolitaryFocused, OneWaveReproducesGoring) {
  // One wave with t_f - x_f / c = T/2: the ODE law is Goring's, started from its value at t = 0.
  const double a = 0.3 * kH;
  const GoringPiston g(a, kH);
  const double xf = 2.0, tf = g.duration() / 2 + xf / g.wave().celerity();
  const FocusedSolitaryPiston f({a}, kH, xf, tf);
  EXPECT_NEAR(f.start_time(), 0.0, 1e-14);
  EXPECT_NEAR(f.emission_times()[0], g.duration() / 2, 1e-14);
  const double s = g.stroke();
  const double vmax = g.wave().celerity() * a / (kH + a);
  double worst_x = 0.0, worst_v = 0.0, worst_a = 0.0;
  for (int i = 0; i <= 5000; ++i) {
    const double t = g.duration() * i / 5000.0;
    worst_x = std::max(worst_x, std::abs(f.position(t) - g.position(t)));
    worst_v = std::max(worst_v, std::abs(f.velocity(t) - g.velocity(t)));
    worst_a = std::max(worst_a, std::abs(f.acceleration(t) - g.acceleration(t)));
  }
  // Measured ~1e-10 S at the default 64 steps per 1/(kappa c), allowed 1e-9 S (the paddle's
  // requirement, 1e-6 S, follows).
  EXPECT_LT(worst_x, 1e-9 * s);
  EXPECT_LT(worst_v, 1e-8 * vmax);
  EXPECT_LT(worst_a, 1e-7 * vmax * g.wave().kappa() * g.wave().celerity());
  RecordProperty("max_position_error_over_stroke", sci(worst_x / s));
  EXPECT_NEAR(f.stroke(), s, 1e-3 * s); // the tails beyond [0, T] are e^{-7.6}-small
}

TEST(SolitaryFocused, EmissionTimesFocusTheCrests) {
  const std::vector<double> heights{0.03, 0.05, 0.08};
  const double xf = 6.0, tf = 12.0;
  const FocusedSolitaryPiston f(heights, kH, xf, tf);
  const auto tn = f.emission_times();
  ASSERT_EQ(tn.size(), 3u);
  for (std::size_t n = 0; n < 3; ++n) {
    EXPECT_NEAR(tn[n], tf - xf / std::sqrt(kG * (kH + heights[n])), 1e-14);
    EXPECT_NEAR(f.waves()[n].crest_position(tf), xf, 1e-13);
  }
  EXPECT_LT(tn[0], tn[1]); // smaller (slower) waves leave first
  EXPECT_LT(tn[1], tn[2]);
  EXPECT_GT(f.start_time(), 0.0);
  // Summed elevation at the focus equals the sum of the heights (linear superposition).
  EXPECT_NEAR(f.eta(xf, tf), 0.16, 1e-15);
}

TEST(SolitaryFocused, SummedLawIsConsistentAndConverges) {
  const std::vector<double> heights{0.03, 0.05, 0.08};
  const double xf = 6.0, tf = 12.0;
  const FocusedSolitaryPiston f(heights, kH, xf, tf);
  double vmax = 0.0;
  const double d = 1e-5;
  const double t0 = f.start_time(), t1 = f.end_time();
  for (int i = 1; i < 1000; ++i) {
    const double t = t0 + (t1 - t0) * i / 1000.0;
    vmax = std::max(vmax, f.velocity(t));
  }
  double rate = 0.0; // 1 / (shortest time scale)
  for (const auto& w : f.waves())
    rate = std::max(rate, w.kappa() * w.celerity());
  double single_strokes = 0.0;
  for (double a : heights)
    single_strokes += GoringPiston(a, kH).stroke();
  EXPECT_NEAR(f.stroke(), single_strokes, 0.05 * single_strokes);
  for (int i = 1; i < 1000; ++i) {
    const double t = t0 + (t1 - t0) * i / 1000.0;
    const double fd = (f.position(t + d) - f.position(t - d)) / (2 * d);
    EXPECT_NEAR(fd, f.velocity(t), 1e-7 * vmax) << t;
    const double fda = (f.velocity(t + d) - f.velocity(t - d)) / (2 * d);
    EXPECT_NEAR(fda, f.acceleration(t), 1e-6 * vmax * rate) << t;
  }
  // Convergence: against a 4x finer table, halving dt must divide the error by ~16 (RK4 + Hermite).
  const FocusedSolitaryPiston ref(heights, kH, xf, tf, kG, 256);
  const FocusedSolitaryPiston c1(heights, kH, xf, tf, kG, 16);
  const FocusedSolitaryPiston c2(heights, kH, xf, tf, kG, 32);
  double e1 = 0.0, e2 = 0.0, e64 = 0.0;
  for (int i = 0; i <= 4000; ++i) {
    const double t = t0 + (t1 - t0) * i / 4000.0;
    e1 = std::max(e1, std::abs(c1.position(t) - ref.position(t)));
    e2 = std::max(e2, std::abs(c2.position(t) - ref.position(t)));
    e64 = std::max(e64, std::abs(f.position(t) - ref.position(t)));
  }
  RecordProperty("error_ratio_16_to_32_steps", sci(e1 / e2));
  EXPECT_GT(e1 / e2, 10.0);
  EXPECT_LT(e1 / e2, 24.0);
  EXPECT_LT(e64, 1e-8 * f.stroke());
  RecordProperty("focused_error_over_stroke_default", sci(e64 / f.stroke()));
  // At rest outside the table.
  EXPECT_EQ(f.velocity(t0 - 1.0), 0.0);
  EXPECT_EQ(f.position(t1 + 1.0), f.position(t1));
  EXPECT_THROW(FocusedSolitaryPiston({}, kH, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(FocusedSolitaryPiston({0.1}, kH, -1.0, 1.0), std::invalid_argument);
}
