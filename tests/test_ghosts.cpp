// Tests of the slip-wall ghosts (scheme.md 3), one code path for 2D and 3D: the mirror across an
// inclined wall, moving walls (normal velocity mirrored relative to the wall), the hydrostatic
// ghost density, corners (2^D - 1 ghosts; the full mirror is the point reflection through the
// corner), the support cut-off, and the safeguard reflect_crossings. Also the wall motion law's
// derivatives.
#include "boundary/ghosts.hpp"
#include "boundary/wall.hpp"
#include "boundary/wall_motion.hpp"
#include "test_helpers.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <set>

using namespace houle;
using houle_test::DimensionNames;
using houle_test::Dimensions;

namespace {

constexpr double kEps = 0.0133, kRadius = 3.0 * kEps, kRho0 = 1000.0, kC0 = 20.0;
constexpr double kCompress = kRho0 / (kC0 * kC0);

template <int D> ParticleSet<D> one_particle(const Vec<D>& x, const Vec<D>& u, double rho) {
  ParticleSet<D> p;
  p.push_back(x, u, rho, 0.37);
  return p;
}

/// The inclined unit normal (1, ..., 1) / sqrt(D) and a unit vector orthogonal to it.
template <int D> Vec<D> inclined_normal() {
  return houle_test::filled<D>(1.0 / std::sqrt(D));
}
template <int D> Vec<D> tangent() {
  Vec<D> t = Vec<D>::zero();
  t[0] = 1.0 / std::sqrt(2.0);
  t[1] = -1.0 / std::sqrt(2.0);
  return t;
}
template <int D> Vec<D> gravity() {
  Vec<D> g = Vec<D>::zero();
  g[kVertical<D>] = -9.81;
  return g;
}
template <int D> Vec<D> some_point() {
  Vec<D> x;
  for (int k = 0; k < D; ++k)
    x[k] = 0.1 * (k + 1) + 0.013;
  return x;
}

template <int D> Vec<D> tangential_part(const Vec<D>& u, const Vec<D>& n) {
  return u - n * dot(u, n);
}

GhostOptions options(bool hydrostatic) {
  return {kRadius, hydrostatic, kCompress};
}

template <class T> class GhostTest : public ::testing::Test {};
TYPED_TEST_SUITE(GhostTest, Dimensions, DimensionNames);

// The ghost is the exact mirror across the wall plane: x_g = x_i - 2 d n, at distance 2d from its
// source, on the other side at the same distance; tangential velocity kept, normal reversed; the
// source's mass and (without the hydrostatic correction) density.
TYPED_TEST(GhostTest, InclinedWallGhostIsMirrorImage) {
  constexpr int D = TypeParam::value;
  const Vec<D> n = inclined_normal<D>(), t = tangent<D>(), xw = some_point<D>();
  const WallState<D> wall{xw, n, Vec<D>::zero(), Vec<D>::zero()};
  const double d = 0.7 * kRadius;
  const Vec<D> x = xw + n * d + t * 0.05;
  Vec<D> u;
  for (int k = 0; k < D; ++k)
    u[k] = 0.3 - 0.25 * k;
  const auto p = one_particle<D>(x, u, 1003.0);
  GhostSet<D> g;
  build_ghosts(p, {wall}, gravity<D>(), options(false), g);
  ASSERT_EQ(g.size(), 1u);
  // Tolerance 1e-15 m (coordinates ~0.3 m, a few ulps): the mirror is computed in one expression.
  const Vec<D> expected = x - n * (2.0 * d);
  for (int k = 0; k < D; ++k)
    EXPECT_NEAR(g.pos[0][k], expected[k], 1e-15) << k;
  EXPECT_NEAR(wall.distance(g.pos[0]), -d, 1e-15);
  EXPECT_NEAR(norm(g.pos[0] - x), 2.0 * d, 1e-15);
  EXPECT_NEAR(wall.distance((g.pos[0] + x) * 0.5), 0.0, 1e-15);    // midpoint on the plane
  EXPECT_NEAR(norm(tangential_part(g.pos[0] - x, n)), 0.0, 1e-15); // displacement along n
  // Velocity: tangential kept, normal reversed (tolerance 1e-15 m/s, velocities ~0.5 m/s).
  const Vec<D> dt = tangential_part(g.vel[0], n) - tangential_part(u, n);
  EXPECT_NEAR(norm(dt), 0.0, 1e-15);
  EXPECT_NEAR(dot(g.vel[0], n), -dot(u, n), 1e-15);
  EXPECT_EQ(g.mass[0], p.mass[0]);
  EXPECT_EQ(g.rho[0], p.rho[0]); // exact: hydrostatic correction off
  EXPECT_EQ(g.source[0], 0u);
}

// A wall moving along its normal with velocity u_w: u_g . n = 2 u_w . n - u_i . n (the normal
// velocity mirrored relative to the wall), tangential kept; the hydrostatic density uses g - a_w.
TYPED_TEST(GhostTest, MovingWallMirrorsNormalVelocityRelativeToWall) {
  constexpr int D = TypeParam::value;
  const Vec<D> n = inclined_normal<D>(), t = tangent<D>();
  const double amplitude = 0.05, period = 1.3;
  Wall<D> wall{"piston", some_point<D>(), n, n,
               std::make_shared<SinusoidalMotion>(amplitude, period, 0.0)};
  const double time = 0.21;
  const WallState<D> ws = wall.at(time);
  const double omega = 2.0 * std::numbers::pi / period;
  // The state of the wall at t (tolerance 1e-15, one product each).
  const double s = amplitude * std::sin(omega * time),
               v = amplitude * omega * std::cos(omega * time),
               a = -amplitude * omega * omega * std::sin(omega * time);
  EXPECT_NEAR(norm(ws.point - (wall.point0 + n * s)), 0.0, 1e-15);
  EXPECT_NEAR(norm(ws.velocity - n * v), 0.0, 1e-15);
  EXPECT_NEAR(norm(ws.acceleration - n * a), 0.0, 1e-14);
  ASSERT_GT(std::abs(v), 0.01);

  const double d = 0.4 * kRadius;
  const Vec<D> x = ws.point + n * d + t * 0.02;
  const Vec<D> u = n * 0.11 + t * 0.07;
  const auto p = one_particle<D>(x, u, 1001.0);
  GhostSet<D> g;
  build_ghosts(p, {ws}, gravity<D>(), options(true), g);
  ASSERT_EQ(g.size(), 1u);
  EXPECT_NEAR(dot(g.vel[0], n), 2.0 * v - dot(u, n), 1e-15);
  EXPECT_NEAR(norm(tangential_part(g.vel[0], n) - tangential_part(u, n)), 0.0, 1e-15);
  // rho_g = rho_i + (rho0/c0^2) (g - a_w) . (x_g - x_i); tolerance 1e-13 kg/m^3 (rho ~ 1e3).
  const double expected = 1001.0 + kCompress * dot(gravity<D>() - ws.acceleration, g.pos[0] - x);
  EXPECT_NEAR(g.rho[0], expected, 1e-13);
  // A fixed wall at the same place gives the plain mirror: u_g . n = -u . n.
  GhostSet<D> g_fixed;
  build_ghosts(p, {WallState<D>{ws.point, n, Vec<D>::zero(), Vec<D>::zero()}}, gravity<D>(),
               options(true), g_fixed);
  ASSERT_EQ(g_fixed.size(), 1u);
  EXPECT_NEAR(dot(g_fixed.vel[0], n), -dot(u, n), 1e-15);
}

// Hydrostatic ghost density: below a bottom wall (n = +vertical) the ghost is denser by
// (rho0/c0^2) |g| 2d; across a wall parallel to gravity there is no correction; off, none either.
// The neighbour view gives the ghost P(rho_g).
TYPED_TEST(GhostTest, HydrostaticGhostDensity) {
  constexpr int D = TypeParam::value;
  const Vec<D> up = Vec<D>::unit(kVertical<D>), side = Vec<D>::unit(0);
  const WallState<D> bottom{Vec<D>::zero(), up, Vec<D>::zero(), Vec<D>::zero()};
  const WallState<D> left{Vec<D>::zero(), side, Vec<D>::zero(), Vec<D>::zero()};
  const double d = 0.3 * kRadius;
  // Far from the other wall, near this one.
  Vec<D> x_bottom = houle_test::filled<D>(1.0);
  x_bottom[kVertical<D>] = d;
  Vec<D> x_left = houle_test::filled<D>(1.0);
  x_left[0] = d;
  const double rho = 1002.0;
  ParticleSet<D> p;
  p.push_back(x_bottom, Vec<D>::zero(), rho, 0.5);
  p.push_back(x_left, Vec<D>::zero(), rho, 0.5);
  GhostSet<D> g;
  build_ghosts(p, {bottom, left}, gravity<D>(), options(true), g);
  ASSERT_EQ(g.size(), 2u);
  // Ghost 0 mirrors particle 0 across the bottom: denser (tolerance 1e-13 kg/m^3).
  EXPECT_EQ(g.source[0], 0u);
  EXPECT_NEAR(g.rho[0], rho + kCompress * 9.81 * 2.0 * d, 1e-13);
  EXPECT_GT(g.rho[0], rho);
  // Ghost 1 mirrors particle 1 across the side wall: g . (x_g - x_i) = 0 exactly.
  EXPECT_EQ(g.source[1], 1u);
  EXPECT_EQ(g.rho[1], rho);
  // Correction off: the source's density, exactly.
  GhostSet<D> g_off;
  build_ghosts(p, {bottom, left}, gravity<D>(), options(false), g_off);
  ASSERT_EQ(g_off.size(), 2u);
  EXPECT_EQ(g_off.rho[0], rho);
  // The view computes the ghost's pressure from its own density.
  const TaitEos eos(kRho0, kC0);
  NeighborView<D> v;
  v.build(p, g, eos, kRadius);
  int ghosts = 0;
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (!v.is_ghost(k)) continue;
    ++ghosts;
    EXPECT_EQ(v.pressure(k), eos.pressure(v.rho[k]));
    EXPECT_TRUE(v.rho[k] == g.rho[0] || v.rho[k] == g.rho[1]);
  }
  EXPECT_EQ(ghosts, 2);
  EXPECT_GT(eos.pressure(g.rho[0]), eos.pressure(rho));
}

// D orthogonal walls meeting at a corner c: a particle near all of them (|x - c| < 3 eps) gets
// 2^D - 1 ghosts (2D: 3, 3D: 7), the mirrors across every non-empty subset of the walls; the full
// mirror is the point reflection 2c - x. Velocities flip the mirrored components; the hydrostatic
// density follows the ghost's height.
TYPED_TEST(GhostTest, CornerGivesAllMultipleMirrors) {
  constexpr int D = TypeParam::value;
  const Vec<D> c = some_point<D>();
  std::vector<WallState<D>> walls;
  for (int k = 0; k < D; ++k)
    walls.push_back({c, Vec<D>::unit(k), Vec<D>::zero(), Vec<D>::zero()});
  Vec<D> offset, u;
  const double frac[3] = {0.3, 0.5, 0.4}; // |offset| = sqrt(0.5) * 3 eps in 3D, less in 2D
  for (int k = 0; k < D; ++k) {
    offset[k] = frac[k] * kRadius;
    u[k] = 0.1 * (k + 1);
  }
  const Vec<D> x = c + offset;
  const double rho = 1004.0;
  const auto p = one_particle<D>(x, u, rho);
  GhostSet<D> g;
  build_ghosts(p, walls, gravity<D>(), options(true), g);
  ASSERT_EQ(g.size(), (1u << D) - 1u);
  std::set<unsigned> patterns;
  for (std::size_t m = 0; m < g.size(); ++m) {
    unsigned pattern = 0;
    for (int k = 0; k < D; ++k) {
      const double rel = g.pos[m][k] - c[k];
      // Each coordinate is either kept or mirrored (tolerance 1e-15 m).
      if (std::abs(rel + offset[k]) < 1e-15) {
        pattern |= 1u << k;
        EXPECT_NEAR(g.vel[m][k], -u[k], 1e-15);
      } else {
        EXPECT_NEAR(rel, offset[k], 1e-15) << m << " " << k;
        EXPECT_NEAR(g.vel[m][k], u[k], 1e-15);
      }
    }
    patterns.insert(pattern);
    if (pattern == (1u << D) - 1u) { // the full mirror: point reflection through the corner
      for (int k = 0; k < D; ++k)
        EXPECT_NEAR(g.pos[m][k], 2.0 * c[k] - x[k], 1e-15);
    }
    EXPECT_NEAR(g.rho[m], rho + kCompress * dot(gravity<D>(), g.pos[m] - x), 1e-13);
    EXPECT_EQ(g.source[m], 0u);
  }
  // All non-empty subsets, each once.
  EXPECT_EQ(patterns.size(), (1u << D) - 1u);
  EXPECT_EQ(patterns.count(0u), 0u);
}

// Which multiple mirrors are kept: the mirror across the subset S of the corner's walls lies at
// distance sqrt(sum_{k in S} d_k^2) from the fluid region (the corner's octant), so it can matter
// only when that is < 3 eps; build_ghosts keeps exactly those (its test |x_g - x_i| < 2 * 3 eps is
// the same for orthogonal walls). Random particles near the corner.
TYPED_TEST(GhostTest, CornerKeepsExactlyTheMirrorsWithinReach) {
  constexpr int D = TypeParam::value;
  const Vec<D> c = some_point<D>();
  std::vector<WallState<D>> walls;
  for (int k = 0; k < D; ++k)
    walls.push_back({c, Vec<D>::unit(k), Vec<D>::zero(), Vec<D>::zero()});
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(0.01, 1.1);
  std::size_t dropped = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Vec<D> d;
    for (int k = 0; k < D; ++k)
      d[k] = u(rng) * kRadius;
    const auto p = one_particle<D>(c + d, Vec<D>::zero(), kRho0);
    GhostSet<D> g;
    build_ghosts(p, walls, gravity<D>(), options(false), g);
    std::size_t expected = 0;
    for (unsigned mask = 1; mask < (1u << D); ++mask) {
      bool near_all = true;
      double reach2 = 0.0;
      for (int k = 0; k < D; ++k)
        if (mask & (1u << k)) {
          near_all = near_all && d[k] < kRadius;
          reach2 += d[k] * d[k];
        }
      if (!near_all) continue;
      if (reach2 < kRadius * kRadius)
        ++expected;
      else
        ++dropped;
    }
    // Exact count (tolerance 0); sample points near the threshold are improbable.
    EXPECT_EQ(g.size(), expected) << "trial " << trial;
    // Every kept ghost is within 3 eps of the octant (distance = norm of its negative part).
    for (const auto& xg : g.pos) {
      double out2 = 0.0;
      for (int k = 0; k < D; ++k)
        out2 += std::pow(std::min(0.0, xg[k] - c[k]), 2);
      EXPECT_LT(out2, kRadius * kRadius);
    }
  }
  EXPECT_GT(dropped, 10u); // the threshold case was exercised
}

// The ghosts are built on every thread, each mirroring its own block of particles: the ghost set
// must be the same, in the same order (particle order), on any number of threads. A box corner
// region filled with random particles, most near one, two or D walls, some near none.
TYPED_TEST(GhostTest, SameGhostsInTheSameOrderOnAnyThreadCount) {
  constexpr int D = TypeParam::value;
  std::vector<WallState<D>> walls;
  for (int k = 0; k < D; ++k)
    walls.push_back({Vec<D>::zero(), Vec<D>::unit(k), Vec<D>::zero(), Vec<D>::zero()});
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(0.001, 3.0 * kRadius);
  ParticleSet<D> p;
  for (int i = 0; i < 700; ++i) {
    Vec<D> x, v;
    for (int k = 0; k < D; ++k) {
      x[k] = u(rng);
      v[k] = u(rng) - kRadius;
    }
    p.push_back(x, v, kRho0 + u(rng), 0.37 + u(rng));
  }
  const int before = omp_get_max_threads();
  std::vector<GhostSet<D>> sets;
  for (const int threads : {1, 2, 3, 4}) {
    omp_set_num_threads(threads);
    GhostSet<D> g;
    g.pos.resize(5); // stale content must go
    build_ghosts(p, walls, gravity<D>(), options(true), g);
    sets.push_back(g);
  }
  omp_set_num_threads(before);
  const GhostSet<D>& a = sets.front();
  EXPECT_GT(a.size(), p.size() / 2); // most particles are near a wall
  EXPECT_TRUE(std::is_sorted(a.source.begin(), a.source.end()));
  for (std::size_t s = 1; s < sets.size(); ++s) {
    const GhostSet<D>& b = sets[s];
    ASSERT_EQ(b.size(), a.size()) << "set " << s;
    for (std::size_t k = 0; k < a.size(); ++k) {
      EXPECT_EQ(b.pos[k], a.pos[k]);
      EXPECT_EQ(b.vel[k], a.vel[k]);
      EXPECT_EQ(b.rho[k], a.rho[k]);
      EXPECT_EQ(b.mass[k], a.mass[k]);
      EXPECT_EQ(b.source[k], a.source[k]);
      EXPECT_EQ(b.walls[k], a.walls[k]);
    }
  }
}

// No ghost beyond the support: a particle at 3 eps (1 + 1e-9) from a wall gets none, one at
// 3 eps (1 - 1e-9) gets one; a particle far from every wall of a box gets none.
TYPED_TEST(GhostTest, NoGhostBeyondSupport) {
  constexpr int D = TypeParam::value;
  const Vec<D> n = inclined_normal<D>(), xw = some_point<D>();
  const WallState<D> wall{xw, n, Vec<D>::zero(), Vec<D>::zero()};
  GhostSet<D> g;
  build_ghosts(one_particle<D>(xw + n * (kRadius * (1.0 + 1e-9)), Vec<D>::zero(), kRho0), {wall},
               gravity<D>(), options(true), g);
  EXPECT_EQ(g.size(), 0u);
  build_ghosts(one_particle<D>(xw + n * (kRadius * (1.0 - 1e-9)), Vec<D>::zero(), kRho0), {wall},
               gravity<D>(), options(true), g);
  EXPECT_EQ(g.size(), 1u);
  // A box [0, 1]^D: 2D walls; a particle in the middle is farther than 3 eps from all.
  std::vector<WallState<D>> box;
  for (int k = 0; k < D; ++k) {
    box.push_back({Vec<D>::zero(), Vec<D>::unit(k), Vec<D>::zero(), Vec<D>::zero()});
    box.push_back({houle_test::filled<D>(1.0), -Vec<D>::unit(k), Vec<D>::zero(), Vec<D>::zero()});
  }
  build_ghosts(one_particle<D>(houle_test::filled<D>(0.5), Vec<D>::zero(), kRho0), box,
               gravity<D>(), options(true), g);
  EXPECT_EQ(g.size(), 0u);
  // And a whole lattice in the box: only particles within 3 eps of a wall have ghosts.
  std::array<int, D> nb;
  nb.fill(D == 2 ? 40 : 16);
  const double dx = 1.0 / nb[0];
  const auto lat = houle_test::make_block<D>(nb, dx, kRho0);
  build_ghosts(lat, box, gravity<D>(), GhostOptions{3.0 * 1.33 * dx, true, kCompress}, g);
  std::vector<int> has(lat.size(), 0);
  for (auto s : g.source)
    has[s] = 1;
  for (std::size_t i = 0; i < lat.size(); ++i) {
    bool near = false;
    for (const auto& w : box)
      near = near || w.distance(lat.pos[i]) < 3.0 * 1.33 * dx;
    EXPECT_EQ(has[i], near ? 1 : 0) << i;
  }
}

// The safeguard: a particle behind a wall, moving further in, is put back at its mirror position
// with its normal velocity (relative to the wall) reversed, and counted; a particle in front is
// untouched.
TYPED_TEST(GhostTest, ReflectCrossingsMirrorsEscapedParticles) {
  constexpr int D = TypeParam::value;
  const Vec<D> n = inclined_normal<D>(), t = tangent<D>(), xw = some_point<D>();
  const Vec<D> uw = n * 0.2; // the wall moves along its normal
  const WallState<D> wall{xw, n, uw, Vec<D>::zero()};
  const double d = 0.1 * kEps;
  const Vec<D> behind = xw - n * d + t * 0.01;
  const Vec<D> u_behind = n * (-0.5) + t * 0.3; // relative normal velocity -0.7: moving in
  const Vec<D> front = xw + n * (5.0 * kEps);
  const Vec<D> u_front = n * (-1.0);
  ParticleSet<D> p;
  p.push_back(behind, u_behind, kRho0, 0.5);
  p.push_back(front, u_front, kRho0, 0.5);
  EXPECT_EQ(reflect_crossings(p, {wall}), 1u);
  // Tolerances 1e-15 (m, m/s): one mirror expression each.
  EXPECT_NEAR(wall.distance(p.pos[0]), d, 1e-15);
  EXPECT_NEAR(norm(p.pos[0] - (behind + n * (2.0 * d))), 0.0, 1e-15);
  EXPECT_NEAR(dot(p.vel[0] - uw, n), -dot(u_behind - uw, n), 1e-15);
  EXPECT_NEAR(norm(tangential_part(p.vel[0], n) - tangential_part(u_behind, n)), 0.0, 1e-15);
  // Untouched (exact).
  EXPECT_TRUE(p.pos[1] == front);
  EXPECT_TRUE(p.vel[1] == u_front);
  // Now in front: nothing more to do.
  EXPECT_EQ(reflect_crossings(p, {wall}), 0u);
  // Behind but already returning (relative normal velocity > 0): the position is mirrored, the
  // velocity kept (reversing it would send the particle back into the wall).
  ParticleSet<D> q;
  const Vec<D> u_back = n * 0.5;
  q.push_back(behind, u_back, kRho0, 0.5);
  EXPECT_EQ(reflect_crossings(q, {wall}), 1u);
  EXPECT_NEAR(wall.distance(q.pos[0]), d, 1e-15);
  EXPECT_TRUE(q.vel[0] == u_back);
}

// SinusoidalMotion: velocity and acceleration are the derivatives of the position (central finite
// differences), during the ramp and after it, and the ramp is continuous (C1) at its end.
TEST(GhostWallMotionTest, SinusoidalMotionDerivativesAreConsistent) {
  const double period = 0.8;
  const SinusoidalMotion m(0.03, period, 2.0);
  const double h = 1e-6;
  for (double t = 0.013; t < 3.0; t += 0.0917) {
    const double v_fd = (m.position(t + h) - m.position(t - h)) / (2.0 * h);
    const double a_fd = (m.velocity(t + h) - m.velocity(t - h)) / (2.0 * h);
    // Tolerances: truncation h^2 |x'''| / 6 ~ 1e-12 and round-off 1e-16 * 0.03 / h ~ 3e-12 on v;
    // on a, the same with one more derivative (~1e-10 m/s^2). 1e-8 leaves margin.
    EXPECT_NEAR(m.velocity(t), v_fd, 1e-8) << t;
    EXPECT_NEAR(m.acceleration(t), a_fd, 1e-8) << t;
  }
  const double t_ramp = 2.0 * period;
  EXPECT_NEAR(m.position(t_ramp - 1e-9), m.position(t_ramp + 1e-9), 1e-9);
  EXPECT_NEAR(m.velocity(t_ramp - 1e-9), m.velocity(t_ramp + 1e-9), 1e-8);
  EXPECT_EQ(m.position(0.0), 0.0);
  EXPECT_EQ(m.velocity(0.0), 0.0);
}

} // namespace

// A flat bottom and a slope rising from it at 1:10 meet at 174 degrees: nearly one plane. A
// particle near both must see one plane (keep_nearer_of_nearly_one_plane): one ghost, the mirror
// across the nearer wall; without the rule it would get two ghosts almost on the same spot and a
// double mirror 0.2 dx from itself, inside the fluid. A right-angle corner keeps its three.
TYPED_TEST(GhostTest, NearlyOnePlaneWallsGiveOneGhostFromTheNearer) {
  constexpr int D = TypeParam::value;
  constexpr int z = kVertical<D>;
  const double s = 0.1;
  Vec<D> up = Vec<D>::zero(), slope_n = Vec<D>::zero();
  up[z] = 1.0;
  slope_n[0] = -s / std::sqrt(1 + s * s);
  slope_n[z] = 1.0 / std::sqrt(1 + s * s);
  const Vec<D> toe = Vec<D>::zero();
  const std::vector<WallState<D>> walls{{toe, up, Vec<D>::zero(), Vec<D>::zero()},
                                        {toe, slope_n, Vec<D>::zero(), Vec<D>::zero()}};
  for (const double x_over_r : {-0.5, 0.2, 1.5}) {
    Vec<D> x = Vec<D>::zero();
    x[0] = x_over_r * kRadius;
    x[z] = std::max(0.0, s * x[0]) + 0.3 * kRadius; // 0.3 * 3 eps above the bottom it stands on
    const auto p = one_particle<D>(x, Vec<D>::zero(), kRho0);
    ASSERT_LT(walls[0].distance(x), kRadius);
    ASSERT_LT(walls[1].distance(x), kRadius);
    GhostSet<D> g;
    build_ghosts(p, walls, gravity<D>(), options(false), g);
    ASSERT_EQ(g.size(), 1u) << "x = " << x_over_r << " radius";
    const std::size_t nearer = walls[0].distance(x) <= walls[1].distance(x) ? 0 : 1;
    EXPECT_EQ(g.walls[0], std::uint64_t{1} << nearer);
    const Vec<D> mirror = x - walls[nearer].normal * (2.0 * walls[nearer].distance(x));
    EXPECT_LT(norm2(g.pos[0] - mirror), 1e-30);
  }
  // Perpendicular walls (n_a . n_b = 0): unchanged, their three mirrors.
  Vec<D> side = Vec<D>::zero();
  side[0] = 1.0;
  const std::vector<WallState<D>> corner{{toe, up, Vec<D>::zero(), Vec<D>::zero()},
                                         {toe, side, Vec<D>::zero(), Vec<D>::zero()}};
  Vec<D> x = Vec<D>::zero();
  x[0] = 0.3 * kRadius;
  x[z] = 0.4 * kRadius;
  GhostSet<D> g;
  build_ghosts(one_particle<D>(x, Vec<D>::zero(), kRho0), corner, gravity<D>(), options(false), g);
  EXPECT_EQ(g.size(), 3u);
}
