// SPH gradient of a linear pressure field on a lattice (eps/dx = 1.33), in the bulk (more than
// 3 eps from the lattice box): the difference form sum_j (P_j - P_i) grad_i W_ij V_j, the
// symmetric form of the momentum equation sum_j (P_i + P_j) grad_i W_ij V_j, and the momentum
// equation itself through FluidRates (-rho_i du_i/dt = grad P with g = 0).
#include "neighbors/pair_loop.hpp"
#include "test_helpers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

using namespace houle;
using houle_test::DimensionNames;
using houle_test::Dimensions;

namespace {

/// Both SPH gradients of a field given per view entry.
template <int D> struct GradientProbe {
  struct Accumulator {
    Vec<D> diff, sym;
  };
  const NeighborView<D>& v;
  const std::vector<double>& field; ///< per view entry
  std::vector<Vec<D>>& diff_out;    ///< per fluid index
  std::vector<Vec<D>>& sym_out;

  void pair(Accumulator& a, std::uint32_t k, std::uint32_t l, const Vec<D>& xkl, double,
            double f) const {
    const Vec<D> grad = xkl * f; // grad_k W_kl
    a.diff += grad * ((field[l] - field[k]) * v.vol[l]);
    a.sym += grad * ((field[k] + field[l]) * v.vol[l]);
  }
  void finish(std::uint32_t, std::uint32_t fi, const Accumulator& a) {
    diff_out[fi] = a.diff;
    sym_out[fi] = a.sym;
  }
};

template <int D> struct Setup {
  static constexpr double dx = 0.01, eps = 1.33 * dx, p0 = 2000.0;
  std::array<int, D> n;
  Vec<D> lo = Vec<D>::zero(), hi, grad_p;
  Setup() {
    n.fill(D == 2 ? 36 : 18);
    for (int k = 0; k < D; ++k)
      hi[k] = n[static_cast<std::size_t>(k)] * dx;
    const double g[3] = {300.0, -500.0, 200.0}; // Pa/m, not along an axis
    for (int k = 0; k < D; ++k)
      grad_p[k] = g[k];
  }
  double pressure(const Vec<D>& x) const { return p0 + dot(grad_p, x); }
  bool bulk(const Vec<D>& x) const { return houle_test::in_bulk(x, lo, hi, 3.0 * eps); }
};

template <class T> class SphOperatorsTest : public ::testing::Test {};
TYPED_TEST_SUITE(SphOperatorsTest, Dimensions, DimensionNames);

TYPED_TEST(SphOperatorsTest, LinearPressureGradientRecoveredInBulk) {
  constexpr int D = TypeParam::value;
  const Setup<D> s;
  const TruncatedGaussian<D> w(s.eps);
  const TaitEos eos(1000.0, 20.0);
  const auto p = houle_test::make_block<D>(s.n, s.dx, 1000.0);
  NeighborView<D> v;
  v.build(p, GhostSet<D>{}, eos, w.radius());
  std::vector<double> field(v.size());
  for (std::size_t k = 0; k < v.size(); ++k)
    field[k] = s.pressure(v.position(k));
  std::vector<Vec<D>> diff(p.size()), sym(p.size());
  GradientProbe<D> probe{v, field, diff, sym};
  for_each_fluid_pair(v, w, probe);

  double worst_diff = 0.0, worst_sym = 0.0;
  std::size_t bulk = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!s.bulk(p.pos[i])) continue;
    ++bulk;
    worst_diff = std::max(worst_diff, norm(diff[i] - s.grad_p) / norm(s.grad_p));
    worst_sym = std::max(worst_sym, norm(sym[i] - s.grad_p) / norm(s.grad_p));
  }
  std::printf("[ measured ] %dD bulk (%zu particles): worst relative error of grad P: difference "
              "form %.2e, symmetric form %.2e\n",
              D, bulk, worst_diff, worst_sym);
  ASSERT_GT(bulk, 100u);
  // The error is that of the lattice first moment of the truncated kernel: measured 9.76e-4 (2D)
  // and 4.54e-4 (3D) at 80c697a, allowed 2e-3 (the requirement is 1 %); the symmetric form adds
  // 2 P_i sum_j grad W V_j, zero by lattice symmetry up to round-off (~1e-16 P0 / (dx |grad P|)
  // ~ 1e-11 relative).
  EXPECT_LT(worst_diff, 2e-3);
  EXPECT_LT(worst_sym, 2e-3);
  // The two forms agree much more closely than either agrees with grad P: their difference is the
  // round-off of the symmetric cancellation.
  for (std::size_t i = 0; i < p.size(); ++i)
    if (s.bulk(p.pos[i])) {
      EXPECT_LT(norm(sym[i] - diff[i]) / norm(s.grad_p), 1e-9) << i;
    }
}

// The momentum equation of FluidRates, with the density set so that the EOS gives the linear
// pressure field and the masses so that V_j = dx^D: -rho_i du_i/dt = grad P in the bulk.
TYPED_TEST(SphOperatorsTest, MomentumEquationRecoversPressureGradient) {
  constexpr int D = TypeParam::value;
  const Setup<D> s;
  const TruncatedGaussian<D> w(s.eps);
  const TaitEos eos(1000.0, 20.0);
  auto p = houle_test::make_block<D>(s.n, s.dx, 1000.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.rho[i] = eos.density(s.pressure(p.pos[i]));
    p.mass[i] = p.rho[i] * houle_test::power(s.dx, D);
  }
  const auto r = houle_test::evaluate_rates<D>(p, GhostSet<D>{}, w, eos, Vec<D>::zero(),
                                               houle_test::scheme_options(eos, s.eps));
  double worst = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!s.bulk(p.pos[i])) continue;
    worst = std::max(worst, norm(r.dudt[i] * (-p.rho[i]) - s.grad_p) / norm(s.grad_p));
  }
  std::printf("[ measured ] %dD momentum equation: worst relative error of -rho du/dt vs grad P "
              "%.2e\n",
              D, worst);
  // Measured as above (9.76e-4 in 2D, 4.54e-4 in 3D), allowed 2e-3 (the EOS round trip adds
  // ~1e-12 relative to P).
  EXPECT_LT(worst, 2e-3);
}

} // namespace
