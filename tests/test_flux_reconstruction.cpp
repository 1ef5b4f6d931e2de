// The linearly reconstructed Rusanov jump (FluxJump::linear, physics/fluid_rates.hpp): with the
// renormalised density gradient of physics/density_gradient.hpp, the jump between the two states
// reconstructed at a pair's midpoint vanishes for any linear density field, also at free edges and
// corners where the kernel is truncated; this is what keeps a still tank hydrostatic where the
// plain jump diffuses the hydrostatic gradient and the g-corrected jump errs near the surface.
#include <cmath>
#include <gtest/gtest.h>

#include "test_helpers.hpp"

namespace houle_test {
namespace {

template <class T> class FluxReconstructionTest : public ::testing::Test {};
TYPED_TEST_SUITE(FluxReconstructionTest, Dimensions, DimensionNames);

// A free block (no walls) at rest with rho = rho0 (1 + 0.01 s . x / L): at rest the continuity
// rate is the pure flux. The linear jump must give zero everywhere (edges and corners included) to
// round-off relative to the plain flux of the same field; the plain jump must not.
TYPED_TEST(FluxReconstructionTest, LinearDensityFieldHasNoFluxEvenAtTheEdges) {
  constexpr int D = TypeParam::value;
  const double dx = 0.01, rho0 = 1000.0, c0 = 20.0, eps = 1.33 * dx;
  std::array<int, D> n;
  n.fill(D == 2 ? 16 : 9);
  houle::ParticleSet<D> p = make_block<D>(n, dx, rho0);
  Vec<D> slope;
  for (int k = 0; k < D; ++k)
    slope[k] = 0.01 * rho0 * (k + 1) / (n[0] * dx);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.rho[i] = rho0 + houle::dot(slope, p.pos[i]);
    p.mass[i] = p.rho[i] * power(dx, D);
  }
  const houle::TruncatedGaussian<D> kernel(eps);
  const houle::TaitEos eos(rho0, c0);
  houle::FluidRatesOptions opt = scheme_options(eos, eps);
  const Vec<D> no_gravity = Vec<D>::zero();

  opt.jump = houle::FluxJump::plain;
  const auto plain = evaluate_rates(p, houle::GhostSet<D>{}, kernel, eos, no_gravity, opt);
  opt.jump = houle::FluxJump::linear;
  const auto linear = evaluate_rates(p, houle::GhostSet<D>{}, kernel, eos, no_gravity, opt);

  double plain_max = 0.0, linear_max = 0.0, sum_v_drho = 0.0, sum_abs = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    plain_max = std::max(plain_max, std::abs(plain.drhodt[i]));
    linear_max = std::max(linear_max, std::abs(linear.drhodt[i]));
    const double v = p.mass[i] / p.rho[i];
    sum_v_drho += v * linear.drhodt[i];
    sum_abs += v * std::abs(plain.drhodt[i]);
  }
  std::printf("[ measured ] %dD linear field: max |drho/dt| plain jump %.3e, linear jump %.3e\n", D,
              plain_max, linear_max);
  EXPECT_GT(plain_max, 1.0) << "the plain jump should diffuse a linear field at the edges";
  // Round-off: the jump is a difference of O(rho0) numbers, so 1e-9 of the plain flux.
  EXPECT_LT(linear_max, 1e-9 * plain_max);
  EXPECT_LT(std::abs(sum_v_drho), 1e-12 * sum_abs) << "the linear jump must stay conservative";
}

// The reconstructed jump still diffuses what is not linear: a one-particle density bump decays,
// more slowly than with the plain jump, and the flux keeps the mass. At the bump the renormalised
// gradient vanishes by symmetry and each neighbour's points at the bump, so the reconstructed
// jump of each pair is the plain one less a fraction of it: 0 < rate(linear) / rate(plain) < 1.
TYPED_TEST(FluxReconstructionTest, LinearJumpStillDampsABump) {
  constexpr int D = TypeParam::value;
  const double dx = 0.01, rho0 = 1000.0, c0 = 20.0, eps = 1.33 * dx;
  std::array<int, D> n;
  n.fill(D == 2 ? 15 : 9);
  houle::ParticleSet<D> p = make_block<D>(n, dx, rho0);
  std::size_t centre = 0;
  Vec<D> mid;
  for (int k = 0; k < D; ++k)
    mid[k] = 0.5 * n[0] * dx;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (houle::norm2(p.pos[i] - mid) < houle::norm2(p.pos[centre] - mid)) centre = i;
  p.rho[centre] *= 1.01;
  const houle::TruncatedGaussian<D> kernel(eps);
  const houle::TaitEos eos(rho0, c0);
  houle::FluidRatesOptions opt = scheme_options(eos, eps);
  opt.jump = houle::FluxJump::plain;
  const auto plain = evaluate_rates(p, houle::GhostSet<D>{}, kernel, eos, Vec<D>::zero(), opt);
  opt.jump = houle::FluxJump::linear;
  const auto r = evaluate_rates(p, houle::GhostSet<D>{}, kernel, eos, Vec<D>::zero(), opt);
  const double ratio = r.drhodt[centre] / plain.drhodt[centre];
  double sum_v_drho = 0.0, sum_abs = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double v = p.mass[i] / p.rho[i];
    sum_v_drho += v * r.drhodt[i];
    sum_abs += v * std::abs(r.drhodt[i]);
  }
  std::printf(
      "[ measured ] %dD one-particle bump: drho/dt at the bump, linear / plain jump = %.4f; "
      "|sum V drho/dt| / sum V |drho/dt| = %.1e\n",
      D, ratio, std::abs(sum_v_drho) / sum_abs);
  EXPECT_LT(plain.drhodt[centre], 0.0);
  EXPECT_LT(r.drhodt[centre], 0.0);
  // Measured 0.949 (2D) and 0.980 (3D) at 80c697a: the reconstruction removes a few per cent of
  // the damping of a one-particle bump. Above 0.5: a reconstruction that cancelled most of it
  // (a wrong gradient, a doubled correction) would leave particle noise undamped.
  EXPECT_LT(ratio, 1.0);
  EXPECT_GT(ratio, 0.5);
  // Conservative to round-off (1e-12 of the sum of |terms|, as the linear-field test).
  EXPECT_LT(std::abs(sum_v_drho), 1e-12 * sum_abs);
}

} // namespace
} // namespace houle_test
