// Wall force (src/probes/wall_force.hpp) against a conservation law and an analytic solution:
// - the stage weights of SSP-RK3/RK2 are the Butcher weights 1/6, 1/6, 2/3 and 1/2, 1/2;
// - a block thrown into the corner of two perpendicular walls without gravity: the fluid momentum
//   changes by exactly the walls' impulses (the time integral with the stage weights), and a slip
//   wall pushes along its normal only;
// - a water column at rest (hydrostatic initial state): the side wall carries rho g H^2 / 2 per
//   unit length (2D) and the bottom rho g H W.
#include "probes/wall_force.hpp"
#include "sim/solver.hpp"
#include "test_helpers.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <limits>

using namespace houle;
using houle_test::DimensionNames;
using houle_test::Dimensions;

namespace {

constexpr double kDx = 0.01, kRho0 = 1000.0;

template <int D> Wall<D> fixed_wall(const char* name, int axis, double at, double sign) {
  Wall<D> w;
  w.name = name;
  w.point0 = Vec<D>::zero();
  w.point0[axis] = at;
  w.normal = Vec<D>::zero();
  w.normal[axis] = sign;
  w.direction = w.normal;
  return w;
}

/// The walls of the tests: the bottom z = 0 and a side wall at x = x_w facing -x (the fluid is at
/// x < x_w); in 3D no wall in y.
template <int D> std::vector<Wall<D>> corner_walls(double x_w) {
  return {fixed_wall<D>("bottom", D - 1, 0.0, 1.0), fixed_wall<D>("side", 0, x_w, -1.0)};
}

template <int D> SolverOptions options(double c0, WallModel walls = WallModel::mirror) {
  SolverOptions opt;
  opt.wall_model = walls;
  opt.dx = kDx;
  opt.eps = 1.33 * kDx;
  opt.rho0 = kRho0;
  opt.c0 = c0;
  return opt;
}

template <int D> Vec<D> momentum(const ParticleSet<D>& p) {
  Vec<D> m = Vec<D>::zero();
  for (std::size_t i = 0; i < p.size(); ++i)
    m += p.vel[i] * p.mass[i];
  return m;
}

template <class T> class WallForceTest : public ::testing::Test {};
TYPED_TEST_SUITE(WallForceTest, Dimensions, DimensionNames);

} // namespace

TEST(WallForce, StageWeightsAreTheButcherWeights) {
  EXPECT_NEAR(ssp_stage_weight(kSspRk3, 0), 1.0 / 6.0, 1e-15);
  EXPECT_NEAR(ssp_stage_weight(kSspRk3, 1), 1.0 / 6.0, 1e-15);
  EXPECT_NEAR(ssp_stage_weight(kSspRk3, 2), 2.0 / 3.0, 1e-15);
  EXPECT_NEAR(ssp_stage_weight(kSspRk2, 0), 0.5, 1e-15);
  EXPECT_NEAR(ssp_stage_weight(kSspRk2, 1), 0.5, 1e-15);
}

/// The block of the momentum tests: 16^2 (8^3) particles of spacing kDx from the origin, thrown
/// at V0 = 1 m/s along x and V0/2 down; x_w is its face x = n kDx, where the side wall stands.
template <int D> std::pair<ParticleSet<D>, double> thrown_block() {
  std::array<int, D> n;
  n.fill(D == 2 ? 16 : 8);
  auto p = houle_test::make_block<D>(n, kDx, kRho0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.vel[i][0] = 1.0;
    p.vel[i][D - 1] = -0.5;
  }
  return {p, n[0] * kDx};
}

// A block moving at V0 (towards the side wall and down onto the bottom) for 200 steps (80 in 3D),
// no gravity:
// P(t) - P(0) = sum of the wall impulses (ghost forces with the stage weights, plus the momentum
// of the safeguard's reflections) to round-off (1e-9 of the impulse). With mirror ghosts each
// wall's force has no tangential part (1e-9 of its normal part): a mirror image acts along the
// normal. Fixed wall particles push along the line of each pair, so a wall whose particles carry
// different pressures along it takes a tangential part too; the identity holds all the same, the
// wall force being the sum of the very pair forces of its particles.
template <int D>
void check_impulse_equals_momentum_change(WallModel model, const char* integrator = "rk3") {
  const double c0 = 20.0;
  const auto [p, x_w] = thrown_block<D>();
  const double box = D == 2 ? 1.0 : 0.3; // the domain: the wall particles cover it
  SolverOptions opt = options<D>(c0, model);
  opt.integrator = integrator;
  Solver<D> solver(p, corner_walls<D>(x_w), Vec<D>::zero(), opt, houle_test::filled<D>(-box),
                   houle_test::filled<D>(box));
  WallForceMeter<D> meter(solver.walls().size(), solver.stages());
  solver.set_stage_observer([&](std::size_t s, const NeighborView<D>& v) {
    meter.observe(s, v, solver.ghosts(), solver.walls(), solver.kernel(), solver.gravity(),
                  solver.fluid_rates_options());
  });
  const Vec<D> p0 = momentum(solver.particles());
  std::vector<Vec<D>> f;
  const int steps = D == 2 ? 200 : 80; // 3D: enough for the walls to stop part of the block
  for (int s = 0; s < steps; ++s) {
    solver.step(std::numeric_limits<double>::max());
    meter.end_step(solver.last_dt());
    if (s % 40 == 39) {
      wall_forces(solver.build_view(solver.time()), solver.ghosts(), solver.walls(),
                  solver.kernel(), solver.gravity(), solver.fluid_rates_options(), f);
      // bottom: normal z; side: normal x (the normal force changes sign as the block rings).
      EXPECT_GT(std::abs(f[0][D - 1]), 0.0);
      EXPECT_GT(std::abs(f[1][0]), 0.0);
      if (model != WallModel::mirror) continue;
      for (int k = 0; k < D - 1; ++k)
        EXPECT_LE(std::abs(f[0][k]), 1e-9 * std::abs(f[0][D - 1]));
      for (int k = 1; k < D; ++k)
        EXPECT_LE(std::abs(f[1][k]), 1e-9 * std::abs(f[1][0]));
    }
  }
  // The safeguard's reflections (if any) are the rest of the walls' action.
  const Vec<D> dp = momentum(solver.particles()) - p0;
  const auto& kick = solver.safeguard_impulse();
  const Vec<D> impulse = meter.impulse()[0] + meter.impulse()[1] + kick[0] + kick[1];
  // The walls stopped a good part of the block's momentum: the check is not vacuous.
  EXPECT_GT(-impulse[0], 0.05 * p0[0]);
  for (int k = 0; k < D; ++k)
    EXPECT_NEAR(dp[k], impulse[k], 1e-9 * norm(impulse)) << "axis " << k;
}

TYPED_TEST(WallForceTest, ImpulseEqualsMomentumChange) {
  check_impulse_equals_momentum_change<TypeParam::value>(WallModel::mirror);
}

// The kick-drift-kick integrator: the meter's trapezoid over the step's two ends
// (integrate/kick_drift_kick.hpp) is the update's own weighting of the two accelerations.
TYPED_TEST(WallForceTest, ImpulseEqualsMomentumChangeWithKickDriftKick) {
  check_impulse_equals_momentum_change<TypeParam::value>(WallModel::mirror, "kdk");
  check_impulse_equals_momentum_change<TypeParam::value>(WallModel::particles, "kdk");
}

TYPED_TEST(WallForceTest, ImpulseEqualsMomentumChangeWithWallParticles) {
  check_impulse_equals_momentum_change<TypeParam::value>(WallModel::particles);
}

// The same identity with a solid (docs/geometry.md) in place of the side wall: a box standing on
// the bottom, its face at x = x_w, 0.2 m high (across the whole block in 3D). The box's force is
// that of its wall particles, so the fluid momentum changes by the bottom's and the box's
// impulses and the safeguard's kicks, to round-off; and the box stops a good part of the block.
TYPED_TEST(WallForceTest, ImpulseEqualsMomentumChangeWithASolid) {
  constexpr int D = TypeParam::value;
  const double c0 = 20.0;
  const auto [p, x_w] = thrown_block<D>();
  std::vector<Wall<D>> walls{fixed_wall<D>("bottom", D - 1, 0.0, 1.0)};
  Vec<D> lo = houle_test::filled<D>(-0.1), hi = houle_test::filled<D>(0.2);
  lo[0] = x_w;
  hi[0] = x_w + 0.1;
  lo[D - 1] = 0.0;
  Wall<D> box;
  box.name = "box";
  box.point0 = lo;
  box.solid = std::make_shared<const Solid<D>>(
      box_solid<D>(lo, hi).wetted({{Vec<D>::zero(), Vec<D>::unit(D - 1)}}));
  walls.push_back(box);
  const double extent = D == 2 ? 1.0 : 0.3;
  Solver<D> solver(p, walls, Vec<D>::zero(), options<D>(c0, WallModel::particles),
                   houle_test::filled<D>(-extent), houle_test::filled<D>(extent));
  WallForceMeter<D> meter(solver.walls().size(), solver.stages());
  solver.set_stage_observer([&](std::size_t s, const NeighborView<D>& v) {
    meter.observe(s, v, solver.ghosts(), solver.walls(), solver.kernel(), solver.gravity(),
                  solver.fluid_rates_options());
  });
  const Vec<D> p0 = momentum(solver.particles());
  for (int s = 0; s < (D == 2 ? 200 : 80); ++s) {
    solver.step(std::numeric_limits<double>::max());
    meter.end_step(solver.last_dt());
  }
  const Vec<D> dp = momentum(solver.particles()) - p0;
  const auto& kick = solver.safeguard_impulse();
  const Vec<D> impulse = meter.impulse()[0] + meter.impulse()[1] + kick[0] + kick[1];
  EXPECT_GT(-(meter.impulse()[1][0] + kick[1][0]), 0.05 * p0[0]);
  for (int k = 0; k < D; ++k)
    EXPECT_NEAR(dp[k], impulse[k], 1e-9 * norm(impulse)) << "axis " << k;
  for (const Vec<D>& x : solver.particles().pos)
    EXPECT_FALSE(solver.walls()[1].solid->contains(x));
}

// A moving solid: a box 0.04 m across, submerged in water at rest in a closed tank (no gravity),
// swung along x by a sinusoidal motion (amplitude 1 cm, period 0.2 s, a one-period ramp) for 300
// steps (100 in 3D). Its wall particles move with it at its velocity; the fluid's momentum changes
// by the impulses of the walls and the box and the safeguard's kicks, to round-off, and the box
// gives most of it. In 2D (long enough for the sound to cross the tank several times) the water's
// momentum is that of incompressible water in a closed tank, -rho V_box u_box, within 5 % on
// average. The mass of the fluid is that of its particles, which none loses.
TYPED_TEST(WallForceTest, ImpulseEqualsMomentumChangeWithAMovingSolid) {
  constexpr int D = TypeParam::value;
  std::array<int, D> n;
  n.fill(D == 2 ? 16 : 10);
  const double side = n[0] * kDx;
  auto block = houle_test::make_block<D>(n, kDx, kRho0);
  Vec<D> lo = houle_test::filled<D>(0.5 * side - 0.02),
         hi = houle_test::filled<D>(0.5 * side + 0.02);
  const Solid<D> cube = box_solid<D>(lo, hi);
  ParticleSet<D> p;
  for (std::size_t i = 0; i < block.size(); ++i)
    if (!cube.contains(block.pos[i]))
      p.push_back(block.pos[i], block.vel[i], block.rho[i], block.mass[i]);
  double mass0 = 0.0;
  for (double m : p.mass)
    mass0 += m;
  std::vector<Wall<D>> walls;
  for (int k = 0; k < D; ++k) {
    walls.push_back(fixed_wall<D>("low", k, 0.0, 1.0));
    walls.push_back(fixed_wall<D>("high", k, side, -1.0));
  }
  Wall<D> box;
  box.name = "box";
  box.point0 = lo;
  box.direction = Vec<D>::unit(0);
  box.motion = std::make_shared<SinusoidalMotion>(0.01, 0.2, 1.0);
  box.solid = std::make_shared<const Solid<D>>(cube);
  walls.push_back(box);
  Solver<D> solver(p, walls, Vec<D>::zero(), options<D>(20.0, WallModel::particles),
                   houle_test::filled<D>(-0.5), houle_test::filled<D>(0.5));
  const std::size_t b = walls.size() - 1;
  WallForceMeter<D> meter(solver.walls().size(), solver.stages());
  solver.set_stage_observer([&](std::size_t s, const NeighborView<D>& v) {
    meter.observe(s, v, solver.ghosts(), solver.walls(), solver.kernel(), solver.gravity(),
                  solver.fluid_rates_options());
  });
  const Vec<D> p0 = momentum(solver.particles());
  double ratio_sum = 0.0;
  int ratios = 0;
  for (int s = 0; s < (D == 2 ? 300 : 100); ++s) {
    solver.step(std::numeric_limits<double>::max());
    meter.end_step(solver.last_dt());
    // A closed tank full of water: the water's momentum is -rho V u_box once the sound has
    // crossed the tank a few times (c0 = 20 m/s, 0.16 m: 8 ms).
    if (D == 2 && s % 10 == 9 && solver.time() >= 0.03) {
      ratio_sum += (momentum(solver.particles()) - p0)[0] /
                   (-kRho0 * cube.measure() * solver.walls()[b].at(solver.time()).velocity[0]);
      ++ratios;
    }
  }
  const Vec<D> dp = momentum(solver.particles()) - p0;
  const auto& kick = solver.safeguard_impulse();
  Vec<D> impulse = Vec<D>::zero();
  for (std::size_t w = 0; w < walls.size(); ++w)
    impulse += meter.impulse()[w] + kick[w];
  const double u_box = solver.walls()[b].at(solver.time()).velocity[0];
  const double expected = -kRho0 * cube.measure() * u_box;
  std::printf("[ measured ] moving box: fluid momentum change %.3e N s, box impulse %.3e N s, "
              "t = %.3f s, box velocity %.3e m/s, P_x / (-rho V u_box) = %.4f\n",
              norm(dp), norm(meter.impulse()[b]), solver.time(), u_box, dp[0] / expected);
  EXPECT_GT(norm(meter.impulse()[b]), 0.5 * norm(dp));
  if (D == 2) { // measured: 0.984 (0.88 to 1.08 as the sound rings), 0.03 s < t < 0.06 s
    ASSERT_GT(ratios, 5);
    std::printf("[ measured ] mean P_x / (-rho V u_box) after 0.03 s: %.4f\n", ratio_sum / ratios);
    EXPECT_NEAR(ratio_sum / ratios, 1.0, 0.05);
  }
  EXPECT_GT(norm(dp), 0.0);
  for (int k = 0; k < D; ++k)
    EXPECT_NEAR(dp[k], impulse[k], 1e-9 * norm(impulse)) << "axis " << k;
  double mass = 0.0;
  for (double m : solver.particles().mass)
    mass += m;
  EXPECT_EQ(mass, mass0);
  for (const Vec<D>& x : solver.particles().pos)
    EXPECT_FALSE(
        solver.walls()[b].solid->contains(x - solver.walls()[b].at(solver.time()).displacement));
  // The box's wall particles are where the box is: laid at t = 0, displaced by s(t) along x.
  solver.build_view(solver.time());
  const auto& g = solver.ghosts();
  const auto& laid = solver.wall_particles();
  double moved = 0.0, at_start = 0.0;
  std::size_t count = 0, count0 = 0;
  for (std::size_t k = 0; k < g.size(); ++k)
    if (g.walls[k] == std::uint64_t{1} << b) moved += g.pos[k][0], ++count;
  for (std::size_t j = 0; j < laid.size(); ++j)
    if (laid.wall[j] == b) at_start += laid.offset[j][0], ++count0;
  ASSERT_EQ(count, count0);
  ASSERT_GT(count, 0U);
  EXPECT_NEAR((moved - at_start) / static_cast<double>(count),
              solver.walls()[b].at(solver.time()).displacement[0], 1e-12);
  EXPECT_GT(solver.walls()[b].at(solver.time()).displacement[0], 1e-4); // it moved
}

// A 2D column of height H = 0.4 m and width W = 0.2 m at rest with its hydrostatic initial
// density: the side wall carries the integral of the hydrostatic pressure, rho0 g H^2 / 2, and
// the bottom rho0 g H W, within 3 %: the discretisation error of the SPH pressure gradient next to
// the free surface and the corner, of order eps / H = 1.33 dx / H = 3.3 %.
static void check_hydrostatic_column(WallModel model, double tolerance) {
  constexpr int D = 2;
  const double g = 9.81, h = 0.4, c0 = 10.0 * std::sqrt(g * h);
  const std::array<int, D> n{20, 40};
  auto p = houle_test::make_block<D>(n, kDx, kRho0);
  const TaitEos eos(kRho0, c0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.rho[i] = eos.density(kRho0 * g * (h - p.pos[i][1]));
    p.mass[i] = p.rho[i] * kDx * kDx;
  }
  Solver<D> solver(p, corner_walls<D>(n[0] * kDx), Vec<D>{{0.0, -g}}, options<D>(c0, model),
                   houle_test::filled<D>(-1.0), houle_test::filled<D>(1.0));
  std::vector<Vec<D>> f;
  wall_forces(solver.build_view(0.0), solver.ghosts(), solver.walls(), solver.kernel(),
              solver.gravity(), solver.fluid_rates_options(), f);
  const double bottom = kRho0 * g * h * n[0] * kDx, side = 0.5 * kRho0 * g * h * h;
  std::printf("[ measured ] bottom %+.2f %%, side %+.2f %% of the hydrostatic load\n",
              100 * (f[0][1] / bottom - 1), 100 * (-f[1][0] / side - 1));
  EXPECT_NEAR(f[0][1], bottom, tolerance * bottom);
  EXPECT_NEAR(-f[1][0], side, tolerance * side);
}

TEST(WallForce, HydrostaticColumnLoadsItsWalls) {
  check_hydrostatic_column(WallModel::mirror, 0.03);
}

// The same with fixed wall particles: measured bottom -0.08 %, side -1.77 % (mirror ghosts:
// -1.71 %, -0.10 %: the corner block below the side wall belongs to the bottom); the same 3 %
// (the discretisation error eps / H above).
TEST(WallForce, HydrostaticColumnLoadsItsWallParticles) {
  check_hydrostatic_column(WallModel::particles, 0.03);
}
