// delta-SPH density diffusion (physics/terms/delta_sph.hpp; scheme.md 10; Antuono et al. 2010):
// the pair loop's term against the published formula evaluated by brute force (renormalisation
// matrix, renormalised gradients and psi_ij written out as in scheme.md 10), zero for a linear
// density field also at the free edges with the renormalised gradient, conservative, diffusive,
// and weaker than the Rusanov flux by the ratio of their coefficients.
#include <cmath>
#include <gtest/gtest.h>
#include <random>

#include "test_helpers.hpp"

namespace houle_test {
namespace {

using houle::Diffusion;
using houle::FluxJump;

template <class T> class DeltaSphTest : public ::testing::Test {};
TYPED_TEST_SUITE(DeltaSphTest, Dimensions, DimensionNames);

constexpr double kDx = 0.01, kRho0 = 1000.0, kC0 = 20.0, kEps = 1.33 * kDx, kDelta = 0.1;

template <int D> houle::ParticleSet<D> random_ball(std::uint64_t seed) {
  const double radius = (D == 2 ? 8.0 : 5.0) * kDx;
  auto p = make_ball<D>(radius, kDx, kRho0, filled<D>(0.5));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (int k = 0; k < D; ++k)
      p.pos[i][k] += 0.1 * kDx * u(rng);
    p.rho[i] = kRho0 * (1.0 + 0.01 * u(rng));
    p.mass[i] = p.rho[i] * power(kDx, D) * (1.0 + 0.05 * u(rng));
    for (int k = 0; k < D; ++k)
      p.vel[i][k] = 0.02 * kC0 * u(rng);
  }
  return p;
}

template <int D> houle::FluidRatesOptions delta_options(const houle::TaitEos& eos, FluxJump j) {
  houle::FluidRatesOptions o = scheme_options(eos, kEps);
  o.diffusion = Diffusion::delta;
  o.delta = kDelta;
  o.jump = j;
  return o;
}

/// D_i = delta h c0 sum_j psi_ij . grad_i W_ij V_j by brute force over all pairs, with
/// L_i = [sum_j x_ji (x) grad_i W_ij V_j]^-1 and <grad rho>_i = sum_j (rho_j - rho_i) L_i
/// grad_i W_ij V_j (scheme.md 10). Returns D_i and, in scale, sum_j |psi_ij . grad_i W_ij| V_j.
template <int D>
std::vector<double> brute_force_delta(const houle::ParticleSet<D>& p,
                                      const houle::TruncatedGaussian<D>& w,
                                      std::vector<double>& scale) {
  const std::size_t n = p.size();
  std::vector<Vec<D>> grad(n, Vec<D>::zero());
  for (std::size_t i = 0; i < n; ++i) {
    std::array<double, D * D> m{}; // sum_j x_ji (x) grad_i W_ij V_j, row-major
    Vec<D> b = Vec<D>::zero();     // sum_j (rho_j - rho_i) grad_i W_ij V_j
    for (std::size_t j = 0; j < n; ++j) {
      const Vec<D> xij = p.pos[i] - p.pos[j];
      const double r2 = norm2(xij);
      if (i == j || r2 >= w.radius2()) continue;
      const double vj = p.mass[j] / p.rho[j];
      const Vec<D> gw = xij * w.gradient_factor(r2);
      for (int r = 0; r < D; ++r)
        for (int c = 0; c < D; ++c)
          m[static_cast<std::size_t>(r * D + c)] += -xij[r] * gw[c] * vj;
      b += gw * ((p.rho[j] - p.rho[i]) * vj);
    }
    // <grad rho>_i = L_i b with L_i = m^-1 (the matrix is symmetric for a radial kernel).
    grad[i] = houle::DensityGradient<D>::solve(m, b);
  }
  std::vector<double> d(n, 0.0);
  scale.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      const Vec<D> xij = p.pos[i] - p.pos[j];
      const double r2 = norm2(xij);
      if (i == j || r2 >= w.radius2()) continue;
      const double vj = p.mass[j] / p.rho[j];
      const Vec<D> gw = xij * w.gradient_factor(r2);
      const Vec<D> xji = xij * -1.0;
      const Vec<D> psi = xji * (2.0 * (p.rho[j] - p.rho[i]) / r2) - (grad[i] + grad[j]);
      d[i] += kDelta * kEps * kC0 * dot(psi, gw) * vj;
      scale[i] += kDelta * kEps * kC0 * std::abs(dot(psi, gw)) * vj;
    }
  return d;
}

// The loop's delta-SPH term is the published formula: in a random moving state, drho/dt with the
// term less drho/dt without any diffusion equals delta h c0 sum_j psi_ij . grad_i W_ij V_j.
TYPED_TEST(DeltaSphTest, MatchesThePublishedFormula) {
  constexpr int D = TypeParam::value;
  const auto p = random_ball<D>(3);
  const houle::TruncatedGaussian<D> w(kEps);
  const houle::TaitEos eos(kRho0, kC0);
  Vec<D> g = Vec<D>::zero();
  g[D - 1] = -9.81;
  auto none = scheme_options(eos, kEps);
  none.diffusion = Diffusion::none;
  const auto base = evaluate_rates<D>(p, houle::GhostSet<D>{}, w, eos, g, none);
  const auto with = evaluate_rates<D>(p, houle::GhostSet<D>{}, w, eos, g,
                                      delta_options<D>(eos, FluxJump::linear));
  std::vector<double> scale;
  const std::vector<double> d = brute_force_delta<D>(p, w, scale);
  double worst = 0.0, largest = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    worst = std::max(worst, std::abs(with.drhodt[i] - base.drhodt[i] - d[i]) / scale[i]);
    largest = std::max(largest, std::abs(d[i]));
    // The momentum equation does not see the density diffusion.
    EXPECT_EQ(norm(with.dudt[i] - base.dudt[i]), 0.0) << i;
  }
  std::printf("[ measured ] %dD delta-SPH vs brute-force psi_ij formula: %.2e of sum |terms| "
              "(largest |D_i| %.3g kg/m^3/s)\n",
              D, worst, largest);
  // Measured 4e-15 (2D) / 5e-15 (3D): the same sums in another order, and the pair term's
  // drho/dt is that of the whole right-hand side less the rest (the difference of two O(rho c0/h)
  // numbers costs about two digits); allowed 1e-12.
  EXPECT_LT(worst, 1e-12);
  EXPECT_GT(largest, 1.0) << "the random state should have a density diffusion to compare";
}

// Zero for a linear density field with the renormalised gradient, at the free edges and corners of
// a block too (psi_ij vanishes); with the plain jump (Molteni & Colagrossi 2009) it does not.
TYPED_TEST(DeltaSphTest, LinearDensityFieldHasNoDiffusionEvenAtTheEdges) {
  constexpr int D = TypeParam::value;
  std::array<int, D> n;
  n.fill(D == 2 ? 16 : 9);
  houle::ParticleSet<D> p = make_block<D>(n, kDx, kRho0);
  Vec<D> slope;
  for (int k = 0; k < D; ++k)
    slope[k] = 0.01 * kRho0 * (k + 1) / (n[0] * kDx);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.rho[i] = kRho0 + houle::dot(slope, p.pos[i]);
    p.mass[i] = p.rho[i] * power(kDx, D);
  }
  const houle::TruncatedGaussian<D> w(kEps);
  const houle::TaitEos eos(kRho0, kC0);
  const Vec<D> g0 = Vec<D>::zero();
  const auto plain =
      evaluate_rates(p, houle::GhostSet<D>{}, w, eos, g0, delta_options<D>(eos, FluxJump::plain));
  const auto linear =
      evaluate_rates(p, houle::GhostSet<D>{}, w, eos, g0, delta_options<D>(eos, FluxJump::linear));
  double plain_max = 0.0, linear_max = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    plain_max = std::max(plain_max, std::abs(plain.drhodt[i]));
    linear_max = std::max(linear_max, std::abs(linear.drhodt[i]));
  }
  std::printf("[ measured ] %dD linear field, delta-SPH: max |drho/dt| plain jump %.3e, "
              "renormalised %.3e\n",
              D, plain_max, linear_max);
  EXPECT_GT(plain_max, 0.1) << "the plain jump should diffuse a linear field at the edges";
  // Round-off: the jump is a difference of O(rho0) numbers (as the Rusanov test): 1e-9 of plain.
  EXPECT_LT(linear_max, 1e-9 * plain_max);
}

// A one-particle bump: delta-SPH lowers it, raises its neighbours, keeps sum V drho/dt = 0 to
// round-off, and is weaker than the Rusanov flux (same jump) by about 2 delta h c0 / (c0 r) at the
// neighbours' distance: between 0.1 and 0.4 for delta = 0.1, h = 1.33 dx.
TYPED_TEST(DeltaSphTest, DampsABumpConservativelyAndWeakerThanRusanov) {
  constexpr int D = TypeParam::value;
  std::array<int, D> n;
  n.fill(D == 2 ? 15 : 9);
  houle::ParticleSet<D> p = make_block<D>(n, kDx, kRho0);
  std::size_t centre = 0;
  const Vec<D> mid = filled<D>(0.5 * n[0] * kDx);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (norm2(p.pos[i] - mid) < norm2(p.pos[centre] - mid)) centre = i;
  p.rho[centre] *= 1.01;
  const houle::TruncatedGaussian<D> w(kEps);
  const houle::TaitEos eos(kRho0, kC0);
  const Vec<D> g0 = Vec<D>::zero();
  const auto d =
      evaluate_rates(p, houle::GhostSet<D>{}, w, eos, g0, delta_options<D>(eos, FluxJump::linear));
  auto rus = scheme_options(eos, kEps);
  rus.jump = FluxJump::linear;
  const auto r = evaluate_rates(p, houle::GhostSet<D>{}, w, eos, g0, rus);
  double sum_v = 0.0, sum_abs = 0.0;
  std::size_t raised = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double v = p.mass[i] / p.rho[i];
    sum_v += v * d.drhodt[i];
    sum_abs += v * std::abs(d.drhodt[i]);
    if (i != centre && norm2(p.pos[i] - p.pos[centre]) < 1.01 * kDx * kDx)
      raised += d.drhodt[i] > 0.0 ? 1 : 0;
  }
  const double ratio = d.drhodt[centre] / r.drhodt[centre];
  std::printf("[ measured ] %dD bump: delta-SPH / Rusanov at the bump %.4f, |sum V drho/dt| / "
              "sum V |drho/dt| = %.1e\n",
              D, ratio, std::abs(sum_v) / sum_abs);
  EXPECT_LT(d.drhodt[centre], 0.0);
  EXPECT_EQ(raised, std::size_t{2 * D}) << "each nearest neighbour of the bump gains density";
  EXPECT_LT(std::abs(sum_v), 1e-12 * sum_abs);
  // 2 delta h c0 / (c0 r) = 0.27 at r = dx, 0.13 at 2 dx: the bump's rate mixes both.
  EXPECT_GT(ratio, 0.1);
  EXPECT_LT(ratio, 0.4);
}

} // namespace
} // namespace houle_test
