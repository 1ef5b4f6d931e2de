// Still water in a closed tank (cases/hydrostatic_tank_2d.toml at dx = 0.02 m, H = 0.3 m): the
// water must stay at rest with the hydrostatic pressure (scheme.md 2). The long run reaches
// t sqrt(g/H) = 40 and asserts the energy budget and the drift it measures.
#include <cmath>
#include <gtest/gtest.h>

#include "probes/diagnostics.hpp"
#include "probes/pressure_probe.hpp"
#include "probes/surface_gauge.hpp"
#include "shipped_case.hpp"
#include "sim/case_setup.hpp"

namespace houle {
namespace {

constexpr double kDepth = 0.3;
constexpr double kG = 9.81;

struct TankState {
  double p_bottom, p_mid, max_speed, surface_min, surface_max, energy0, energy_max;
};

TankState run_tank(double t_end, double dx, std::vector<std::string> extra = {}) {
  std::vector<std::string> overrides{"simulation.dx=" + std::to_string(dx),
                                     "simulation.t_end=" + std::to_string(t_end)};
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  const CaseConfig c = test::shipped_case("hydrostatic_tank_2d.toml", overrides);
  Solver<2> s = make_solver<2>(c);
  TankState st{};
  st.energy0 = compute_diagnostics(s.particles(), s.eos(), s.gravity()).total();
  st.energy_max = st.energy0;
  while (s.time() < t_end) {
    s.step(t_end);
    if (s.step_count() % 50 == 0)
      st.energy_max =
          std::max(st.energy_max, compute_diagnostics(s.particles(), s.eos(), s.gravity()).total());
  }
  const auto& v = s.build_view(s.time());
  st.p_bottom = probe_pressure(v, s.kernel(), Vec<2>{{0.3, 0.0}});
  st.p_mid = probe_pressure(v, s.kernel(), Vec<2>{{0.3, 0.15}});
  const Diagnostics d = compute_diagnostics(s.particles(), s.eos(), s.gravity());
  st.max_speed = d.max_speed;
  st.energy_max = std::max(st.energy_max, d.total());
  st.surface_min = 1e9;
  st.surface_max = -1e9;
  for (double x : {0.1, 0.2, 0.3, 0.4, 0.5}) {
    const double z = surface_elevation(v, s.kernel(), &x, dx, -1.0, 1.0);
    st.surface_min = std::min(st.surface_min, z);
    st.surface_max = std::max(st.surface_max, z);
  }
  return st;
}

void report(const char* what, const TankState& st) {
  std::printf("[ measured ] %s: p_bottom %.1f Pa (%+.2f %% of rho0 g d), p_mid %.1f Pa (%+.2f %%), "
              "max |u| %.2e m/s (%.2f %% of sqrt(gH)), surface %.4f..%.4f m, total energy "
              "%+.3e relative\n",
              what, st.p_bottom, 100 * (st.p_bottom / (1000 * kG * kDepth) - 1), st.p_mid,
              100 * (st.p_mid / (1000 * kG * 0.15) - 1), st.max_speed,
              100 * st.max_speed / std::sqrt(kG * kDepth), st.surface_min, st.surface_max,
              (st.energy_max - st.energy0) / st.energy0);
}

// After settling (t = 1 s, t sqrt(g/H) = 5.7): probes within 2 % of rho0 g d, max |u| below 1 %
// of sqrt(g H), the free surface flat to within a quarter of a particle spacing.
TEST(HydrostaticTank, StaysAtRestWithHydrostaticPressure) {
  const double dx = 0.02;
  const TankState st = run_tank(1.0, dx);
  report("still tank, t = 1 s", st);
  const double rho0 = 1000.0;
  EXPECT_NEAR(st.p_bottom, rho0 * kG * kDepth, 0.02 * rho0 * kG * kDepth);
  EXPECT_NEAR(st.p_mid, rho0 * kG * 0.15, 0.02 * rho0 * kG * 0.15);
  EXPECT_LT(st.max_speed, 0.01 * std::sqrt(kG * kDepth));
  EXPECT_NEAR(st.surface_min, kDepth, 0.25 * dx);
  EXPECT_NEAR(st.surface_max, kDepth, 0.25 * dx);
}

// Energy budget (scheme.md 2): without the density flux the semi-discrete scheme conserves
// kinetic + potential + elastic energy in the bulk and RK3 only dissipates. The wall ghosts with
// their hydrostatic density are not derived from a potential, so the total is not exactly
// conserved: measured, it fluctuates by up to +6.2e-6 of the total over 2 s with no trend (the
// sign changes over 7 s). The bound, 1e-5, separates that from the growth with the Rusanov flux
// (+1.8e-3 by t = 1 s, +6.5e-3 by 7 s), which a regression of the wall or integrator would reach.
// (With the Rusanov flux and its hydrostatic correction the total does grow; see
// docs/validation/hydrostatic-tank.md: that is the open problem this test guards the rest from.)
TEST(HydrostaticTank, EnergyDoesNotGrowWithoutDensityFlux) {
  const TankState st = run_tank(2.0, 0.02, {"scheme.density_diffusion=\"none\""});
  report("still tank without density flux, t = 2 s", st);
  EXPECT_LT((st.energy_max - st.energy0) / st.energy0, 1e-5);
}

// The long run, t sqrt(g/H) = 40 (t = 7 s), with the default scheme. It states the drift it
// measures. The bounds are the figures measured when this test was written (bottom pressure
// +3.1 %, max |u| 1.35 % of sqrt(gH), total energy +0.72 %), rounded up: they guard against a
// regression, they are NOT the targets of the still-tank validation (2 %, 1 %), which the
// default scheme misses at this time; docs/validation/hydrostatic-tank.md explains the causes.
TEST(HydrostaticTank, LongRunDriftStaysAtItsMeasuredLevel) {
  const double t_end = 40.0 * std::sqrt(kDepth / kG);
  const TankState st = run_tank(t_end, 0.02);
  report("still tank, t sqrt(g/H) = 40", st);
  EXPECT_NEAR(st.p_bottom, 1000 * kG * kDepth, 0.035 * 1000 * kG * kDepth);
  EXPECT_LT(st.max_speed, 0.02 * std::sqrt(kG * kDepth));
  EXPECT_LT((st.energy_max - st.energy0) / st.energy0, 0.008);
}

} // namespace
} // namespace houle
