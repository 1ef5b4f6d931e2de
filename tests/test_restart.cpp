// Restart (sim/runner.cpp, docs/running.md): a run stopped after k steps and restarted from its
// checkpoint ends bit for bit where the uninterrupted run ends -- every particle field by id, the
// time, the last dt, the counters, every CSV row and snapshot entry -- for a dam break (particles
// reordered by cell along the way) and a wave flume (a moving paddle, a damping zone). A
// checkpoint of another case, or a damaged one, is refused before anything is written.
#include <fmt/format.h>
#include <fstream>
#include <gtest/gtest.h>

#include "io/checkpoint_file.hpp"
#include "io/checkpoint_store.hpp"
#include "shipped_case.hpp"
#include "sim/runner.hpp"
#include "temp_dir.hpp"

namespace houle {
namespace {

namespace fs = std::filesystem;

RunSummary run(const CaseConfig& c, const fs::path& out, int stop_after_steps = -1,
               const fs::path& restart = {}, std::vector<std::string>* notes = nullptr) {
  RunOptions o;
  o.out_dir = out;
  o.restart_from = restart;
  if (stop_after_steps >= 0)
    o.stop_requested = [n = 0, stop_after_steps]() mutable { return n++ >= stop_after_steps; };
  if (notes) o.on_note = [notes](const std::string& m) { notes->push_back(m); };
  return run_case(c, o);
}

/// Every record of two checkpoints but the wall-clock time and the run id (two runs, the same
/// state) is identical, byte for byte.
void expect_same_state(const fs::path& a, const fs::path& b) {
  const CheckpointReader ra = CheckpointReader::read(a), rb = CheckpointReader::read(b);
  ASSERT_EQ(ra.names(), rb.names());
  for (const std::string& name : ra.names()) {
    if (name == "run.wall_seconds" || name == "run.id") continue;
    EXPECT_TRUE(ra.raw(name) == rb.raw(name)) << "record " << name << " differs";
  }
  // And explicitly, the particles by id.
  const auto ida = ra.u32("particles.id"), idb = rb.u32("particles.id");
  const auto pa = ra.f64("particles.pos"), pb = rb.f64("particles.pos");
  ASSERT_EQ(ida.size(), idb.size());
  EXPECT_EQ(ra.f64_scalar("solver.time"), rb.f64_scalar("solver.time"));
  EXPECT_EQ(ra.f64_scalar("solver.dt"), rb.f64_scalar("solver.dt"));
  std::vector<std::size_t> where(ida.size());
  for (std::size_t i = 0; i < idb.size(); ++i)
    where[idb[i]] = i;
  const std::size_t d = pa.size() / ida.size();
  for (std::size_t i = 0; i < ida.size(); ++i)
    for (std::size_t k = 0; k < d; ++k)
      ASSERT_EQ(pa[i * d + k], pb[where[ida[i]] * d + k]) << "particle " << ida[i];
}

void expect_same_outputs(const fs::path& a, const fs::path& b) {
  for (const char* f : {"diagnostics.csv", "probes.csv", "gauges.csv", "particles.pvd"}) {
    if (!fs::exists(a / f)) continue;
    EXPECT_EQ(test::read_all(a / f), test::read_all(b / f)) << f << " differs";
  }
  EXPECT_EQ(test::directory_names(a), test::directory_names(b));
  for (const auto& e : fs::directory_iterator(a)) {
    if (e.path().extension() == ".vtu") {
      EXPECT_EQ(test::read_all(e.path()), test::read_all(b / e.path().filename()))
          << e.path().filename() << " differs";
    }
  }
}

void check_bitwise_restart(const CaseConfig& c, int stop_after) {
  test::TempDir tmp("houle_restart_");
  const RunSummary whole = run(c, tmp.path() / "whole");
  ASSERT_FALSE(whole.interrupted);
  const RunSummary first = run(c, tmp.path() / "split", stop_after);
  ASSERT_TRUE(first.interrupted);
  ASSERT_EQ(first.steps, static_cast<std::uint64_t>(stop_after));
  ASSERT_LT(first.simulated_time, c.simulation.t_end);
  // As if the run had gone on past its checkpoint before it died: rows and snapshots beyond the
  // checkpoint are on disk. The restart must replace them, neither keep nor append to them.
  const fs::path split = tmp.path() / "split";
  std::ofstream(split / "diagnostics.csv", std::ios::app) << "1,2,3,4,5,6,7,8,9,10,11\n";
  for (int k = 0; k < 40; ++k) {
    const fs::path f = split / fmt::format("particles_{:06d}.vtu", k);
    if (!fs::exists(f)) std::ofstream(f) << "a stale snapshot";
  }
  const RunSummary second = run(c, tmp.path() / "split", -1, tmp.path() / "split");
  ASSERT_FALSE(second.interrupted);
  EXPECT_EQ(second.steps, whole.steps);
  EXPECT_EQ(second.pair_interactions, whole.pair_interactions);
  expect_same_state(whole.checkpoint, second.checkpoint);
  expect_same_outputs(tmp.path() / "whole", tmp.path() / "split");
}

// Diagnostics every 0.1 ms, shorter than the time step: every step lands on a row, so the row
// written just after the restart reads the restored dt, step and counters. 150 steps with the
// stop after 23: the particles were reordered by cell at steps 10 and 20 and are again at 30,
// 40, ... after the restart. Probes every 0.25 ms: the case's 1 ms filters hold the last
// samples, refilled from the checkpoint's probes.csv after the restart (one probe moved onto the
// left wall, in the collapsing column: the downstream wall is still dry).
TEST(Restart, DamBreakContinuesBitForBit) {
  const CaseConfig c = test::shipped_case(
      "dam_break_2d.toml", {"simulation.dx=0.03", "simulation.t_end=0.015", "output.interval=0.005",
                            "output.probe_interval=0.00025", "output.diagnostics_interval=0.0001",
                            "probe.3.point=[0.0, 0.1]"});
  check_bitwise_restart(c, 23);
}

// The kick-drift-kick integrator carries its rates and their evaluation state from step to step
// (Solver::Carried): the checkpoint holds them, permuted with the particles at every reordering
// (steps 10 and 20 before the stop at 23), so the continuation is the whole run to the bit, its
// probes and wall forces at the restart instant included.
TEST(Restart, KickDriftKickContinuesBitForBit) {
  const CaseConfig c = test::shipped_case(
      "dam_break_2d.toml",
      {"simulation.dx=0.03", "simulation.t_end=0.015", "output.interval=0.005",
       "output.probe_interval=0.00025", "output.diagnostics_interval=0.0001",
       "probe.3.point=[0.0, 0.1]", "simulation.integrator=\"kdk\"", "output.forces=true"});
  check_bitwise_restart(c, 23);
  // Interrupted before its first step: a checkpoint with no carried rates yet, which the
  // continuation computes.
  check_bitwise_restart(c, 0);
  // A moving paddle and a damping zone: the walls' work and the damping's removal at the restart
  // instant come from the carried rates' time and forcing power.
  const CaseConfig flume = test::shipped_case(
      "wave_flume_2d.toml", {"simulation.dx=0.05", "simulation.t_end=0.06", "output.interval=0.02",
                             "output.gauge_interval=0.005", "output.diagnostics_interval=0.001",
                             "simulation.integrator=\"kdk\""});
  check_bitwise_restart(flume, 17);
}

TEST(Restart, WaveFlumeWithMovingPaddleContinuesBitForBit) {
  const CaseConfig c = test::shipped_case("wave_flume_2d.toml",
                                          {"simulation.dx=0.05", "simulation.t_end=0.06",
                                           "output.interval=0.02", "output.gauge_interval=0.005"});
  check_bitwise_restart(c, 17);
}

// With the particle shift, whose energy (Solver::shift_energy, the last two columns of
// diagnostics.csv) the checkpoint carries: the band's tangential shift makes both sums nonzero.
TEST(Restart, WithTheParticleShiftContinuesBitForBit) {
  const CaseConfig c = test::shipped_case(
      "wave_flume_2d.toml", {"simulation.dx=0.05", "simulation.t_end=0.06", "output.interval=0.02",
                             "output.gauge_interval=0.005", "output.diagnostics_interval=0.001",
                             "scheme.preset=\"low-dissipation\"", "scheme.shifting=2.5",
                             "scheme.shifting_surface=\"tangential\""});
  // The checkpoint at step 17 must carry a nonzero shift energy, in both zones, for the test to
  // show that it is restored.
  test::TempDir tmp("houle_restart_");
  const RunSummary first = run(c, tmp.path() / "first", 17);
  ASSERT_TRUE(first.interrupted);
  EXPECT_NE(first.energy.shift_inside, 0.0);
  EXPECT_NE(first.energy.shift_band, 0.0);
  check_bitwise_restart(c, 17);
}

// Periodic checkpoints of an uninterrupted run are restart points too, and restarting from one
// into another folder (the earlier outputs come from the checkpoint) gives the same end.
TEST(Restart, FromAPeriodicCheckpointIntoAnotherFolder) {
  test::TempDir tmp("houle_restart_");
  const CaseConfig c = test::shipped_case(
      "dam_break_2d.toml", {"simulation.dx=0.03", "simulation.t_end=0.015", "output.interval=0.005",
                            "output.checkpoint_interval=0.004", "output.checkpoint_keep=2"});
  const RunSummary whole = run(c, tmp.path() / "whole");
  const auto kept = list_checkpoints(checkpoint_dir(tmp.path() / "whole"));
  ASSERT_EQ(kept.size(), 2u) << "checkpoint_keep = 2";
  EXPECT_EQ(kept.front(), whole.checkpoint);
  std::vector<std::string> notes;
  const RunSummary again = run(c, tmp.path() / "again", -1, kept.back(), &notes);
  ASSERT_FALSE(notes.empty());
  EXPECT_NE(notes.front().find("restarting from"), std::string::npos) << notes.front();
  expect_same_state(whole.checkpoint, again.checkpoint);
  EXPECT_EQ(test::read_all(tmp.path() / "whole/diagnostics.csv"),
            test::read_all(tmp.path() / "again/diagnostics.csv"));
}

// A checkpoint after every step (a wall-clock interval of 1 us) changes nothing in the results,
// and only the newest `checkpoint_keep` remain. 3D, so the 3D records are exercised too.
TEST(Restart, CheckpointsLeaveTheResultsUnchangedIn3D) {
  test::TempDir tmp("houle_restart_");
  const std::vector<std::string> base = {"simulation.dx=0.04", "simulation.t_end=0.004",
                                         "output.interval=0.002"};
  const CaseConfig plain = test::shipped_case("dam_break_3d.toml", base);
  auto often = base;
  often.push_back("output.checkpoint_wall_interval=1e-6");
  often.push_back("output.checkpoint_keep=2");
  const RunSummary a = run(plain, tmp.path() / "a");
  const RunSummary b = run(test::shipped_case("dam_break_3d.toml", often), tmp.path() / "b");
  ASSERT_GT(b.steps, 3u);
  EXPECT_EQ(list_checkpoints(checkpoint_dir(tmp.path() / "b")).size(), 2u);
  expect_same_state(a.checkpoint, b.checkpoint);
  expect_same_outputs(tmp.path() / "a", tmp.path() / "b");
  // And a 3D restart from the one before the last.
  const fs::path before = list_checkpoints(checkpoint_dir(tmp.path() / "b")).back();
  const RunSummary c = run(plain, tmp.path() / "c", -1, before);
  expect_same_state(a.checkpoint, c.checkpoint);
}

std::string refusal(const CaseConfig& c, const fs::path& out, const fs::path& from) {
  try {
    run(c, out, -1, from);
  } catch (const CheckpointError& e) {
    return e.what();
  }
  ADD_FAILURE() << "the checkpoint was accepted";
  return {};
}

TEST(Restart, RefusesAnotherCaseOrADamagedCheckpointAndWritesNothing) {
  test::TempDir tmp("houle_restart_");
  const std::vector<std::string> base = {"simulation.dx=0.03", "simulation.t_end=0.004",
                                         "output.interval=0.002"};
  const CaseConfig c = test::shipped_case("dam_break_2d.toml", base);
  const RunSummary done = run(c, tmp.path() / "a");
  // Another scheme coefficient: same particles, another case.
  auto other = base;
  other.push_back("scheme.eta_flux=0.5");
  const std::string msg =
      refusal(test::shipped_case("dam_break_2d.toml", other), tmp.path() / "b", done.checkpoint);
  EXPECT_NE(msg.find("another case"), std::string::npos) << msg;
  EXPECT_NE(msg.find("eta_flux"), std::string::npos) << msg;
  EXPECT_FALSE(fs::exists(tmp.path() / "b")) << "a refused restart must write nothing";
  // A longer t_end is allowed: the run is extended from its last checkpoint.
  auto longer = base;
  longer.push_back("simulation.t_end=0.006");
  const RunSummary extended =
      run(test::shipped_case("dam_break_2d.toml", longer), tmp.path() / "a", -1, tmp.path() / "a");
  EXPECT_EQ(extended.simulated_time, 0.006);
  EXPECT_GT(extended.steps, done.steps);
  // A corrupted byte in the middle of the particles.
  std::string bytes = test::read_all(done.checkpoint);
  bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x10);
  std::ofstream(tmp.path() / "bad.houle", std::ios::binary) << bytes;
  const std::string corrupt = refusal(c, tmp.path() / "c", tmp.path() / "bad.houle");
  EXPECT_NE(corrupt.find("corrupted"), std::string::npos) << corrupt;
  EXPECT_FALSE(fs::exists(tmp.path() / "c"));
  // Truncated (a copy cut short).
  std::ofstream(tmp.path() / "short.houle", std::ios::binary)
      << test::read_all(done.checkpoint).substr(0, 1000);
  const std::string truncated = refusal(c, tmp.path() / "c", tmp.path() / "short.houle");
  EXPECT_NE(truncated.find("truncated"), std::string::npos) << truncated;
  EXPECT_FALSE(fs::exists(tmp.path() / "c"));
}

/// A copy of checkpoint `from` without the record `drop`: a checkpoint of an older houle.
void write_without(const fs::path& from, const fs::path& to, const std::string& drop) {
  const CheckpointReader r = CheckpointReader::read(from);
  CheckpointWriter w;
  for (const std::string& name : r.names()) {
    if (name == drop) continue;
    // The record's type: the typed getters refuse the others.
    try {
      w.put(name, std::span<const double>(r.f64(name)));
      continue;
    } catch (const CheckpointError&) {
    }
    try {
      w.put(name, std::span<const std::uint64_t>(r.u64(name)));
      continue;
    } catch (const CheckpointError&) {
    }
    try {
      w.put(name, std::span<const std::uint32_t>(r.u32(name)));
      continue;
    } catch (const CheckpointError&) {
    }
    w.put_text(name, r.text(name));
  }
  w.write(to);
}

// A checkpoint written before the energy budget of diagnostics.csv (without its records) cannot
// continue the budget: it is refused, naming the missing record, and nothing is written. The
// same file with every record copied is accepted (the copy itself is faithful).
TEST(Restart, RefusesACheckpointWithoutTheEnergyBudget) {
  test::TempDir tmp("houle_restart_");
  const CaseConfig c =
      test::shipped_case("dam_break_2d.toml",
                         {"simulation.dx=0.03", "simulation.t_end=0.004", "output.interval=0.002"});
  const RunSummary done = run(c, tmp.path() / "a");
  for (const char* record : {"run.energy", "solver.safeguard_work"}) {
    const fs::path old = tmp.path() / (std::string(record) + ".houle");
    write_without(done.checkpoint, old, record);
    const std::string msg = refusal(c, tmp.path() / "b", old);
    EXPECT_NE(msg.find(record), std::string::npos) << msg;
    EXPECT_NE(msg.find("without the energy budget"), std::string::npos) << msg;
    EXPECT_FALSE(fs::exists(tmp.path() / "b")) << "a refused restart must write nothing";
  }
  write_without(done.checkpoint, tmp.path() / "copy.houle", "");
  EXPECT_NO_THROW(run(c, tmp.path() / "b", -1, tmp.path() / "copy.houle"));
}

// A checkpoint without the particle shift's energy (written before houle counted it, with a
// diagnostics.csv of fewer columns) is refused, naming the record, whether the run shifts or not.
TEST(Restart, RefusesACheckpointWithoutTheShiftEnergy) {
  test::TempDir tmp("houle_restart_");
  for (const bool shifting : {true, false}) {
    std::vector<std::string> o{"simulation.dx=0.03", "simulation.t_end=0.004",
                               "output.interval=0.002"};
    if (shifting) o.push_back("scheme.shifting=2.5");
    const CaseConfig c = test::shipped_case("dam_break_2d.toml", o);
    const fs::path dir = tmp.path() / (shifting ? "shift" : "plain");
    const RunSummary done = run(c, dir / "a");
    const fs::path old = dir / "old.houle";
    write_without(done.checkpoint, old, "solver.shift_energy");
    const std::string msg = refusal(c, dir / "b", old);
    EXPECT_NE(msg.find("solver.shift_energy"), std::string::npos) << msg;
    EXPECT_FALSE(fs::exists(dir / "b")) << "a refused restart must write nothing";
  }
}

// In a folder, a damaged newest checkpoint is passed over (with a warning) for the one before.
TEST(Restart, ResumeSkipsADamagedNewestCheckpoint) {
  test::TempDir tmp("houle_restart_");
  const CaseConfig c = test::shipped_case(
      "dam_break_2d.toml", {"simulation.dx=0.03", "simulation.t_end=0.01", "output.interval=0.005",
                            "output.checkpoint_interval=0.004"});
  const RunSummary whole = run(c, tmp.path() / "whole");
  const auto kept = list_checkpoints(checkpoint_dir(tmp.path() / "whole"));
  ASSERT_GE(kept.size(), 2u);
  std::string bytes = test::read_all(kept[0]);
  std::ofstream(kept[0], std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() - 9);
  std::vector<std::string> notes;
  const RunSummary resumed = run(c, tmp.path() / "whole", -1, tmp.path() / "whole", &notes);
  ASSERT_GE(notes.size(), 2u);
  EXPECT_NE(notes[0].find("truncated"), std::string::npos) << notes[0];
  EXPECT_NE(notes[1].find(kept[1].string()), std::string::npos) << notes[1];
  EXPECT_EQ(resumed.steps, whole.steps);
}

} // namespace
} // namespace houle
