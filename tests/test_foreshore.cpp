// Still water over a foreshore: a flat bottom and a 1:10 slope rising from it, two walls meeting at
// 174 degrees (the set-up of the breaking focused wave, cases/focused_wall_2d.toml). The water
// must stay at rest with the hydrostatic pressure (scheme.md 2 and 3): near the toe, where a
// particle is within the kernel support of both planes, it must feel one wall, not two
// (keep_nearer_of_nearly_one_plane in src/boundary/ghosts.hpp). Without that rule the water near
// the toe is pushed off the doubled wall and the tank sloshes.
#include <cmath>
#include <gtest/gtest.h>

#include "io/case_file.hpp"
#include "probes/diagnostics.hpp"
#include "probes/pressure_probe.hpp"
#include "sim/case_setup.hpp"

namespace houle {
namespace {

constexpr double kG = 9.81, kRho0 = 1000.0, kDepth = 0.1;

constexpr const char* kCase = R"(
[simulation]
dimension = 2
dx = 0.01
t_end = 1.0

[[fluid]]
type = "polygon"
vertices = [[0.0, 0.0], [0.4, 0.0], [0.8, 0.04], [0.8, 0.1], [0.0, 0.1]]

[[wall]]
name = "bottom"
point = [0.0, 0.0]
normal = [0.0, 1.0]

[[wall]]
name = "slope"
point = [0.4, 0.0]
normal = [-0.1, 1.0]

[[wall]]
name = "left"
point = [0.0, 0.0]
normal = [1.0, 0.0]

[[wall]]
name = "right"
point = [0.8, 0.0]
normal = [-1.0, 0.0]
)";

// After t sqrt(g/h) = 9.9 (1 s): the pressure one dx above the bottom within 3 % of
// rho0 g (depth - z) before the toe, at it and on the slope (measured at 80c697a: +1.62, +0.09,
// +0.63, +0.55 %; the discrete equilibrium is about +0.5 %, a doubled wall at the toe gives tens of
// per cent), and max |u|
// below 8 % of sqrt(g h). The speed bound is a regression bound around the measured 5.8 %, not a
// still-water target (the flat tank stays below 0.1 %, tests/test_hydrostatic_tank.cpp): on the
// slope the lattice is a staircase, and particles of its first layer settle onto the inclined
// plane, where their own ghost gives no push (docs/validation/solitary.md, focused waves). A
// doubled wall at the toe pushes the water near it up with about its weight.
TEST(Foreshore, StillWaterOverFlatBottomAndSlopeStaysAtRest) {
  const CaseConfig c = parse_case(kCase, "foreshore.toml");
  Solver<2> s = make_solver<2>(c);
  while (s.time() < c.simulation.t_end)
    s.step(c.simulation.t_end);
  const Diagnostics d = compute_diagnostics(s.particles(), s.eos(), s.gravity());
  const double u_ref = std::sqrt(kG * kDepth);
  std::printf("[ measured ] foreshore at rest, t = 1 s: max |u| = %.2e m/s (%.2f %% of sqrt(gh))\n",
              d.max_speed, 100 * d.max_speed / u_ref);
  EXPECT_LT(d.max_speed, 0.08 * u_ref);
  const auto& v = s.build_view(s.time());
  for (const double x : {0.2, 0.4, 0.5, 0.6}) {
    const double zb = x > 0.4 ? 0.1 * (x - 0.4) : 0.0;
    const double z = zb + 0.01;
    const double p = probe_pressure(v, s.kernel(), Vec<2>{{x, z}});
    const double p_ref = kRho0 * kG * (kDepth - z);
    std::printf("[ measured ] p(x = %.2f, z = %.3f) = %.1f Pa (%+.2f %% of rho0 g (h - z))\n", x, z,
                p, 100 * (p / p_ref - 1));
    EXPECT_NEAR(p, p_ref, 0.03 * p_ref) << "x = " << x;
  }
}

} // namespace
} // namespace houle
