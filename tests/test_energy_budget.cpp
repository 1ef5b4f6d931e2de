// The energy budget of diagnostics.csv (probes/energy_budget.hpp, docs/running.md "Energy
// budget"): E(t) - E(0) = wall_work - damping_removed + scheme_change, row by row, with
//  - a shaken tank (the bottom moving vertically): the wall work is the energy the bottom gives
//    the water, which moves with it almost rigidly: W ~ M g s(t) + M u_w(t)^2 / 2, and the
//    scheme's rest is small against it;
//  - a wave flume (a piston and a damping zone): the damping removes energy, never gives it;
//  - a closed still tank: no wall work, no damping, exactly, and the rest is the whole change;
//  - the check "the scheme never creates energy" on hand-made series, and its report in run.json.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "boundary/ghosts.hpp"
#include "csv_table.hpp"
#include "probes/diagnostics.hpp"
#include "probes/energy_budget.hpp"
#include "shipped_case.hpp"
#include "sim/case_setup.hpp"
#include "sim/runner.hpp"
#include "temp_dir.hpp"

namespace houle {
namespace {

namespace fs = std::filesystem;

using test::Csv;
using test::read_csv;

RunSummary run(const CaseConfig& c, const fs::path& out) {
  RunOptions o;
  o.out_dir = out;
  o.checkpoints = false;
  return run_case(c, o);
}

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v)
    m = std::max(m, std::abs(x));
  return m;
}

/// Every row: energy_change = total_energy - total_energy(0) and the budget adds up (the rest
/// is defined by it: this checks the columns against each other, to round-off).
void expect_budget_adds_up(const Csv& d) {
  const auto e = d.column("total_energy"), de = d.column("energy_change"),
             w = d.column("wall_work"), dmp = d.column("damping_removed"),
             r = d.column("scheme_change");
  ASSERT_FALSE(e.empty());
  EXPECT_EQ(de[0], 0.0);
  for (std::size_t k = 0; k < e.size(); ++k) {
    EXPECT_EQ(de[k], e[k] - e[0]) << "row " << k;
    EXPECT_NEAR(de[k], w[k] - dmp[k] + r[k], 1e-12 * (std::abs(e[0]) + 1.0)) << "row " << k;
  }
}

// A 0.6 x 0.3 m tank whose bottom oscillates vertically, s(t) = A sin(2 pi t / T) after a
// one-period ramp, A = 2 mm, T = 0.25 s (peak acceleration 0.13 g), dx = 0.02 m (450 particles),
// two periods. The bottom lifts and lowers the whole column: the work it does is the column's
// potential and kinetic energy as a rigid body, M g s(t) + M u_w(t)^2 / 2, to the compressible
// column's own oscillation. The scheme's rest R is what the same tank does at rest (the default
// flux makes still water gain energy, scheme.md "Known weaknesses"): the shaking adds to R only
// a small part of the wall work. Without the density flux the scheme conserves energy and R itself
// is small against the wall work.
struct ShakenRun {
  Csv d;
  double mass = 0.0;
};
ShakenRun shaken_tank(double amplitude, const std::vector<std::string>& extra = {}) {
  test::TempDir tmp("houle_energy_");
  std::vector<std::string> sets = {
      "simulation.dx=0.02",           "simulation.t_end=0.5", "wall.0.motion.period=0.25",
      "wall.0.motion.ramp_periods=1", "output.interval=10",   "output.diagnostics_interval=0.005"};
  sets.push_back("wall.0.motion.amplitude=" + std::to_string(amplitude));
  sets.insert(sets.end(), extra.begin(), extra.end());
  const CaseConfig c =
      load_case(test::source_dir() / "tests" / "mpi" / "shaken_tank_2d.toml", sets);
  run(c, tmp.path());
  ShakenRun r{read_csv(tmp.path() / "diagnostics.csv")};
  r.mass = r.d.column("mass")[0];
  return r;
}

TEST(EnergyBudget, ShakenTankWallWorkIsTheEnergyTheBottomGives) {
  constexpr double kPeriod = 0.25, kAmp = 0.002, kG = 9.81;
  const ShakenRun shaken = shaken_tank(kAmp), still = shaken_tank(0.0),
                  no_flux = shaken_tank(kAmp, {"scheme.density_diffusion=\"none\""});
  const SinusoidalMotion motion(kAmp, kPeriod, 1.0);
  for (const ShakenRun* r : {&shaken, &still, &no_flux}) {
    expect_budget_adds_up(r->d);
    for (const char* col : {"safeguard_work", "damping_removed"}) // gentle shaking, no zone
      for (double x : r->d.column(col))
        EXPECT_EQ(x, 0.0) << col;
  }
  for (double x : still.d.column("wall_work")) // a wall of amplitude 0 does no work
    EXPECT_EQ(x, 0.0);
  const auto t = shaken.d.column("time"), w = shaken.d.column("wall_work"),
             r = shaken.d.column("scheme_change"), r_still = still.d.column("scheme_change"),
             w_nf = no_flux.d.column("wall_work"), r_nf = no_flux.d.column("scheme_change");
  ASSERT_EQ(r_still.size(), t.size());
  ASSERT_EQ(r_nf.size(), t.size());
  const double M = shaken.mass;
  double rigid_err = 0.0, rigid_err_nf = 0.0, shaking_r = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double u = motion.velocity(t[k]);
    const double rigid = M * kG * motion.position(t[k]) + 0.5 * M * u * u;
    rigid_err = std::max(rigid_err, std::abs(w[k] - rigid));
    rigid_err_nf = std::max(rigid_err_nf, std::abs(w_nf[k] - rigid));
    shaking_r = std::max(shaking_r, std::abs(r[k] - r_still[k]));
  }
  const double w_max = max_abs(w);
  std::printf("[ measured ] shaken tank: max |wall work| %.4g J/m; max |W - (M g s + M u^2/2)| "
              "%.3g of it (without the flux %.3g); max |R| %.3g of it, of which the still tank's "
              "own: max |R - R_still| %.3g of it; without the flux max |R| %.3g of it\n",
              w_max, rigid_err / w_max, rigid_err_nf / w_max, max_abs(r) / w_max, shaking_r / w_max,
              max_abs(r_nf) / w_max);
  // The rigid lift M g A = 3.5 J/m: the wall work is of that size, and only a moving wall gives it.
  EXPECT_GT(w_max, 0.5 * M * kG * kAmp);
  // Measured when this test was written: W against the rigid body's energy to 1.26e-2 of the peak
  // work (1.35e-2 without the flux: the column is a spring, omega / omega_r = 25 / 90, whose
  // compression the rigid model leaves out), allowed 3e-2; the shaking's part of the rest,
  // max |R - R_still|, 4.3e-3 of it, allowed 1e-2; without the flux max |R| 6.4e-4 of it, allowed
  // 3e-3. (With the flux max |R| is 7.8e-2 of the peak work: the still tank's own gain, not the
  // shaking's.) A wall work missing the stage weights or taken at the wrong stage time misses
  // the rigid energy by far more (the break demonstrations of docs/testing.md).
  EXPECT_LT(rigid_err, 3e-2 * w_max);
  EXPECT_LT(rigid_err_nf, 3e-2 * w_max);
  EXPECT_LT(shaking_r, 1e-2 * w_max);
  EXPECT_LT(max_abs(r_nf), 3e-3 * w_max);
}

// The shipped wave flume, shortened as in WaveFlume.FirstGaugeSeesWavesOfThePaddlePeriod and run
// for 1.5 periods: the piston does work, the damping zone removes energy (never adds any: the
// removal grows monotonically, every stage's power being <= 0, waves/damping_zone.hpp).
TEST(EnergyBudget, WaveFlumeDampingRemovesEnergy) {
  const double T = 1.0 / 1.5;
  test::TempDir tmp("houle_energy_");
  const CaseConfig c =
      test::shipped_case("wave_flume_2d.toml",
                         {"simulation.dx=0.025", "simulation.t_end=" + std::to_string(1.5 * T),
                          "wall.1.motion.ramp_periods=0.5", "gauge=[]", "fluid.0.max=[1.0, 0.305]",
                          "wall.2.point=[1.0, 0.0]", "damping.0.start=0.3", "damping.0.length=0.7",
                          "output.interval=10", "output.diagnostics_interval=0.01"});
  run(c, tmp.path());
  const Csv d = read_csv(tmp.path() / "diagnostics.csv");
  expect_budget_adds_up(d);
  const auto dmp = d.column("damping_removed"), w = d.column("wall_work"),
             r = d.column("scheme_change");
  for (std::size_t k = 1; k < dmp.size(); ++k)
    EXPECT_GE(dmp[k], dmp[k - 1]) << "row " << k;
  std::printf("[ measured ] wave flume: wall work %.4g J/m, damping removed %.4g J/m, scheme "
              "change %.4g J/m at t = %.3f s\n",
              w.back(), dmp.back(), r.back(), d.column("time").back());
  EXPECT_GT(dmp.back(), 0.0);
  EXPECT_GT(max_abs(w), 0.0);
}

// The particle shift's energy (Solver::shift_energy): the columns shift_inside and shift_band of
// diagnostics.csv start at 0 and end at run.json's energy.shift_moved; with the band left alone
// (shifting_surface = "none", the default) the band moves only where one of its particles comes
// nearer a wall than dx/4 and the shift takes it away from the wall (scheme.shifting_wall_gap):
// its column stays below 1e-4 of the tangential band's (measured 1.2e-7 against 0.087 J/m, the
// piston's particles), with the tangential band it does not.
TEST(EnergyBudget, ParticleShiftEnergyIsCountedByZone) {
  const double T = 1.0 / 1.5;
  double tangential_band = NAN, none_band = NAN;
  for (const char* surface : {"none", "tangential"}) {
    test::TempDir tmp("houle_energy_");
    const CaseConfig c = test::shipped_case(
        "wave_flume_2d.toml",
        {"simulation.dx=0.025", "simulation.t_end=" + std::to_string(1.5 * T),
         "wall.1.motion.ramp_periods=0.5", "gauge=[]", "fluid.0.max=[1.0, 0.305]",
         "wall.2.point=[1.0, 0.0]", "damping.0.start=0.3", "damping.0.length=0.7",
         "output.interval=10", "output.diagnostics_interval=0.01",
         "scheme.preset=\"low-dissipation\"", "scheme.shifting=2.5",
         std::string("scheme.shifting_surface=\"") + surface + "\""});
    run(c, tmp.path());
    const Csv d = read_csv(tmp.path() / "diagnostics.csv");
    expect_budget_adds_up(d);
    const auto inside = d.column("shift_inside"), band = d.column("shift_band");
    ASSERT_GT(inside.size(), 10U);
    EXPECT_EQ(inside.front(), 0.0);
    EXPECT_EQ(band.front(), 0.0);
    EXPECT_NE(inside.back(), 0.0) << surface;
    if (std::string(surface) == "none") {
      none_band = max_abs(band);
    } else {
      tangential_band = std::abs(band.back());
      EXPECT_NE(band.back(), 0.0);
    }
    const auto j = nlohmann::json::parse(test::read_all(tmp.path() / "run.json"));
    const auto& e = j["energy"]["shift_moved"];
    EXPECT_EQ(e["inside"].get<double>(), inside.back());
    EXPECT_EQ(e["band"].get<double>(), band.back());
    std::printf("[ measured ] wave flume, band %s: the shift moved %.4g J/m inside, %.4g J/m in "
                "the band; scheme change %.4g J/m\n",
                surface, inside.back(), band.back(), d.column("scheme_change").back());
  }
  EXPECT_LT(none_band, 1e-4 * tangential_band);
}

// What Solver::shift_energy counts is the energy the shift moves: two solvers from the same
// state, one with the shift (tangential band, so that both zones move) and one without, take one
// step each; the shift is added after an otherwise identical update and changes no velocity, so
// the difference of their total energies is the step's shift energy, to the round-off of the
// energy sums (1e-13 of the total). The state: the still tank with the standing wave's linear
// velocity field (tests/test_standing_wave.cpp), so that the largest speed, which scales the
// shift, is not zero. Both zones' shifts are nonzero and the sum matches to 1e-6 of itself: a
// wrong sign, a dropped elastic term or the elastic energy taken at the wrong density would not.
TEST(EnergyBudget, ShiftEnergyIsTheEnergyTheShiftMoves) {
  const double length = 0.2, depth = 0.3, a = 0.01, g = 9.81;
  const double k = std::numbers::pi / length, omega = std::sqrt(g * k * std::tanh(k * depth));
  auto solver = [&](double beta) {
    const CaseConfig c = test::shipped_case(
        "hydrostatic_tank_2d.toml",
        {"simulation.dx=0.0125", "simulation.t_end=1", "fluid.0.max=[0.2, 0.3]",
         "wall.2.point=[0.2, 0.0]", "probe=[]", "gauge=[]", "scheme.density_diffusion=\"delta\"",
         "scheme.flux_jump=\"linear\"", "scheme.shifting=" + std::to_string(beta),
         "scheme.shifting_surface=\"tangential\""});
    Solver<2> s = make_solver<2>(c);
    auto& p = s.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double x = p.pos[i][0], z = p.pos[i][1], sh = std::sinh(k * depth);
      p.vel[i][0] = -a * omega * std::sin(k * x) * std::cosh(k * z) / sh;
      p.vel[i][1] = a * omega * std::cos(k * x) * std::sinh(k * z) / sh;
    }
    s.step(1.0);
    return s;
  };
  const Solver<2> shifted = solver(2.5), plain = solver(0.0);
  const Diagnostics ds = compute_diagnostics(shifted.particles(), shifted.eos(), shifted.gravity());
  const Diagnostics dp = compute_diagnostics(plain.particles(), plain.eos(), plain.gravity());
  const std::array<double, 2> e = shifted.shift_energy();
  EXPECT_EQ(plain.shift_energy()[0] + plain.shift_energy()[1], 0.0);
  EXPECT_NE(e[0], 0.0);
  EXPECT_NE(e[1], 0.0);
  const double moved = e[0] + e[1], difference = ds.total() - dp.total();
  std::printf("[ measured ] one step: the shift moved %.6g J/m (inside %.3g, band %.3g); total "
              "energy difference %.6g J/m\n",
              moved, e[0], e[1], difference);
  EXPECT_NEAR(difference, moved, 1e-6 * std::abs(moved) + 1e-13 * std::abs(dp.total()));
  EXPECT_EQ(ds.kinetic, dp.kinetic); // the shift changes no velocity
}

// A closed still tank (no moving wall, no damping zone): the budget has nothing but the scheme,
// exactly.
TEST(EnergyBudget, ClosedStillTankHasNoWallWorkNorDamping) {
  test::TempDir tmp("houle_energy_");
  const CaseConfig c = test::shipped_case(
      "hydrostatic_tank_2d.toml", {"simulation.dx=0.03", "simulation.t_end=0.2",
                                   "output.interval=10", "output.diagnostics_interval=0.01"});
  run(c, tmp.path());
  const Csv d = read_csv(tmp.path() / "diagnostics.csv");
  ASSERT_GT(d.rows.size(), 10U);
  const auto de = d.column("energy_change"), r = d.column("scheme_change");
  for (const char* col :
       {"wall_work", "safeguard_work", "damping_removed", "shift_inside", "shift_band"})
    for (double x : d.column(col))
      EXPECT_EQ(x, 0.0) << col;
  for (std::size_t k = 0; k < de.size(); ++k)
    EXPECT_EQ(r[k], de[k]) << "row " << k;
  // run.json reports the budget of the last row and the check over all rows.
  const auto j = nlohmann::json::parse(test::read_all(tmp.path() / "run.json"));
  ASSERT_TRUE(j.contains("energy"));
  const auto& e = j["energy"];
  EXPECT_EQ(e["wall_work"].get<double>(), 0.0);
  EXPECT_EQ(e["damping_removed"].get<double>(), 0.0);
  EXPECT_EQ(e["scheme_change"].get<double>(), r.back());
  double r_max = 0.0;
  for (double x : r)
    r_max = std::max(r_max, x);
  EXPECT_EQ(e["scheme_change_max"].get<double>(), r_max);
  EXPECT_EQ(e["creates_energy"].get<bool>(), r_max > e["allowance"].get<double>());
  std::printf("[ measured ] still tank, 0.2 s at dx = 0.03 m: scheme change max %.3g J/m, min "
              "%.3g J/m, allowance %.3g J/m: creates energy: %s\n",
              r_max, e["scheme_change_min"].get<double>(), e["allowance"].get<double>(),
              e["creates_energy"].get<bool>() ? "yes" : "no");
}

// The safeguard's work (Solver::safeguard_work): a particle found behind a wall moving at u_w is
// mirrored back and its velocity relative to the wall reflected; the kinetic energy this changes
// is J . u_w, J the momentum kick, exactly (to round-off: 1e-14 of the kinetic energy). Particles
// behind a bottom moving up and sideways, with velocities towards and away from it.
TEST(EnergyBudget, SafeguardKickWorkIsTheReflectionsKineticEnergy) {
  ParticleSet<2> p;
  for (int k = 0; k < 8; ++k) {
    const double a = 0.7 * k;
    p.push_back(Vec<2>{{0.01 * k, -0.001 * (k + 1)}}, Vec<2>{{std::cos(a), std::sin(a) - 0.3}},
                1000.0, 0.1 + 0.01 * k);
  }
  std::vector<WallState<2>> walls = {
      {Vec<2>{{0.0, 0.0}}, Vec<2>{{0.0, 1.0}}, Vec<2>{{0.3, 0.4}}, Vec<2>::zero()}};
  const auto kinetic = [&p] {
    double e = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
      e += 0.5 * p.mass[i] * norm2(p.vel[i]);
    return e;
  };
  const double before = kinetic();
  std::vector<Vec<2>> kick(1, Vec<2>::zero());
  EXPECT_EQ(reflect_crossings(p, walls, nullptr, &kick), 8U);
  const double change = kinetic() - before, work = wall_power(kick, walls);
  std::printf("[ measured ] safeguard: kinetic energy change %.6g J/m, J . u_w %.6g J/m\n", change,
              work);
  EXPECT_GT(std::abs(change), 0.01 * before); // the reflections did change the energy
  EXPECT_NEAR(change, work, 1e-14 * before);
  // At a fixed wall the reflections keep the kinetic energy: no work.
  walls[0].velocity = Vec<2>::zero();
  for (std::size_t i = 0; i < p.size(); ++i)
    p.pos[i][1] = -0.001;
  kick.assign(1, Vec<2>::zero());
  const double before_fixed = kinetic();
  reflect_crossings(p, walls, nullptr, &kick);
  EXPECT_NEAR(kinetic(), before_fixed, 1e-14 * before_fixed);
  EXPECT_EQ(wall_power(kick, walls), 0.0);
}

// The check on hand-made series: a rest that stays at or below 0 passes; one that rises above
// 1e-3 of the energy scale fails, one that rises to just under it passes; the round-off term
// grows with the particle count and the size of the energies.
TEST(EnergyBudget, CheckFlagsARestAboveTheAllowance) {
  using Row = EnergyCheck::Row;
  // time, kinetic, potential, elastic, wall work, damping removed, scheme change
  std::vector<Row> rows = {{0.0, 0.0, 100.0, 1.0, 0.0, 0.0, 0.0},
                           {0.1, 2.0, 98.0, 1.0, 0.0, 0.0, -0.01},
                           {0.2, 1.0, 99.0, 1.0, 0.0, 0.0, -0.02}};
  const EnergyCheck quiet = check_energy(rows, 100);
  EXPECT_TRUE(quiet.ok());
  EXPECT_EQ(quiet.energy_scale, 2.0);
  EXPECT_EQ(quiet.scheme_change_min, -0.02);
  EXPECT_NEAR(quiet.roundoff, 4 * 2.220446049250313e-16 * 100 * 101.0, 1e-25);
  rows[2].scheme_change = 1.001e-3 * 2.0 + quiet.roundoff;
  const EnergyCheck gain = check_energy(rows, 100);
  EXPECT_FALSE(gain.ok());
  EXPECT_EQ(gain.time_of_max, 0.2);
  rows[2].scheme_change = 0.999e-3 * 2.0;
  EXPECT_TRUE(check_energy(rows, 100).ok());
  // Wall work and damping count in the scale.
  rows[2].wall_work = -10.0;
  rows[2].scheme_change = 5e-3;
  EXPECT_TRUE(check_energy(rows, 100).ok());
}

} // namespace
} // namespace houle
