// Tests of the truncated Gaussian kernel (scheme.md 1), one code path for 2D and 3D: the
// normalisation (by radial quadrature, and the closed forms N_2, N_3), the lattice sum at the
// default eps/dx = 1.33, the gradient (antisymmetry, finite differences of W, the first moment on a
// lattice) and the cut-off at 3 eps (W, and the pair loop never handing F beyond it).
#include "kernels/truncated_gaussian.hpp"
#include "neighbors/pair_loop.hpp"
#include "test_helpers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

using namespace houle;
using houle_test::DimensionNames;
using houle_test::Dimensions;

namespace {

/// Area of the unit circle's perimeter (2D) or the unit sphere's surface (3D), times s^(D-1).
template <int D> double shell(double s) {
  if constexpr (D == 2)
    return 2.0 * std::numbers::pi * s;
  else
    return 4.0 * std::numbers::pi * s * s;
}

/// Composite Simpson rule of f on [a, b] with n (even) intervals.
template <class F> double simpson(F&& f, double a, double b, int n) {
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int k = 1; k < n; ++k)
    s += (k % 2 ? 4.0 : 2.0) * f(a + k * h);
  return s * h / 3.0;
}

template <class T> class KernelTest : public ::testing::Test {};
TYPED_TEST_SUITE(KernelTest, Dimensions, DimensionNames);

// int W dV = 1, by radial quadrature of W itself, for several eps (the eps^D scaling).
TYPED_TEST(KernelTest, IntegratesToOne) {
  constexpr int D = TypeParam::value;
  for (double eps : {0.013, 1.0, 2.5}) {
    const TruncatedGaussian<D> w(eps);
    const double integral =
        simpson([&](double s) { return w.value(s * s) * shell<D>(s); }, 0.0, w.radius(), 4000);
    // Tolerance 1e-10 (relative; 1e-6 is the requirement): W is smooth on [0, 3 eps) and vanishes
    // at 3 eps, so Simpson with 4000 intervals is accurate to ~1e-14; 1e-10 still leaves margin.
    EXPECT_NEAR(integral, 1.0, 1e-10) << "eps = " << eps;
  }
}

// The closed forms N_2 = pi eps^2 (1 - 10 e^-9) and
// N_3 = pi^1.5 eps^3 erf(3) - 4 pi eps^3 e^-9 (3/2 + 9) against quadrature of their definition
// N_d = int_{|s|<3eps} (exp(-s^2/eps^2) - e^-9) dV.
TYPED_TEST(KernelTest, NormalisationMatchesQuadrature) {
  constexpr int D = TypeParam::value;
  const double e9 = std::exp(-9.0);
  for (double eps : {0.013, 1.0, 2.5}) {
    const double quad =
        simpson([&](double s) { return (std::exp(-s * s / (eps * eps)) - e9) * shell<D>(s); }, 0.0,
                3.0 * eps, 4000);
    const double closed = TruncatedGaussian<D>::normalisation(eps);
    // Tolerance 1e-11 relative: Simpson error ~1e-14 for this smooth integrand; a wrong term of
    // the closed form (e.g. 3/2 + 9 misprinted) would be off by more than 1e-5.
    EXPECT_NEAR(closed / quad, 1.0, 1e-11) << "eps = " << eps;
  }
}

// sum_j W(x_i - x_j) dx^D on an infinite lattice at eps/dx = 1.33.
TYPED_TEST(KernelTest, LatticeSumIsOne) {
  constexpr int D = TypeParam::value;
  const double dx = 0.01, eps = 1.33 * dx;
  const TruncatedGaussian<D> w(eps);
  const double vol = houle_test::power(dx, D);
  const double n_full = std::pow(std::numbers::pi, 0.5 * D) * houle_test::power(eps, D);
  double sum = 0.0, sum_untruncated = 0.0;
  houle_test::for_each_offset<D>(8, [&](const std::array<int, D>& o) {
    const double r2 = norm2(houle_test::to_vec<D>(o, dx));
    sum += w.value(r2) * vol;
    sum_untruncated += std::exp(-r2 / (eps * eps)) / n_full * vol;
  });
  std::printf("[ measured ] %dD lattice sum - 1 at eps/dx = 1.33: truncated %.3e, untruncated "
              "Gaussian %.3e\n",
              D, sum - 1.0, sum_untruncated - 1.0);
  // The untruncated Gaussian's lattice sum is 1 + 2D exp(-pi^2 (eps/dx)^2) + ... = 1 + 1e-7
  // (Poisson summation): tolerance 1e-6, the requirement.
  EXPECT_NEAR(sum_untruncated, 1.0, 1e-6);
  // The truncated kernel misses 1 by more. Truncation makes the summand non-smooth at r = 3 eps
  // (W' jumps by O(e^-9)), so the lattice sum is no longer spectrally accurate: the lattice points
  // of the ball r < 3 eps (45 in 2D, 251 in 3D) differ from its volume / dx^D (50.0, 266.1), and
  // each missing point is worth O(e^-9 / N_d); the shift and the Gaussian part give terms of
  // ~1e-4 that partly cancel. Measured: 2D +6.1e-6, 3D +7.5e-5. The tolerances are just above
  // these truncation errors (properties of the kernel at eps/dx = 1.33, not of the code).
  const double tol = D == 2 ? 1e-5 : 1e-4;
  EXPECT_NEAR(sum, 1.0, tol);
}

// grad_i W_ij = F(r) x_ij = -grad_j W_ji, exactly.
TYPED_TEST(KernelTest, GradientIsAntisymmetric) {
  constexpr int D = TypeParam::value;
  const double eps = 0.0133;
  const TruncatedGaussian<D> w(eps);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int tested = 0;
  while (tested < 200) {
    Vec<D> xi, xj;
    for (int k = 0; k < D; ++k) {
      xi[k] = 0.3 + u(rng) * 0.02;
      xj[k] = 0.3 + u(rng) * 0.02;
    }
    const Vec<D> xij = xi - xj, xji = xj - xi;
    if (norm2(xij) >= w.radius2()) continue;
    ++tested;
    const Vec<D> gi = xij * w.gradient_factor(norm2(xij));
    const Vec<D> gj = xji * w.gradient_factor(norm2(xji));
    // Exact (tolerance 0): IEEE subtraction is antisymmetric and |x_ij|^2 = |x_ji|^2 bit for bit.
    for (int k = 0; k < D; ++k)
      EXPECT_EQ(gi[k], -gj[k]);
  }
}

// F(r) x_ij against central finite differences of W at random points of the support.
TYPED_TEST(KernelTest, GradientMatchesFiniteDifference) {
  constexpr int D = TypeParam::value;
  const double eps = 0.0133;
  const TruncatedGaussian<D> w(eps);
  const double h = 1e-5 * eps;
  // Largest |grad W| = (2/eps^2)/N_d max_r (r exp(-r^2/eps^2)) = sqrt(2/e) / (eps N_d).
  const double gmax =
      std::sqrt(2.0 / std::exp(1.0)) / (eps * TruncatedGaussian<D>::normalisation(eps));
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0.0;
  int tested = 0;
  while (tested < 500) {
    Vec<D> x;
    for (int k = 0; k < D; ++k)
      x[k] = 3.0 * eps * u(rng);
    if (norm(x) > w.radius() - 2.0 * h) continue; // the FD stencil must not straddle the cut
    ++tested;
    const Vec<D> grad = x * w.gradient_factor(norm2(x));
    for (int k = 0; k < D; ++k) {
      const Vec<D> e = Vec<D>::unit(k) * h;
      const double fd = (w.value(norm2(x + e)) - w.value(norm2(x - e))) / (2.0 * h);
      worst = std::max(worst, std::abs(fd - grad[k]) / gmax);
    }
  }
  // Tolerance 1e-7 of max|grad W|: truncation (h/eps)^2 ~ 1e-10 and round-off
  // ~1e-16 W / h ~ 1e-11 relative; measured worst is printed.
  std::printf("[ measured ] %dD worst |FD - F x| / max|grad W| = %.2e\n", D, worst);
  EXPECT_LT(worst, 1e-7);
}

// sum_j (x_j - x_i) (x) grad_i W_ij V_j = +I on a lattice (equivalently sum_j x_ij (x) grad_i W_ij
// V_j = -I): the SPH gradient of the linear field x is the identity. The continuous integral is
// exactly I (integration by parts, W(3 eps) = 0).
TYPED_TEST(KernelTest, GradientFirstMomentIsIdentity) {
  constexpr int D = TypeParam::value;
  const double dx = 0.01, eps = 1.33 * dx;
  const TruncatedGaussian<D> w(eps);
  const double vol = houle_test::power(dx, D);
  double m[3][3] = {};
  houle_test::for_each_offset<D>(5, [&](const std::array<int, D>& o) {
    const Vec<D> xji = houle_test::to_vec<D>(o, dx); // x_j - x_i with x_i = 0
    const double r2 = norm2(xji);
    if (r2 == 0.0 || r2 >= w.radius2()) return;
    const Vec<D> grad = (-xji) * w.gradient_factor(r2); // grad_i W_ij = F x_ij
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b)
        m[a][b] += xji[a] * grad[b] * vol;
  });
  std::printf("[ measured ] %dD first moment: M_xx - 1 = %.3e\n", D, m[0][0] - 1.0);
  for (int a = 0; a < D; ++a)
    for (int b = 0; b < D; ++b) {
      if (a == b) {
        // Tolerance 2e-3: the lattice quadrature of the gradient is off by the lattice-point count
        // near the cut where F jumps by e^-9 terms; measured 2D -9.8e-4, 3D -4.5e-4 (the
        // Gaussian part alone is exact to ~1e-7).
        EXPECT_NEAR(m[a][b], 1.0, 2e-3) << a << b;
      } else {
        // Off-diagonal terms cancel by the lattice's mirror symmetry: round-off only.
        EXPECT_NEAR(m[a][b], 0.0, 1e-13) << a << b;
      }
    }
}

// W vanishes at and beyond 3 eps (exactly), is continuous there, and is positive inside.
TYPED_TEST(KernelTest, ValueVanishesBeyondSupport) {
  constexpr int D = TypeParam::value;
  const double eps = 0.0133;
  const TruncatedGaussian<D> w(eps);
  EXPECT_EQ(w.radius(), 3.0 * eps);
  EXPECT_EQ(w.radius2(), w.radius() * w.radius());
  // Exact zeros (tolerance 0): value() returns the literal 0 from r^2 >= (3 eps)^2 on.
  for (double r : {3.0 * eps, 3.0000001 * eps, 3.5 * eps, 10.0 * eps, 1e3 * eps})
    EXPECT_EQ(w.value(r * r), 0.0) << r / eps;
  // Just inside: W = (exp(-r^2/eps^2) - e^-9)/N_d -> 0 continuously; 1e-6 eps inside, W is
  // 2 r/eps^2 e^-9 dr / N_d ~ 7e-9 of W(0): tolerance 1e-8 of W(0).
  const double r_in = (3.0 - 1e-6) * eps;
  EXPECT_GT(w.value(r_in * r_in), 0.0);
  EXPECT_LT(w.value(r_in * r_in), 1e-8 * w.value(0.0));
  // W(0) = (1 - e^-9) / N_d.
  EXPECT_NEAR(w.value(0.0) * TruncatedGaussian<D>::normalisation(eps), 1.0 - std::exp(-9.0), 1e-15);
}

// The gradient factor F is only defined inside the support (its documented precondition): the
// pair loop is what makes it vanish beyond 3 eps. It must never hand a pair at r >= 3 eps, nor
// the pair (k, k), and must hand every other pair within 3 eps exactly once per fluid entry.
TYPED_TEST(KernelTest, PairLoopNeverUsesGradientBeyondSupport) {
  constexpr int D = TypeParam::value;
  const double dx = 0.01, eps = 1.33 * dx;
  const TruncatedGaussian<D> w(eps);
  const TaitEos eos(1000.0, 20.0);
  std::array<int, D> n;
  n.fill(D == 2 ? 14 : 9);
  auto p = houle_test::make_block<D>(n, dx, 1000.0);
  // Jitter so that distances near 3 eps occur with many values.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-0.3 * dx, 0.3 * dx);
  for (auto& x : p.pos)
    for (int k = 0; k < D; ++k)
      x[k] += u(rng);
  NeighborView<D> v;
  v.build(p, GhostSet<D>{}, eos, w.radius());

  struct Recorder {
    struct Accumulator {
      std::uint32_t count = 0;
    };
    const NeighborView<D>* view;
    double radius2;
    std::vector<std::uint32_t>* counts;
    int* bad;
    void pair(Accumulator& a, std::uint32_t k, std::uint32_t l, const Vec<D>& xkl, double r2,
              double f) const {
      if (k == l || r2 >= radius2 || r2 != norm2(view->position(k) - view->position(l)) ||
          !(xkl == view->position(k) - view->position(l)) || !(f < 0.0)) {
#pragma omp atomic
        ++*bad;
      }
      ++a.count;
    }
    void finish(std::uint32_t, std::uint32_t fi, const Accumulator& a) {
      (*counts)[fi] = a.count;
    }
  };
  std::vector<std::uint32_t> counts(p.size(), 0);
  int bad = 0;
  Recorder rec{&v, w.radius2(), &counts, &bad};
  for_each_fluid_pair(v, w, rec);
  EXPECT_EQ(bad, 0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::uint32_t brute = 0;
    for (std::size_t j = 0; j < p.size(); ++j)
      if (j != i && norm2(p.pos[i] - p.pos[j]) < w.radius2()) ++brute;
    // Exact count (tolerance 0): the same strict test r^2 < (3 eps)^2 on the same doubles.
    EXPECT_EQ(counts[i], brute) << i;
  }
}

} // namespace

// The pair loop's exponential (GaussianExp: table of exp(-k/32) times a Taylor polynomial of
// degree 6) against std::exp over the whole support: its truncation bound is d^7/7! < 6e-15 with
// d < 1/32, so 1e-14 relative leaves room for rounding only.
TEST(KernelGaussianExp, MatchesStdExpOverTheSupport) {
  const houle::GaussianExp fast;
  double worst = 0.0;
  for (int i = 0; i < 900000; ++i) {
    const double s = 9.0 * i / 900000.0;
    worst = std::max(worst, std::abs(fast(s) / std::exp(-s) - 1.0));
  }
  std::printf("[ measured ] GaussianExp worst relative error on [0, 9): %.2e\n", worst);
  EXPECT_LT(worst, 1e-14);
}
