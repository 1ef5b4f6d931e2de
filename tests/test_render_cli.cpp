// `houle render` and houle_tools.plot_series end to end on a short dam-break run: frames of every
// snapshot, exit code 2 for a bad field or a folder without a run, 4 for a damaged snapshot
// (named in the message); the plot script writes one PNG per series and rejects a malformed CSV.
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "cli_run.hpp"
#include "temp_dir.hpp"

namespace {

namespace fs = std::filesystem;

using Result = houle::test::CliResult;
using houle::test::shell;
Result houle(const std::string& args) {
  return houle::test::houle_cli(args);
}

bool is_png(const fs::path& p) {
  return houle::test::read_all(p).substr(0, 8) == std::string("\x89PNG\r\n\x1a\n", 8);
}

class RenderCli : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("houle_render_cli_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const fs::path case_file = fs::path(HOULE_SOURCE_DIR) / "cases" / "dam_break_2d.toml";
    const Result r = houle("run " + case_file.string() + " --out " + out().string() +
                           " --threads 1 --set simulation.dx=0.03 --set simulation.t_end=0.02 "
                           "--set output.interval=0.01 --set output.probe_interval=0.002");
    ASSERT_EQ(r.code, 0) << r.output;
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  static fs::path out() { return dir_ / "run"; }
  static fs::path dir_;
};
fs::path RenderCli::dir_;

TEST_F(RenderCli, RendersEverySnapshotOfARun) {
  const Result r = houle("render " + out().string() + " --field velocity --width 320");
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"velocity_000000.png", "velocity_000001.png", "velocity_000002.png"})
    EXPECT_TRUE(is_png(out() / "frames" / f)) << f << "\n" << r.output;
  EXPECT_NE(r.output.find("rendered 3 frames"), std::string::npos) << r.output;
}

TEST_F(RenderCli, BadFieldsAndFoldersExitWith2) {
  EXPECT_EQ(houle("render " + out().string() + " --field vorticity").code, 2);
  EXPECT_EQ(houle("render " + out().string() + " --range 5 1").code, 2);
  const Result r = houle("render " + dir_.string()); // a folder, but not a run
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("particles.pvd"), std::string::npos) << r.output;
}

TEST_F(RenderCli, ADamagedSnapshotExitsWith4AndIsNamed) {
  const fs::path copy = dir_ / "damaged";
  fs::create_directories(copy);
  for (const auto& e : fs::directory_iterator(out()))
    if (e.is_regular_file()) fs::copy_file(e.path(), copy / e.path().filename());
  const std::string vtu = houle::test::read_all(copy / "particles_000001.vtu");
  std::ofstream(copy / "particles_000001.vtu", std::ios::binary) << vtu.substr(0, vtu.size() / 2);
  const Result r = houle("render " + copy.string());
  EXPECT_EQ(r.code, 4) << r.output;
  EXPECT_NE(r.output.find("particles_000001.vtu"), std::string::npos) << r.output;
}

TEST_F(RenderCli, AnimationWithoutFfmpegExitsWith2AndKeepsTheFrames) {
  // PATH without ffmpeg: the frames are written, then the animation is refused by name. (An
  // MPI build asks for a remote shell agent on PATH at start-up: give it one by its path.)
  const Result r =
      shell("env PATH=/nonexistent OMPI_MCA_plm_rsh_agent=/bin/false " + std::string(HOULE_BINARY) +
            " render " + out().string() + " --field density --width 200 --animation");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("ffmpeg"), std::string::npos) << r.output;
  EXPECT_TRUE(is_png(out() / "frames" / "density_000002.png")) << r.output;
  EXPECT_FALSE(fs::exists(out() / "frames" / "density.mp4"));
}

TEST_F(RenderCli, AnimationHoldsEveryFrameWhenFfmpegIsPresent) {
  if (shell("command -v ffmpeg && command -v ffprobe").code != 0)
    GTEST_SKIP() << "ffmpeg (Debian package ffmpeg, optional) is not installed";
  const Result r = houle("render " + out().string() + " --field pressure --width 320 --animation");
  ASSERT_EQ(r.code, 0) << r.output;
  const fs::path mp4 = out() / "frames" / "pressure.mp4";
  ASSERT_TRUE(fs::exists(mp4)) << r.output;
  const Result probe = shell("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                             "stream=codec_name,nb_read_frames -of csv=p=0 " +
                             mp4.string());
  ASSERT_EQ(probe.code, 0) << probe.output;
  // The run has 3 snapshots; the concat list repeats the last frame to give it a duration.
  EXPECT_EQ(probe.output.substr(0, 5), "h264,") << probe.output;
  EXPECT_GE(std::stoi(probe.output.substr(5)), 3) << probe.output;
}

TEST_F(RenderCli, PlotScriptWritesOnePngPerSeries) {
  // The tool runs as a module of the package python/houle_tools (docs/running.md).
  const std::string script = "PYTHONPATH=" + std::string(HOULE_SOURCE_DIR) +
                             "/python /usr/bin/python3 -m houle_tools.plot_series";
  const fs::path plots = dir_ / "plots";
  const Result r = shell(script + " " + out().string() + " --out " + plots.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(is_png(plots / "probes.png"));
  EXPECT_TRUE(is_png(plots / "gauges.png"));
  EXPECT_NE(r.output.find("probes.png"), std::string::npos);

  const fs::path bad = dir_ / "bad";
  fs::create_directories(bad);
  std::ofstream(bad / "probes.csv") << "time,a\n0,1\n0.1,x\n";
  const Result e = shell(script + " " + bad.string());
  EXPECT_EQ(e.code, 2) << e.output;
  EXPECT_NE(e.output.find("probes.csv:3"), std::string::npos) << e.output;
  EXPECT_FALSE(fs::exists(bad / "plots" / "probes.png"));
}

} // namespace
