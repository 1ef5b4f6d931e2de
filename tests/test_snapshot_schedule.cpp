// The particle snapshots follow their schedule t = k * interval from k = 0: the first one is the
// initial state at t = 0 (the lattice x = min + (k + 1/2) dx of scheme.md 5, at rest), and a
// continued run neither repeats nor skips one. houle_tools.mpi_compare places the slab bounds of
// a parallel run from that first snapshot, as the program places them from the initial state.
#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "io/pvd_reader.hpp"
#include "io/vtu_reader.hpp"
#include "temp_dir.hpp"

namespace {

namespace fs = std::filesystem;

std::vector<double> snapshot_times(const fs::path& out) {
  std::vector<double> t;
  for (const auto& e : houle::read_pvd(out / "particles.pvd"))
    t.push_back(e.time);
  return t;
}

TEST(SnapshotSchedule, FirstSnapshotIsTheInitialStateAndARestartRepeatsNone) {
  houle::test::TempDir tmp("houle_snapshots_");
  const fs::path out = tmp.path() / "run";
  const std::string tank =
      (fs::path(HOULE_SOURCE_DIR) / "cases" / "hydrostatic_tank_2d.toml").string();
  const double dx = 0.02, interval = 0.005;
  const std::string common = " --threads 1 --out " + out.string() +
                             " --set simulation.dx=0.02 --set output.interval=0.005";
  auto r = houle::test::houle_cli("run " + tank + common + " --set simulation.t_end=0.01");
  ASSERT_EQ(r.code, 0) << r.output;
  std::vector<double> t = snapshot_times(out);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0], 0.0);
  EXPECT_NEAR(t[1], interval, 1e-12);
  EXPECT_NEAR(t[2], 2 * interval, 1e-12);

  // The first snapshot: 30 x 15 lattice points of the 0.6 x 0.3 m tank, at rest.
  const houle::VtuSnapshot s = houle::read_vtu(out / "particles_000000.vtu");
  EXPECT_EQ(s.time, 0.0);
  ASSERT_EQ(s.n, 450u);
  for (std::size_t i = 0; i < s.n; ++i)
    for (int k = 0; k < 2; ++k) {
      const double q = s.points[3 * i + k] / dx - 0.5; // an integer on the lattice
      ASSERT_NEAR(q, std::round(q), 1e-9) << "particle " << i << ", axis " << k;
    }
  const houle::VtuArray* v = s.find("velocity");
  ASSERT_NE(v, nullptr);
  for (double c : v->values)
    ASSERT_EQ(c, 0.0);

  // Continued to twice the time: the snapshots of (0.01, 0.02] are added once each.
  r = houle::test::houle_cli("run " + tank + common + " --set simulation.t_end=0.02 --resume");
  ASSERT_EQ(r.code, 0) << r.output;
  t = snapshot_times(out);
  ASSERT_EQ(t.size(), 5u);
  for (std::size_t k = 0; k < t.size(); ++k)
    EXPECT_NEAR(t[k], k * interval, 1e-12) << "snapshot " << k;
}

} // namespace
