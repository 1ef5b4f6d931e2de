// Still water in a closed tank (cases/hydrostatic_tank_2d.toml at dx = 0.02 m, H = 0.3 m): the
// water must stay at rest with the hydrostatic pressure (scheme.md 2). The long run reaches
// t sqrt(g/H) = 40 and asserts the energy budget and the drift it measures.
#include <cmath>
#include <gtest/gtest.h>

#include "probes/diagnostics.hpp"
#include "probes/pressure_probe.hpp"
#include "probes/surface_gauge.hpp"
#include "scheme_variants.hpp"
#include "shipped_case.hpp"
#include "sim/case_setup.hpp"

namespace houle {
namespace {

constexpr double kDepth = 0.3;
constexpr double kG = 9.81;

struct TankState {
  double p_bottom, p_mid, max_speed, surface_min, surface_max, energy0, energy_max;
  std::uint64_t wall_crossings;
};

/// The tank of cases/hydrostatic_tank_2d.toml (0.6 m x 0.3 m of water) in 2D; in 3D the same
/// depth in a 0.2 m x 0.1 m tank closed on every side (cases/dam_break_3d.toml's walls, the water
/// filling it), to keep the 3D run small. Probes at the centre of the bottom and at mid-depth,
/// gauges on the centre line.
template <int D> TankState run_tank(double t_end, double dx, std::vector<std::string> extra = {}) {
  std::vector<std::string> overrides{"simulation.dx=" + std::to_string(dx),
                                     "simulation.t_end=" + std::to_string(t_end)};
  if constexpr (D == 3)
    overrides.insert(overrides.end(),
                     {"fluid.0.max=[0.2, 0.1, 0.3]", "wall.2.point=[0.2, 0.0, 0.0]",
                      "wall.4.point=[0.0, 0.1, 0.0]", "simulation.c0_factor=10",
                      "probe=[]"}); // the dam break's probe is behind the moved front wall
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  const CaseConfig c =
      test::shipped_case(D == 2 ? "hydrostatic_tank_2d.toml" : "dam_break_3d.toml", overrides);
  Solver<D> s = make_solver<D>(c);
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
  const double xc = D == 2 ? 0.3 : 0.1;
  Vec<D> bottom = Vec<D>::zero(), mid = Vec<D>::zero();
  bottom[0] = mid[0] = xc;
  if constexpr (D == 3) bottom[1] = mid[1] = 0.05;
  mid[kVertical<D>] = 0.15;
  st.p_bottom = probe_pressure(v, s.kernel(), bottom);
  st.p_mid = probe_pressure(v, s.kernel(), mid);
  const Diagnostics d = compute_diagnostics(s.particles(), s.eos(), s.gravity());
  st.max_speed = d.max_speed;
  st.energy_max = std::max(st.energy_max, d.total());
  st.surface_min = 1e9;
  st.surface_max = -1e9;
  const std::vector<double> xs =
      D == 2 ? std::vector<double>{0.1, 0.2, 0.3, 0.4, 0.5} : std::vector<double>{0.05, 0.1, 0.15};
  for (double x : xs) {
    const double h[2] = {x, 0.05};
    const double z = surface_elevation(v, s.kernel(), h, dx, -1.0, 1.0);
    st.surface_min = std::min(st.surface_min, z);
    st.surface_max = std::max(st.surface_max, z);
  }
  st.wall_crossings = s.wall_crossings();
  return st;
}

void report(const char* what, const TankState& st) {
  std::printf("[ measured ] %s: p_bottom %.1f Pa (%+.2f %% of rho0 g d), p_mid %.1f Pa (%+.2f %%), "
              "max |u| %.2e m/s (%.2f %% of sqrt(gH)), surface %.4f..%.4f m, total energy "
              "%+.3e relative, wall crossings %llu\n",
              what, st.p_bottom, 100 * (st.p_bottom / (1000 * kG * kDepth) - 1), st.p_mid,
              100 * (st.p_mid / (1000 * kG * 0.15) - 1), st.max_speed,
              100 * st.max_speed / std::sqrt(kG * kDepth), st.surface_min, st.surface_max,
              (st.energy_max - st.energy0) / st.energy0,
              static_cast<unsigned long long>(st.wall_crossings));
}

// The bounds of a settled still tank (the 2D test below states the figures they rest on).
void expect_settled_at_rest(const TankState& st, double dx) {
  const double rho0 = 1000.0;
  EXPECT_NEAR(st.p_bottom, rho0 * kG * kDepth, 0.02 * rho0 * kG * kDepth);
  EXPECT_NEAR(st.p_mid, rho0 * kG * 0.15, 0.01 * rho0 * kG * 0.15);
  EXPECT_LT(st.max_speed, 0.001 * std::sqrt(kG * kDepth));
  EXPECT_NEAR(st.surface_min, kDepth, 0.05 * dx);
  EXPECT_NEAR(st.surface_max, kDepth, 0.05 * dx);
  EXPECT_EQ(st.wall_crossings, 0U);
}

// After settling (t = 1 s, t sqrt(g/H) = 5.7), against the figures measured at 80c697a
// (docs/validation/hydrostatic-tank.md): bottom pressure +1.74 % of rho0 g d, allowed 2 % (the
// still-tank target); mid-depth +0.37 %, allowed 1 % (the discrete equilibrium is +0.5 %); max |u|
// 0.04 % of sqrt(gH), allowed 0.1 %; the free surface 0.3005 m (+0.025 dx), allowed 0.05 dx; no
// wall crossing (the safeguard of scheme.md 3 must have nothing to catch in still water).
TEST(HydrostaticTank, StaysAtRestWithHydrostaticPressure) {
  const double dx = 0.02;
  const TankState st = run_tank<2>(1.0, dx);
  report("still tank, t = 1 s", st);
  expect_settled_at_rest(st, dx);
}

// Energy budget (scheme.md 2): without the density flux the semi-discrete scheme conserves
// kinetic + potential + elastic energy in the bulk and RK3 only dissipates. The wall ghosts with
// their hydrostatic density are not derived from a potential, so the total is not exactly
// conserved: measured, it fluctuates by up to +6.2e-6 of the total over 2 s with no trend (the
// sign changes over 7 s; +5.0e-6 at 7 s). The bound, 1e-5 (1.6 times the largest measured
// fluctuation), separates that from the growth with the Rusanov flux
// (+1.8e-3 by t = 1 s, +6.5e-3 by 7 s), which a regression of the wall or integrator would reach.
// (With the Rusanov flux and its hydrostatic correction the total does grow; see
// docs/validation/hydrostatic-tank.md: that is the open problem this test guards the rest from.)
TEST(HydrostaticTank, EnergyDoesNotGrowWithoutDensityFlux) {
  const TankState st = run_tank<2>(2.0, 0.02, {"scheme.density_diffusion=\"none\""});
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
  const TankState st = run_tank<2>(t_end, 0.02);
  report("still tank, t sqrt(g/H) = 40", st);
  EXPECT_NEAR(st.p_bottom, 1000 * kG * kDepth, 0.035 * 1000 * kG * kDepth);
  EXPECT_LT(st.max_speed, 0.02 * std::sqrt(kG * kDepth));
  EXPECT_LT((st.energy_max - st.energy0) / st.energy0, 0.008);
}

// The same tank in 3D, coarse (H/dx = 15, 750 particles, 0.2 m x 0.1 m), after settling (t = 1 s),
// with the bounds of the 2D test: measured at 80c697a bottom +1.75 %, mid-depth +0.37 %, max |u|
// 0.04 % of sqrt(gH), surface 0.3006 m (+0.03 dx), no wall crossing -- the 2D figures to 0.01 %,
// as one code path (the same solver templated on the dimension, the 3D kernel, five walls) with
// slip walls should give.
TEST(HydrostaticTank, StaysAtRestWithHydrostaticPressureIn3D) {
  const double dx = 0.02;
  const TankState st = run_tank<3>(1.0, dx);
  report("3D still tank, t = 1 s", st);
  expect_settled_at_rest(st, dx);
}

// The still-tank rows of docs/validation/scheme-study.md: every scheme variant at H/dx = 15 to
// t sqrt(g/H) = 100 (17.5 s):
//   build/houle_tests --gtest_also_run_disabled_tests
//   --gtest_filter=HydrostaticTank.DISABLED_SchemeStudy
TEST(HydrostaticTank, DISABLED_SchemeStudy) {
  const double t_end = 100.0 * std::sqrt(kDepth / kG);
  for (const test::SchemeVariant& v : test::study_variants()) {
    const TankState st = run_tank<2>(t_end, 0.02, v.overrides);
    report(v.name, st);
  }
}

} // namespace
} // namespace houle
