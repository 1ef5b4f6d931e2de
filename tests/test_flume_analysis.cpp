// The wave-flume analysis (src/waves/flume_analysis.hpp) on synthetic gauges.csv files: known
// incident and reflected waves, a ramp and a wave front travelling at the group velocity, and
// the readers of gauges.csv and used-parameters.toml.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <sys/wait.h>
#include <vector>

#include "waves/dispersion.hpp"
#include "waves/flume_analysis.hpp"

using namespace houle::waves;
namespace fs = std::filesystem;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kH = 0.305, kA = 0.02;

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("houle_flume_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A synthetic flume: paddle at 0, gauges every L/8 from L/2, damping zone from x_d, end wall
// x_e. The incident wave is a_I cos(k' x - omega t) (k' = k_true) at full amplitude once the
// ramp end has reached the gauge, zero before its front; the reflected wave a_R cos(k' x + omega
// t + phi_R) is switched on at the gauge from `t_reflect_on(x)`.
struct Flume {
  double f = 1.5, T = 1.0 / 1.5, omega = 2 * kPi * 1.5;
  double k_true = 0.0;  // the wave number in the signals (differs from linear on purpose)
  double a_i = kA, a_r = 0.0, phi_r = 0.7;
  double decay = 0.0;   // 1/m
  double L = linear_wavelength(1.0 / 1.5, kH);
  double xd = 3.5 * L, xe = 4.5 * L;
  double ramp = 2.0;    // periods
  double cg = linear_group_velocity(2 * kPi / L, kH);
  double t_end = 20.0;
  double dt = 0.01;
  std::vector<double> x;
  bool zero_before_front = true;

  double envelope(double t) const { // ramp of the paddle, in paddle time
    const double tau = std::clamp(t / (ramp * T), 0.0, 1.0);
    return tau * tau * tau * (10 - 15 * tau + 6 * tau * tau);
  }
  double eta(double xg, double t) const {
    const double ei = zero_before_front ? envelope(t - xg / cg) : 1.0;
    const double er = zero_before_front ? envelope(t - (2 * xe - xg) / cg) : 1.0;
    return kH + ei * a_i * std::exp(-decay * xg) * std::cos(k_true * xg - omega * t) +
           er * a_r * std::cos(k_true * xg + omega * t + phi_r);
  }
  void write(const fs::path& dir, bool with_layout = true) const {
    std::ofstream csv(dir / "gauges.csv");
    csv << "time";
    for (std::size_t g = 0; g < x.size(); ++g) csv << fmt::format(",g{:02}", g + 1);
    csv << "\n";
    const int n = static_cast<int>(std::round(t_end / dt));
    for (int i = 0; i <= n; ++i) {
      const double t = i * dt;
      csv << fmt::format("{}", t);
      for (const double xg : x) csv << fmt::format(",{}", eta(xg, t));
      csv << "\n";
    }
    if (!with_layout) return;
    std::ofstream toml(dir / "used-parameters.toml");
    toml << "[simulation]\ngravity = [0.0, -9.81]\n\n";
    toml << "[[wall]]\nname = \"bottom\"\npoint = [0.0, 0.0]\nnormal = [0.0, 1.0]\n"
            "[wall.motion]\ntype = \"fixed\"\n\n";
    toml << fmt::format("[[wall]]\nname = \"paddle\"\npoint = [0.0, 0.0]\nnormal = [1.0, 0.0]\n"
                        "[wall.motion]\ntype = \"piston_regular\"\namplitude = {}\nperiod = {}\n"
                        "ramp_periods = {}\n\n", a_i, T, ramp);
    toml << fmt::format("[[wall]]\nname = \"end\"\npoint = [{}, 0.0]\nnormal = [-1.0, 0.0]\n\n", xe);
    toml << fmt::format("[[damping]]\nstart = {}\nlength = {}\n\n", xd, xe - xd);
    for (std::size_t g = 0; g < x.size(); ++g)
      toml << fmt::format("[[gauge]]\nname = \"g{:02}\"\nposition = [{}]\n\n", g + 1, x[g]);
  }
  FlumeAnalysisOptions options() const {
    FlumeAnalysisOptions o;
    o.period = T;
    o.depth = kH;
    o.amplitude = a_i;
    o.ramp_periods = ramp;
    o.damping_start = xd;
    o.end_wall_x = xe;
    return o;
  }
};

Flume make_flume(double k_factor = 1.0) {
  Flume fl;
  fl.k_true = k_factor * 2 * kPi / fl.L;
  for (int i = 0; i < 36; ++i) fl.x.push_back(fl.L / 8 * (i + 1));
  return fl;
}

GaugeRecord load(const fs::path& dir) {
  GaugeRecord r = read_gauges_csv(dir / "gauges.csv");
  const FlumeLayout l = read_flume_layout(dir / "used-parameters.toml");
  for (std::size_t g = 0; g < r.names.size(); ++g) r.x[g] = l.gauge_x[g];
  return r;
}

} // namespace

TEST(FlumeAnalysis, ReadsGaugesAndLayout) {
  const fs::path d = temp_dir("read");
  Flume fl = make_flume();
  fl.x = {0.1, 0.2, 0.3};
  fl.t_end = 0.05;
  fl.write(d);
  const GaugeRecord r = read_gauges_csv(d / "gauges.csv");
  ASSERT_EQ(r.names.size(), 3u);
  EXPECT_EQ(r.names[2], "g03");
  ASSERT_EQ(r.time.size(), 6u);
  EXPECT_DOUBLE_EQ(r.time[5], 0.05);
  const FlumeLayout l = read_flume_layout(d / "used-parameters.toml");
  ASSERT_EQ(l.gauge_x.size(), 3u);
  EXPECT_DOUBLE_EQ(l.gauge_x[1], 0.2);
  EXPECT_DOUBLE_EQ(l.paddle_x, 0.0);
  EXPECT_DOUBLE_EQ(l.ramp_periods, 2.0);
  EXPECT_DOUBLE_EQ(l.damping_start, fl.xd);
  EXPECT_DOUBLE_EQ(l.end_wall_x, fl.xe);
  EXPECT_DOUBLE_EQ(l.gravity, 9.81);
  EXPECT_NEAR(l.paddle_period, fl.T, 1e-15);

  // NaN (dry) values are read; a malformed row names the file and line.
  std::ofstream(d / "bad.csv") << "time,a\n0,0.3\n0.01,nan\n0.02,x\n";
  EXPECT_THROW(read_gauges_csv(d / "bad.csv"), std::runtime_error);
  std::ofstream(d / "nan.csv") << "time,a\n0,0.3\n0.01,nan\n";
  EXPECT_TRUE(std::isnan(read_gauges_csv(d / "nan.csv").eta[0][1]));
  try {
    read_gauges_csv(d / "bad.csv");
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:4"), std::string::npos) << e.what();
  }
}

TEST(FlumeAnalysis, WindowRule) {
  const Flume fl = make_flume();
  const FlumeAnalysisOptions o = fl.options();
  const GaugeWindow w = incident_window(fl.L, o, fl.cg);
  EXPECT_NEAR(w.t_begin, 2 * fl.T + fl.L / fl.cg + fl.T, 1e-12);
  EXPECT_NEAR(w.t_end, (2 * fl.xd - fl.L) / fl.cg, 1e-12);
  const GaugeWindow wr = reflected_window(fl.L, o, fl.cg);
  EXPECT_NEAR(wr.t_begin, 2 * fl.T + (2 * fl.xe - fl.L) / fl.cg + fl.T, 1e-12);
}

// A purely progressive wave whose wave number is 3 % below linear: L_s is recovered by both
// methods to 0.1 %, the amplitude exactly, no reflection in either window, no decay; the ramp
// and the front are excluded by the window rule (with the front included the fits would be off).
TEST(FlumeAnalysis, ProgressiveWaveWithFront) {
  const fs::path d = temp_dir("progressive");
  const Flume fl = make_flume(1.0 / 1.03);
  fl.write(d);
  const FlumeAnalysis a = analyze_flume(load(d), fl.options());
  EXPECT_NEAR(a.L_linear, fl.L, 1e-12);
  EXPECT_GE(a.used_gauges, 10u);
  const double L_true = 2 * kPi / fl.k_true;
  EXPECT_NEAR(a.L_s / L_true, 1.0, 1e-6);
  EXPECT_NEAR(a.crossings.mean / L_true, 1.0, 2e-3);
  EXPECT_GT(a.crossings.profiles, 20u);
  for (const auto& g : a.gauges) {
    if (!g.incident_fit) continue;
    EXPECT_NEAR(g.incident_fit->amplitude, kA, 1e-6) << g.name;
    EXPECT_NEAR(g.incident_fit->mean, kH, 1e-6) << g.name;
    EXPECT_GE(g.x, 2 * kH);
    EXPECT_LT(g.x, fl.xd);
  }
  ASSERT_TRUE(a.decay);
  EXPECT_NEAR(a.decay->rate, 0.0, 1e-5);
  ASSERT_TRUE(a.reflection_incident && a.reflection_incident->mansard_funke);
  EXPECT_LT(a.reflection_incident->mansard_funke->K_r, 1e-4);
  ASSERT_TRUE(a.reflection_reflected && a.reflection_reflected->mansard_funke);
  EXPECT_LT(a.reflection_reflected->mansard_funke->K_r, 1e-4);
  EXPECT_GT(a.reflection_reflected->goda_suzuki_pairs, 0u);
  EXPECT_LT(a.reflection_reflected->goda_suzuki_max, 1e-4);

  // The JSON holds the table's numbers.
  const auto j = nlohmann::json::parse(flume_analysis_json(a));
  EXPECT_NEAR(j["wavelength"]["L_s"].get<double>(), a.L_s, 1e-12);
  EXPECT_NEAR(j["theory"]["L_t"].get<double>(), fl.L, 1e-12);
  EXPECT_NEAR(j["wavelength"]["rel_error_linear"].get<double>(), L_true / fl.L - 1, 1e-6);
  EXPECT_EQ(j["gauges"].size(), fl.x.size());
}

// A reflected wave of 10 % appears once it has come back from the end wall: K_r = 0.1 in the
// reflected window by both methods; the pre-reflection window does not see it.
TEST(FlumeAnalysis, ReflectedWaveIsMeasuredInTheReflectedWindow) {
  const fs::path d = temp_dir("reflected");
  Flume fl = make_flume();
  fl.a_r = 0.1 * kA;
  fl.t_end = 24.0;
  fl.write(d);
  const FlumeAnalysis a = analyze_flume(load(d), fl.options());
  ASSERT_TRUE(a.reflection_reflected && a.reflection_reflected->mansard_funke);
  EXPECT_GE(a.reflection_reflected->gauges.size(), 3u);
  EXPECT_NEAR(a.reflection_reflected->mansard_funke->K_r, 0.1, 1e-4);
  EXPECT_NEAR(a.reflection_reflected->goda_suzuki_median, 0.1, 1e-4);
  ASSERT_TRUE(a.reflection_incident && a.reflection_incident->mansard_funke);
  EXPECT_LT(a.reflection_incident->mansard_funke->K_r, 1e-4);
  EXPECT_NEAR(a.L_s / fl.L, 1.0, 1e-6);
}

// Decay along the flume is measured; a record too short for the reflected window says so.
TEST(FlumeAnalysis, DecayAndShortRecord) {
  const fs::path d = temp_dir("decay");
  Flume fl = make_flume();
  fl.decay = 0.05;
  fl.t_end = 8.0;
  fl.write(d);
  const FlumeAnalysis a = analyze_flume(load(d), fl.options());
  ASSERT_TRUE(a.decay);
  EXPECT_NEAR(a.decay->rate, 0.05, 1e-6);
  EXPECT_FALSE(a.reflection_reflected);
  bool warned = false;
  for (const auto& w : a.warnings) warned = warned || w.find("K_r of the absorber") != std::string::npos;
  EXPECT_TRUE(warned);
}

// Gauges sparser than L/8 give no crossing wavelength (and say why), but a phase-slope one.
TEST(FlumeAnalysis, SparseGaugesNoCrossings) {
  const fs::path d = temp_dir("sparse");
  Flume fl = make_flume();
  fl.x.clear();
  for (int i = 0; i < 12; ++i) fl.x.push_back(fl.L / 4 * (i + 2));
  fl.write(d);
  const FlumeAnalysis a = analyze_flume(load(d), fl.options());
  EXPECT_NEAR(a.L_s / fl.L, 1.0, 1e-6);
  EXPECT_TRUE(std::isnan(a.crossings.mean));
  EXPECT_NE(a.crossings.note.find("L/8"), std::string::npos) << a.crossings.note;
}

TEST(FlumeAnalysis, BadInput) {
  GaugeRecord r;
  r.time = {0, 1, 2};
  r.names = {"a"};
  r.eta = {{0, 0, 0}};
  r.x = {std::nan("")};
  FlumeAnalysisOptions o;
  o.period = 1;
  o.depth = 0.3;
  o.amplitude = 0.01;
  EXPECT_THROW(analyze_flume(r, o), std::invalid_argument); // no position
  r.x = {1.0};
  o.period = 0;
  EXPECT_THROW(analyze_flume(r, o), std::invalid_argument);
}

// `houle analyze-waves` end to end on a synthetic run folder: exit 0 and wave-analysis.json
// with the wavelength; a gauge count that --x-gauges does not match, or no positions, exit 2.
TEST(FlumeAnalysis, AnalyzeWavesCommand) {
  const fs::path d = temp_dir("cli");
  const Flume fl = make_flume(1.0 / 1.02);
  fl.write(d);
  auto run = [](const std::string& args) {
    const std::string cmd = std::string(HOULE_BINARY) + " analyze-waves " + args + " > /dev/null 2>&1";
    const int status = std::system(cmd.c_str());
    return WEXITSTATUS(status);
  };
  ASSERT_EQ(run(d.string() + fmt::format(" --period {} --depth {} --amplitude {}", fl.T, kH, kA)), 0);
  std::ifstream in(d / "wave-analysis.json");
  ASSERT_TRUE(in.good());
  const auto j = nlohmann::json::parse(in);
  EXPECT_NEAR(j["wavelength"]["L_s"].get<double>(), 2 * kPi / fl.k_true, 1e-6);
  EXPECT_TRUE(j["reflection"]["reflected_window"].is_object());
  EXPECT_EQ(run(d.string() + " --period 0.6667 --depth 0.305 --amplitude 0.02 --x-gauges 0.1 0.2"), 2);
  fs::remove(d / "used-parameters.toml");
  EXPECT_EQ(run(d.string() + " --period 0.6667 --depth 0.305 --amplitude 0.02"), 2);
  EXPECT_EQ(run(d.string() + " --depth 0.305 --amplitude 0.02"), 2); // --period missing
}
