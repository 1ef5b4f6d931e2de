// Pressure probes as transducers (probes/pressure_probe.hpp, probes/probe_filter.hpp,
// docs/wall-forces.md "Pressure probes"):
//  - a sensing area's samples average a linear field to its centre value, exactly, in 2D and 3D,
//    and a quadratic one to the area's mean within the stated sampling error;
//  - a sensor on the wall of a still tank reads rho0 g times the depth of its centre;
//  - the filter leaves a constant unchanged and passes a sine at its stated -3 dB frequency
//    with the gain 1/sqrt(2);
//  - the case keys: a sensing area off a wall or behind another wall is an error naming the key,
//    a filter window of one sample a warning; probes.csv holds the raw and filtered columns.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "csv_table.hpp"
#include "io/case_file.hpp"
#include "probes/pressure_probe.hpp"
#include "probes/probe_filter.hpp"
#include "shipped_case.hpp"
#include "sim/case_setup.hpp"
#include "sim/runner.hpp"
#include "temp_dir.hpp"

namespace houle {
namespace {

namespace fs = std::filesystem;

template <int D> Vec<D> unit(Vec<D> v) {
  v *= 1.0 / norm(v);
  return v;
}

// Linear f = a + b . x on tilted and axis-aligned walls, several sizes against dx: the weighted
// mean is f(centre) to round-off (1e-14 of |f|), every point lies on the wall's plane and inside
// the area, the weights sum to 1 and the points are as many as the stated rule gives. The mean of
// the quadratic |x - c|^2 is the area's, d^2/12 (segment) or R^2/2 (disk), within the midpoint
// rules' error: 1/n^2 relative in 2D (n points), 1/(2 n_r^2) in 3D (n_r rings).
TEST(PressureProbe, SensorSamplesAverageALinearFieldToItsCentre) {
  const double dx = 0.005;
  for (double d : {0.001, 0.004, 0.0045, 0.02}) {
    {
      const Vec<2> c{{1.61, 0.03}}, n = unit(Vec<2>{{-1.0, 0.3}}), b{{120.0, -9810.0}};
      const auto s = sensor_samples<2>(c, n, d, dx);
      const std::size_t expect = std::max(2, static_cast<int>(std::ceil(2 * d / dx - 1e-9)));
      ASSERT_EQ(s.points.size(), expect) << "d = " << d;
      double mean = 0.0, wsum = 0.0, q = 0.0;
      for (std::size_t k = 0; k < s.points.size(); ++k) {
        EXPECT_LE(std::abs(dot(s.points[k] - c, n)), 1e-15);
        EXPECT_LE(norm(s.points[k] - c), 0.5 * d * (1 + 1e-12));
        mean += s.weights[k] * (3000.0 + dot(b, s.points[k]));
        q += s.weights[k] * norm2(s.points[k] - c);
        wsum += s.weights[k];
      }
      const double f_c = 3000.0 + dot(b, c);
      EXPECT_NEAR(wsum, 1.0, 1e-15);
      EXPECT_NEAR(mean, f_c, 1e-14 * std::abs(f_c));
      const double exact = d * d / 12.0, n_pts = static_cast<double>(expect);
      EXPECT_NEAR(q, exact * (1.0 - 1.0 / (n_pts * n_pts)), 1e-12 * exact) << "2D, d = " << d;
    }
    {
      const Vec<3> c{{0.0, 0.1, 0.1}}, n = unit(Vec<3>{{1.0, 0.2, -0.1}}), b{{50.0, 80.0, -9810.0}};
      const auto s = sensor_samples<3>(c, n, d, dx);
      double mean = 0.0, wsum = 0.0, q = 0.0;
      for (std::size_t k = 0; k < s.points.size(); ++k) {
        EXPECT_LE(std::abs(dot(s.points[k] - c, n)), 1e-15);
        EXPECT_LE(norm(s.points[k] - c), 0.5 * d * (1 + 1e-12));
        mean += s.weights[k] * (3000.0 + dot(b, s.points[k]));
        q += s.weights[k] * norm2(s.points[k] - c);
        wsum += s.weights[k];
      }
      const double f_c = 3000.0 + dot(b, c);
      EXPECT_NEAR(wsum, 1.0, 1e-14);
      EXPECT_NEAR(mean, f_c, 1e-14 * std::abs(f_c));
      const int rings = std::max(1, static_cast<int>(std::ceil(d / dx - 1e-9)));
      const double exact = d * d / 8.0; // R^2 / 2
      // sum_k 2 r_k dr r_k^2 / R^2 with r_k = (k + 1/2) dr: R^2/2 (1 - 1/(2 n_r^2)) exactly.
      EXPECT_NEAR(q, exact * (1.0 - 0.5 / (rings * rings)), 1e-12 * exact) << "3D, d = " << d;
      // Points at most dx/2 apart along each ring and across them.
      EXPECT_LE(0.5 * d / rings, 0.5 * dx * (1 + 1e-12));
    }
  }
  // No area: the centre itself (the point probe).
  const auto p = sensor_samples<3>(Vec<3>{{1.0, 2.0, 3.0}}, Vec<3>{{1.0, 0.0, 0.0}}, 0.0, dx);
  ASSERT_EQ(p.points.size(), 1U);
  EXPECT_EQ(p.weights[0], 1.0);
}

/// The mean pressure over a sensing area read from view v (probes/pressure_probe.hpp).
template <int D>
double sensor_reading(const NeighborView<D>& v, const TruncatedGaussian<D>& w, const Vec<D>& c,
                      const Vec<D>& n, double d, double dx) {
  const auto s = sensor_samples<D>(c, n, d, dx);
  double p = 0.0;
  for (std::size_t k = 0; k < s.points.size(); ++k)
    p += s.weights[k] * probe_pressure(v, w, s.points[k]);
  return p;
}

// The still tank at t = 0 (hydrostatic density, cases/hydrostatic_tank_2d.toml at dx = 0.01 m, and
// the 3D dam break's column at rest, dx = 0.02 m): a sensor of diameter d on a side wall reads
// rho0 g (H - z_c) at its centre z_c, and the sensor's mean is the point probe's value at its
// centre to the interpolated field's curvature.
TEST(PressureProbe, SensorOnAStillTankWallReadsHydrostaticPressure) {
  constexpr double kRhoG = 1000.0 * 9.81;
  {
    const CaseConfig c = test::shipped_case("hydrostatic_tank_2d.toml", {"simulation.dx=0.01"});
    Solver<2> s = make_solver<2>(c);
    const auto& v = s.build_view(0.0);
    double worst = 0.0, worst_point = 0.0;
    for (double d : {0.0045, 0.02, 0.05})
      for (double z : {0.05, 0.15, 0.25}) {
        const Vec<2> centre{{0.6, z}}, n{{-1.0, 0.0}};
        const double p = sensor_reading(v, s.kernel(), centre, n, d, 0.01);
        const double point = probe_pressure(v, s.kernel(), centre);
        worst = std::max(worst, std::abs(p - kRhoG * (0.3 - z)) / (kRhoG * 0.3));
        worst_point = std::max(worst_point, std::abs(p - point) / (kRhoG * 0.3));
      }
    std::printf("[ measured ] 2D still tank, sensors of 4.5-50 mm on the side wall at 50-250 mm "
                "depth: max |p - rho0 g depth| %.3g of rho0 g H, max |p - point probe| %.3g\n",
                worst, worst_point);
    // Measured when this test was written: 1.13e-5 and 1.13e-5 of rho0 g H (the Shepard
    // interpolation of the ghost-completed hydrostatic field), allowed 5e-5 both.
    EXPECT_LT(worst, 5e-5);
    EXPECT_LT(worst_point, 5e-5);
  }
  {
    const CaseConfig c = test::shipped_case("dam_break_3d.toml", {"simulation.dx=0.02"});
    Solver<3> s = make_solver<3>(c);
    const auto& v = s.build_view(0.0);
    double worst = 0.0, worst_point = 0.0;
    for (double d : {0.0045, 0.04})
      for (double z : {0.06, 0.1}) {
        const Vec<3> centre{{0.0, 0.1, z}}, n{{1.0, 0.0, 0.0}};
        const double p = sensor_reading(v, s.kernel(), centre, n, d, 0.02);
        const double point = probe_pressure(v, s.kernel(), centre);
        worst = std::max(worst, std::abs(p - kRhoG * (0.2 - z)) / (kRhoG * 0.2));
        worst_point = std::max(worst_point, std::abs(p - point) / (kRhoG * 0.2));
      }
    std::printf("[ measured ] 3D column, sensors of 4.5 and 40 mm on the back wall at 100 and "
                "140 mm depth: max |p - rho0 g depth| %.3g of rho0 g H, max |p - point probe| "
                "%.3g\n",
                worst, worst_point);
    // Measured when this test was written: 3.3e-6 and 2.6e-6 of rho0 g H, allowed 2e-5 both.
    EXPECT_LT(worst, 2e-5);
    EXPECT_LT(worst_point, 2e-5);
  }
}

// Fixed wall particles are there with or without water, and one within the support of a single
// fluid particle takes its whole pressure (boundary/wall_particle_values.hpp): a probe on a wall
// with no water near it must read 0 (dry), not the wall particles' pressure; once the water
// covers the kernel it reads the Shepard mean of water and wall. Three layers of wall particles
// under y = 0 at 10 kPa, one fluid particle at 50 kPa.
TEST(PressureProbe, WallParticlesAloneDoNotWetAProbe) {
  const double dx = 0.01;
  const TruncatedGaussian<2> kernel(1.33 * dx);
  const TaitEos eos(1000.0, 20.0);
  GhostSet<2> g;
  for (int layer = 0; layer < 3; ++layer)
    for (int k = -10; k <= 10; ++k) {
      g.pos.push_back(Vec<2>{{(k + 0.5) * dx, -(layer + 0.5) * dx}});
      g.vel.push_back(Vec<2>::zero());
      g.rho.push_back(eos.density(1e4));
      g.mass.push_back(g.rho.back() * dx * dx);
      g.source.push_back(0);
      g.walls.push_back(1);
    }
  const auto view_with_fluid_at = [&](double y, NeighborView<2>& v) {
    ParticleSet<2> p;
    const double rho = eos.density(5e4);
    p.push_back(Vec<2>{{0.0, y}}, Vec<2>::zero(), rho, rho * dx * dx);
    v.build(p, g, eos, kernel.radius());
    for (std::size_t k = 0; k < v.size(); ++k)
      if (v.is_ghost(k)) v.diffuses[k] = 0.0; // fixed wall particles
  };
  NeighborView<2> far, near;
  view_with_fluid_at(1.0, far); // far out of the probe's support
  EXPECT_EQ(probe_pressure(far, kernel, Vec<2>{{0.0, 0.0}}), 0.0) << "dry: no water near it";
  // The fluid particle 0.005 m above the probe: W V about 0.17 of water, wet.
  view_with_fluid_at(0.5 * dx, near);
  const double p = probe_pressure(near, kernel, Vec<2>{{0.0, 0.0}});
  EXPECT_GT(p, 1e4);
  EXPECT_LT(p, 5e4);
}

/// Amplitude of the sine of frequency f in y(t) by least squares over whole periods.
double amplitude(const std::vector<double>& t, const std::vector<double>& y, double f) {
  double sc = 0, ss = 0, cc = 0, sn = 0, cs = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double s = std::sin(2 * std::numbers::pi * f * t[k]);
    const double c = std::cos(2 * std::numbers::pi * f * t[k]);
    sn += s * s;
    cs += c * c;
    sc += s * c;
    ss += y[k] * s;
    cc += y[k] * c;
  }
  const double det = sn * cs - sc * sc;
  const double a = (ss * cs - cc * sc) / det, b = (cc * sn - ss * sc) / det;
  return std::hypot(a, b);
}

// The 1 ms window at 20 kHz (N = 20) and at 4 kHz (N = 4, cases/dam_break_2d.toml): a constant
// passes unchanged (to round-off, from the first sample on); the -3 dB frequency is 0.4429 / T
// for large N (442.9 Hz at 1 ms; 443.4 Hz for N = 20, 455.4 Hz for N = 4 by the exact discrete
// gain) and a sine there comes out with the gain 1/sqrt(2); a sine at 1/T is removed.
TEST(ProbeFilter, ConstantPassesAndTheCutoffIsMinus3dB) {
  for (const std::size_t n : {std::size_t{20}, std::size_t{4}}) {
    const double T = 1e-3, dt = T / static_cast<double>(n);
    MovingAverage c(T);
    for (int k = 0; k < 100; ++k)
      EXPECT_NEAR(c.add(k * dt, 1234.5), 1234.5, 4 * 2.3e-16 * 1234.5) << "sample " << k;
    const double fc = MovingAverage::cutoff(n, dt);
    EXPECT_NEAR(MovingAverage::gain(fc, n, dt), std::numbers::sqrt2 / 2, 1e-12);
    std::printf("[ measured ] moving average of %zu samples over 1 ms: -3 dB at %.1f Hz "
                "(0.4429 / T = 442.9 Hz)\n",
                n, fc);
    EXPECT_NEAR(fc * T, n == 20 ? 0.44343 : 0.45539, 1e-5);
    for (const double f : {fc, 1.0 / T}) {
      MovingAverage m(T);
      std::vector<double> t, y;
      // 40 periods, the first 5 left out (the window filling); whole periods fitted.
      const int total = static_cast<int>(std::round(40.0 / (f * dt)));
      const int skip = static_cast<int>(std::round(5.0 / (f * dt)));
      for (int k = 0; k < total; ++k) {
        const double out = m.add(k * dt, std::sin(2 * std::numbers::pi * f * k * dt));
        if (k < skip) continue;
        t.push_back(k * dt);
        y.push_back(out);
      }
      const double a = amplitude(t, y, f);
      std::printf("[ measured ]   at %.1f Hz: gain %.5f\n", f, a);
      if (f == fc)
        EXPECT_NEAR(a, std::numbers::sqrt2 / 2, 2e-3); // sampling of a non-integer period count
      else
        EXPECT_LT(a, 1e-3);
    }
  }
}

using test::Csv;
using test::read_csv;

// probes.csv of a still tank with a point probe, the same point with diameter = 0, a 20 mm sensor
// with a 1 ms filter (probes every 0.25 ms, the step held to it: 4 samples a window): the columns
// are in order, the diameter-0 probe is the point probe bit for bit, the t = 0 row of the sensor
// reads rho0 g depth, and each filtered value is the mean of the last 4 raw values (fewer at the
// start).
TEST(ProbeKeys, ProbesCsvHoldsTheRawAndFilteredColumns) {
  test::TempDir tmp("houle_probe_");
  std::ofstream(tmp.path() / "case.toml")
      << test::read_all(test::source_dir() / "cases" / "hydrostatic_tank_2d.toml")
      << "\n[[probe]]\nname = \"sensor\"\npoint = [0.6, 0.15]\ndiameter = 0.02\n"
         "filter_ms = 1.0\n";
  const CaseConfig c =
      load_case(tmp.path() / "case.toml",
                {"simulation.dx=0.03", "simulation.t_end=0.01", "simulation.dt_max=0.00025",
                 "output.interval=1", "output.probe_interval=0.00025", "probe.0.point=[0.6, 0.15]",
                 "probe.1.point=[0.6, 0.15]", "probe.1.diameter=0.0"});
  RunOptions o;
  o.out_dir = tmp.path() / "out"; // not beside case.toml: a run's folder holds only the run
  o.checkpoints = false;
  run_case(c, o);
  const Csv p = read_csv(o.out_dir / "probes.csv");
  const std::vector<std::string> want = {"time", "bottom_centre", "mid_depth", "sensor",
                                         "sensor_filtered"};
  ASSERT_EQ(p.header, want);
  ASSERT_EQ(p.rows.size(), 41U);
  const auto a = p.column("bottom_centre"), b = p.column("mid_depth"), raw = p.column("sensor"),
             filtered = p.column("sensor_filtered");
  for (std::size_t k = 0; k < a.size(); ++k)
    EXPECT_EQ(a[k], b[k]) << "row " << k;
  EXPECT_NEAR(raw[0], 1000.0 * 9.81 * 0.15, 0.02 * 1000.0 * 9.81 * 0.15);
  for (std::size_t k = 0; k < raw.size(); ++k) {
    const std::size_t first = k >= 3 ? k - 3 : 0;
    double sum = 0.0;
    for (std::size_t j = first; j <= k; ++j)
      sum += raw[j];
    EXPECT_EQ(filtered[k], sum / static_cast<double>(k - first + 1)) << "row " << k;
  }
}

std::string load_error(const std::vector<std::string>& sets) {
  try {
    test::shipped_case("dam_break_2d.toml", sets);
  } catch (const CaseError& e) {
    return e.what();
  }
  ADD_FAILURE() << "the case was accepted";
  return {};
}

// A sensing area must lie on a wall and in front of the others; the errors name the file, the
// probe, the key and what would be valid. A window of one sample is a warning.
TEST(ProbeKeys, SensingAreaOffAWallOrBehindAnotherIsAnError) {
  const std::string off = load_error({"probe.1.point=[1.5, 0.1]"});
  EXPECT_NE(off.find("dam_break_2d.toml:"), std::string::npos) << off;
  EXPECT_NE(off.find("[[probe]] #1 diameter = 0.004"), std::string::npos) << off;
  EXPECT_NE(off.find("within dx/2 = 0.00375 m of a wall's plane, the nearest is 0.1 m away"),
            std::string::npos)
      << off;
  const std::string behind = load_error({"probe.0.diameter=0.01"});
  EXPECT_NE(behind.find("[[probe]] #0 diameter = 0.01"), std::string::npos) << behind;
  EXPECT_NE(behind.find("reaches behind wall \"bottom\""), std::string::npos) << behind;
  EXPECT_NE(behind.find("at most 0.006 m across"), std::string::npos) << behind;
  const std::string negative = load_error({"probe.0.filter_ms=-1"});
  EXPECT_NE(negative.find("filter_ms = -1"), std::string::npos) << negative;
  const CaseConfig c = test::shipped_case("dam_break_2d.toml", {"output.probe_interval=0.001"});
  bool warned = false;
  for (const std::string& w : case_warnings(c))
    warned = warned || w.find("filter_ms = 1 holds 1 sample") != std::string::npos;
  EXPECT_TRUE(warned);
  EXPECT_TRUE(case_warnings(test::shipped_case("dam_break_2d.toml")).empty());
}

} // namespace
} // namespace houle
