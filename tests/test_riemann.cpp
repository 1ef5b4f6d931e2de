// The low-dissipation Riemann solver's terms (physics/terms/riemann_dissipation.hpp,
// riemann_flux.hpp; scheme.md 10; Zhang, Hu & Adams 2017): the limiter acts on an approaching
// pair by the formula and not at all on a receding one, momentum stays conserved, and the flux is
// the published intermediate-velocity term, zero for a linear density field with the linear jump.
#include <cmath>
#include <gtest/gtest.h>
#include <random>

#include "test_helpers.hpp"

namespace houle_test {
namespace {

using houle::Diffusion;
using houle::FluxJump;

template <class T> class RiemannTest : public ::testing::Test {};
TYPED_TEST_SUITE(RiemannTest, Dimensions, DimensionNames);

constexpr double kDx = 0.01, kRho0 = 1000.0, kC0 = 20.0, kEps = 1.33 * kDx;

template <int D> houle::FluidRatesOptions options(const houle::TaitEos& eos, double limiter) {
  houle::FluidRatesOptions o = scheme_options(eos, kEps);
  o.diffusion = Diffusion::none;
  o.riemann_limiter = limiter;
  return o;
}

// Two particles dx apart closing (or parting) at speed w along their line: the limiter adds
// beta rho_bar c_bar w with beta = min(3 w / c_bar, 1) to the pair pressure P_i + P_j when they
// close, nothing when they part; the extra acceleration of i is -(mom F V_j / rho_i) x_ij.
TYPED_TEST(RiemannTest, LimiterActsInCompressionOnly) {
  constexpr int D = TypeParam::value;
  const houle::TruncatedGaussian<D> w(kEps);
  const houle::TaitEos eos(kRho0, kC0);
  for (const double speed : {0.01 * kC0, 0.2 * kC0, 0.5 * kC0}) {
    for (const double sign : {1.0, -1.0}) { // +1: closing, -1: parting
      houle::ParticleSet<D> p;
      Vec<D> x0 = Vec<D>::zero(), x1 = Vec<D>::zero(), u0 = Vec<D>::zero(), u1 = Vec<D>::zero();
      x1[0] = kDx;
      u0[0] = 0.5 * sign * speed;
      u1[0] = -0.5 * sign * speed;
      const double m = kRho0 * power(kDx, D);
      p.push_back(x0, u0, kRho0, m);
      p.push_back(x1, u1, kRho0, m);
      const Vec<D> g0 = Vec<D>::zero();
      const auto off = evaluate_rates(p, houle::GhostSet<D>{}, w, eos, g0, options<D>(eos, 0.0));
      const auto on = evaluate_rates(p, houle::GhostSet<D>{}, w, eos, g0, options<D>(eos, 3.0));
      const double extra = on.dudt[0][0] - off.dudt[0][0];
      // Expected: du = u_ij . x_ij / r = sign speed; mom = beta rho c du; a_i = -mom F V_j x_ij /
      // rho_i with x_ij = -dx e_x.
      const double du = sign * speed;
      const double beta = std::min(3.0 * std::max(du, 0.0) / kC0, 1.0);
      const double f = w.gradient_factor(kDx * kDx);
      const double expected = -(beta * kRho0 * kC0 * du) * f * power(kDx, D) * (-kDx) / kRho0;
      std::printf("[ measured ] %dD pair %s at %.2f c0: extra du_i/dt %.6e, formula %.6e\n", D,
                  sign > 0 ? "closing" : "parting", speed / kC0, extra, expected);
      if (sign < 0) {
        EXPECT_EQ(extra, 0.0) << "no Riemann dissipation in expansion";
      } else {
        EXPECT_LT(extra, 0.0) << "particle 0 (left, moving right) is pushed back";
        // The same product in another order: 1e-14 relative.
        EXPECT_NEAR(extra, expected, 1e-14 * std::abs(expected));
      }
      // Momentum: the pair's forces are opposite (equal masses).
      EXPECT_NEAR(on.dudt[0][0] + on.dudt[1][0], 0.0, 1e-12 * std::abs(on.dudt[0][0]) + 1e-300);
    }
  }
}

template <int D> houle::ParticleSet<D> random_ball(std::uint64_t seed) {
  auto p = make_ball<D>((D == 2 ? 8.0 : 5.0) * kDx, kDx, kRho0, filled<D>(0.5));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.rho[i] = kRho0 * (1.0 + 0.01 * u(rng));
    p.mass[i] = p.rho[i] * power(kDx, D) * (1.0 + 0.05 * u(rng));
    for (int k = 0; k < D; ++k)
      p.vel[i][k] = 0.05 * kC0 * u(rng);
  }
  return p;
}

// With the Riemann dissipation and flux on, in a random state: sum_i m_i du_i/dt = 0 to round-off
// (the dissipation is symmetric), and the flux equals the published
// 2 rho_i sum_j (u_i - v*) . grad_i W_ij V_j less the velocity divergence, i.e.
// rho_i sum_j r (P_i - P_j)/(rho_bar c_bar) F V_j with P_i - P_j = -c_bar^2 jump (plain jump).
TYPED_TEST(RiemannTest, FluxMatchesTheIntermediateVelocityAndMomentumIsConserved) {
  constexpr int D = TypeParam::value;
  const auto p = random_ball<D>(5);
  const houle::TruncatedGaussian<D> w(kEps);
  const houle::TaitEos eos(kRho0, kC0);
  const Vec<D> g0 = Vec<D>::zero();
  auto o = options<D>(eos, 3.0);
  const auto base = evaluate_rates(p, houle::GhostSet<D>{}, w, eos, g0, o);
  o.diffusion = Diffusion::riemann;
  o.jump = FluxJump::plain;
  const auto r = evaluate_rates(p, houle::GhostSet<D>{}, w, eos, g0, o);
  Vec<D> total = Vec<D>::zero();
  double scale_m = 0.0, worst = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    total += r.dudt[i] * p.mass[i];
    scale_m += norm(r.dudt[i]) * p.mass[i];
    double flux = 0.0, scale = 0.0;
    for (std::size_t j = 0; j < p.size(); ++j) {
      const Vec<D> xij = p.pos[i] - p.pos[j];
      const double r2 = norm2(xij);
      if (i == j || r2 >= w.radius2()) continue;
      const double rr = std::sqrt(r2), vj = p.mass[j] / p.rho[j];
      const Vec<D> e = xij * (-1.0 / rr); // from i to j
      const double ul = dot(p.vel[i], e), ur = dot(p.vel[j], e);
      const double cb = 0.5 * (eos.sound_speed(p.rho[i]) + eos.sound_speed(p.rho[j]));
      const double rb = 0.5 * (p.rho[i] + p.rho[j]);
      const double dp = -cb * cb * (p.rho[j] - p.rho[i]); // P_i - P_j, acoustic
      const double ustar = 0.5 * (ul + ur) + dp / (2.0 * rb * cb);
      const Vec<D> mean = (p.vel[i] + p.vel[j]) * 0.5;
      const Vec<D> vstar = e * ustar + (mean - e * dot(mean, e));
      const Vec<D> gw = xij * w.gradient_factor(r2);
      const double full = 2.0 * p.rho[i] * dot(p.vel[i] - vstar, gw) * vj;
      const double divergence = -p.rho[i] * dot(p.vel[j] - p.vel[i], gw) * vj;
      flux += full - divergence;
      scale += std::abs(full) + std::abs(divergence);
    }
    worst = std::max(worst, std::abs(r.drhodt[i] - base.drhodt[i] - flux) / scale);
  }
  std::printf("[ measured ] %dD Riemann flux vs 2 rho_i (u_i - v*) . grad W: %.2e of sum |terms|; "
              "|sum m du/dt| / sum m |du/dt| = %.1e\n",
              D, worst, norm(total) / scale_m);
  // Measured ~1e-15; allowed 1e-12 (the flux is the difference of two rates of O(rho c0 / h)).
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(norm(total), 1e-13 * scale_m);
}

} // namespace
} // namespace houle_test
