// The adaptive time step (src/integrate/time_step.hpp, scheme.md 4)
//   dt = min( C_cfl eps / (c0 + max|u|),  C_f sqrt(eps / max|a|) ),
// capped by simulation.dt_max and shortened to land on t_stop: the formula on hand values, then
// every step the solver takes in a dam break (2D and 3D), recomputed here from the solver's own
// state at the start of the step (max |u| of the particles, max |a| of the first stage's rates)
// and the case's eps, c0, cfl and force_factor.
#include "integrate/time_step.hpp"
#include "shipped_case.hpp"
#include "sim/case_setup.hpp"
#include "test_helpers.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace houle;
using houle_test::DimensionNames;
using houle_test::Dimensions;

namespace {

// Hand values, default limits (C_cfl = 0.3, C_f = 0.25), eps = 0.01 m, c0 = 20 m/s, u = 5 m/s:
// acoustic 0.3 * 0.01 / 25 = 1.2e-4 s; force 0.25 sqrt(0.01 / a) = 2.5e-4 s at a = 1e4 m/s^2,
// 7.905694150420949e-5 s at a = 1e5 m/s^2. EXPECT_DOUBLE_EQ: equal within 4 ulp (round-off).
TEST(TimeStep, FormulaOnHandValues) {
  const TimeStepLimits lim; // the defaults of scheme.md 4
  EXPECT_DOUBLE_EQ(lim.cfl, 0.3);
  EXPECT_DOUBLE_EQ(lim.force_factor, 0.25);
  // The acoustic criterion binds.
  EXPECT_DOUBLE_EQ(adaptive_time_step(lim, 0.01, 20.0, 5.0, 1e4), 1.2e-4);
  // The force criterion binds.
  EXPECT_DOUBLE_EQ(adaptive_time_step(lim, 0.01, 20.0, 5.0, 1e5), 7.905694150420949e-5);
  // No acceleration: no force limit, the acoustic step (also at rest, 0.3 * 0.01 / 20).
  EXPECT_DOUBLE_EQ(adaptive_time_step(lim, 0.01, 20.0, 5.0, 0.0), 1.2e-4);
  EXPECT_DOUBLE_EQ(adaptive_time_step(lim, 0.01, 20.0, 0.0, 0.0), 1.5e-4);
  // Other limits (C_cfl = 0.5, C_f = 0.1), eps = 0.04, c0 = 30, u = 10: acoustic 5e-4 s;
  // force 0.1 sqrt(0.04 / a) = 5e-3 s at a = 16, 5e-4 (a tie) at a = 1600, 2.5e-4 at a = 6400.
  const TimeStepLimits other{0.5, 0.1};
  EXPECT_DOUBLE_EQ(adaptive_time_step(other, 0.04, 30.0, 10.0, 16.0), 5e-4);
  EXPECT_DOUBLE_EQ(adaptive_time_step(other, 0.04, 30.0, 10.0, 1600.0), 5e-4);
  EXPECT_DOUBLE_EQ(adaptive_time_step(other, 0.04, 30.0, 10.0, 6400.0), 2.5e-4);
}

/// The dam break of the dimension at a coarse spacing (2D: 20 x 10 particles, 3D: 5^3).
CaseConfig coarse_dam_break(int dim, std::vector<std::string> extra) {
  std::vector<std::string> o{dim == 2 ? "simulation.dx=0.03" : "simulation.dx=0.04"};
  o.insert(o.end(), extra.begin(), extra.end());
  return test::shipped_case(dim == 2 ? "dam_break_2d.toml" : "dam_break_3d.toml", o);
}

struct StepCheck {
  int steps = 0, acoustic_binds = 0, force_binds = 0, capped = 0, landing = 0;
  double max_rel_diff = 0.0, max_speed = 0.0, max_accel = 0.0;
};

/// Runs the case to t_end and checks every step against scheme.md 4, recomputed from the
/// solver's state at the start of the step and the given eps, c0, C_cfl, C_f, dt_max.
template <int D>
StepCheck check_steps(const CaseConfig& c, double eps, double c0, double cfl, double force_factor,
                      double dt_max) {
  Solver<D> s = make_solver<D>(c);
  const double t_end = c.simulation.t_end;
  StepCheck r;
  while (s.time() < t_end) {
    const double t0 = s.time();
    double u_max = 0.0, a_max = 0.0;
    // The state the step starts from: the particles at t0 and the first stage's rates.
    auto at_start = [&](double, double, const NeighborView<D>&) {
      for (std::size_t i = 0; i < s.particles().size(); ++i) {
        u_max = std::max(u_max, norm(s.particles().vel[i]));
        a_max = std::max(a_max, norm(s.acceleration()[i]));
      }
    };
    const double dt = s.step(t_end, at_start);
    const double acoustic = cfl * eps / (c0 + u_max);
    const double force = a_max > 0.0 ? force_factor * std::sqrt(eps / a_max) : INFINITY;
    double expected = std::min({acoustic, force, dt_max});
    ++r.steps;
    if (t0 + expected >= t_end) { // the last step lands on t_end
      expected = t_end - t0;
      ++r.landing;
    } else if (t0 + 1.5 * expected > t_end) { // the one before halves what is left
      expected = 0.5 * (t_end - t0);
      ++r.landing;
    } else if (dt_max < std::min(acoustic, force)) {
      ++r.capped;
    } else if (acoustic <= force) {
      ++r.acoustic_binds;
    } else {
      ++r.force_binds;
    }
    r.max_rel_diff = std::max(r.max_rel_diff, std::abs(dt - expected) / expected);
    r.max_speed = std::max(r.max_speed, u_max);
    r.max_accel = std::max(r.max_accel, a_max);
    EXPECT_EQ(s.last_dt(), dt);
  }
  EXPECT_EQ(s.time(), t_end); // landed exactly
  std::printf("[ measured ] %dD dam break, %d steps: acoustic binds %d, force %d, dt_max %d, "
              "landing %d; max |u| %.3f m/s (%.1f %% of c0), max |a| %.3g m/s^2; max |dt - "
              "formula| / dt = %.1e\n",
              D, r.steps, r.acoustic_binds, r.force_binds, r.capped, r.landing, r.max_speed,
              100 * r.max_speed / c0, r.max_accel, r.max_rel_diff);
  return r;
}

template <class T> class TimeStepTest : public ::testing::Test {};
TYPED_TEST_SUITE(TimeStepTest, Dimensions, DimensionNames);

// Every step of a coarse dam break to t = 0.3 s in 2D (the front moves at 12 % of c0), 0.1 s in
// 3D (7 %; 3D steps cost 10 times more): the step equals the formula to round-off. Three runs: the
// case's limits (the acoustic criterion binds throughout: max |a| stays below 100 m/s^2); C_f =
// 0.006, so that the force criterion binds; and a dt_max of 0.8 times the initial step. eps, c0 and
// the limits come from the case as written (eps = 1.33 dx, c0 = 14.14 sqrt(g H)), not from the
// solver, so a setup that passed another value fails too.
TYPED_TEST(TimeStepTest, SolverStepsEqualTheFormula) {
  constexpr int D = TypeParam::value;
  const double dx = D == 2 ? 0.03 : 0.04, height = D == 2 ? 0.3 : 0.2;
  const double eps = 1.33 * dx, c0 = 14.14 * std::sqrt(9.81 * height);
  const double t_end = D == 2 ? 0.3 : 0.1;
  const std::string t_key = "simulation.t_end=" + std::to_string(t_end);
  {
    const StepCheck r = check_steps<D>(coarse_dam_break(D, {t_key}), eps, c0, 0.3, 0.25, INFINITY);
    // Measured 0 (the same operations in the same order); allowed 1e-14: round-off.
    EXPECT_LT(r.max_rel_diff, 1e-14);
    EXPECT_GT(r.acoustic_binds, 0);
    // The max |u| term was exercised: measured 12.1 % of c0 (2D), 7.4 % (3D); required 2 %.
    EXPECT_GT(r.max_speed, 0.02 * c0);
  }
  {
    const StepCheck r =
        check_steps<D>(coarse_dam_break(D, {t_key, "simulation.force_factor=0.006"}), eps, c0, 0.3,
                       0.006, INFINITY);
    EXPECT_LT(r.max_rel_diff, 1e-14);
    EXPECT_GT(r.force_binds, 0);
  }
  {
    const double cap = 0.8 * 0.3 * eps / c0;
    const StepCheck r =
        check_steps<D>(coarse_dam_break(D, {t_key, fmt::format("simulation.dt_max={}", cap)}), eps,
                       c0, 0.3, 0.25, cap);
    EXPECT_LT(r.max_rel_diff, 1e-14);
    EXPECT_GT(r.capped, 0);
  }
}

} // namespace
