// A still tank whose bottom oscillates vertically (tests/mpi/shaken_tank_2d.toml, made gentle): in
// the frame of the bottom the water feels the gravity g plus the wall's upward acceleration a_w(t),
// so the bottom pressure is rho0 (g + a_w(t)) H while the forcing is slow against the column's
// acoustic period 4 H / c0 (scheme.md 3: the moving wall's ghosts carry its velocity and
// acceleration). The side walls are vertical planes, unchanged by a vertical motion.
//
// Forcing: period T = 0.5 s (omega = 12.6 rad/s), peak acceleration 0.2 g, a one-period ramp,
// three periods. The quarter-wave acoustic mode of the column, omega_r = pi c0 / (2 H) = 90 rad/s,
// amplifies the quasi-static response by 1 / (1 - (omega / omega_r)^2) = 1.020 (a weakly
// compressible column is a spring): that is the expected gain.
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <numbers>
#include <string>
#include <vector>

#include "io/case_file.hpp"
#include "probes/pressure_probe.hpp"
#include "shipped_case.hpp"
#include "sim/case_setup.hpp"

namespace houle {
namespace {

TEST(ShakenTank, BottomPressureFollowsGravityPlusWallAcceleration) {
  constexpr double kG = 9.81, kH = 0.3, kRho0 = 1000.0, kPeriod = 0.5;
  const double omega = 2 * std::numbers::pi / kPeriod;
  const double accel = 0.2 * kG, amplitude = accel / (omega * omega);
  const CaseConfig c = load_case(
      test::source_dir() / "tests" / "mpi" / "shaken_tank_2d.toml",
      {"simulation.dx=0.02", "simulation.t_end=" + std::to_string(3 * kPeriod),
       "wall.0.motion.amplitude=" + std::to_string(amplitude),
       "wall.0.motion.period=" + std::to_string(kPeriod), "wall.0.motion.ramp_periods=1"});
  Solver<2> s = make_solver<2>(c);
  // p_bottom(t) against a_w(t) after the ramp, sampled every step: least squares p = p0 + beta a_w.
  double n = 0, sa = 0, sp = 0, saa = 0, sap = 0;
  while (s.time() < c.simulation.t_end) {
    s.step(c.simulation.t_end);
    const double t = s.time();
    if (t < 1.5 * kPeriod) continue; // the ramp and the start-up transient
    const auto walls = s.wall_states(t);
    const double a_w = walls[0].acceleration[1];
    const auto& v = s.build_view(t);
    const double p = probe_pressure(v, s.kernel(), Vec<2>{{0.3, walls[0].point[1]}});
    n += 1;
    sa += a_w;
    sp += p;
    saa += a_w * a_w;
    sap += a_w * p;
  }
  const double beta = (n * sap - sa * sp) / (n * saa - sa * sa);
  const double p0 = (sp - beta * sa) / n;
  const double omega_r = std::numbers::pi * s.eos().c0() / (2 * kH);
  const double gain = beta / (kRho0 * kH), expected = 1.0 / (1.0 - std::pow(omega / omega_r, 2));
  // The response relative to the static pressure: beta g / p0 (the column's static error, the
  // flux's +1.7 % drift of the still tank, scales both alike).
  const double relative = beta * kG / p0;
  std::printf("[ measured ] shaken tank, a_w = 0.2 g at T = 0.5 s: p_bottom = p0 + beta a_w with "
              "p0 / (rho0 g H) = %.4f, beta / (rho0 H) = %.4f, beta g / p0 = %.4f (quasi-static "
              "with the column's spring: %.4f); %llu steps, %llu wall crossings\n",
              p0 / (kRho0 * kG * kH), gain, relative, expected,
              static_cast<unsigned long long>(s.step_count()),
              static_cast<unsigned long long>(s.wall_crossings()));
  // Measured at 80c697a + this test: p0 +1.81 % of rho0 g H (the still tank's +1.74 %), allowed
  // 2 % as in tests/test_hydrostatic_tank.cpp; beta g / p0 = 1.0183 against 1.0200, allowed 1 %
  // (a wall acceleration missing from the ghosts gives 0, a doubled one 2); beta / (rho0 H) =
  // 1.0367, allowed 5 % of the expected gain.
  EXPECT_NEAR(p0, kRho0 * kG * kH, 0.02 * kRho0 * kG * kH);
  EXPECT_NEAR(relative, expected, 0.01 * expected);
  EXPECT_NEAR(gain, expected, 0.05 * expected);
  EXPECT_EQ(s.wall_crossings(), 0U);
}

} // namespace
} // namespace houle
