// What a run will need before it allocates (sim/memory_estimate.hpp, docs/running.md "Memory and
// disk"): the fluid particles counted on the lattice are those the case makes, and the refusals
// and figures of `houle check` and `houle run` on a case that cannot fit.
#include <filesystem>
#include <gtest/gtest.h>
#include <string>

#include "cli_run.hpp"
#include "shipped_case.hpp"
#include "sim/case_setup.hpp"
#include "sim/memory_estimate.hpp"

namespace fs = std::filesystem;

// The count without the particles equals the particles made, for every shipped case (boxes,
// polygons, 2D and 3D, several blocks).
TEST(MemoryEstimate, TheLatticeCountIsTheCasesParticles) {
  for (const auto& entry : fs::directory_iterator(houle::test::source_dir() / "cases")) {
    if (entry.path().extension() != ".toml") continue;
    const houle::CaseConfig c = houle::load_case(entry.path(), {});
    const std::size_t made = c.simulation.dimension == 2 ? houle::make_particles<2>(c).size()
                                                         : houle::make_particles<3>(c).size();
    EXPECT_EQ(houle::fluid_particle_count(c), made) << entry.path();
  }
}

// The snapshots and checkpoints of the dam break: 21 snapshots (t_end / 20 apart, t = 0
// included) of 85 bytes a particle with every field, one checkpoint of 52 bytes a particle.
TEST(MemoryEstimate, SnapshotsAndCheckpointsOfTheDamBreak) {
  const houle::CaseConfig c = houle::test::shipped_case(
      "dam_break_2d.toml", {"output.interval=0.05", "simulation.t_end=1"});
  const houle::MemoryEstimate m = houle::estimate_memory(c);
  EXPECT_EQ(m.fluid_particles, 3200u);
  EXPECT_EQ(m.snapshots, 21u);
  EXPECT_DOUBLE_EQ(m.snapshot_bytes, 3200.0 * 85.0);
  EXPECT_EQ(m.checkpoints_kept, 1u);
  EXPECT_DOUBLE_EQ(m.checkpoint_bytes, 3200.0 * 52.0);
  EXPECT_DOUBLE_EQ(m.run_bytes, houle::MemoryEstimate::kBaseBytes +
                                    3200.0 * houle::MemoryEstimate::kBytesPerParticle2D);
}

namespace {
// The dam break at dx = 2e-5 m (4.5e8 particles, about 160 GB), under an address-space limit of
// 3 GB (ulimit -v, in kB), which building it would exceed many times.
const std::string kHuge = " " + (houle::test::source_dir() / "cases/dam_break_2d.toml").string() +
                          " --set simulation.dx=2e-5";
std::string huge_memory() {
  return houle::format_bytes(
      houle::estimate_memory(houle::test::shipped_case("dam_break_2d.toml", {"simulation.dx=2e-5"}))
          .run_bytes);
}
houle::test::CliResult limited(const std::string& args) {
  return houle::test::shell("ulimit -v 3000000; " + houle::test::houle_binary() + " " + args);
}
} // namespace

TEST(MemoryEstimate, CheckOfAHugeCaseGivesItsMemoryWithoutBuildingIt) {
  const auto r = limited("check" + kHuge);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("fluid particles   450000000"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("not built for the check"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("memory about " + huge_memory()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("NOT ENOUGH MEMORY"), std::string::npos) << r.output;
}

TEST(MemoryEstimate, ARunThatCannotFitIsRefusedBeforeItAllocates) {
  const fs::path out = fs::temp_directory_path() / "houle_memory_refused";
  fs::remove_all(out);
  const auto r = limited("run" + kHuge + " --out " + out.string());
  EXPECT_EQ(r.code, 7) << r.output;
  EXPECT_NE(r.output.find("the run needs about " + huge_memory()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("450000000 fluid particles"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("bad_alloc"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out)) << "a refused run must write nothing";
}
