// Tests of the Tait equation of state (gamma = 7, scheme.md 2): the inverse, the sound speed as
// sqrt(dP/drho), and the elastic energy per mass as the antiderivative of P / rho^2.
#include "physics/tait_eos.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

using namespace houle;

namespace {

// Densities from 0.9 to 1.1 rho0 (far wider than the ~1 % of weakly compressible flow): a regular
// sample and random values.
std::vector<double> densities(double rho0) {
  std::vector<double> r;
  for (int k = -20; k <= 20; ++k)
    r.push_back(rho0 * (1.0 + 0.005 * k + 1e-4 * (k % 3)));
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(0.9, 1.1);
  for (int k = 0; k < 200; ++k)
    r.push_back(rho0 * u(rng));
  return r;
}

TEST(TaitEosTest, ReferenceState) {
  const TaitEos eos(1000.0, 17.0);
  // Exact (tolerance 0): (rho0/rho0)^7 - 1 = 0 and 1^3 = 1 in floating point.
  EXPECT_EQ(eos.pressure(1000.0), 0.0);
  EXPECT_EQ(eos.sound_speed(1000.0), 17.0);
  EXPECT_EQ(eos.density(0.0), 1000.0);
  EXPECT_EQ(eos.elastic_energy_per_mass(1000.0), 0.0);
  EXPECT_DOUBLE_EQ(eos.stiffness(), 1000.0 * 17.0 * 17.0 / 7.0);
  // P = B ((rho/rho0)^7 - 1) against pow(): 1e-14 relative (a few roundings of the product).
  EXPECT_NEAR(eos.pressure(1010.0) / (eos.stiffness() * (std::pow(1.01, 7.0) - 1.0)), 1.0, 1e-14);
}

TEST(TaitEosTest, DensityInvertsPressure) {
  for (const auto& [rho0, c0] : {std::pair{1000.0, 17.0}, std::pair{1.2, 340.0}}) {
    const TaitEos eos(rho0, c0);
    double worst = 0.0;
    for (double rho : densities(rho0)) {
      const double back = eos.density(eos.pressure(rho));
      worst = std::max(worst, std::abs(back / rho - 1.0));
      // And the other way: P(rho(P)) = P, relative to the scale B (P itself crosses zero).
      const double pr = eos.pressure(rho);
      EXPECT_NEAR(eos.pressure(eos.density(pr)), pr, 1e-12 * eos.stiffness());
    }
    std::printf("[ measured ] Tait round trip rho(P(rho)): worst relative error %.2e\n", worst);
    // Tolerance 1e-12 relative (the requirement): s^7 costs a few ulps and the 7th root divides
    // that by 7, so the round trip is exact or within an ulp (measured: exact on all samples).
    EXPECT_LT(worst, 1e-12);
  }
}

TEST(TaitEosTest, SoundSpeedIsSqrtOfPressureDerivative) {
  const TaitEos eos(1000.0, 17.0);
  const double h = 1e-5 * 1000.0;
  for (double rho : densities(1000.0)) {
    const double dpdrho = (eos.pressure(rho + h) - eos.pressure(rho - h)) / (2.0 * h);
    // Tolerance 1e-8 relative: the central difference's truncation (h/rho)^2 * 35/6 ~ 6e-10 and
    // round-off 1e-16 B / h ~ 1e-12 relative to c^2.
    EXPECT_NEAR(std::sqrt(dpdrho) / eos.sound_speed(rho), 1.0, 1e-8) << rho;
  }
}

TEST(TaitEosTest, ElasticEnergyDerivativeIsPressureOverDensitySquared) {
  const TaitEos eos(1000.0, 17.0);
  const double h = 1e-6 * 1000.0;
  double worst = 0.0;
  for (double rho : densities(1000.0)) {
    const double target = eos.pressure(rho) / (rho * rho);
    const double de =
        (eos.elastic_energy_per_mass(rho + h) - eos.elastic_energy_per_mass(rho - h)) / (2.0 * h);
    // Tolerance 1e-7 relative to the scale B / rho0^2 * 7 * 0.005 (about |P|/rho^2 at the sample
    // point nearest rho0): the truncation h^2/6 (P/rho^2)'' is ~1e-15 of it; the round-off of e
    // (its terms are ~2.3 B/rho0 ~ 100 J/kg, ~1e-14 absolute) divided by 2h = 2e-3 is ~5e-12,
    // i.e. ~4e-9 of the scale (measured 3.9e-9).
    const double scale = eos.stiffness() / (1000.0 * 1000.0) * 7.0 * 0.005;
    worst = std::max(worst, std::abs(de - target) / scale);
    // e >= 0 with equality at rho0 only: rho0 is a minimum.
    if (rho != 1000.0) {
      EXPECT_GT(eos.elastic_energy_per_mass(rho), 0.0) << rho;
    }
  }
  std::printf("[ measured ] Tait de/drho - P/rho^2: worst %.2e of the scale\n", worst);
  EXPECT_LT(worst, 1e-7);
}

} // namespace
