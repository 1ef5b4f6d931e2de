// The wave-absorbing damping zone (src/waves/damping_zone.hpp) and its [[damping]] keys: the
// factor goes smoothly and monotonically from 1 to 0, the relaxation rate from 0 to its maximum,
// and the modified acceleration can only remove kinetic energy.
#include <cmath>
#include <gtest/gtest.h>
#include <random>
#include <string>

#include "io/case_file.hpp"
#include "sim/case_setup.hpp"
#include "waves/damping_zone.hpp"

namespace houle {
namespace {

using waves::DampingZone;

const DampingZone kZone{0, 2.0, 0.7, 5.0};

TEST(DampingZone, FactorGoesSmoothlyFromOneToZero) {
  EXPECT_EQ(kZone.factor(2.0), 1.0);
  EXPECT_EQ(kZone.factor(1.0), 1.0); // before the zone
  EXPECT_EQ(kZone.factor(2.7), 0.0);
  EXPECT_EQ(kZone.factor(3.5), 0.0); // beyond its end
  EXPECT_DOUBLE_EQ(kZone.factor(2.35), 0.5);
  EXPECT_EQ(kZone.beta(2.0), 0.0);
  EXPECT_EQ(kZone.beta(2.7), 5.0);
  double prev_f = 1.0, prev_b = 0.0;
  for (int i = 0; i <= 1000; ++i) {
    const double x = 1.9 + 0.9 * i / 1000.0;
    EXPECT_LE(kZone.factor(x), prev_f) << x;
    EXPECT_GE(kZone.beta(x), prev_b) << x;
    EXPECT_GE(kZone.factor(x), 0.0);
    EXPECT_LE(kZone.factor(x), 1.0);
    EXPECT_NEAR(kZone.factor(x) + kZone.beta(x) / kZone.relaxation, 1.0, 1e-15);
    prev_f = kZone.factor(x);
    prev_b = kZone.beta(x);
  }
  // Smooth: zero slope at both ends (no step in the forcing a particle sees entering the zone).
  const double h = 1e-6;
  EXPECT_NEAR((kZone.factor(2.0 + h) - kZone.factor(2.0)) / h, 0.0, 1e-5);
  EXPECT_NEAR((kZone.factor(2.7) - kZone.factor(2.7 - h)) / h, 0.0, 1e-5);
}

TEST(DampingZone, LeavesParticlesBeforeTheZoneAlone) {
  const Vec<2> u{{0.3, -0.1}}, a{{1.0, 2.0}};
  EXPECT_EQ(kZone.damp<2>(1.99, u, a), a);
  EXPECT_EQ(kZone.damp<2>(2.0, u, a), a);
  // At rest the acceleration is just scaled; beyond the end it vanishes.
  EXPECT_NEAR(kZone.damp<2>(2.35, Vec<2>::zero(), a)[0], 0.5, 1e-15);
  EXPECT_NEAR(kZone.damp<2>(2.35, Vec<2>::zero(), a)[1], 1.0, 1e-15);
  EXPECT_EQ(kZone.damp<2>(2.8, Vec<2>::zero(), a), Vec<2>::zero());
  // Beyond the end a moving particle only relaxes: a' = -relaxation u (when a accelerates it).
  const Vec<2> r = kZone.damp<2>(2.8, u, Vec<2>{{0.3, -0.1}});
  EXPECT_NEAR(r[0], -5.0 * 0.3, 1e-15);
  EXPECT_NEAR(r[1], 5.0 * 0.1, 1e-15);
}

TEST(DampingZone, OnlyRemovesKineticEnergy) {
  // For any velocity and acceleration, the power of the modification u.(a' - a) is <= 0, and
  // the kinetic-energy rate u.a' never exceeds the undamped u.a.
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> U(-1.0, 1.0), X(1.8, 3.0);
  int decelerating = 0;
  for (int n = 0; n < 20000; ++n) {
    const Vec<3> u{{U(rng), U(rng), U(rng)}}, a{{10 * U(rng), 10 * U(rng), 10 * U(rng)}};
    const double x = X(rng);
    const Vec<3> d = kZone.damp<3>(x, u, a);
    const double power = dot(u, d - a);
    EXPECT_LE(power, 1e-14 * (norm2(u) + norm(u) * norm(a))) << n;
    // The stated closed form: -(1 - f) max(u.a, 0) - beta |u|^2.
    const double f = kZone.factor(x), b = kZone.beta(x);
    EXPECT_NEAR(power, -(1 - f) * std::max(dot(u, a), 0.0) - b * norm2(u), 1e-12);
    if (dot(u, a) < 0 && f < 1) ++decelerating;
  }
  EXPECT_GT(decelerating, 1000); // the case a bare f a would get wrong was exercised
  // ... which the bare product f a indeed gets wrong: it would inject (1 - f) |u.a|.
  const Vec<2> u{{1.0, 0.0}}, a{{-2.0, 0.0}};
  EXPECT_GT(dot(u, a * kZone.factor(2.35) - a), 0.0);
  EXPECT_LE(dot(u, kZone.damp<2>(2.35, u, a) - a), 0.0);
}

TEST(DampingZone, ParticleCoastingIntoTheZoneComesToRest) {
  // A free particle (a = 0) moving along +x: its kinetic energy decreases monotonically.
  Vec<2> x{{1.9, 0.1}}, u{{0.5, 0.05}};
  double ke = 0.5 * norm2(u);
  const double dt = 1e-3;
  for (int n = 0; n < 20000; ++n) {
    const Vec<2> a = kZone.damp<2>(x[0], u, Vec<2>::zero());
    u += a * dt;
    x += u * dt;
    const double k = 0.5 * norm2(u);
    ASSERT_LE(k, ke + 1e-18) << n;
    ke = k;
  }
  EXPECT_LT(norm(u), 1e-3);
  EXPECT_LT(x[0], 3.0); // stopped inside (or just beyond) the zone
}

const std::string kTank = R"([simulation]
dx = 0.02
t_end = 0.1

[[fluid]]
min = [0.0, 0.0]
max = [1.0, 0.3]

[[wall]]
point = [0.0, 0.0]
normal = [0.0, 1.0]

[[wall]]
point = [0.0, 0.0]
normal = [1.0, 0.0]

[[wall]]
point = [1.0, 0.0]
normal = [-1.0, 0.0]
)";

std::string damping_error(const std::string& extra) {
  try {
    parse_case(kTank + extra, "tank.toml");
  } catch (const CaseError& e) {
    return e.what();
  }
  return "";
}

TEST(DampingKeys, ParsesDefaultsAndRejectsBadZones) {
  const CaseConfig c = parse_case(kTank + "[[damping]]\nstart = 0.5\nlength = 0.5\n", "tank.toml");
  ASSERT_EQ(c.dampings.size(), 1U);
  EXPECT_EQ(c.dampings[0].start, 0.5);
  EXPECT_EQ(c.dampings[0].length, 0.5);
  EXPECT_EQ(c.dampings[0].axis, 0);
  ASSERT_TRUE(c.dampings[0].relaxation);
  EXPECT_DOUBLE_EQ(*c.dampings[0].relaxation, std::sqrt(9.81 / 0.3));
  // Round trip through used-parameters.
  const CaseConfig b = parse_case(to_toml(c), "used.toml");
  ASSERT_EQ(b.dampings.size(), 1U);
  EXPECT_EQ(b.dampings[0].relaxation, c.dampings[0].relaxation);

  std::string m = damping_error("[[damping]]\nstart = 0.5\nlength = 0.0\n");
  EXPECT_NE(m.find("[[damping]] #0 length = 0: must be > 0"), std::string::npos) << m;
  m = damping_error("[[damping]]\nlength = 0.5\n");
  EXPECT_NE(m.find("[[damping]] #0: missing key 'start'"), std::string::npos) << m;
  m = damping_error("[[damping]]\nstart = 0.5\nlength = 0.5\naxis = 1\n");
  EXPECT_NE(m.find("[[damping]] #0 axis = 1: must be 0 in 2D"), std::string::npos) << m;
  m = damping_error("[[damping]]\nstart = 0.5\nlength = 0.5\nrelaxation = -1\n");
  EXPECT_NE(m.find("relaxation = -1: must be >= 0"), std::string::npos) << m;
  m = damping_error("[[damping]]\nstart = 0.5\nlenght = 0.5\n");
  EXPECT_NE(m.find("did you mean 'length'?"), std::string::npos) << m;
  m = damping_error("[damping]\nstart = 0.5\nlength = 0.5\n");
  EXPECT_NE(m.find("must be an array of tables: write [[damping]]"), std::string::npos) << m;
}

TEST(DampingKeys, MakeSolverInstallsTheZone) {
  // The same still tank with and without a zone over its right half: the accelerations of the
  // particles beyond x = 0.5 are scaled by the factor (they start at rest), the others unchanged.
  const CaseConfig plain = parse_case(kTank, "tank.toml");
  const CaseConfig damped =
      parse_case(kTank + "[[damping]]\nstart = 0.5\nlength = 0.4\n", "tank.toml");
  Solver<2> a = make_solver<2>(plain);
  Solver<2> b = make_solver<2>(damped);
  a.compute_rates(0.0);
  b.compute_rates(0.0);
  const DampingZone z = make_damping_zones(damped).at(0);
  ASSERT_EQ(a.particles().size(), b.particles().size());
  int inside = 0;
  for (std::size_t i = 0; i < a.particles().size(); ++i) {
    const double x = a.particles().pos[i][0];
    ASSERT_EQ(x, b.particles().pos[i][0]);
    for (int k = 0; k < 2; ++k)
      EXPECT_NEAR(b.acceleration()[i][k], z.factor(x) * a.acceleration()[i][k], 1e-12) << i;
    if (x > 0.9) {
      EXPECT_EQ(b.acceleration()[i], Vec<2>::zero());
      ++inside;
    }
  }
  EXPECT_GT(inside, 0);
}

} // namespace
} // namespace houle
