// The command-line program end to end: every shipped case runs a few steps and writes its outputs;
// bad input exits with 2 and a message naming the file and key; a blow-up exits with 3, says
// when, where and which particle, and leaves the outputs written before it intact.
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <omp.h>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

#include "cli_run.hpp"
#include "io/pvd_reader.hpp"
#include "io/vtu_reader.hpp"

namespace {

namespace fs = std::filesystem;

using Result = houle::test::CliResult;
Result run(const std::string& args) {
  return houle::test::houle_cli(args);
}

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("houle_cli_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string read(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

class ShippedCase : public ::testing::TestWithParam<const char*> {};

// A few steps of every shipped case: exit 0, the outputs exist and agree with each other: the
// series lists the snapshots at t = 0, 0.002 and 0.004 s (the first one is the initial state),
// each snapshot holds the particles run.json counts, and the diagnostics run from t = 0 to t_end.
TEST_P(ShippedCase, RunsAFewStepsAndWritesItsOutputs) {
  const std::string name = GetParam();
  const fs::path out = temp_dir(name);
  const fs::path case_file = fs::path(HOULE_SOURCE_DIR) / "cases" / (name + ".toml");
  const Result r = run("run " + case_file.string() + " --out " + out.string() +
                       " --set simulation.t_end=0.004 --set output.interval=0.002");
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"particles.pvd", "particles_000000.vtu", "diagnostics.csv", "run.json",
                        "used-parameters.toml"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const auto j = nlohmann::json::parse(read(out / "run.json"));
  EXPECT_GT(j["steps"].get<int>(), 0);
  const auto fluid = j["particles"]["fluid"].get<std::size_t>();
  EXPECT_GT(fluid, 0U);
  const auto series = houle::read_pvd(out / "particles.pvd");
  ASSERT_EQ(series.size(), 3U);
  for (std::size_t k = 0; k < series.size(); ++k) {
    // Output times are multiples of the interval, landed on exactly up to rounding (1e-12 s).
    EXPECT_NEAR(series[k].time, 0.002 * static_cast<double>(k), 1e-12) << k;
    const houle::VtuSnapshot v = houle::read_vtu(out / series[k].file);
    EXPECT_EQ(v.n, fluid) << series[k].file;
    EXPECT_NEAR(v.time, series[k].time, 1e-12) << series[k].file;
  }
  // diagnostics.csv: the time column (1st) rises from 0 to t_end at the instants k x interval
  // (interpolated between steps' ends: there may be more rows than steps).
  std::istringstream diag(read(out / "diagnostics.csv"));
  std::string line;
  std::getline(diag, line);
  EXPECT_EQ(line.rfind("time,", 0), 0U) << line;
  std::vector<double> times;
  while (std::getline(diag, line))
    times.push_back(std::stod(line.substr(0, line.find(','))));
  ASSERT_GE(times.size(), 2U);
  EXPECT_EQ(times.front(), 0.0);
  EXPECT_NEAR(times.back(), 0.004, 1e-12);
  const double interval = times[1] - times[0];
  EXPECT_GT(interval, 0.0);
  for (std::size_t k = 1; k < times.size(); ++k)
    EXPECT_NEAR(times[k], static_cast<double>(k) * interval, 1e-12) << k;
}

INSTANTIATE_TEST_SUITE_P(Cli, ShippedCase,
                         ::testing::Values("hydrostatic_tank_2d", "dam_break_2d", "dam_break_3d",
                                           "wave_flume_2d", "solitary_wall_2d", "focused_wall_2d",
                                           "triangular_jet_2d", "dam_break_obstacle_2d",
                                           "dam_break_obstacle_3d", "solitary_breakwater_2d"));

TEST(Cli, BadInputExitsWithTwoAndNamesTheKey) {
  const fs::path dir = temp_dir("bad");
  const fs::path f = dir / "bad.toml";
  std::ofstream(f) << "[simulation]\ndimension = 2\ndx = -0.01\nt_end = 1\n"
                      "[[fluid]]\nmin = [0, 0]\nmax = [1, 1]\n";
  const Result r = run("run " + f.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("bad.toml:3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("dx"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out")) << "bad input must write nothing";
  const Result u = run("run " + (fs::path(HOULE_SOURCE_DIR) / "cases/dam_break_2d.toml").string() +
                       " --set simulation.t_ned=1");
  EXPECT_EQ(u.code, 2);
  EXPECT_NE(u.output.find("t_ned"), std::string::npos) << u.output;
}

// A geometry that cannot be a solid is bad input like any other: exit 2, the file and line named,
// nothing written (docs/geometry.md lists the classes; CaseFile.Solid* checks each message).
TEST(Cli, BadSolidExitsWithTwoAndWritesNothing) {
  const fs::path dir = temp_dir("bad_solid");
  const std::string base = "[simulation]\ndimension = 2\ndx = 0.01\nt_end = 0.01\n"
                           "[scheme]\nwall_model = \"particles\"\n"
                           "[[fluid]]\nmin = [0, 0]\nmax = [0.5, 0.3]\n"
                           "[[wall]]\npoint = [0, 0]\nnormal = [0, 1]\n";
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"[[solid]]\ntype = \"polygon\"\nvertices = [[0.6, 0], [0.8, 0.1], [0.8, 0], [0.6, 0.1]]\n",
       "not simple"},
      {"[[solid]]\nmin = [0.4, 0.0]\nmax = [0.6, 0.1]\n", "lies inside [[solid]]"},
      {"[[solid]]\ntype = \"stl\"\nfile = \"a.stl\"\n", "3D solid"}};
  for (const auto& [solid, why] : bad) {
    const fs::path f = dir / "solid.toml";
    std::ofstream(f) << base << solid;
    const Result r = run("run " + f.string() + " --out " + (dir / "out").string());
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("solid.toml:"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(why), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "out")) << "bad input must write nothing";
  }
}

// --threads takes 1 to 4 per core (at least 64): 0 and negative counts, which OpenMP would read as
// "all cores", and absurd counts are refused with exit 2 naming the option; more threads than
// cores run, with a warning.
TEST(Cli, ThreadCountOutsideItsRangeIsRefused) {
  const fs::path dir = temp_dir("threads");
  const std::string tank = (fs::path(HOULE_SOURCE_DIR) / "cases/hydrostatic_tank_2d.toml").string();
  for (const char* n : {"0", "-3", "100000"}) {
    const Result r = run("run " + tank + " --out " + (dir / "out").string() + " --threads " + n +
                         " --set simulation.t_end=0.001");
    EXPECT_EQ(r.code, 2) << n << ": " << r.output;
    EXPECT_NE(r.output.find("--threads"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "out")) << n << ": a refused run must write nothing";
  }
  const Result one = run("run " + tank + " --out " + (dir / "one").string() +
                         " --threads 1 --set simulation.t_end=0.001");
  EXPECT_EQ(one.code, 0) << one.output;
  EXPECT_NE(one.output.find("on 1 thread\n"), std::string::npos) << one.output;
  const std::string more = std::to_string(omp_get_num_procs() + 1);
  const Result many = run("run " + tank + " --out " + (dir / "many").string() + " --threads " +
                          more + " --set simulation.t_end=0.001");
  EXPECT_EQ(many.code, 0) << many.output;
  EXPECT_NE(many.output.find("warning: --threads " + more + " is more than"), std::string::npos)
      << many.output;
}

// The run of the issue "garbage is reported as done": a sound speed of 5.2 m/s for a front of
// about 3.4 m/s, a step at CFL 1 and no density diffusion. It ends with every output, but its
// health verdict (docs/running.md) is suspect: the water compressed by far more than 5 % and the
// walls crossed more than once in 1000 particle-steps; a warning naming the figures, run.json's
// "health", and with --strict exit code 6. The same case with the low-dissipation preset at
// dx = 0.02 m, through the impact (t = 0.5 s), is healthy (exit code 0 with --strict).
TEST(Cli, AGarbageRunEndsSuspectWithExitCodeSix) {
  const fs::path dir = temp_dir("health");
  const std::string dam = (fs::path(HOULE_SOURCE_DIR) / "cases/dam_break_2d.toml").string();
  const std::string garbage = " --set simulation.cfl=1 --set simulation.force_factor=50"
                              " --set simulation.c0=5.2 --set scheme.density_diffusion='\"none\"'"
                              " --set simulation.t_end=0.6";
  const Result bad = run("run " + dam + " --strict --out " + (dir / "bad").string() + garbage);
  EXPECT_EQ(bad.code, 6) << bad.output;
  EXPECT_NE(bad.output.find("health: SUSPECT"), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("warning: the run is suspect"), std::string::npos) << bad.output;
  const auto j = nlohmann::json::parse(read(dir / "bad" / "run.json"));
  EXPECT_EQ(j["status"], "done");
  EXPECT_EQ(j["health"]["verdict"], "suspect");
  const auto& f = j["health"]["figures"];
  EXPECT_FALSE(f["max_density_error"]["ok"].get<bool>());
  EXPECT_GT(f["max_density_error"]["value"].get<double>(), 0.5); // 0.78 when written
  EXPECT_FALSE(f["wall_crossings_per_particle_step"]["ok"].get<bool>());
  EXPECT_TRUE(f["particle_count_change"]["ok"].get<bool>());
  for (const char* name :
       {"max_density_error", "energy_created", "wall_crossings_per_particle_step",
        "particle_count_change", "smallest_step_ratio"})
    EXPECT_NE(bad.output.find(name), std::string::npos) << name << " not explained";
  // Without --strict: the same warning and verdict, exit code 0.
  const Result warned = run("run " + dam + " --out " + (dir / "warned").string() + garbage);
  EXPECT_EQ(warned.code, 0) << warned.output;
  EXPECT_NE(warned.output.find("warning: the run is suspect"), std::string::npos) << warned.output;
  EXPECT_EQ(nlohmann::json::parse(read(dir / "warned" / "run.json"))["health"]["verdict"],
            "suspect");

  const Result good = run("run " + dam + " --strict --out " + (dir / "good").string() +
                          " --set 'scheme.preset=\"low-dissipation\"' --set simulation.dx=0.02"
                          " --set simulation.t_end=0.5");
  EXPECT_EQ(good.code, 0) << good.output;
  EXPECT_NE(good.output.find("health: healthy"), std::string::npos) << good.output;
  EXPECT_EQ(nlohmann::json::parse(read(dir / "good" / "run.json"))["health"]["verdict"], "healthy");
}

// A domain box that the falling column leaves at once: the run must stop with exit code 3, name
// the particle and the quantity, and leave the first snapshot and the series readable.
TEST(Cli, BlowUpExitsWithThreeAndKeepsEarlierOutputs) {
  const fs::path out = temp_dir("blowup");
  const fs::path case_file = fs::path(HOULE_SOURCE_DIR) / "cases" / "dam_break_2d.toml";
  const Result r = run("run " + case_file.string() + " --out " + out.string() +
                       " --set simulation.dx=0.02 --set simulation.t_end=1" +
                       " --set domain.min=[-0.1,-0.1] --set domain.max=[0.7,0.4]"
                       " --set 'probe=[]' --set 'gauge=[]'");
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("particle"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("left the domain"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("step"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(out / "particles_000000.vtu"));
  const std::string pvd = read(out / "particles.pvd");
  EXPECT_NE(pvd.find("</VTKFile>"), std::string::npos);
  const std::string diag = read(out / "diagnostics.csv");
  EXPECT_FALSE(diag.empty());
  EXPECT_EQ(diag.back(), '\n');
  for (const auto& e : fs::directory_iterator(out))
    EXPECT_NE(e.path().extension(), ".tmp") << "a temporary file was left behind";
}

// The same blow-up (docs/running.md, "Blow-ups"): the failing state and the state at the start
// of the failed step, each with the field blow_up = 1 on exactly the particle the message names
// (outside the domain in the first, inside in the second); a checkpoint of the last good step,
// from which --resume meets the same blow-up at the same step; run.json with status "failed"
// and the reason.
TEST(Cli, ABlowUpLeavesTheFailingAndTheLastGoodStateAndACheckpoint) {
  const fs::path out = temp_dir("blowup_files");
  const std::string args =
      "run " + (fs::path(HOULE_SOURCE_DIR) / "cases/dam_break_2d.toml").string() + " --out " +
      out.string() + " --set simulation.dx=0.02 --set simulation.t_end=1" +
      " --set domain.min=[-0.1,-0.1] --set domain.max=[0.7,0.4] --set 'probe=[]' --set 'gauge=[]'";
  const Result r = run(args);
  ASSERT_EQ(r.code, 3) << r.output;
  // "... step S: particle ID: particle left the domain ..."
  const std::size_t at = r.output.find(": particle ");
  ASSERT_NE(at, std::string::npos) << r.output;
  const double id = std::stod(r.output.substr(at + 11));
  const std::string step =
      r.output.substr(r.output.rfind(" step ", at), at - r.output.rfind(" step ", at));
  for (const char* name : {"blow-up-failing.vtu", "blow-up-last-good.vtu"}) {
    const houle::VtuSnapshot v = houle::read_vtu(out / name);
    const houle::VtuArray* marks = v.find("blow_up");
    const houle::VtuArray* ids = v.find("id");
    ASSERT_TRUE(marks && ids) << name;
    std::size_t marked = 0;
    for (std::size_t i = 0; i < v.n; ++i)
      if (marks->values[i] == 1.0) {
        ++marked;
        EXPECT_EQ(ids->values[i], id) << name;
        const double x = v.points[3 * i];
        if (std::string(name) == "blow-up-failing.vtu")
          EXPECT_GT(x, 0.7) << "the failing state has the particle out of the domain";
        else
          EXPECT_LT(x, 0.7) << "the last good state has it inside";
      }
    EXPECT_EQ(marked, 1u) << name;
  }
  const auto j = nlohmann::json::parse(read(out / "run.json"));
  EXPECT_EQ(j["status"], "failed");
  EXPECT_NE(j["failure"].get<std::string>().find("left the domain"), std::string::npos);
  const fs::path checkpoint = j["failure_files"]["last_good_checkpoint"].get<std::string>();
  EXPECT_TRUE(fs::exists(checkpoint)) << checkpoint;
  const Result again = run(args + " --resume");
  EXPECT_EQ(again.code, 3) << again.output;
  EXPECT_NE(again.output.find(step + ": particle " + r.output.substr(at + 11, 3)),
            std::string::npos)
      << "the same blow-up at the same step:" << step << "\n"
      << again.output;
}

// houle analyze-waves on a run without waves (a dam break): no gauge sees a steady wave train,
// so it refuses, with the reason and exit code 2, and writes no wave-analysis.json (it used to
// write NaN everywhere and exit 0).
TEST(Cli, AnalyzeWavesRefusesARunWithoutWaves) {
  const fs::path out = temp_dir("analyze_dam_break");
  const Result r = run("run " + (fs::path(HOULE_SOURCE_DIR) / "cases/dam_break_2d.toml").string() +
                       " --out " + (out / "run").string() +
                       " --threads 1 --set simulation.dx=0.02 --set simulation.t_end=0.3");
  ASSERT_EQ(r.code, 0) << r.output;
  const Result a =
      run("analyze-waves " + (out / "run").string() + " --period 1 --depth 0.3 --amplitude 0.01");
  EXPECT_EQ(a.code, 2) << a.output;
  EXPECT_NE(a.output.find("nothing to analyse"), std::string::npos) << a.output;
  EXPECT_FALSE(fs::exists(out / "run" / "wave-analysis.json"));
}

TEST(Cli, VersionAndHelp) {
  const Result v = run("--version");
  EXPECT_EQ(v.code, 0);
  EXPECT_NE(v.output.find("houle"), std::string::npos);
  const Result h = run("--help");
  EXPECT_EQ(h.code, 0);
  EXPECT_NE(h.output.find("run"), std::string::npos);
  EXPECT_NE(h.output.find("check"), std::string::npos);
}

// `houle check --json` (docs/running.md): one JSON object on stdout with the figures of the text
// report (the tools read it instead of the text), the same numbers as that text; a bad case exits
// with 2, its message on stderr and nothing on stdout.
TEST(Cli, CheckJsonHoldsTheFiguresOfTheText) {
  const fs::path dir = temp_dir("check_json");
  // stdout into `file`, stderr in the result's output.
  const auto json_run = [](const std::string& args, const fs::path& file) {
    return houle::test::shell("{ " + std::string(HOULE_BINARY) + " " + args + " > " +
                              file.string() + "; }");
  };
  for (const char* name : {"dam_break_2d", "dam_break_3d"}) {
    const std::string args =
        "check " + (fs::path(HOULE_SOURCE_DIR) / "cases" / (std::string(name) + ".toml")).string() +
        " --set simulation.dx=0.02";
    const fs::path json_file = dir / (std::string(name) + ".json");
    const Result r = json_run(args + " --json", json_file);
    ASSERT_EQ(r.code, 0) << r.output;
    const auto j = nlohmann::json::parse(read(json_file));
    EXPECT_EQ(j["format"], 1);
    EXPECT_EQ(j["valid"], true);
    EXPECT_EQ(j["dimension"], name == std::string("dam_break_2d") ? 2 : 3);
    EXPECT_EQ(j["dx"].get<double>(), 0.02);
    EXPECT_EQ(j["support_radius"].get<double>(), 3 * j["eps"].get<double>());
    const double dt = j["initial_dt"].get<double>();
    ASSERT_GT(dt, 0.0);
    EXPECT_EQ(j["steps"].get<long long>(),
              static_cast<long long>(std::ceil(j["t_end"].get<double>() / dt)));
    EXPECT_TRUE(j["warnings"].is_array());
    for (const char* key : {"case", "fluid_particles", "ghost_particles", "c0", "water_depth",
                            "neighbours_per_particle", "threads", "estimated_seconds"})
      EXPECT_TRUE(j.contains(key)) << key;
    const Result text = run(args);
    ASSERT_EQ(text.code, 0) << text.output;
    const auto has = [&](const std::string& s) {
      EXPECT_NE(text.output.find(s), std::string::npos) << s << " in\n" << text.output;
    };
    has(fmt::format("fluid particles   {}\n", j["fluid_particles"].get<std::size_t>()));
    has(fmt::format("ghost particles   {} ", j["ghost_particles"].get<std::size_t>()));
    has(fmt::format("dx = {} m, eps = {:.6g} m", j["dx"].get<double>(), j["eps"].get<double>()));
    has(fmt::format("initial dt = {:.3e} s, about {} steps", dt, j["steps"].get<long long>()));
  }
  const fs::path bad = dir / "bad.toml";
  std::ofstream(bad) << "[simulation]\ndimension = 2\ndx = -0.01\nt_end = 1\n"
                        "[[fluid]]\nmin = [0, 0]\nmax = [1, 1]\n";
  const Result e = json_run("check " + bad.string() + " --json", dir / "bad.json");
  EXPECT_EQ(e.code, 2);
  EXPECT_NE(e.output.find("bad.toml:3"), std::string::npos) << e.output;
  EXPECT_EQ(read(dir / "bad.json"), "") << "nothing on stdout for a bad case";
}

// `houle validate` finds the Python tools (docs/running.md, "Python tools"): --tools, then
// HOULE_TOOLS, then PREFIX/share/houle/python of an install; a folder without the package, or
// none found, is exit 2 with a message naming where it looked. A fake driver prints what it got.
TEST(Cli, ValidateFindsItsToolsAndNamesWhereItLooked) {
  const fs::path dir = temp_dir("validate_tools");
  const fs::path tools = dir / "tools";
  fs::create_directories(tools / "houle_tools" / "validation");
  std::ofstream(tools / "houle_tools" / "__init__.py") << "";
  std::ofstream(tools / "houle_tools" / "validation" / "__init__.py") << "";
  std::ofstream(tools / "houle_tools" / "validation" / "echo_args.py")
      << "import sys\nimport houle_tools\nprint('driver', houle_tools.__file__, sys.argv[1:])\n";
  const std::string self = fs::canonical(HOULE_BINARY).string();
  const std::string expected_args = "['--houle', '" + self + "', 'a', '--quick']";

  const Result opt = run("validate --tools " + tools.string() + " echo-args a --quick");
  ASSERT_EQ(opt.code, 0) << opt.output;
  EXPECT_NE(opt.output.find("driver " + (tools / "houle_tools" / "__init__.py").string()),
            std::string::npos)
      << opt.output;
  EXPECT_NE(opt.output.find(expected_args), std::string::npos) << opt.output;

  const Result env = houle::test::shell("HOULE_TOOLS=" + tools.string() + " " + HOULE_BINARY +
                                        " validate echo-args a --quick");
  ASSERT_EQ(env.code, 0) << env.output;
  EXPECT_NE(env.output.find(expected_args), std::string::npos) << env.output;

  const Result unknown = run("validate --tools " + tools.string() + " no-such");
  EXPECT_EQ(unknown.code, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("no validation named 'no-such'"), std::string::npos)
      << unknown.output;
  EXPECT_NE(unknown.output.find("known: echo-args)"), std::string::npos) << unknown.output;

  for (const std::string& bad : {std::string("--tools ") + (dir / "nowhere").string() + " ",
                                 std::string("--tools ") + dir.string() + " "}) {
    const Result r = run("validate " + bad + "echo-args");
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("no houle_tools/validation/ there"), std::string::npos) << r.output;
  }
  const Result bad_env = houle::test::shell("HOULE_TOOLS=" + (dir / "nowhere").string() + " " +
                                            HOULE_BINARY + " validate echo-args");
  EXPECT_EQ(bad_env.code, 2) << bad_env.output;
  EXPECT_NE(bad_env.output.find("HOULE_TOOLS = " + (dir / "nowhere").string()), std::string::npos)
      << bad_env.output;

  // An install: PREFIX/bin/houle finds PREFIX/share/houle/python with no option or variable.
  const fs::path prefix = dir / "prefix";
  fs::create_directories(prefix / "bin");
  fs::create_directories(prefix / "share" / "houle");
  fs::copy_file(HOULE_BINARY, prefix / "bin" / "houle");
  fs::permissions(prefix / "bin" / "houle", fs::perms::owner_all);
  fs::rename(tools, prefix / "share" / "houle" / "python");
  const Result installed = houle::test::shell(
      "env -u HOULE_TOOLS " + (prefix / "bin" / "houle").string() + " validate echo-args b");
  ASSERT_EQ(installed.code, 0) << installed.output;
  EXPECT_NE(installed.output.find("'--houle', '" + (prefix / "bin" / "houle").string() + "', 'b'"),
            std::string::npos)
      << installed.output;
  // Nothing there: the error names the places looked in.
  fs::remove_all(prefix / "share");
  const Result none = houle::test::shell(
      "env -u HOULE_TOOLS " + (prefix / "bin" / "houle").string() + " validate echo-args");
  EXPECT_EQ(none.code, 2) << none.output;
  EXPECT_NE(none.output.find("cannot find the Python tools"), std::string::npos) << none.output;
  EXPECT_NE(none.output.find((prefix / "share" / "houle" / "python").string()), std::string::npos)
      << none.output;
  EXPECT_NE(none.output.find((prefix / "bin" / "python").string()), std::string::npos)
      << none.output;
}

} // namespace
