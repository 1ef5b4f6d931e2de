// Wave-makers as wall motions (src/waves/piston_wavemaker.hpp, src/waves/time_series_motion.hpp)
// and their case-file keys: velocities and accelerations against finite differences of the
// position, Biesel's stroke, the time-series spline and its errors, the parser's checks.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <gtest/gtest.h>
#include <numbers>
#include <string>

#include "io/case_file.hpp"
#include "sim/case_setup.hpp"
#include "waves/dispersion.hpp"
#include "waves/piston_transfer.hpp"
#include "waves/piston_wavemaker.hpp"
#include "waves/time_series_motion.hpp"

namespace houle {
namespace {

namespace fs = std::filesystem;
using waves::PistonFocusedMotion;
using waves::PistonRegularMotion;
using waves::PistonSolitaryMotion;
using waves::TimeSeries;
using waves::TimeSeriesError;
using waves::TimeSeriesMotion;

constexpr double kPi = std::numbers::pi;
constexpr double kDepth = 0.305, kPeriod = 1.0 / 1.5, kHeight = 0.04;

/// Central differences of position and velocity against velocity and acceleration at every t,
/// relative to the motion's scales (s_scale, v_scale, a_scale).
void expect_consistent(const WallMotion& m, const std::vector<double>& times, double h,
                       double tol_v, double tol_a) {
  for (const double t : times) {
    const double v_fd = (m.position(t + h) - m.position(t - h)) / (2.0 * h);
    const double a_fd = (m.velocity(t + h) - m.velocity(t - h)) / (2.0 * h);
    const double a_fd2 = (m.position(t + h) - 2.0 * m.position(t) + m.position(t - h)) / (h * h);
    EXPECT_NEAR(m.velocity(t), v_fd, tol_v) << "t = " << t;
    EXPECT_NEAR(m.acceleration(t), a_fd, tol_a) << "t = " << t;
    EXPECT_NEAR(m.acceleration(t), a_fd2, 10.0 * tol_a) << "t = " << t;
  }
}

std::vector<double> linspace(double a, double b, int n) {
  std::vector<double> t;
  for (int i = 0; i < n; ++i) t.push_back(a + (b - a) * i / (n - 1));
  return t;
}

TEST(SmoothRamp, IsC2WithExactDerivatives) {
  const waves::SmoothRamp r{2.0};
  EXPECT_EQ(r(0.0).r, 0.0);
  EXPECT_EQ(r(-1.0).r, 0.0);
  EXPECT_EQ(r(2.0).r, 1.0);
  EXPECT_EQ(r(5.0).r, 1.0);
  EXPECT_NEAR(r(1.0).r, 0.5, 1e-15);
  const double h = 1e-5;
  for (const double t : linspace(0.01, 1.99, 25)) {
    EXPECT_NEAR(r(t).dr, (r(t + h).r - r(t - h).r) / (2 * h), 1e-8);
    EXPECT_NEAR(r(t).ddr, (r(t + h).dr - r(t - h).dr) / (2 * h), 1e-8);
    EXPECT_GE(r(t).dr, 0.0); // monotone
  }
  // Derivatives vanish at both ends: the paddle acceleration is continuous.
  EXPECT_NEAR(r(1e-9).ddr, 0.0, 1e-7);
  EXPECT_NEAR(r(2.0 - 1e-9).ddr, 0.0, 1e-7);
  EXPECT_NEAR(r(2.0 - 1e-9).dr, 0.0, 1e-12);
}

TEST(PistonRegular, StrokeIsBieselsAndAmplitudeIsHalfStrokeAfterTheRamp) {
  const PistonRegularMotion m(kHeight, kPeriod, kDepth, 3.0);
  const double S = waves::piston_stroke(kHeight, kPeriod, kDepth);
  EXPECT_DOUBLE_EQ(m.stroke(), S);
  // kh = 2.78 for f = 1.5 Hz at h = 0.305 m (scheme.md 5: L = 0.6886 m), H/S from Biesel.
  const double k = waves::linear_wavenumber(2 * kPi / kPeriod, kDepth);
  EXPECT_NEAR(m.wavelength(), 0.6886, 1e-4);
  const double kh = k * kDepth;
  EXPECT_NEAR(kHeight / S, 2 * (std::cosh(2 * kh) - 1) / (std::sinh(2 * kh) + 2 * kh), 1e-12);
  EXPECT_NEAR(S, 0.0206, 5e-4);
  // After the ramp (3 periods) the displacement is (S/2) sin(omega t) exactly; its peak is S/2.
  double peak = 0.0;
  for (const double t : linspace(3 * kPeriod, 5 * kPeriod, 2001)) {
    EXPECT_NEAR(m.position(t), 0.5 * S * std::sin(2 * kPi * t / kPeriod), 1e-15);
    peak = std::max(peak, std::abs(m.position(t)));
  }
  EXPECT_NEAR(peak, 0.5 * S, 1e-6 * S);
  // During the ramp it stays below S/2, and it starts at rest.
  for (const double t : linspace(0.0, 3 * kPeriod, 301)) EXPECT_LE(std::abs(m.position(t)), 0.5 * S);
  EXPECT_EQ(m.position(0.0), 0.0);
  EXPECT_EQ(m.velocity(0.0), 0.0);
  EXPECT_EQ(m.acceleration(0.0), 0.0);
  EXPECT_EQ(m.position(-1.0), 0.0);
}

TEST(PistonRegular, VelocityAndAccelerationMatchFiniteDifferences) {
  const PistonRegularMotion m(kHeight, kPeriod, kDepth, 3.0);
  const double omega = 2 * kPi / kPeriod, s = 0.5 * m.stroke();
  // Across the ramp, its end and the steady part.
  expect_consistent(m, linspace(0.013, 5 * kPeriod, 97), 1e-5, 1e-7 * s * omega,
                    1e-5 * s * omega * omega);
  // The acceleration is continuous at the end of the ramp.
  const double tr = 3 * kPeriod;
  EXPECT_NEAR(m.acceleration(tr - 1e-9), m.acceleration(tr + 1e-9), 1e-6 * s * omega * omega);
  // No ramp: a plain sinusoid.
  const PistonRegularMotion plain(kHeight, kPeriod, kDepth, 0.0);
  EXPECT_NEAR(plain.velocity(0.1), s * omega * std::cos(omega * 0.1), 1e-14);
}

TEST(PistonRegular, RejectsMeaninglessParameters) {
  EXPECT_THROW(PistonRegularMotion(0.0, kPeriod, kDepth, 3), std::invalid_argument);
  EXPECT_THROW(PistonRegularMotion(kHeight, -1, kDepth, 3), std::invalid_argument);
  EXPECT_THROW(PistonRegularMotion(kHeight, kPeriod, 0.0, 3), std::invalid_argument);
  EXPECT_THROW(PistonRegularMotion(kHeight, kPeriod, kDepth, -1), std::invalid_argument);
}

TEST(PistonSolitary, StartsAtZeroAndFollowsGoring) {
  const double A = 0.05, h = 0.3, t0 = 0.4;
  const PistonSolitaryMotion m(A, h, t0);
  const auto& g = m.piston();
  EXPECT_EQ(m.position(0.0), 0.0);
  // Goring's law starts with an exponentially small velocity (solitary.hpp): ~4 e^{-2(3.8 + A/h)}
  // of the peak.
  EXPECT_LT(std::abs(m.velocity(0.0)), 4 * std::exp(-2 * (3.8 + A / h)) * g.wave().celerity() * A / (h + A));
  // The full travel is the stroke S = sqrt(16 A h / 3).
  const double T = g.duration();
  EXPECT_NEAR(m.position(t0 + 2 * T), std::sqrt(16 * A * h / 3), 1e-4 * g.stroke());
  // Peak velocity c A / (h + A) when the crest meets the paddle.
  const double t_peak = t0 + 0.5 * T + 0.5 * g.stroke() / g.wave().celerity();
  EXPECT_NEAR(m.velocity(t_peak), g.wave().celerity() * A / (h + A), 1e-6);
  const double c = g.wave().celerity(), kc = g.wave().kappa() * c;
  expect_consistent(m, linspace(0.0, t0 + T, 81), 1e-5, 1e-7 * c, 1e-5 * c * kc);
  EXPECT_THROW(PistonSolitaryMotion(A, h, -1.0), std::invalid_argument);
}

TEST(PistonFocused, StartsAtZeroAtRestAndRejectsAnEarlyFocus) {
  const std::vector<double> heights{0.02, 0.04, 0.06};
  const PistonFocusedMotion m(heights, 0.3, 6.0, 12.0);
  EXPECT_GE(m.piston().start_time(), 0.0);
  EXPECT_EQ(m.position(0.0), 0.0);
  EXPECT_EQ(m.velocity(0.0), 0.0);
  EXPECT_NEAR(m.position(m.piston().end_time() + 1.0), m.piston().stroke(), 1e-14);
  const double c = std::sqrt(9.81 * 0.36);
  expect_consistent(m, linspace(m.piston().start_time() + 0.05, m.piston().end_time() - 0.05, 61),
                    1e-5, 1e-6 * c, 1e-3 * c);
  try {
    PistonFocusedMotion early(heights, 0.3, 6.0, 1.0);
    FAIL() << "an early focus must be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("focus_time must be at least"), std::string::npos)
        << e.what();
  }
}

// --- time series ---------------------------------------------------------------------------

TEST(TimeSeriesMotion, PassesThroughTheSamplesAndReproducesQuadratics) {
  // Non-uniform times, a quadratic s = 1 + 2 t - 3 t^2: the spline is exact, with v and a.
  TimeSeries q;
  for (const double t : {0.0, 0.1, 0.25, 0.3, 0.55, 0.8, 1.0}) {
    q.time.push_back(t);
    q.value.push_back(1 + 2 * t - 3 * t * t);
  }
  const TimeSeriesMotion m(q);
  for (std::size_t i = 0; i < q.time.size(); ++i) EXPECT_NEAR(m.position(q.time[i]), q.value[i], 1e-15);
  for (const double t : linspace(0.001, 0.999, 57)) {
    EXPECT_NEAR(m.position(t), 1 + 2 * t - 3 * t * t, 1e-13);
    EXPECT_NEAR(m.velocity(t), 2 - 6 * t, 1e-12);
    EXPECT_NEAR(m.acceleration(t), -6.0, 1e-10);
  }
  // Held at rest outside the samples.
  EXPECT_EQ(m.position(-1.0), q.value.front());
  EXPECT_EQ(m.position(5.0), q.value.back());
  EXPECT_EQ(m.velocity(5.0), 0.0);
  EXPECT_EQ(m.acceleration(5.0), 0.0);
  // Two rows: the chord.
  const TimeSeriesMotion line(TimeSeries{{0.0, 2.0}, {0.0, 1.0}});
  EXPECT_DOUBLE_EQ(line.position(0.5), 0.25);
  EXPECT_DOUBLE_EQ(line.velocity(0.5), 0.5);
}

TEST(TimeSeriesMotion, InterpolatesASineAccuratelyWithConsistentDerivatives) {
  TimeSeries s;
  const double T = kPeriod, a = 0.01;
  for (int i = 0; i <= 200; ++i) {
    const double t = i * T / 40.0;
    s.time.push_back(t);
    s.value.push_back(a * std::sin(2 * kPi * t / T));
  }
  const TimeSeriesMotion m(s);
  const double w = 2 * kPi / T;
  for (const double t : linspace(0.2, 3.2, 101)) {
    EXPECT_NEAR(m.position(t), a * std::sin(w * t), 2e-4 * a);
    EXPECT_NEAR(m.velocity(t), a * w * std::cos(w * t), 5e-3 * a * w);
  }
  // Derivatives are those of the interpolant (inside intervals; knots excluded).
  std::vector<double> inside;
  for (int i = 0; i < 60; ++i) inside.push_back((i + 0.37) * T / 40.0);
  expect_consistent(m, inside, 1e-6, 1e-7 * a * w, 1e-5 * a * w * w);
}

std::string series_error(const std::string& text) {
  try {
    waves::parse_time_series(text, "paddle.csv");
  } catch (const TimeSeriesError& e) {
    return e.what();
  }
  return "";
}

TEST(TimeSeriesMotion, ParsesCsvOrBlanksWithCommentsAndHeader) {
  const TimeSeries s = waves::parse_time_series(
      "# paddle signal\ntime,displacement\n0.0, 0.0\n\n0.5 0.01  # comment\n1.0\t0.02\n", "x");
  EXPECT_EQ(s.time, (std::vector<double>{0.0, 0.5, 1.0}));
  EXPECT_EQ(s.value, (std::vector<double>{0.0, 0.01, 0.02}));
}

TEST(TimeSeriesMotion, ErrorsNameTheFileAndLine) {
  EXPECT_NE(series_error("0 0\n1 1\n0.5 2\n").find("paddle.csv:3: times must increase strictly"),
            std::string::npos)
      << series_error("0 0\n1 1\n0.5 2\n");
  EXPECT_NE(series_error("0 0\n0 1\n").find("paddle.csv:2:"), std::string::npos);
  EXPECT_NE(series_error("0 0\n").find("paddle.csv: needs at least 2 rows"), std::string::npos);
  EXPECT_NE(series_error("# nothing\n").find("found 0"), std::string::npos);
  EXPECT_NE(series_error("0 0\n1 x\n").find("paddle.csv:2: expected two numbers"),
            std::string::npos);
  EXPECT_NE(series_error("0 0 0\n1 1\n").find("paddle.csv:1: expected two numbers"),
            std::string::npos);
  EXPECT_NE(series_error("0 0\n1 nan\n").find("paddle.csv:2: values must be finite"),
            std::string::npos);
  try {
    waves::read_time_series("/nonexistent/paddle.csv");
    FAIL();
  } catch (const TimeSeriesError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/paddle.csv: no such file"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(TimeSeriesMotion(TimeSeries{{0.0, 0.0}, {1.0, 2.0}}), TimeSeriesError);
}

// --- case file -----------------------------------------------------------------------------

const std::string kFlume = R"([simulation]
dx = 0.025
t_end = 1.0

[[fluid]]
min = [0.0, 0.0]
max = [2.75, 0.305]

[[wall]]
name = "bottom"
point = [0.0, 0.0]
normal = [0.0, 1.0]

[[wall]]
name = "paddle"
point = [0.0, 0.0]
normal = [1.0, 0.0]

[wall.motion]
MOTION

[[wall]]
name = "end"
point = [2.75, 0.0]
normal = [-1.0, 0.0]
)";

std::string flume(const std::string& motion) {
  std::string s = kFlume;
  s.replace(s.find("MOTION"), 6, motion);
  return s;
}

std::string case_error(const std::string& text, const std::string& source = "flume.toml") {
  try {
    parse_case(text, source);
  } catch (const CaseError& e) {
    return e.what();
  }
  return "";
}

void expect_case_error(const std::string& text, const std::vector<std::string>& parts) {
  const std::string m = case_error(text);
  ASSERT_FALSE(m.empty()) << "no error for\n" << text;
  for (const auto& p : parts) EXPECT_NE(m.find(p), std::string::npos) << "'" << p << "' not in: " << m;
}

TEST(WaveMakerKeys, PistonRegularFromAmplitudeFillsHeightDepthAndRamp) {
  const CaseConfig c =
      parse_case(flume("type = \"piston_regular\"\namplitude = 0.02\nperiod = 0.6666666666666666"),
                 "flume.toml");
  const MotionSpec& m = c.walls[1].motion;
  ASSERT_TRUE(m.height && m.depth);
  EXPECT_DOUBLE_EQ(*m.height, 0.04);
  EXPECT_DOUBLE_EQ(*m.depth, 0.305);
  EXPECT_EQ(m.ramp_periods, 3.0);
  const auto motion = make_motion(m, 9.81);
  const auto* p = dynamic_cast<const PistonRegularMotion*>(motion.get());
  ASSERT_NE(p, nullptr);
  EXPECT_DOUBLE_EQ(p->stroke(), waves::piston_stroke(0.04, 0.6666666666666666, 0.305));
  // The same from height, with an explicit depth and ramp; both forms agree when consistent.
  const CaseConfig h = parse_case(
      flume("type = \"piston_regular\"\nheight = 0.04\nperiod = 0.5\ndepth = 0.3\nramp_periods = 1"),
      "flume.toml");
  EXPECT_DOUBLE_EQ(h.walls[1].motion.amplitude, 0.02);
  EXPECT_EQ(h.walls[1].motion.ramp_periods, 1.0);
  EXPECT_NO_THROW(parse_case(
      flume("type = \"piston_regular\"\nheight = 0.04\namplitude = 0.02"), "flume.toml"));
  // The sinusoidal default ramp is still 0.
  EXPECT_EQ(parse_case(flume("type = \"sinusoidal\"\namplitude = 0.01"), "f.toml")
                .walls[1].motion.ramp_periods,
            0.0);
}

TEST(WaveMakerKeys, RoundTripThroughToToml) {
  for (const std::string motion :
       {"type = \"piston_regular\"\namplitude = 0.02\nperiod = 0.6666666666666666",
        "type = \"piston_solitary\"\nheight = 0.05\nstart_time = 0.2",
        "type = \"piston_focused\"\nheights = [0.02, 0.04]\nfocus_distance = 2.0\nfocus_time = 6.0"}) {
    const CaseConfig a = parse_case(flume(motion), "flume.toml");
    const std::string written = to_toml(a);
    const CaseConfig b = parse_case(written, "used.toml");
    const std::string again = to_toml(b);
    EXPECT_EQ(again.substr(again.find('\n')), written.substr(written.find('\n'))) << motion;
    EXPECT_EQ(written.find("file = "), std::string::npos) << "an unset file is not written";
    EXPECT_EQ(a.walls[1].motion.height, b.walls[1].motion.height);
    EXPECT_EQ(a.walls[1].motion.heights, b.walls[1].motion.heights);
    EXPECT_EQ(a.walls[1].motion.depth, b.walls[1].motion.depth);
  }
}

TEST(WaveMakerKeys, RejectsMissingConflictingAndForeignKeys) {
  expect_case_error(flume("type = \"piston_regular\"\nperiod = 0.5"),
                    {"flume.toml:", "[[wall]] #1 [motion] height", "missing", "amplitude = H/2"});
  expect_case_error(flume("type = \"piston_regular\"\nheight = 0.04\namplitude = 0.03"),
                    {"[[wall]] #1 [motion] amplitude = 0.03", "conflicts with height"});
  expect_case_error(flume("type = \"piston_regular\"\namplitude = 0.02\nheights = [0.1]"),
                    {"[[wall]] #1 [motion] heights = [0.1]", "not a key of type \"piston_regular\"",
                     "height, amplitude, period, depth, ramp_periods"});
  expect_case_error(flume("type = \"piston_regular\"\nheight = -0.04"),
                    {"height = -0.04", "must be > 0"});
  expect_case_error(flume("type = \"piston_solitary\"\ndepth = 0.3"),
                    {"[motion] height", "missing", "solitary wave height"});
  expect_case_error(flume("type = \"piston_solitary\"\nheight = 0.3"), {"A/h = 0.984", "breaks"});
  expect_case_error(flume("type = \"piston_solitary\"\nheight = 0.03\nperiod = 2.0\namplitude = 0.1"),
                    {"amplitude", "not a key of type \"piston_solitary\""});
  expect_case_error(flume("type = \"sinusoidal\"\namplitude = 0.01\nstart_time = 1.0"),
                    {"start_time = 1", "not a key of type \"sinusoidal\""});
  expect_case_error(flume("type = \"piston_focused\"\nheights = [0.02, 0.04]\nfocus_distance = 2.0"),
                    {"focus_time", "missing"});
  expect_case_error(flume("type = \"piston_focused\"\nheights = []\nfocus_distance = 2.0\nfocus_time = 5"),
                    {"heights = []", "non-empty array of numbers"});
  expect_case_error(
      flume("type = \"piston_focused\"\nheights = [0.02, -0.04]\nfocus_distance = 2\nfocus_time = 5"),
      {"heights = [0.02, -0.04]", "every entry must be > 0", "-0.04 is not"});
  expect_case_error(
      flume("type = \"piston_focused\"\nheights = [0.02, 0.04]\nfocus_distance = 6\nfocus_time = 1"),
      {"[[wall]] #1 [motion] focus_time = 1", "focus_time must be at least"});
  expect_case_error(flume("type = \"piston_wave\""), {"must be one of", "\"piston_regular\""});
  // A paddle no fluid reaches needs its depth.
  std::string far = flume("type = \"piston_regular\"\namplitude = 0.02");
  const std::string paddle = "point = [0.0, 0.0]\nnormal = [1.0, 0.0]";
  far.replace(far.find(paddle), paddle.size(), "point = [-1.0, 0.0]\nnormal = [1.0, 0.0]");
  expect_case_error(far, {"[motion] depth", "missing", "no [[fluid]] block reaches"});
}

struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name) : path(fs::temp_directory_path() / name) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name) << text;
  }
};

TEST(WaveMakerKeys, TimeSeriesFileIsRelativeToTheCaseFolder) {
  const TempDir dir("houle_wavemakers_series");
  fs::create_directories(dir.path / "signals");
  dir.write("signals/paddle.csv", "time,displacement\n0,0\n0.5,0.01\n1.0,0.0\n");
  dir.write("flume.toml", flume("type = \"time_series\"\nfile = \"signals/paddle.csv\""));
  const CaseConfig c = load_case(dir.path / "flume.toml");
  const MotionSpec& m = c.walls[1].motion;
  EXPECT_EQ(m.series_time, (std::vector<double>{0.0, 0.5, 1.0}));
  EXPECT_TRUE(fs::path(m.file).is_absolute());
  EXPECT_EQ(fs::path(m.file), (dir.path / "signals" / "paddle.csv").lexically_normal());
  const auto motion = make_motion(m);
  EXPECT_DOUBLE_EQ(motion->position(0.5), 0.01);
  // used-parameters.toml (to_toml) reads back from anywhere: the path is absolute.
  EXPECT_EQ(parse_case(to_toml(c), "/elsewhere/used.toml").walls[1].motion.series_time,
            m.series_time);

  // Errors: the case file and line, the key, then the series file and its line.
  dir.write("bad.csv", "0 0\n1 1\n0.5 2\n");
  dir.write("bad.toml", flume("type = \"time_series\"\nfile = \"bad.csv\""));
  try {
    load_case(dir.path / "bad.toml");
    FAIL();
  } catch (const CaseError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("bad.toml:"), std::string::npos) << w;
    EXPECT_NE(w.find("[[wall]] #1 [motion] file = \"bad.csv\""), std::string::npos) << w;
    EXPECT_NE(w.find("bad.csv:3: times must increase strictly"), std::string::npos) << w;
  }
  dir.write("missing.toml", flume("type = \"time_series\"\nfile = \"nope.csv\""));
  try {
    load_case(dir.path / "missing.toml");
    FAIL();
  } catch (const CaseError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("file = \"nope.csv\""), std::string::npos) << w;
    EXPECT_NE(w.find("nope.csv: no such file"), std::string::npos) << w;
  }
  dir.write("one.csv", "0 0\n");
  dir.write("one.toml", flume("type = \"time_series\"\nfile = \"one.csv\""));
  EXPECT_THROW(load_case(dir.path / "one.toml"), CaseError);
  expect_case_error(flume("type = \"time_series\""), {"[motion] file", "missing"});
}

} // namespace
} // namespace houle
