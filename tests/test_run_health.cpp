// The health verdict of a run (probes/run_health.hpp, docs/running.md "Health verdict"): each
// figure against its limit, on series made for the purpose.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "probes/run_health.hpp"

using houle::RunHealth;
using houle::RunHealthMonitor;

namespace {

/// A still series: rows every 100 steps of dt = 1e-4 s, density error 1 %, no energy change.
std::vector<RunHealthMonitor::Row> still_rows(int n) {
  std::vector<RunHealthMonitor::Row> rows;
  for (int k = 0; k < n; ++k) {
    RunHealthMonitor::Row r;
    r.time = 0.01 * k;
    r.step = 100.0 * k;
    r.max_density_error = 0.01;
    r.energy = {r.time, 0.0, -100.0, 0.1, 0.0, 0.0, 0.0};
    rows.push_back(r);
  }
  return rows;
}

RunHealthMonitor::Totals totals(std::uint64_t crossings = 0) {
  return {.wall_crossings = crossings,
          .particle_steps = 1000 * 1000,
          .particles_start = 1000,
          .particles_end = 1000};
}

RunHealth judge(const std::vector<RunHealthMonitor::Row>& rows,
                const RunHealthMonitor::Totals& t = totals()) {
  RunHealthMonitor m;
  for (const auto& r : rows)
    m.add(r, 1000);
  return m.verdict(t);
}

const RunHealth::Figure& figure(const RunHealth& h, const std::string& name) {
  for (const auto& f : h.figures)
    if (f.name == name) return f;
  throw std::runtime_error("no figure " + name);
}

} // namespace

TEST(RunHealth, AStillSeriesIsHealthy) {
  const RunHealth h = judge(still_rows(10));
  EXPECT_TRUE(h.ok());
  ASSERT_EQ(h.figures.size(), 5u);
  for (const auto& f : h.figures) {
    EXPECT_TRUE(f.known) << f.name;
    EXPECT_TRUE(f.ok()) << f.name << " = " << f.value;
  }
  EXPECT_DOUBLE_EQ(figure(h, "max_density_error").value, 0.01);
  EXPECT_NEAR(figure(h, "smallest_step_ratio").value, 1.0, 1e-12);
}

TEST(RunHealth, ADensityErrorPastFivePercentIsSuspect) {
  std::vector<RunHealthMonitor::Row> rows = still_rows(10);
  rows[6].max_density_error = 0.049;
  EXPECT_TRUE(judge(rows).ok());
  rows[7].max_density_error = 0.051;
  const RunHealth h = judge(rows);
  EXPECT_FALSE(h.ok());
  EXPECT_FALSE(figure(h, "max_density_error").ok());
  EXPECT_DOUBLE_EQ(figure(h, "max_density_error").value, 0.051);
  EXPECT_TRUE(figure(h, "energy_created").ok());
}

// The mean step of an interval is time / steps: a step shortened to land on an output instant
// does not count, a collapse of the step over a whole interval does.
TEST(RunHealth, TheStepRatioFollowsTheMeanStepOfEachInterval) {
  std::vector<RunHealthMonitor::Row> rows = still_rows(10);
  // Intervals of 0.01 s in 100 steps, then one in 101 (a shortened landing step): 0.99.
  for (std::size_t k = 5; k < rows.size(); ++k)
    rows[k].step += 1.0;
  EXPECT_NEAR(figure(judge(rows), "smallest_step_ratio").value, 100.0 / 101.0, 1e-12);
  // An interval of 0.01 s in 600 steps: the step fell to 1/6 of the first.
  for (std::size_t k = 8; k < rows.size(); ++k)
    rows[k].step += 500.0;
  const RunHealth h = judge(rows);
  EXPECT_NEAR(figure(h, "smallest_step_ratio").value, 100.0 / 600.0, 1e-12);
  EXPECT_FALSE(figure(h, "smallest_step_ratio").ok());
  EXPECT_FALSE(h.ok());
}

TEST(RunHealth, CrossingsPerParticleStepPastTheLimitAreSuspect) {
  EXPECT_TRUE(judge(still_rows(5), totals(999)).ok()); // 9.99e-4 per particle-step
  const RunHealth h = judge(still_rows(5), totals(1001));
  EXPECT_FALSE(h.ok());
  EXPECT_NEAR(figure(h, "wall_crossings_per_particle_step").value, 1.001e-3, 1e-15);
}

TEST(RunHealth, ALostOrAGainedParticleIsSuspect) {
  for (const std::uint64_t end : {999u, 1001u}) {
    RunHealthMonitor::Totals t = totals();
    t.particles_end = end;
    const RunHealth h = judge(still_rows(5), t);
    EXPECT_FALSE(h.ok()) << end;
    EXPECT_DOUBLE_EQ(figure(h, "particle_count_change").value, 1.0);
  }
}

// A row at every step, each second step shortened to a third to land on an output instant (a
// probe sampled at every other step): the windows of 20 steps keep the ratio near 1.
TEST(RunHealth, RowsAtEveryStepWithLandingStepsAreHealthy) {
  std::vector<RunHealthMonitor::Row> rows;
  double t = 0.0;
  for (int k = 0; k <= 200; ++k) {
    RunHealthMonitor::Row r;
    r.time = t;
    r.step = k;
    r.max_density_error = 0.01;
    r.energy = {r.time, 0.0, -100.0, 0.1, 0.0, 0.0, 0.0};
    rows.push_back(r);
    t += k % 2 == 0 ? 1e-4 : 1e-4 / 3.0;
  }
  const RunHealth h = judge(rows);
  EXPECT_NEAR(figure(h, "smallest_step_ratio").value, 1.0, 1e-9);
  EXPECT_TRUE(h.ok());
}

// The energy figure is probes/energy_budget.hpp's check: a rest R that rises above the
// allowance (1e-3 of the energy the flow moves about) is energy created.
TEST(RunHealth, EnergyCreatedByTheSchemeIsSuspect) {
  std::vector<RunHealthMonitor::Row> rows = still_rows(10);
  for (std::size_t k = 1; k < rows.size(); ++k)
    rows[k].energy.kinetic = 1.0; // the energy scale S = 1 J: allowance about 1e-3 J
  rows[4].energy.scheme_change = 0.9e-3;
  EXPECT_TRUE(judge(rows).ok());
  rows[5].energy.scheme_change = 2e-3;
  const RunHealth h = judge(rows);
  EXPECT_FALSE(h.ok());
  EXPECT_DOUBLE_EQ(figure(h, "energy_created").value, 2e-3);
}

// Without rows the series' figures are unknown (shown as such), not failed and not passed.
TEST(RunHealth, WithoutRowsTheSeriesFiguresAreUnknown) {
  const RunHealth h = judge({});
  EXPECT_FALSE(figure(h, "max_density_error").known);
  EXPECT_FALSE(figure(h, "energy_created").known);
  EXPECT_FALSE(figure(h, "smallest_step_ratio").known);
  EXPECT_TRUE(figure(h, "wall_crossings_per_particle_step").known);
  EXPECT_TRUE(h.ok());
}
