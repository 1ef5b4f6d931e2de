// Tests of the free-surface gauge (src/probes/surface_gauge.hpp), one code path for 2D and 3D:
// the elevation read is the highest point of the vertical line where the kernel-interpolated
// fluid fraction C = sum_j W V_j crosses 1/2.
//
// What the 1/2 level of C is, for the checks below: C is the fluid indicator smoothed by the
// kernel. Linearised about the surface z = eta(x), C = 1/2 where the surface smoothed
// horizontally by the kernel's marginal (a Gaussian of variance eps^2/2 per horizontal axis)
// passes; for a plane wave eta = h + a cos(k s), in any horizontal direction s, that is
// h + a exp(-k^2 eps^2 / 4) cos(k s): lower at a crest and higher at a trough by
// a (1 - exp(-k^2 eps^2 / 4)), the kernel's known smoothing of a curved surface, stated below,
// not a gauge error. On a flat lattice the 1/2 level is the top face of the particles' cells
// (dx/2 above the top particles), by symmetry: no offset there.
//
// The gauge reads surfaces of any height on its line. A splash or an overturning crest above the
// water is read as its own top (the highest crossing), so that a gauge's record jumps from the
// water to the splash and back; the cases below pin that rule down, not the physics of a splash.
// Measured in cases/dam_break_2d.toml (dx = 7.5 mm, t <= 1 s, gauges every 2 ms): the case's
// gauges at x = 0.3 and 1.0 m never jump by more than 3 dx between samples; added gauges near
// the downstream wall do, when the jet thrown back from it passes over them as a sheet a
// fraction of dx thick (three crossings on the line): at x = 1.55 m from 0.076 to 0.240 m at
// t = 0.70 s, at x = 1.4 m from 0.070 to 0.258 m at t = 0.92 s.
#include "parallel/global_series.hpp"
#include "probes/surface_gauge.hpp"
#include "sim/solver.hpp"
#include "test_helpers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <vector>

using namespace houle;
using houle_test::DimensionNames;
using houle_test::Dimensions;

namespace {

constexpr double kDx = 0.02, kEps = 1.33 * kDx, kRho0 = 1000.0, kC0 = 20.0;

template <int D> using Horizontal = std::array<double, D - 1>;

/// dx^(D-1) dz: the volume of a cell of a column of layer spacing dz.
template <int D> double column_cell(double dz) {
  return houle_test::power(kDx, D - 1) * dz;
}

/// Fluid whose free surface is exactly z = eta(horizontal) above every column: the horizontal
/// lattice of spacing dx from `lo` (n columns per axis), each column filled from z = 0 with
/// m = round(eta / dx) layers of equal spacing eta / m (within a few % of dx), every particle with
/// the volume of its cell, so that the column's top face is at eta. A plain lattice cut at eta
/// (points below eta kept) has its surface on the lattice faces instead, a staircase up to dx/2
/// off eta: the gauge reads it 0.15 to 0.3 dx off eta (measured, a = 1..3 dx, wavelength 16..32
/// dx), the fill's error, not the gauge's.
template <int D, class Eta>
ParticleSet<D> fill_columns(const Horizontal<D>& lo, int n, const Eta& eta) {
  ParticleSet<D> p;
  std::array<int, D - 1> shape;
  shape.fill(n);
  houle_test::for_each_index<D - 1>(shape, [&](const std::array<int, D - 1>& i) {
    Horizontal<D> x;
    for (int k = 0; k < D - 1; ++k)
      x[static_cast<std::size_t>(k)] =
          lo[static_cast<std::size_t>(k)] + (i[static_cast<std::size_t>(k)] + 0.5) * kDx;
    const double top = eta(x);
    const int m = static_cast<int>(std::lround(top / kDx));
    const double dz = top / m;
    for (int l = 0; l < m; ++l) {
      Vec<D> q;
      for (int k = 0; k < D - 1; ++k)
        q[k] = x[static_cast<std::size_t>(k)];
      q[D - 1] = (l + 0.5) * dz;
      p.push_back(q, Vec<D>::zero(), kRho0, kRho0 * column_cell<D>(dz));
    }
  });
  return p;
}

/// The lattice points (i + 1/2) dx of the box [lo, hi) (hi - lo whole multiples of dx).
template <int D> void add_lattice_box(ParticleSet<D>& p, const Vec<D>& lo, const Vec<D>& hi) {
  std::array<int, D> n;
  for (int k = 0; k < D; ++k)
    n[static_cast<std::size_t>(k)] = static_cast<int>(std::lround((hi[k] - lo[k]) / kDx));
  const ParticleSet<D> b = houle_test::make_block<D>(n, kDx, kRho0, lo);
  for (std::size_t i = 0; i < b.size(); ++i)
    p.push_back(b.pos[i], b.vel[i], b.rho[i], b.mass[i]);
}

/// The gauge of a view of the particles without walls (no ghosts).
template <int D> struct Gauge {
  NeighborView<D> view;
  TruncatedGaussian<D> kernel{kEps};

  explicit Gauge(const ParticleSet<D>& p) {
    view.build(p, GhostSet<D>{}, TaitEos(kRho0, kC0), kernel.radius());
  }
  double read(const Horizontal<D>& x) const {
    return surface_elevation(view, kernel, x.data(), kDx, -1.0, 10.0);
  }
};

/// Every 1/2-crossing of C on the vertical line at x, by brute force: C summed over every
/// particle (no cell grid), sampled every dx/200 from z_hi down to z_lo, each crossing
/// interpolated linearly. Highest first. (Below half depth: the water's bottom face, without a
/// wall under it, is a crossing as well.)
template <int D>
std::vector<double> all_crossings(const ParticleSet<D>& p, const Horizontal<D>& x, double z_lo,
                                  double z_hi) {
  const TruncatedGaussian<D> w(kEps);
  std::vector<std::size_t> near;
  for (std::size_t i = 0; i < p.size(); ++i) {
    double d2 = 0.0;
    for (int k = 0; k < D - 1; ++k)
      d2 += (p.pos[i][k] - x[static_cast<std::size_t>(k)]) *
            (p.pos[i][k] - x[static_cast<std::size_t>(k)]);
    if (d2 < w.radius2()) near.push_back(i);
  }
  auto fraction = [&](double z) {
    double c = 0.0;
    for (std::size_t i : near) {
      Vec<D> q;
      for (int k = 0; k < D - 1; ++k)
        q[k] = x[static_cast<std::size_t>(k)];
      q[D - 1] = z;
      c += w.value(norm2(q - p.pos[i])) * p.mass[i] / p.rho[i];
    }
    return c;
  };
  std::vector<double> out;
  const double step = kDx / 200.0;
  double z = z_hi, c = fraction(z);
  while (z > z_lo) {
    const double zn = z - step, cn = fraction(zn);
    if ((c - 0.5) * (cn - 0.5) < 0.0) out.push_back(zn + (cn - 0.5) / (cn - c) * step);
    z = zn;
    c = cn;
  }
  return out;
}

template <class T> class SurfaceGaugeTest : public ::testing::Test {};
TYPED_TEST_SUITE(SurfaceGaugeTest, Dimensions, DimensionNames);

// The wave of (a) and (d): z = h + a cos(k s), s the horizontal distance along the diagonal
// (x in 2D, (x + y)/sqrt 2 in 3D: the wave runs across the lattice); depth h = 12 dx, amplitude
// a = 2 dx, wavelength 24 dx (slope ak = 0.52).
constexpr double kDepth = 12 * kDx, kAmp = 2 * kDx, kLambda = 24 * kDx;
constexpr double kWaveK = 2 * std::numbers::pi / kLambda;
/// exp(-k^2 eps^2 / 4): the kernel's smoothing of a plane wave's amplitude (the header's note).
const double kSmoothing = std::exp(-kWaveK * kWaveK * kEps * kEps / 4.0);

template <int D> double along(const Horizontal<D>& x) {
  double s = 0.0;
  for (double xk : x)
    s += xk;
  return s / std::sqrt(double(D - 1));
}
template <int D> double wave(const Horizontal<D>& x) {
  return kDepth + kAmp * std::cos(kWaveK * along<D>(x));
}
/// The wave smoothed by the kernel's marginal: where C = 1/2 to first order in the slope.
template <int D> double smoothed_wave(const Horizontal<D>& x) {
  return kDepth + kAmp * kSmoothing * std::cos(kWaveK * along<D>(x));
}

// (a) A flat lattice is read at its top face (the known offset of the 1/2 level of a lattice:
// none, by symmetry, beyond the truncation's 1 + 6e-6 in the kernel sum), and a wave
// z = h + a cos(kx) (along the diagonal in 3D) at 17 (2D) or 25 (3D) positions over a wavelength,
// off the lattice columns, within 0.07 dx of the surface (the issue asks for 0.1 dx). The error
// is the kernel's smoothing of the curved surface; the smoothed surface is read 10 times closer.
TYPED_TEST(SurfaceGaugeTest, ReadsAWavySurfaceWithinATenthOfDx) {
  constexpr int D = TypeParam::value;
  Horizontal<D> lo;
  lo.fill(-kLambda / 2 - 6 * kDx);
  const int n = static_cast<int>(std::lround((kLambda + 12 * kDx) / kDx));
  {
    const ParticleSet<D> flat = fill_columns<D>(lo, n, [](const Horizontal<D>&) { return kDepth; });
    const Gauge<D> g(flat);
    Horizontal<D> x;
    x.fill(0.137 * kDx);
    const double z = g.read(x);
    std::printf("[ measured ] %dD flat lattice: gauge - top face = %+.2e dx\n", D,
                (z - kDepth) / kDx);
    // Measured +1.3e-4 dx (2D), +9.5e-5 dx (3D): the gauge's linear interpolation over its dx/4
    // step; allowed 1e-3 dx.
    EXPECT_NEAR(z, kDepth, 1e-3 * kDx);
  }
  const ParticleSet<D> p = fill_columns<D>(lo, n, wave<D>);
  const Gauge<D> g(p);
  double err = 0.0, err_smoothed = 0.0;
  int reads = 0;
  std::array<int, D - 1> shape;
  shape.fill(D == 2 ? 17 : 5);
  houle_test::for_each_index<D - 1>(shape, [&](const std::array<int, D - 1>& i) {
    Horizontal<D> x;
    for (int k = 0; k < D - 1; ++k)
      x[static_cast<std::size_t>(k)] =
          (-0.5 + i[static_cast<std::size_t>(k)] / double(shape[0] - 1)) * kLambda + 0.137 * kDx;
    const double z = g.read(x);
    ASSERT_TRUE(std::isfinite(z));
    err = std::max(err, std::abs(z - wave<D>(x)));
    err_smoothed = std::max(err_smoothed, std::abs(z - smoothed_wave<D>(x)));
    ++reads;
  });
  const double offset = kAmp * (1 - kSmoothing);
  std::printf("[ measured ] %dD wave a = 2 dx, L = 24 dx, %d positions: max |gauge - eta| = "
              "%.4f dx (kernel smoothing a (1 - exp(-k^2 eps^2/4)) = %.4f dx), "
              "max |gauge - smoothed eta| = %.4f dx\n",
              D, reads, err / kDx, offset / kDx, err_smoothed / kDx);
  // Measured 0.0595 dx (2D), 0.0593 dx (3D): the kernel's smoothing, 0.0597 dx; allowed 0.07 dx
  // (that smoothing plus the margin below; the issue asks for 0.1 dx).
  EXPECT_LT(err, 0.07 * kDx);
  // Measured 0.0058 dx (2D), 0.0057 dx (3D): the terms of higher order in the slope (ak = 0.52)
  // the linearisation leaves out; allowed 0.01 dx.
  EXPECT_LT(err_smoothed, 0.01 * kDx);
}

/// A point of the horizontal plane with every coordinate equal to a.
template <int D> Horizontal<D> at(double a) {
  Horizontal<D> x;
  x.fill(a);
  return x;
}

/// Flat water: the lattice box [0, w)^(D-1) x [0, kDepth), its top face at kDepth.
template <int D> ParticleSet<D> flat_water(double width) {
  ParticleSet<D> p;
  Vec<D> hi = houle_test::filled<D>(width);
  hi[D - 1] = kDepth;
  add_lattice_box<D>(p, Vec<D>::zero(), hi);
  return p;
}

// (b) A detached cluster above the water (a lattice disc or ball of radius 3 dx, 7 dx above the
// surface): the line crosses C = 1/2 at the cluster's top and bottom and at the water; the gauge
// reads the highest, the top of the cluster, by the documented rule. A single particle above
// the water (spray: its C peaks at 0.18 in 2D, 0.08 in 3D) has no crossing and is not read.
TYPED_TEST(SurfaceGaugeTest, ReadsTheTopOfADetachedClusterAndIgnoresSpray) {
  constexpr int D = TypeParam::value;
  const double width = 24 * kDx, radius = 3 * kDx;
  Vec<D> centre = houle_test::filled<D>(12.5 * kDx);
  centre[D - 1] = kDepth + 7 * kDx + radius;
  ParticleSet<D> p = flat_water<D>(width);
  const ParticleSet<D> ball = houle_test::make_ball<D>(radius, kDx, kRho0, centre);
  double ball_top = -1.0;
  for (std::size_t i = 0; i < ball.size(); ++i) {
    p.push_back(ball.pos[i], ball.vel[i], ball.rho[i], ball.mass[i]);
    ball_top = std::max(ball_top, ball.pos[i][D - 1]);
  }
  const Gauge<D> g(p);
  for (double offset : {0.0, 0.7 * kDx}) {
    const Horizontal<D> x = at<D>(12.5 * kDx + offset);
    const double z = g.read(x);
    const std::vector<double> c = all_crossings<D>(p, x, 0.5 * kDepth, 2 * centre[D - 1]);
    std::printf("[ measured ] %dD cluster, gauge %.1f dx off its axis: %zu crossings, gauge - "
                "highest = %+.1e dx, gauge - top face of the cluster's top cell = %+.3f dx, "
                "lowest crossing - water surface = %+.1e dx\n",
                D, offset / kDx, c.size(), (z - c.front()) / kDx, (z - ball_top - 0.5 * kDx) / kDx,
                (c.back() - kDepth) / kDx);
    ASSERT_EQ(c.size(), 3u); // the cluster's top and bottom, the water
    // Measured |gauge - highest crossing| <= 3.1e-4 dx (the gauge's linear interpolation over
    // dx/4); allowed 2e-3 dx. The water's crossing is at its top face (measured <= 2.2e-5 dx).
    EXPECT_NEAR(z, c.front(), 2e-3 * kDx);
    EXPECT_NEAR(c.back(), kDepth, 2e-3 * kDx);
    // The top of the cluster: measured 0.59 and 0.72 dx (2D), 0.86 and 0.99 dx (3D) below its top
    // cells' face (on and off the axis), mostly the kernel's smoothing of a surface of radius
    // 3 dx, (D - 1) eps^2 / (4 R) = 0.15 dx (2D), 0.29 dx (3D), and the sphere's fall off the
    // axis. Required: within the cluster's top layer, [top particle - dx, its cell's face]
    // (the cluster's bottom is 6 dx lower, the water 10 dx).
    EXPECT_LT(z, ball_top + 0.5 * kDx);
    EXPECT_GT(z, ball_top - kDx);
  }
  // Spray: one particle 8 dx above the water.
  ParticleSet<D> spray = flat_water<D>(width);
  Vec<D> drop = houle_test::filled<D>(12.5 * kDx);
  drop[D - 1] = kDepth + 8 * kDx;
  spray.push_back(drop, Vec<D>::zero(), kRho0, kRho0 * houle_test::power(kDx, D));
  const double z = Gauge<D>(spray).read(at<D>(12.5 * kDx));
  EXPECT_EQ(all_crossings<D>(spray, at<D>(12.5 * kDx), 0.5 * kDepth, kDepth + 12 * kDx).size(), 1u);
  // Measured 1e-4 dx from the water's top face, as on a flat lattice; allowed 1e-3 dx.
  EXPECT_NEAR(z, kDepth, 1e-3 * kDx);
}

// (b) An overhang, fluid above air above fluid (the shape of an overturning crest): water to
// h = 12 dx, a column standing on it from x = 30 dx to 40 dx up to h + 10 dx, and from it an
// arm 4 dx thick over the water, x = 16 dx to 30 dx, z = h + 6 dx to h + 10 dx. A gauge under
// the arm, 7 dx from its tip, reads the top of the arm, the highest of three crossings (the
// arm's top and bottom faces and the water's), each at its lattice face.
TYPED_TEST(SurfaceGaugeTest, ReadsTheTopOfAnOverhang) {
  constexpr int D = TypeParam::value;
  ParticleSet<D> p;
  auto box = [&](double x0, double x1, double z0, double z1) {
    Vec<D> lo = Vec<D>::zero(), hi = houle_test::filled<D>(10 * kDx);
    lo[0] = x0;
    hi[0] = x1;
    lo[D - 1] = z0;
    hi[D - 1] = z1;
    add_lattice_box<D>(p, lo, hi);
  };
  const double h = kDepth;
  box(0.0, 40 * kDx, 0.0, h);
  box(30 * kDx, 40 * kDx, h, h + 10 * kDx);
  box(16 * kDx, 30 * kDx, h + 6 * kDx, h + 10 * kDx);
  Horizontal<D> x = at<D>(5.1 * kDx); // y: 5 dx from the sides in 3D
  x[0] = 23.1 * kDx;
  const double z = Gauge<D>(p).read(x);
  const std::vector<double> c = all_crossings<D>(p, x, 0.5 * h, h + 16 * kDx);
  std::printf("[ measured ] %dD overhang: %zu crossings, gauge - arm top = %+.1e dx, crossings - "
              "faces:",
              D, c.size(), (z - h - 10 * kDx) / kDx);
  const double faces[3] = {h + 10 * kDx, h + 6 * kDx, h};
  for (std::size_t k = 0; k < c.size() && k < 3; ++k)
    std::printf(" %+.1e", (c[k] - faces[k]) / kDx);
  std::printf(" dx\n");
  ASSERT_EQ(c.size(), 3u);
  // Measured 2e-5 dx (2D and 3D); allowed 2e-3 dx: each crossing at its flat face.
  for (std::size_t k = 0; k < 3; ++k)
    EXPECT_NEAR(c[k], faces[k], 2e-3 * kDx) << "crossing " << k;
  // Measured 1.3e-4 dx (2D), 9.8e-5 dx (3D); allowed 1e-3 dx, as for the flat lattice of (a).
  EXPECT_NEAR(z, h + 10 * kDx, 1e-3 * kDx);
}

// (c) No fluid near the line: NaN, both where no particle is within the kernel's reach of the
// line (10 dx beyond the water's edge; an empty view) and where particles are within reach but C
// stays below 1/2 all the way down (3 dx beyond the edge face: C <= 1/2 erfc(3 dx / eps) = 6e-4).
TYPED_TEST(SurfaceGaugeTest, IsNaNWithoutFluidUnderIt) {
  constexpr int D = TypeParam::value;
  const double width = 12 * kDx;
  const ParticleSet<D> p = flat_water<D>(width);
  const Gauge<D> g(p);
  Horizontal<D> inside = at<D>(6.1 * kDx), far = inside, edge = inside;
  far[0] = width + 10 * kDx;
  edge[0] = width + 3 * kDx;
  EXPECT_TRUE(std::isnan(g.read(far)));
  // The second case must reach the scan: a particle within the kernel's reach of the line.
  bool reached = false;
  for (std::size_t i = 0; i < p.size(); ++i)
    reached = reached || std::abs(p.pos[i][0] - edge[0]) < g.kernel.radius();
  ASSERT_TRUE(reached);
  EXPECT_TRUE(std::isnan(g.read(edge)));
  EXPECT_TRUE(std::isnan(Gauge<D>(ParticleSet<D>{}).read(inside)));
  EXPECT_NEAR(g.read(inside), kDepth, 1e-3 * kDx); // the same view reads the water where it is
}

// (d) A gauge at a wall, read as the runner reads it: the solver's view with the walls' mirror
// ghosts (Solver::build_view) through parallel::gauge_values. The water, filled to
// h + a cos(kx) (crest at the wall, a standing wave's antinode), meets the wall x = 0 (and the
// wall y = 0 in 3D, the gauge in their corner among others) and the bottom. Within 6 dx of the
// wall, where the kernel reaches through it, the gauge reads the surface within the tolerance of
// (a). Without the ghosts the same line reads far from it (C on the wall is half the bulk's).
TYPED_TEST(SurfaceGaugeTest, ReadsTheSurfaceAtAWallWithItsGhosts) {
  constexpr int D = TypeParam::value;
  auto eta = [](const Horizontal<D>& x) { return kDepth + kAmp * std::cos(kWaveK * x[0]); };
  auto eta_smoothed = [](const Horizontal<D>& x) {
    return kDepth + kAmp * kSmoothing * std::cos(kWaveK * x[0]);
  };
  const ParticleSet<D> p = fill_columns<D>(at<D>(0.0), 16, eta);
  std::vector<Wall<D>> walls;
  for (int k = 0; k < D; ++k) { // x = 0, (y = 0,) the bottom
    Vec<D> n = Vec<D>::zero();
    n[k] = 1.0;
    walls.push_back({"wall" + std::to_string(k), Vec<D>::zero(), n, n, nullptr});
  }
  Vec<D> gravity = Vec<D>::zero();
  gravity[D - 1] = -9.81;
  SolverOptions opt;
  opt.dx = kDx;
  opt.eps = kEps;
  opt.rho0 = kRho0;
  opt.c0 = kC0;
  const Vec<D> lo = houle_test::filled<D>(-0.1), hi = houle_test::filled<D>(1.0);
  Solver<D> s(p, walls, gravity, opt, lo, hi);
  const NeighborView<D>& v = s.build_view(0.0);
  ASSERT_GT(s.ghosts().size(), 0u);
  std::vector<std::vector<double>> positions;
  for (double x0 : {0.0, 0.5, 1.0, 2.0, 3.0, 4.0, 6.0})
    for (double y : {0.0, 2.3}) {
      if (D == 2 && y > 0.0) continue;
      std::vector<double> h{x0 * kDx};
      if (D == 3) h.push_back(y * kDx);
      positions.push_back(h);
    }
  NeighborView<D> work;
  const std::vector<double> z =
      parallel::gauge_values(s, v, positions, kDx, lo[D - 1], hi[D - 1], 0.0, work);
  double err = 0.0, err_smoothed = 0.0;
  for (std::size_t k = 0; k < positions.size(); ++k) {
    Horizontal<D> x;
    std::copy(positions[k].begin(), positions[k].end(), x.begin());
    ASSERT_TRUE(std::isfinite(z[k]));
    err = std::max(err, std::abs(z[k] - eta(x)));
    err_smoothed = std::max(err_smoothed, std::abs(z[k] - eta_smoothed(x)));
  }
  // The same line at the wall (the corner in 3D) without the ghosts.
  const Gauge<D> bare(p);
  const double z_bare = bare.read(at<D>(0.0));
  std::printf("[ measured ] %dD gauge at a wall, %zu positions within 6 dx: max |gauge - eta| = "
              "%.4f dx, max |gauge - smoothed eta| = %.4f dx; without ghosts, at the wall: "
              "gauge - eta = %+.3f dx\n",
              D, positions.size(), err / kDx, err_smoothed / kDx, (z_bare - eta(at<D>(0.0))) / kDx);
  // Measured 0.0595 dx (2D), 0.0594 dx (3D) against eta, 0.0051 and 0.0052 dx against the
  // smoothed eta: the figures of (a) away from walls. Allowed as in (a): 0.07 dx and 0.01 dx.
  EXPECT_LT(err, 0.07 * kDx);
  EXPECT_LT(err_smoothed, 0.01 * kDx);
  // Without the ghosts: measured 3.6 dx low in 2D (C on the wall is about half the bulk's);
  // NaN at the 3D corner (a quarter: never 1/2). Required: not within 0.5 dx.
  EXPECT_FALSE(std::abs(z_bare - eta(at<D>(0.0))) <= 0.5 * kDx);
}

} // namespace
