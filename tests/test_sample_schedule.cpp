// Series sampled between time steps (probes/sample_schedule.hpp, docs/running.md "Sampling between
// time steps"): each instant k x interval written once, in order, at its decimal time; a series
// linear in time exact to round-off; a quadratic one within the stated bound dt^2 / 8 max |v''|,
// which it reaches at a step's middle; the step count of a run independent of the sampling rate.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "csv_table.hpp"
#include "probes/sample_schedule.hpp"
#include "temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using houle::Sampling;
using houle::SeriesSampler;

struct Row {
  double t;
  std::vector<double> v;
};

/// Steps of irregular lengths (0.3 to 1.7 of `mean`, a fixed sequence) from 0 to t_end, the
/// sampler called at every step's start with f(t) and at the end with dt = 0.
template <class F>
std::vector<Row> sample_steps(SeriesSampler& s, double mean, double t_end, F f,
                              double* longest = nullptr) {
  std::vector<Row> rows;
  const auto emit = [&](double t, const std::vector<double>& v) { rows.push_back({t, v}); };
  double t = 0.0;
  unsigned k = 0;
  while (t < t_end) {
    double dt = mean * (0.3 + 1.4 * std::fmod(0.618034 * ++k, 1.0));
    dt = std::min(dt, t_end - t);
    if (longest) *longest = std::max(*longest, dt);
    if (s.needs(t, dt)) s.take(t, dt, f(t), emit);
    t += dt;
  }
  if (s.needs(t, 0.0)) s.take(t, 0.0, f(t), emit);
  return rows;
}

TEST(SampleSchedule, ALinearSeriesIsExactAndEveryInstantComesOnce) {
  for (double mean : {0.37e-3, 1e-3, 4.3e-3}) { // steps shorter than, like and longer than 1 ms
    SeriesSampler s(1e-3, Sampling::interpolated);
    const auto rows = sample_steps(s, mean, 0.25, [](double t) {
      return std::vector<double>{2.0 - 3.0 * t, 5.0 * t};
    });
    ASSERT_EQ(rows.size(), 251u) << "mean step " << mean;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      // The decimal instant k x 1 ms, not a step's end near it.
      EXPECT_EQ(rows[k].t, std::strtod(fmt::format("{:.15g}", k * 1e-3).c_str(), nullptr));
      EXPECT_NEAR(rows[k].v[0], 2.0 - 3.0 * rows[k].t, 1e-14);
      EXPECT_NEAR(rows[k].v[1], 5.0 * rows[k].t, 1e-14);
    }
  }
}

TEST(SampleSchedule, AQuadraticSeriesIsWithinTheStatedBound) {
  // v = t^2, v'' = 2: the bound dt^2 / 8 max |v''| = dt^2 / 4, reached at a step's middle.
  SeriesSampler s(1e-4, Sampling::interpolated);
  double longest = 0.0;
  const auto rows = sample_steps(
      s, 1e-3, 0.2, [](double t) { return std::vector<double>{t * t}; }, &longest);
  double worst = 0.0;
  for (const Row& r : rows)
    worst = std::max(worst, r.v[0] - r.t * r.t); // a chord lies above a convex curve
  const double bound = longest * longest / 4.0;
  EXPECT_LE(worst, bound * (1 + 1e-9));
  EXPECT_GE(worst, 0.5 * bound) << "the bound is the error's size, not a loose cap";
}

TEST(SampleSchedule, HeldColumnsComeFromTheStepThatEndsLater) {
  SeriesSampler s(1.0, Sampling::interpolated);
  s.hold_from_later_end({0});
  std::vector<Row> rows;
  const auto emit = [&](double t, const std::vector<double>& v) { rows.push_back({t, v}); };
  s.take(0.0, 0.8, {0.0, 0.0}, emit); // t = 0: written; nothing inside (0, 0.8]
  EXPECT_FALSE(s.pending());
  EXPECT_FALSE(s.needs(0.8, 0.1)); // no instant in [0.8, 0.9]
  ASSERT_TRUE(s.needs(0.9, 0.4));  // t = 1 lies inside (0.9, 1.3]
  s.take(0.9, 0.4, {7.0, 0.9}, emit);
  EXPECT_TRUE(s.pending());
  s.take(1.3, 0.4, {8.0, 1.3}, emit);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].t, 1.0);
  EXPECT_EQ(rows[1].v[0], 8.0);          // step 8 ends after t = 1
  EXPECT_NEAR(rows[1].v[1], 1.0, 1e-15); // interpolated
  EXPECT_FALSE(s.pending());
}

TEST(SampleSchedule, ExactModeWritesOnlyWhatIsDueAtTheStepsEnd) {
  SeriesSampler s(1.0, Sampling::exact);
  std::vector<Row> rows;
  const auto emit = [&](double t, const std::vector<double>& v) { rows.push_back({t, v}); };
  ASSERT_TRUE(s.needs(0.0, 1.0));
  s.take(0.0, 1.0, {1.0}, emit);
  EXPECT_FALSE(s.needs(0.5, 1.0));       // an instant inside the step: the step must land on it
  s.take(1.0 - 1e-12, 1.0, {2.0}, emit); // a step that landed on t = 1 to round-off
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].t, 1.0 - 1e-12);
  EXPECT_FALSE(s.pending());
}

/// The rows of a CSV file by their time, to 1e-9 s.
std::map<long long, std::vector<double>> rows_by_time(const fs::path& csv) {
  std::map<long long, std::vector<double>> m;
  const houle::test::Csv t = houle::test::read_csv(csv);
  for (const auto& r : t.rows)
    m[std::llround(r[0] * 1e9)] = r;
  return m;
}

std::uint64_t run_steps(const fs::path& out) {
  std::ifstream in(out / "run.json");
  return nlohmann::json::parse(in).at("steps").get<std::uint64_t>();
}

TEST(SampleSchedule, TheStepsOfARunDoNotDependOnTheSamplingRate) {
  // The still tank sampled at 20 kHz and at 1 kHz: the same steps, so the same state, and the
  // 1 kHz rows are the 20 kHz rows at the same instants, bit for bit. With exact sampling the
  // 1 kHz run takes more steps (it lands on every instant).
  houle::test::TempDir tmp("houle_sampling_");
  const std::string tank =
      (fs::path(HOULE_SOURCE_DIR) / "cases" / "hydrostatic_tank_2d.toml").string();
  const auto run = [&](const std::string& name, const std::string& rate, const char* mode) {
    const fs::path out = tmp.path() / name;
    const auto r = houle::test::houle_cli(
        "run " + tank + " --threads 1 --out " + out.string() +
        " --set simulation.dx=0.02 --set simulation.t_end=0.1 --set output.interval=0.05" +
        " --set output.probe_interval=" + rate + " --set 'output.sampling=\"" + mode + "\"'");
    EXPECT_EQ(r.code, 0) << r.output;
    return out;
  };
  const fs::path fast = run("fast", "5e-5", "interpolated");
  const fs::path slow = run("slow", "1e-3", "interpolated");
  const fs::path landed = run("landed", "1e-3", "exact");
  EXPECT_EQ(run_steps(fast), run_steps(slow));
  EXPECT_GT(run_steps(landed), run_steps(slow));
  for (const char* series : {"probes.csv", "diagnostics.csv"}) {
    const auto f = rows_by_time(fast / series), s = rows_by_time(slow / series);
    ASSERT_EQ(s.size(), 101u) << series;
    EXPECT_EQ(f.size(), 2001u) << series;
    for (const auto& [t, row] : s) {
      ASSERT_TRUE(f.count(t)) << series << " at " << t;
      EXPECT_EQ(f.at(t), row) << series << " at " << t * 1e-9 << " s";
    }
  }
}

TEST(SampleSchedule, DamBreakImpactPeaksMatchThoseOfLandedSteps) {
  // cases/dam_break_2d.toml at dx = 0.015 m with the low-dissipation preset to t = 0.5 s (the
  // first impact), its four wall probes sampled at 4 kHz: the steps landing on every sample take
  // 1.8 times as many steps as the CFL needs (4000 against 2249 measured) for the same peaks.
  // Tolerance: the 1 ms filter's peak curves over about its window, tau = 1 ms, so |p''| ~
  // peak / tau^2 and the interpolation's bound dt^2 / 8 |p''| is 0.8 % of the peak at dt =
  // 2.5e-4 s; 2 % leaves room for the two runs' different steps (measured: 0.04-0.9 %).
  houle::test::TempDir tmp("houle_sampling_dam_");
  const std::string dam = (fs::path(HOULE_SOURCE_DIR) / "cases" / "dam_break_2d.toml").string();
  const auto run = [&](const char* mode) {
    const fs::path out = tmp.path() / mode;
    const auto r = houle::test::houle_cli(
        "run " + dam + " --threads 1 --out " + out.string() +
        " --set 'scheme.preset=\"low-dissipation\"' --set simulation.dx=0.015" +
        " --set simulation.t_end=0.5 --set output.interval=0.5 --set 'output.sampling=\"" + mode +
        "\"'");
    EXPECT_EQ(r.code, 0) << r.output;
    return out;
  };
  const fs::path interpolated = run("interpolated"), exact = run("exact");
  EXPECT_GT(static_cast<double>(run_steps(exact)),
            1.5 * static_cast<double>(run_steps(interpolated)));
  const houle::test::Csv a = houle::test::read_csv(interpolated / "probes.csv");
  const houle::test::Csv b = houle::test::read_csv(exact / "probes.csv");
  ASSERT_EQ(a.rows.size(), b.rows.size());
  ASSERT_EQ(a.column("time"), b.column("time")); // the same instants, k x 0.25 ms
  for (const char* probe : {"wall_3mm", "wall_15mm", "wall_30mm", "wall_80mm"}) {
    const std::string col = std::string(probe) + "_filtered";
    const auto pa = a.column(col), pb = b.column(col);
    const double peak_a = *std::max_element(pa.begin(), pa.end());
    const double peak_b = *std::max_element(pb.begin(), pb.end());
    EXPECT_GT(peak_b, 5000.0) << probe << ": the water reaches the probe (Pa)";
    EXPECT_NEAR(peak_a / peak_b, 1.0, 0.02) << probe;
  }
}

} // namespace
