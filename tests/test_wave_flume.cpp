// The shipped numerical wave flume (cases/wave_flume_2d.toml) at a coarse resolution for two
// periods: the piston makes waves, and the first gauge (L/8 from the paddle) records them at the
// paddle's period with about the target amplitude. The validation proper (wavelength, decay,
// reflection) is `houle validate wave-flume`, not a unit test.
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
#include "shipped_case.hpp"
#include "sim/runner.hpp"
#include "waves/wave_analysis.hpp"

namespace houle {
namespace {

namespace fs = std::filesystem;

using test::Csv;
using test::read_csv;

TEST(WaveFlume, FirstGaugeSeesWavesOfThePaddlePeriod) {
  const double T = 1.0 / 1.5, a = 0.02, h = 0.305;
  const fs::path out = fs::temp_directory_path() / "houle_wave_flume_test";
  fs::remove_all(out);
  // dx = 0.025 m (12 layers), a one-period ramp, two periods in all, and the flume shortened to
  // 1 m (end wall at 1.0 m, damping from 0.6875 m = L) since the waves travel less than 0.7 m in
  // two periods: 480 particles, 2400 steps, 5 to 40 s on 2 shared threads.
  CaseConfig c = test::shipped_case(
      "wave_flume_2d.toml",
      {"simulation.dx=0.025", "simulation.t_end=" + std::to_string(2 * T),
       "wall.1.motion.ramp_periods=1", "fluid.0.max=[1.0, 0.305]", "wall.2.point=[1.0, 0.0]",
       "damping.0.start=0.6875", "damping.0.length=0.3125", "output.interval=1.0",
       "output.dir=\"" + out.string() + "\"", "gauge=[]"});
  // The shipped flume's gauges in front of the moved end wall (those beyond it are refused).
  for (const auto& g : test::shipped_case("wave_flume_2d.toml").gauges)
    if (g.position[0] < 1.0) c.gauges.push_back(g);
  ASSERT_EQ(c.walls[1].motion.type, "piston_regular");
  ASSERT_EQ(c.dampings.size(), 1U);
  RunOptions o;
  o.out_dir = out;
  const RunSummary s = run_case(c, o);
  EXPECT_NEAR(s.simulated_time, 2 * T, 1e-6);

  const Csv g = read_csv(out / "gauges.csv");
  ASSERT_EQ(c.gauges.size(), 11U); // g01 to g11, 0.086 to 0.947 m
  ASSERT_EQ(g.header.size(), 12U);
  const auto t = g.column("time");
  const auto e1 = g.column("g01");
  // The steady period after the ramp: [T, 2T].
  const waves::HarmonicFit f =
      waves::harmonic_fit(t, e1, 2 * std::numbers::pi / T, T, 2 * T + 1e-9);
  // Regression band, not the paddle's target: in this first period after the ramp, L/8 from the
  // paddle, the gauge also sees the paddle's evanescent modes and the ramp's transient. Measured
  // at 80c697a: 0.0227 m = 1.135 a; allowed 1.135 a +- 10 %, so a 10 % loss of height fails (the
  // band was 0.5 a to 1.5 a before).
  EXPECT_NEAR(f.amplitude, 1.135 * a, 0.1 * 1.135 * a) << "amplitude " << f.amplitude;
  // The paddle's harmonic carries the signal: rms residual measured 0.0016 m = 0.07 of the
  // amplitude, allowed 0.15 of it.
  EXPECT_LT(f.rms_residual, 0.15 * f.amplitude) << "residual " << f.rms_residual;
  // Mean level: the still-water level of the lattice, whole layers of dx (12 dx = 0.300 m for
  // h = 0.305 m at dx = 0.025 m); measured 0.2997 m, allowed 0.1 dx (the still tank's gauge reads
  // +0.025 dx, tests/test_hydrostatic_tank.cpp).
  const double dx = 0.025, level = std::floor(h / dx + 1e-9) * dx;
  EXPECT_NEAR(f.mean, level, 0.1 * dx);
  // At the far end of the zone (g11, 0.95 m from the paddle) the wave has not arrived yet:
  // measured spread 0.0005 m = 0.025 a, allowed 0.1 a.
  const auto e11 = g.column("g11");
  double spread = 0.0;
  for (double v : e11)
    spread = std::max(spread, std::abs(v - e11.front()));
  EXPECT_LT(spread, 0.1 * a);
  std::printf("g01: amplitude %.4f m (a = %.3f m), mean %.4f m, rms residual %.4f m; g11 spread "
              "%.4f m; %zu particles, %llu steps in %.1f s\n",
              f.amplitude, a, f.mean, f.rms_residual, spread, s.fluid_particles,
              static_cast<unsigned long long>(s.steps), s.wall_seconds);
  if (::testing::Test::HasFailure()) return; // keep the outputs for a look
  fs::remove_all(out);
}

} // namespace
} // namespace houle
