// `houle analyze-solitary` and `houle validate` end to end: a synthetic run folder whose crest
// travels at exactly sqrt(g (h + A)) and whose wall gauge peaks at a known height; bad input
// exits with 2.
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <string>
#include <sys/wait.h>

#include "cli_run.hpp"
#include "waves/sech2.hpp"
#include "waves/solitary.hpp"

namespace {

namespace fs = std::filesystem;

using Result = houle::test::CliResult;
using houle::waves::sech2;
Result run(const std::string& args) {
  return houle::test::houle_cli(args);
}

TEST(CliSolitary, AnalyzeSolitaryReadsTheRunAndFindsCelerityAndRunup) {
  const double h = 0.1, A = 0.03, xw = 4.0, R = 0.06;
  const houle::waves::GoringPiston piston(A, h, 9.81);
  const double k = piston.wave().kappa(), c = piston.wave().celerity();
  const double te = 0.2 + 0.5 * piston.duration(); // start_time 0.2 s
  const fs::path dir = fs::temp_directory_path() / "houle_cli_solitary";
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    std::ofstream p(dir / "used-parameters.toml");
    p << "[simulation]\ndx = 0.01\ngravity = [0.0, -9.81]\n"
         "[[wall]]\nname = \"paddle\"\npoint = [0.0, 0.0]\nnormal = [1.0, 0.0]\n"
         "[wall.motion]\ntype = \"piston_solitary\"\nheight = 0.03\ndepth = 0.1\nstart_time = 0.2\n"
         "[[wall]]\nname = \"wall\"\npoint = [4.0, 0.0]\nnormal = [-1.0, 0.0]\n";
    for (int g = 1; g <= 30; ++g)
      p << "[[gauge]]\nname = \"g" << g << "\"\nposition = [" << 0.1 * g << "]\n";
    p << "[[gauge]]\nname = \"wall\"\nposition = [4.0]\n";
    std::ofstream csv(dir / "gauges.csv");
    csv << "time";
    for (int g = 1; g <= 30; ++g)
      csv << ",g" << g;
    csv << ",wall\n";
    csv.precision(12);
    for (int i = 0; i <= 1400; ++i) {
      const double t = 0.005 * i;
      csv << t;
      for (int g = 1; g <= 30; ++g)
        csv << "," << h + A * sech2(k * (0.1 * g - c * (t - te)));
      csv << "," << h + R * sech2(k * (xw - c * (t - te)));
      csv << "\n";
    }
  }
  const Result r = run("analyze-solitary " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream in(dir / "solitary-analysis.json");
  const auto j = nlohmann::json::parse(in);
  // Gauges from 5 h to the last one 3.5 / kappa before the wall: all of g5..g30.
  EXPECT_EQ(j["propagation"]["used_gauges"].get<int>(), 26);
  EXPECT_NEAR(j["propagation"]["celerity_error"].get<double>(), 0.0, 2e-4);
  EXPECT_NEAR(j["propagation"]["amplitude_loss"].get<double>(), 0.0, 2e-3);
  EXPECT_LT(j["propagation"]["profile_rms_max"].get<double>(), 5e-3);
  EXPECT_NEAR(j["runup"]["R"].get<double>(), R, 1e-4);
  EXPECT_NEAR(j["runup"]["su_mirie"].get<double>(), houle::waves::su_mirie_runup(A, h), 1e-12);
  EXPECT_NEAR(j["input"]["emission_time"].get<double>(), te, 1e-12);
  fs::remove_all(dir);
}

TEST(CliSolitary, BadInputExitsWithTwo) {
  const fs::path dir = fs::temp_directory_path() / "houle_cli_solitary_empty";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const Result r = run("analyze-solitary " + dir.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("gauges.csv"), std::string::npos) << r.output;
  const Result v = run("validate no-such-validation");
  EXPECT_EQ(v.code, 2) << v.output;
  EXPECT_NE(v.output.find("solitary"), std::string::npos) << v.output; // lists the known ones
  fs::remove_all(dir);
}

} // namespace
