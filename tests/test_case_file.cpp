// The case-file parser: good cases with their defaults, one test per class of error (each
// checking that the message names the file, the line and the key), overrides, warnings, the
// used-parameters round trip and the generated documentation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "core/fluid_lattice.hpp"
#include "io/case_file.hpp"
#include "io/case_schema.hpp"

namespace houle {
namespace {

// The dam break of docs/case-file.md, in short.
const std::string dam_break = R"([simulation]
dx = 0.01
t_end = 1.0

[[fluid]]
min = [0.0, 0.0]
max = [0.6, 0.3]

[[wall]]
name = "bottom"
point = [0.0, 0.0]
normal = [0.0, 2.0]

[[wall]]
point = [0.0, 0.0]
normal = [1.0, 0.0]

[[wall]]
name = "right"
point = [1.61, 0.0]
normal = [-1.0, 0.0]

[[probe]]
point = [1.61, 0.003]

[[gauge]]
name = "H1"
position = [0.3]
)";

const std::string still_tank_3d = R"([simulation]
dimension = 3
dx = 0.02
t_end = 0.5
c0 = 20

[scheme]
density_diffusion = "none"

[[fluid]]
min = [0, 0, 0]
max = [0.4, 0.2, 0.2]
velocity = [0.1, 0, 0]

[[wall]]
point = [0, 0, 0]
normal = [0, 0, 1]

[[gauge]]
position = [0.2, 0.1]
)";

/// 1-based line of the first line of `text` containing `needle`.
int line_of(const std::string& text, const std::string& needle) {
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.find(needle) != std::string::npos) {
      return n;
    }
  }
  ADD_FAILURE() << "no line contains " << needle;
  return 0;
}

/// 1-based line of the `n`-th (from 1) line of `text` containing `needle`.
int nth_line_of(const std::string& text, const std::string& needle, int n) {
  std::istringstream in(text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.find(needle) != std::string::npos && --n == 0) {
      return number;
    }
  }
  ADD_FAILURE() << "too few lines contain " << needle;
  return 0;
}

/// Replaces the first occurrence of `from` in `text`.
std::string with(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    parse_case(text, "case.toml", overrides);
  } catch (const CaseError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return {};
}

/// Asserts the message names the file and line and contains every fragment.
void expect_message(const std::string& message, int line,
                    const std::vector<std::string>& fragments) {
  const std::string location = line > 0 ? "case.toml:" + std::to_string(line) + ":" : "case.toml";
  EXPECT_EQ(message.rfind(location, 0), 0U) << "expected " << location << " in: " << message;
  for (const auto& f : fragments) {
    EXPECT_NE(message.find(f), std::string::npos) << "expected '" << f << "' in: " << message;
  }
}

/// Parses `text`, expecting an error at the line of `line_needle` containing `fragments`.
void expect_error(const std::string& text, const std::string& line_needle,
                  const std::vector<std::string>& fragments) {
  expect_message(error_of(text), line_of(text, line_needle), fragments);
}

TEST(CaseFile, Good2DCaseFillsDefaults) {
  const CaseConfig c = parse_case(dam_break, "dam.toml");
  EXPECT_EQ(c.source, "dam.toml");
  EXPECT_EQ(c.simulation.dimension, 2);
  EXPECT_DOUBLE_EQ(c.simulation.dx, 0.01);
  EXPECT_DOUBLE_EQ(c.simulation.eps_over_dx, 1.33);
  EXPECT_DOUBLE_EQ(c.simulation.rho0, 1000.0);
  EXPECT_EQ(c.simulation.gravity, (std::vector<double>{0.0, -9.81}));
  ASSERT_TRUE(c.simulation.c0.has_value());
  EXPECT_NEAR(*c.simulation.c0, 10.0 * std::sqrt(9.81 * 0.3), 1e-12);
  EXPECT_EQ(c.simulation.integrator, "rk3");
  EXPECT_FALSE(c.simulation.dt_max.has_value());
  EXPECT_EQ(c.scheme.density_diffusion, "rusanov");
  EXPECT_TRUE(c.scheme.ghost_hydrostatic);
  EXPECT_TRUE(c.domain.min.empty());
  EXPECT_EQ(c.output.dir, "out");
  EXPECT_DOUBLE_EQ(c.output.interval, 0.05);
  EXPECT_DOUBLE_EQ(c.output.probe_interval, 0.005);
  EXPECT_DOUBLE_EQ(c.output.gauge_interval, 0.005);
  EXPECT_DOUBLE_EQ(c.output.diagnostics_interval, 0.005);
  EXPECT_EQ(c.output.fields,
            (std::vector<std::string>{"velocity", "density", "pressure", "mass", "id"}));
  ASSERT_EQ(c.fluids.size(), 1U);
  EXPECT_EQ(c.fluids[0].type, "box");
  EXPECT_EQ(c.fluids[0].velocity, (std::vector<double>{0.0, 0.0}));
  EXPECT_TRUE(c.fluids[0].hydrostatic);
  EXPECT_EQ(c.fluids[0].line, line_of(dam_break, "[[fluid]]"));
  ASSERT_EQ(c.walls.size(), 3U);
  EXPECT_EQ(c.walls[0].name, "bottom");
  EXPECT_EQ(c.walls[1].name, "wall1");
  EXPECT_EQ(c.walls[0].normal, (std::vector<double>{0.0, 1.0})); // normalised
  EXPECT_EQ(c.walls[2].motion.type, "fixed");
  EXPECT_EQ(c.walls[2].motion.direction, (std::vector<double>{-1.0, 0.0}));
  EXPECT_EQ(c.walls[2].line, line_of(dam_break, "name = \"right\"") - 1);
  ASSERT_EQ(c.probes.size(), 1U);
  EXPECT_EQ(c.probes[0].name, "probe0");
  ASSERT_EQ(c.gauges.size(), 1U);
  EXPECT_EQ(c.gauges[0].position, (std::vector<double>{0.3}));
  EXPECT_TRUE(case_warnings(c).empty()) << case_warnings(c).front();
}

TEST(CaseFile, Good3DCase) {
  const CaseConfig c = parse_case(still_tank_3d, "tank.toml");
  EXPECT_EQ(c.simulation.dimension, 3);
  EXPECT_EQ(c.simulation.gravity, (std::vector<double>{0.0, 0.0, -9.81}));
  EXPECT_DOUBLE_EQ(*c.simulation.c0, 20.0); // integer accepted for a float
  EXPECT_EQ(c.scheme.density_diffusion, "none");
  EXPECT_EQ(c.fluids[0].max, (std::vector<double>{0.4, 0.2, 0.2}));
  EXPECT_EQ(c.walls[0].name, "wall0");
  EXPECT_EQ(c.walls[0].motion.direction, (std::vector<double>{0.0, 0.0, 1.0}));
  EXPECT_EQ(c.gauges[0].name, "gauge0");
  EXPECT_EQ(c.gauges[0].position, (std::vector<double>{0.2, 0.1}));
}

TEST(CaseFile, PolygonBlock) {
  const std::string text = R"([simulation]
dx = 0.1
t_end = 1
[[fluid]]
type = "polygon"
vertices = [[0, 0], [2, 0], [0, 1]]
[[wall]]
point = [0, 0]
normal = [0, 1]
)";
  const CaseConfig c = parse_case(text, "case.toml");
  EXPECT_EQ(c.fluids[0].vertices.size(), 3U);
  EXPECT_TRUE(c.fluids[0].min.empty());
}

// A 45 deg right triangle whose hypotenuse x + z = 1 runs through the lattice's diagonal points
// (x, z) = ((i + 1/2) dx, (j + 1/2) dx) with i + j + 1 = n: those points lie on an edge, and they
// are outside on every scaling of the same triangle (before the edge tolerance, the crossing test
// kept some of them by the last bit: the triangular jet at 45 deg,
// docs/validation/triangular-jet.md). The count is the exact number of points strictly inside: n (n
// - 1) / 2 for n = 1 / dx.
TEST(CaseFile, PolygonLatticePointsOnAnEdgeAreOutsideWhateverTheRounding) {
  for (const double scale : {1.0, 0.1, 1.0 + 1e-13, 0.3, 7.0}) {
    const int n = 20;
    const double dx = scale / n;
    houle::FluidSpec f;
    f.type = "polygon";
    f.vertices = {{0.0, 0.0}, {scale, 0.0}, {0.0, scale}};
    long count = 0;
    houle::for_each_lattice_point(f, 2, dx, [&](const std::vector<double>& x) {
      ++count;
      EXPECT_GT(scale - x[0] - x[1], 0.5 * dx)
          << "a point on or beyond the hypotenuse, scale " << scale;
    });
    EXPECT_EQ(count, n * (n - 1) / 2) << "scale " << scale;
  }
}

// A probe or a gauge where no fluid can ever be (behind a fixed wall, outside the [domain]) is an
// error naming its table's line, not a series of zeros or NaN.
TEST(CaseFile, ProbesAndGaugesWhereNoFluidCanBeAreErrors) {
  expect_error(with(dam_break, "point = [1.61, 0.003]", "point = [50, -3]"), "[[probe]]",
               {"[[probe]] 'probe0': point [50.0, -3.0] is 3 m behind wall 'bottom'"});
  expect_error(with(dam_break, "point = [1.61, 0.003]", "point = [1.7, 0.1]"), "[[probe]]",
               {"behind wall 'right'", "0.09 m"});
  expect_error(with(dam_break, "position = [0.3]", "position = [-7]"), "[[gauge]]",
               {"[[gauge]] 'H1': position [-7.0] is 7 m behind wall 'wall1'"});
  expect_error(dam_break + "[domain]\nmin = [0.0, 0.0]\nmax = [1.0, 1.0]\n", "[[probe]]",
               {"[[probe]] 'probe0': point [1.61, 0.003] is outside the [domain]"});
  // On a wall (the wall probe of the dam break) and on the fluid side: accepted.
  EXPECT_NO_THROW(parse_case(dam_break, "case.toml"));
}

TEST(CaseFile, SchemaDefaultsMatchStructDefaults) {
  // Code that builds a CaseConfig directly must get the documented defaults too.
  const CaseConfig parsed = parse_case(dam_break, "case.toml");
  const SimulationSpec sim;
  EXPECT_EQ(parsed.simulation.eps_over_dx, sim.eps_over_dx);
  EXPECT_EQ(parsed.simulation.rho0, sim.rho0);
  EXPECT_EQ(parsed.simulation.c0_factor, sim.c0_factor);
  EXPECT_EQ(parsed.simulation.cfl, sim.cfl);
  EXPECT_EQ(parsed.simulation.force_factor, sim.force_factor);
  EXPECT_EQ(parsed.simulation.integrator, sim.integrator);
  const SchemeSpec scheme;
  EXPECT_EQ(parsed.scheme.density_diffusion, scheme.density_diffusion);
  EXPECT_EQ(parsed.scheme.eta_flux, scheme.eta_flux);
  EXPECT_EQ(parsed.scheme.flux_jump, scheme.flux_jump);
  EXPECT_EQ(parsed.scheme.ghost_hydrostatic, scheme.ghost_hydrostatic);
  EXPECT_EQ(parsed.scheme.artificial_viscosity, scheme.artificial_viscosity);
  EXPECT_EQ(parsed.output.dir, OutputSpec{}.dir);
  const MotionSpec motion;
  EXPECT_EQ(parsed.walls[0].motion.type, motion.type);
  EXPECT_EQ(parsed.walls[0].motion.period, motion.period);
  EXPECT_EQ(parsed.walls[0].motion.amplitude, motion.amplitude);
  EXPECT_EQ(parsed.walls[0].motion.ramp_periods, motion.ramp_periods);
  EXPECT_EQ(parsed.fluids[0].hydrostatic, FluidSpec{}.hydrostatic);
}

TEST(CaseFile, SyntaxErrorGivesLineAndColumn) {
  const std::string text = with(dam_break, "t_end = 1.0", "t_end = ");
  const std::string m = error_of(text);
  expect_message(m, line_of(text, "t_end"), {"TOML syntax error"});
  EXPECT_NE(m.find("case.toml:3:9:"), std::string::npos) << m;
}

TEST(CaseFile, UnknownKeySuggestsClosest) {
  const std::string text = with(dam_break, "t_end = 1.0", "t_end = 1.0\neps_over_x = 1.2");
  expect_error(text, "eps_over_x", {"unknown key 'eps_over_x'", "did you mean 'eps_over_dx'?"});
  // A key of another table says where it belongs.
  const std::string misplaced = with(dam_break, "[[fluid]]", "[[fluid]]\ngravity = [0, -9.81]");
  expect_error(misplaced, "gravity", {"unknown key 'gravity'", "[simulation]", "valid keys:"});
  // In sub-tables too.
  const std::string motion = with(dam_break, "normal = [-1.0, 0.0]",
                                  "normal = [-1.0, 0.0]\n[wall.motion]\namplitud = 0.1");
  expect_error(motion, "amplitud", {"[[wall]] #2 [motion] amplitud", "did you mean 'amplitude'?"});
}

TEST(CaseFile, UnknownTableAndWrongTableKind) {
  expect_error(dam_break + "[ouptut]\ndir = \"x\"\n", "[ouptut]",
               {"unknown table [ouptut]", "did you mean 'output'?", "valid tables:"});
  expect_error(with(dam_break, "[[fluid]]", "[fluid]"), "[fluid]", {"[[fluid]]"});
  expect_error(dam_break + "[[scheme]]\neta_flux = 1\n", "[[scheme]]", {"write [scheme]"});
  expect_error("dx = 0.01\n" + dam_break, "dx = 0.01",
               {"key 'dx' is outside any table", "[simulation]"});
}

TEST(CaseFile, WrongTypes) {
  expect_error(with(dam_break, "dx = 0.01", "dx = \"0.01\""),
               "dx =", {"[simulation] dx = \"0.01\"", "must be a number, not a string"});
  expect_error(with(dam_break, "max = [0.6, 0.3]", "max = [0.6, 0.3, 0.1]"),
               "max =", {"[[fluid]] #0 max", "must be an array of 2 numbers", "dimension = 2"});
  expect_error(with(dam_break, "position = [0.3]", "position = [0.3, 0.1]"), "position",
               {"[[gauge]] #0 position", "array of 1 number"});
  expect_error(with(still_tank_3d, "dimension = 3", "dimension = 3.0"), "dimension",
               {"[simulation] dimension = 3", "must be an integer, not a float"});
  expect_error(with(dam_break, "[[fluid]]", "[[fluid]]\nhydrostatic = 1"), "hydrostatic",
               {"hydrostatic = 1", "must be true or false"});
  const std::string polygon = R"([simulation]
dx = 0.1
t_end = 1
[[fluid]]
type = "polygon"
vertices = [[0, 0], [2, 0, 1], [0, 1]]
)";
  expect_error(polygon, "vertices", {"[[fluid]] #0 vertices", "array of 2 numbers"});
}

TEST(CaseFile, MissingRequiredKeys) {
  expect_error(with(dam_break, "dx = 0.01\n", ""), "[simulation]",
               {"[simulation]: missing key 'dx'", "particle spacing"});
  expect_error(with(dam_break, "t_end = 1.0\n", ""), "[simulation]", {"missing key 't_end'"});
  expect_message(error_of("[[fluid]]\nmin = [0, 0]\nmax = [1, 1]\n"), 0,
                 {"missing table [simulation]", "dx", "t_end"});
  expect_message(error_of("[simulation]\ndx = 0.01\nt_end = 1\n"), 0,
                 {"no [[fluid]] block", "at least one"});
  const std::string no_max = with(dam_break, "max = [0.6, 0.3]\n", "");
  expect_error(no_max, "[[fluid]]", {"[[fluid]] #0 max", "a box needs min and max"});
  const std::string no_normal = with(dam_break, "normal = [1.0, 0.0]\n", "");
  expect_message(error_of(no_normal), nth_line_of(no_normal, "[[wall]]", 2),
                 {"[[wall]] #1: missing key 'normal'"});
  const std::string two_vertices = R"([simulation]
dx = 0.1
t_end = 1
[[fluid]]
type = "polygon"
vertices = [[0, 0], [2, 0]]
)";
  expect_error(two_vertices, "vertices", {"at least 3 vertices"});
  const std::string polygon_3d =
      with(with(two_vertices, "dx = 0.1", "dimension = 3\ndx = 0.1"), "vertices = [[0, 0], [2, 0]]",
           "vertices = [[0, 0], [2, 0], [0, 1]]");
  expect_error(polygon_3d, "type = \"polygon\"", {"[[fluid]] #0 type", "2D only"});
}

TEST(CaseFile, MeaninglessValues) {
  expect_error(with(dam_break, "dx = 0.01", "dx = -0.01"),
               "dx =", {"[simulation] dx = -0.01: must be > 0 (the particle spacing in metres)"});
  expect_error(with(dam_break, "dx = 0.01", "dx = 0.01\neps_over_dx = 4"), "eps_over_dx",
               {"[simulation] eps_over_dx = 4: must be 0.5 to 3", "neighbours"});
  expect_error(with(dam_break, "t_end = 1.0", "t_end = 0"), "t_end", {"t_end = 0: must be > 0"});
  expect_error(with(dam_break, "t_end = 1.0", "t_end = 1.0\ncfl = 1.5"), "cfl",
               {"[simulation] cfl = 1.5: must be (0, 1]", "unstable"});
  expect_error(with(dam_break, "t_end = 1.0", "t_end = 1.0\ncfl = 0"), "cfl", {"must be (0, 1]"});
  expect_error(with(dam_break, "t_end = 1.0", "t_end = 1.0\nrho0 = 0"), "rho0",
               {"rho0 = 0: must be > 0"});
  expect_error(with(dam_break, "t_end = 1.0", "t_end = 1.0\ndt_max = nan"), "dt_max",
               {"must be a finite number"});
  expect_error(with(dam_break, "normal = [1.0, 0.0]", "normal = [0.0, 0]"), "normal = [0.0, 0]",
               {"[[wall]] #1 normal", "zero vector"});
  expect_error(with(dam_break, "max = [0.6, 0.3]", "max = [0.6, 0.0]"),
               "max =", {"[[fluid]] #0 max = [0.6, 0]", "must exceed min", "component 1"});
  const std::string bowtie = R"([simulation]
dx = 0.1
t_end = 1
[[fluid]]
type = "polygon"
vertices = [[0, 0], [1, 1], [1, 0], [0, 1]]
)";
  expect_error(bowtie, "vertices", {"[[fluid]] #0 vertices", "intersects itself"});
  expect_error(with(bowtie, "[[0, 0], [1, 1], [1, 0], [0, 1]]", "[[0, 0], [1, 1], [2, 2]]"),
               "vertices", {"zero area"});
}

TEST(CaseFile, BlockBehindWall) {
  const std::string text = with(dam_break, "point = [1.61, 0.0]", "point = [0.5, 0.0]");
  const std::string m = error_of(text);
  expect_message(m, line_of(text, "[[fluid]]"),
                 {"[[fluid]] #0", "behind wall 'right' (line " +
                                      std::to_string(line_of(text, "name = \"right\"") - 1) + ")"});
  // A polygon poking through the bottom.
  const std::string polygon = R"([simulation]
dx = 0.1
t_end = 1
[[wall]]
name = "floor"
point = [0, 0.5]
normal = [0, 1]
[[fluid]]
type = "polygon"
vertices = [[0, 0], [2, 0], [0, 1]]
)";
  expect_error(polygon, "[[fluid]]", {"behind wall 'floor' (line 4)"});
}

TEST(CaseFile, OverlappingBlocks) {
  const std::string text =
      with(dam_break, "[[wall]]", "[[fluid]]\nmin = [0.5, 0.0]\nmax = [1.0, 0.1]\n\n[[wall]]");
  const std::string m = error_of(text);
  expect_message(m, line_of(text, "min = [0.5") - 1,
                 {"[[fluid]] #1 overlaps [[fluid]] #0 (line 5)"});
  // Touching blocks are fine.
  EXPECT_NO_THROW(parse_case(with(text, "min = [0.5, 0.0]", "min = [0.6, 0.0]"), "case.toml"));
}

TEST(CaseFile, SoundSpeedTooSmall) {
  expect_error(with(dam_break, "t_end = 1.0", "t_end = 1.0\nc0 = 4"), "c0 = 4",
               {"[simulation] c0 = 4", "far too small", "3 sqrt(g H)", "(u/c0)^2"});
  expect_error(with(dam_break, "t_end = 1.0", "t_end = 1.0\nc0_factor = 2"), "c0_factor",
               {"[simulation] c0_factor = 2", "far too small"});
  expect_error(with(still_tank_3d, "velocity = [0.1, 0, 0]", "velocity = [10, 0, 0]"), "c0 = 20",
               {"[simulation] c0 = 20", "3 times the initial speed"});
  expect_error(with(dam_break, "t_end = 1.0", "t_end = 1.0\ngravity = [0, 0]"), "[simulation]",
               {"[simulation] c0: missing", "no velocity scale"});
}

TEST(CaseFile, DuplicateNamesAndBadNames) {
  const std::string text = with(dam_break, "name = \"right\"", "name = \"bottom\"");
  expect_message(error_of(text), nth_line_of(text, "name = \"bottom\"", 2),
                 {"[[wall]] #2 name = \"bottom\"", "duplicate", "[[wall]] #0"});
  expect_error(with(dam_break, "name = \"H1\"", "name = \"H 1\""), "H 1", {"letters, digits"});
  const std::string gauges = dam_break + "[[gauge]]\nname = \"gauge0\"\nposition = [1]\n" +
                             "[[gauge]]\nposition = [1.1]\n";
  expect_error(with(gauges, "name = \"H1\"\n", ""), "name = \"gauge0\"", {"duplicate"});
}

TEST(CaseFile, NegativeIntervalAndUnknownChoice) {
  expect_error(dam_break + "[output]\nprobe_interval = -0.1\n", "probe_interval",
               {"[output] probe_interval = -0.1: must be >= 0"});
  expect_error(with(dam_break, "t_end = 1.0", "t_end = 1.0\nintegrator = \"euler\""), "euler",
               {"[simulation] integrator = \"euler\": must be one of \"rk3\", \"rk2\""});
  expect_error(dam_break + "[output]\nfields = [\"velocity\", \"position\"]\n", "fields",
               {"[output] fields", "always written", "\"pressure\""});
  expect_error(with(dam_break, "[[fluid]]", "[[fluid]]\ntype = \"circle\""), "circle",
               {"\"box\", \"polygon\""});
}

TEST(CaseFile, DimensionMustBe2Or3) {
  expect_error(with(dam_break, "dx = 0.01", "dimension = 1\ndx = 0.01"), "dimension",
               {"[simulation] dimension = 1: must be 2 or 3"});
}

TEST(CaseFile, WarnsAboutLatticeMisfitAndLowSoundSpeed) {
  // The block starts 1.3 mm right of the left wall: its first particles are at 6.3 mm.
  const std::string text = with(with(dam_break, "min = [0.0, 0.0]", "min = [0.0013, 0.0]"),
                                "t_end = 1.0", "t_end = 1.0\nc0 = 8");
  const CaseConfig c = parse_case(text, "case.toml");
  const auto w = case_warnings(c);
  ASSERT_EQ(w.size(), 2U);
  expect_message(w[0], line_of(text, "[[fluid]]"),
                 {"does not fit wall 'wall1'", "particles at 6.3 mm instead of 5 mm",
                  "resize the block to min = [0.0, 0.0], max = [0.6, 0.3]"});
  expect_message(w[1], 0, {"c0 = 8 m/s is below the advised 17.2 m/s"});
}

// Durations and output counts no run can do (docs/case-file.md): a t_end of 1e30 s (at least
// 1e32 steps at the acoustic bound), an output interval of 1 us over 1 s (a million snapshots), a
// probe every 1 ns (a billion rows) are warnings naming the figure; the stock case has none.
TEST(CaseFile, AbsurdDurationsAndOutputCountsAreWarned) {
  const auto warnings = [](const std::string& text) {
    return case_warnings(parse_case(text, "case.toml"));
  };
  EXPECT_TRUE(warnings(dam_break).empty());
  const auto huge = warnings(with(dam_break, "t_end = 1.0", "t_end = 1e30"));
  ASSERT_EQ(huge.size(), 1U);
  expect_message(huge[0], 0, {"t_end = 1e+30 s needs at least", "time steps"});
  const auto files = warnings(dam_break + "[output]\ninterval = 1e-6\n");
  ASSERT_EQ(files.size(), 1U) << files.front();
  expect_message(files[0], 0, {"writes 1000001 particle snapshots"});
  const auto rows = warnings(dam_break + "[output]\nprobe_interval = 1e-9\n");
  ASSERT_EQ(rows.size(), 1U);
  expect_message(rows[0], 0, {"probe_interval = 1e-09 s writes 1e+09 rows of probes.csv"});
}

TEST(CaseFile, Overrides) {
  const CaseConfig c =
      parse_case(dam_break, "case.toml",
                 {"simulation.t_end=0.05", "output.dir=\"x\"", "simulation.gravity=[0,-9.8]",
                  "fluid.0.velocity=[1,0]", "wall.2.motion.type = \"sinusoidal\"",
                  "wall.2.motion.amplitude=0.02"});
  EXPECT_DOUBLE_EQ(c.simulation.t_end, 0.05);
  EXPECT_EQ(c.output.dir, "x");
  EXPECT_EQ(c.simulation.gravity, (std::vector<double>{0.0, -9.8}));
  EXPECT_EQ(c.fluids[0].velocity, (std::vector<double>{1.0, 0.0}));
  EXPECT_EQ(c.walls[2].motion.type, "sinusoidal");
  EXPECT_DOUBLE_EQ(c.walls[2].motion.amplitude, 0.02);

  const auto override_error = [](const std::string& o) {
    const std::string m = error_of(dam_break, {o});
    EXPECT_NE(m.find("case.toml"), std::string::npos) << m;
    EXPECT_NE(m.find(o), std::string::npos) << m;
    return m;
  };
  EXPECT_NE(override_error("simulation.tend=1").find("did you mean 't_end'?"), std::string::npos);
  EXPECT_NE(override_error("simulaton.dx=1").find("unknown table [simulaton]"), std::string::npos);
  EXPECT_NE(override_error("simulation.dx=-1").find("must be > 0"), std::string::npos);
  EXPECT_NE(override_error("fluid.3.velocity=[1,0]").find("(0 to 0)"), std::string::npos);
  EXPECT_NE(override_error("output.dir=x").find("not TOML"), std::string::npos);
  EXPECT_NE(override_error("dx").find("section.key=value"), std::string::npos);
  EXPECT_NE(override_error("probe.name=\"a\"").find("index"), std::string::npos);
}

TEST(CaseFile, RoundTripThroughToToml) {
  const std::string text =
      with(dam_break, "t_end = 1.0",
           "t_end = 1.0\ndt_max = 1e-3\nintegrator = \"rk2\"\n[scheme]\neta_flux = 0.5\n"
           "[domain]\nmin = [-0.1, -0.1]\nmax = [1.7, 1.0]\n[output]\nfields = [\"id\"]");
  const CaseConfig a = parse_case(
      with(text, "normal = [-1.0, 0.0]",
           "normal = [-1.0, 0.0]\n[wall.motion]\ntype = \"sinusoidal\"\namplitude = 0.05\n"
           "period = 1.2\nramp_periods = 2\ndirection = [-3, 0]"),
      "case.toml");
  const std::string written = to_toml(a);
  const CaseConfig b = parse_case(written, "used.toml");
  EXPECT_EQ(to_toml(b).substr(to_toml(b).find('\n')), written.substr(written.find('\n')));
  EXPECT_EQ(a.simulation.dx, b.simulation.dx);
  EXPECT_EQ(a.simulation.c0, b.simulation.c0);
  EXPECT_EQ(a.simulation.dt_max, b.simulation.dt_max);
  EXPECT_EQ(a.simulation.integrator, b.simulation.integrator);
  EXPECT_EQ(a.simulation.gravity, b.simulation.gravity);
  EXPECT_EQ(a.scheme.eta_flux, b.scheme.eta_flux);
  EXPECT_EQ(a.domain.max, b.domain.max);
  EXPECT_EQ(a.output.fields, b.output.fields);
  EXPECT_EQ(a.output.probe_interval, b.output.probe_interval);
  ASSERT_EQ(b.fluids.size(), 1U);
  EXPECT_EQ(a.fluids[0].min, b.fluids[0].min);
  EXPECT_EQ(a.fluids[0].max, b.fluids[0].max);
  ASSERT_EQ(b.walls.size(), 3U);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(a.walls[i].name, b.walls[i].name);
    EXPECT_EQ(a.walls[i].normal, b.walls[i].normal);
    EXPECT_EQ(a.walls[i].motion.type, b.walls[i].motion.type);
    EXPECT_EQ(a.walls[i].motion.direction, b.walls[i].motion.direction);
  }
  EXPECT_EQ(b.walls[2].motion.direction, (std::vector<double>{-1.0, 0.0}));
  EXPECT_EQ(a.walls[2].motion.ramp_periods, b.walls[2].motion.ramp_periods);
  EXPECT_EQ(a.probes[0].name, b.probes[0].name);
  EXPECT_EQ(a.gauges[0].position, b.gauges[0].position);
  // A 3D case and a polygon too.
  const CaseConfig t = parse_case(still_tank_3d, "tank.toml");
  EXPECT_EQ(parse_case(to_toml(t), "used.toml").gauges[0].position, t.gauges[0].position);
}

// [[solid]] (docs/geometry.md): a good one read with its defaults, and each class of error named
// at its table or key.
const std::string with_solid = dam_break + R"(
[[solid]]
name = "step"
type = "polygon"
vertices = [[0.9, 0.0], [1.1, 0.0], [1.1, 0.05], [0.9, 0.05]]
)";

TEST(CaseFile, SolidIsReadWithItsDefaults) {
  const CaseConfig c = parse_case(with_solid, "case.toml", {"scheme.wall_model=\"particles\""});
  ASSERT_EQ(c.solids.size(), 1U);
  EXPECT_EQ(c.solids[0].name, "step");
  EXPECT_EQ(c.solids[0].type, "polygon");
  EXPECT_EQ(c.solids[0].vertices.size(), 4U);
  EXPECT_DOUBLE_EQ(c.solids[0].scale, 1.0);
  EXPECT_EQ(c.solids[0].line, line_of(with_solid, "[[solid]]"));
  const CaseConfig box = parse_case(dam_break + "[[solid]]\nmin = [0.9, 0.0]\nmax = [1.0, 0.1]\n",
                                    "case.toml", {"scheme.wall_model=\"particles\""});
  EXPECT_EQ(box.solids[0].name, "solid0");
  EXPECT_EQ(box.solids[0].type, "box");
}

TEST(CaseFile, SolidErrorsNameTheTableAndKey) {
  const std::vector<std::string> particles{"scheme.wall_model=\"particles\""};
  const auto expect = [&](const std::string& text, const std::string& needle,
                          const std::vector<std::string>& fragments,
                          const std::vector<std::string>& overrides) {
    expect_message(error_of(text, overrides), line_of(text, needle), fragments);
  };
  // The mirror ghosts know only planes.
  expect(with_solid, "[[solid]]", {"[[solid]] #0", "wall_model = \"particles\""}, {});
  // A polygon that crosses itself.
  const std::string bow = with(with_solid, "[[0.9, 0.0], [1.1, 0.0], [1.1, 0.05], [0.9, 0.05]]",
                               "[[0.9, 0.0], [1.1, 0.05], [1.1, 0.0], [0.9, 0.05]]");
  expect(bow, "vertices =", {"[[solid]] #0 vertices", "not simple", "edge 1", "meets edge 3"},
         particles);
  // Fluid inside the solid.
  const std::string buried = with(with_solid, "[0.9, 0.0], [1.1, 0.0], [1.1, 0.05], [0.9, 0.05]",
                                  "[0.5, 0.0], [1.1, 0.0], [1.1, 0.05], [0.5, 0.05]");
  expect(buried, "[[fluid]]", {"[[fluid]] #0", "lies inside [[solid]] 'step'"}, particles);
  // A key the type does not take; a type of the other dimension.
  const std::string extra =
      with(with_solid, "type = \"polygon\"", "type = \"polygon\"\nmin = [0.0, 0.0]");
  expect_message(error_of(extra, particles), nth_line_of(extra, "min =", 2),
                 {"[[solid]] #0 min", "does not take this key", "it takes vertices"});
  const std::string stl = dam_break + "[[solid]]\ntype = \"stl\"\nfile = \"x.stl\"\n";
  expect(stl, "type = \"stl\"", {"[[solid]] #0 type", "3D solid"}, particles);
  // A name a wall has already.
  const std::string clash = with(with_solid, "name = \"step\"", "name = \"right\"");
  expect_message(error_of(clash, particles), nth_line_of(clash, "name = \"right\"", 2),
                 {"[[solid]] #0 name", "[[wall]] 'right'", "must differ"});
}

// A moving solid: [solid.motion] takes the laws and keys of [wall.motion], its direction
// required and normalised; it survives the used-parameters round trip.
TEST(CaseFile, MovingSolidTakesTheWallMotionLaws) {
  const std::vector<std::string> particles{"scheme.wall_model=\"particles\""};
  const std::string moving = with_solid +
                             "[solid.motion]\ntype = \"sinusoidal\"\n"
                             "amplitude = 0.02\nperiod = 1.0\ndirection = [2.0, 0.0]\n";
  const CaseConfig c = parse_case(moving, "case.toml", particles);
  EXPECT_EQ(c.solids[0].motion.type, "sinusoidal");
  EXPECT_DOUBLE_EQ(c.solids[0].motion.amplitude, 0.02);
  EXPECT_EQ(c.solids[0].motion.direction, (std::vector<double>{1.0, 0.0}));
  const CaseConfig again = parse_case(to_toml(c), "used.toml");
  EXPECT_EQ(again.solids[0].motion.type, "sinusoidal");
  EXPECT_EQ(again.solids[0].motion.direction, (std::vector<double>{1.0, 0.0}));
  const std::string no_direction = with(moving, "direction = [2.0, 0.0]\n", "");
  expect_message(error_of(no_direction, particles), line_of(no_direction, "[solid.motion]"),
                 {"[[solid]] #0 [motion] direction", "a moving solid needs the direction"});
  const std::string typo = with(moving, "amplitude", "amplitud");
  expect_message(error_of(typo, particles), line_of(typo, "amplitud"),
                 {"[[solid]] #0 [motion] amplitud", "did you mean 'amplitude'?"});
}

TEST(CaseFile, StlSolidThatIsMissingOrOpenIsRefusedNamingTheFile) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("houle_stl_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  // Three faces of a tetrahedron: an open surface.
  std::ofstream(dir / "open.stl") << "solid s\n"
                                     "facet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                                     "vertex 0 1 0\nendloop\nendfacet\n"
                                     "facet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                                     "vertex 0 0 1\nendloop\nendfacet\n"
                                     "facet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 0 1 0\n"
                                     "vertex 0 0 1\nendloop\nendfacet\nendsolid s\n";
  const std::string text = std::string(still_tank_3d) +
                           "\n[[solid]]\ntype = \"stl\"\nfile = \"open.stl\"\nscale = 0.01\n";
  const std::string source = (dir / "case.toml").string();
  const auto message = [&](const std::string& t) {
    try {
      parse_case(t, source, {"scheme.wall_model=\"particles\""});
    } catch (const CaseError& e) {
      return std::string(e.what());
    }
    ADD_FAILURE() << "no error";
    return std::string();
  };
  const std::string open = message(text);
  EXPECT_NE(open.find("file = "), std::string::npos) << open;
  EXPECT_NE(open.find("open.stl"), std::string::npos) << open;
  EXPECT_NE(open.find("not closed"), std::string::npos) << open;
  EXPECT_NE(open.find("triangle"), std::string::npos) << open;
  const std::string missing = message(with(text, "open.stl", "none.stl"));
  EXPECT_NE(missing.find("none.stl' does not exist"), std::string::npos) << missing;
  std::filesystem::remove_all(dir);
}

TEST(CaseFile, LoadCaseFromFile) {
  const auto dir = std::filesystem::temp_directory_path() / "houle_case_file_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / "dam.toml";
  std::ofstream(path) << dam_break;
  const CaseConfig c = load_case(path, {"simulation.dx=0.02"});
  EXPECT_EQ(c.source, path.string());
  EXPECT_DOUBLE_EQ(c.simulation.dx, 0.02);
  try {
    load_case(dir / "missing.toml");
    ADD_FAILURE() << "no error for a missing file";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.toml"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::filesystem::path docs_path =
    std::filesystem::path(HOULE_SOURCE_DIR) / "docs" / "case-file.md";

TEST(CaseFile, DocsMatchSchema) {
  const std::string begin = "<!-- BEGIN GENERATED -->\n";
  const std::string end = "<!-- END GENERATED -->";
  std::string doc = read_text(docs_path);
  const auto b = doc.find(begin);
  const auto e = doc.find(end);
  ASSERT_NE(b, std::string::npos) << docs_path;
  ASSERT_NE(e, std::string::npos) << docs_path;
  const std::string generated = case_file_reference_markdown();
  if (std::getenv("HOULE_UPDATE_DOCS") != nullptr) {
    doc.replace(b + begin.size(), e - b - begin.size(), generated);
    std::ofstream(docs_path) << doc;
    return;
  }
  EXPECT_EQ(doc.substr(b + begin.size(), e - b - begin.size()), generated)
      << "docs/case-file.md is out of date: run HOULE_UPDATE_DOCS=1 houle_tests "
         "--gtest_filter=CaseFile.DocsMatchSchema";
}

TEST(CaseFile, DocsExampleParses) {
  const std::string doc = read_text(docs_path);
  const auto b = doc.find("```toml\n");
  ASSERT_NE(b, std::string::npos);
  const auto e = doc.find("```\n", b + 8);
  const CaseConfig c = parse_case(doc.substr(b + 8, e - b - 8), "case-file.md");
  EXPECT_EQ(c.walls.size(), 3U);
  EXPECT_TRUE(case_warnings(c).empty());
}

TEST(CaseFile, EveryKeyIsDocumented) {
  for (const auto& key : case_keys()) {
    EXPECT_NE(find_section(key.section), nullptr) << key.key;
    EXPECT_FALSE(key.description.empty()) << key.section << "." << key.key;
    EXPECT_FALSE(key.default_text.empty()) << key.section << "." << key.key;
    EXPECT_NE(key.set, nullptr);
    EXPECT_NE(key.get, nullptr);
  }
}

} // namespace
} // namespace houle

namespace houle {
namespace {

// scheme.preset: "houle" is the schema's defaults written out (so the two cannot drift apart),
// every preset gives every other [scheme] key, "paper" selects the seed paper's scheme, and a key
// the case gives wins over its preset.
TEST(CaseFile, SchemePresetsAreCompleteAndAKeyGivenWins) {
  const auto& presets = scheme_presets();
  ASSERT_FALSE(presets.empty());
  EXPECT_EQ(presets.front().name, find_key("scheme", "preset")->default_text.substr(1, 5));
  for (const KeySpec* k : section_keys("scheme")) {
    if (k->key == "preset") continue;
    for (const SchemePreset& p : presets) {
      std::size_t found = 0;
      for (const auto& [key, literal] : p.values)
        if (key == k->key) {
          ++found;
          if (&p == &presets.front()) {
            EXPECT_EQ(literal, k->default_text) << k->key;
          }
        }
      EXPECT_EQ(found, 1U) << "preset " << p.name << " must give scheme." << k->key << " once";
    }
  }
  const CaseConfig houle_default = parse_case(dam_break, "case.toml");
  EXPECT_EQ(houle_default.scheme.flux_jump, "hydrostatic");
  EXPECT_TRUE(houle_default.scheme.ghost_hydrostatic);
  const CaseConfig paper = parse_case(dam_break + "\n[scheme]\npreset = \"paper\"\n", "case.toml");
  EXPECT_EQ(paper.scheme.flux_jump, "plain");
  EXPECT_FALSE(paper.scheme.ghost_hydrostatic);
  EXPECT_EQ(paper.scheme.density_diffusion, "rusanov");
  const CaseConfig low =
      parse_case(dam_break + "\n[scheme]\npreset = \"low-dissipation\"\n", "case.toml");
  EXPECT_EQ(low.scheme.density_diffusion, "delta");
  EXPECT_EQ(low.scheme.flux_jump, "linear");
  EXPECT_EQ(low.scheme.shifting, 0.5);
  EXPECT_EQ(low.scheme.shifting_surface, "none");
  EXPECT_EQ(low.scheme.wall_model, "particles");
  const CaseConfig mixed = parse_case(
      dam_break + "\n[scheme]\npreset = \"paper\"\nflux_jump = \"linear\"\n", "case.toml");
  EXPECT_EQ(mixed.scheme.flux_jump, "linear");
  EXPECT_FALSE(mixed.scheme.ghost_hydrostatic);
  try {
    parse_case(dam_break + "\n[scheme]\npreset = \"best\"\n", "case.toml");
    ADD_FAILURE() << "an unknown preset must be refused";
  } catch (const CaseError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("preset"), std::string::npos) << what;
    EXPECT_NE(what.find("paper"), std::string::npos) << what;
  }
}

} // namespace
} // namespace houle
