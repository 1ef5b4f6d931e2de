// Momentum conservation of the pressure term (scheme.md 2) on a free blob (a disc or ball of
// lattice particles, random velocities, 1 % random density perturbations, unequal masses, no
// walls, no gravity): the pair force m_i du_i = -(m_i/rho_i)(P_i + P_j) F x_ij (m_j/rho_j) is
// antisymmetric, FluidRates equals the formulas of scheme.md 2 evaluated by brute force, the total
// force vanishes to round-off, and 20 SSP-RK3 steps of the Solver keep the total momentum and the
// mass. Each with and without Monaghan's artificial viscosity (scheme.md 2,
// `scheme.artificial_viscosity`), whose pair term is antisymmetric too.
#include "sim/solver.hpp"
#include "test_helpers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <random>

using namespace houle;
using houle_test::DimensionNames;
using houle_test::Dimensions;

namespace {

constexpr double kDx = 0.01, kEps = 1.33 * kDx, kRho0 = 1000.0, kC0 = 20.0;

template <int D> ParticleSet<D> random_blob(std::uint64_t seed) {
  const double radius = (D == 2 ? 8.0 : 5.0) * kDx;
  auto p = houle_test::make_ball<D>(radius, kDx, kRho0, houle_test::filled<D>(0.5));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.rho[i] = kRho0 * (1.0 + 0.01 * u(rng));
    p.mass[i] *= 1.0 + 0.05 * u(rng);
    for (int k = 0; k < D; ++k)
      p.vel[i][k] = 0.02 * kC0 * u(rng);
  }
  return p;
}

template <class T> class MomentumTest : public ::testing::Test {};
TYPED_TEST_SUITE(MomentumTest, Dimensions, DimensionNames);

// The pair force of the momentum equation is antisymmetric in i, j.
TYPED_TEST(MomentumTest, PairForceIsAntisymmetric) {
  constexpr int D = TypeParam::value;
  const auto p = random_blob<D>(1);
  const TruncatedGaussian<D> w(kEps);
  const TaitEos eos(kRho0, kC0);
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = 0; j < p.size(); ++j) {
      const Vec<D> xij = p.pos[i] - p.pos[j];
      if (i == j || norm2(xij) >= w.radius2()) continue;
      ++pairs;
      auto force = [&](std::size_t a, std::size_t b) {
        const Vec<D> x = p.pos[a] - p.pos[b];
        return x * (-(p.mass[a] / p.rho[a]) * (eos.pressure(p.rho[a]) + eos.pressure(p.rho[b])) *
                    w.gradient_factor(norm2(x)) * (p.mass[b] / p.rho[b]));
      };
      const Vec<D> fij = force(i, j), fji = force(j, i);
      // Tolerance 1e-15 of |f_ij|: the same factors multiplied in a different order.
      EXPECT_LT(norm(fij + fji), 1e-15 * norm(fij)) << i << " " << j;
    }
  EXPECT_GT(pairs, 10 * p.size());
}

// FluidRates against scheme.md 2 evaluated by brute force over all pairs, in a random state with
// gravity and the hydrostatic flux correction on, without and with Monaghan's (1992) artificial
// viscosity: du_i/dt -= sum_j m_j Pi_ij grad_i W_ij, Pi_ij = -alpha cbar mu_ij / rhobar for an
// approaching pair (v_ij . x_ij < 0, v_ij = u_i - u_j), mu_ij = eps v_ij . x_ij / (r^2 + 0.01
// eps^2).
template <int D> void rates_match_brute_force(double alpha) {
  const auto p = random_blob<D>(2);
  const TruncatedGaussian<D> w(kEps);
  const TaitEos eos(kRho0, kC0);
  Vec<D> g = Vec<D>::zero();
  g[kVertical<D>] = -9.81;
  auto opt = houle_test::scheme_options(eos, kEps);
  opt.alpha_viscosity = alpha;
  const auto r = houle_test::evaluate_rates<D>(p, GhostSet<D>{}, w, eos, g, opt);
  std::size_t approaching = 0;
  const double k = kRho0 / (kC0 * kC0);
  double worst_u = 0.0, worst_rho = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    Vec<D> force = Vec<D>::zero();
    double div = 0.0, flux = 0.0, scale_rho = 0.0, scale_u = 0.0;
    const double pi = eos.pressure(p.rho[i]);
    for (std::size_t j = 0; j < p.size(); ++j) {
      const Vec<D> xij = p.pos[i] - p.pos[j];
      const double r2 = norm2(xij);
      if (i == j || r2 >= w.radius2()) continue;
      const double r = std::sqrt(r2), vj = p.mass[j] / p.rho[j];
      const Vec<D> grad = xij * w.gradient_factor(r2); // grad_i W_ij
      const Vec<D> e = xij * (1.0 / r);
      const Vec<D> uij = p.vel[j] - p.vel[i];
      const double cij = std::max(eos.sound_speed(p.rho[i]), eos.sound_speed(p.rho[j]));
      const double jump = p.rho[j] - p.rho[i] - k * dot(g, p.pos[j] - p.pos[i]);
      force += grad * ((pi + eos.pressure(p.rho[j])) * vj);
      const Vec<D> vij = p.vel[i] - p.vel[j];
      if (dot(vij, xij) < 0.0) {
        ++approaching;
        const double mu = kEps * dot(vij, xij) / (r2 + 0.01 * kEps * kEps);
        const double cbar = 0.5 * (eos.sound_speed(p.rho[i]) + eos.sound_speed(p.rho[j]));
        const double pij = -alpha * cbar * mu / (0.5 * (p.rho[i] + p.rho[j]));
        force += grad * (p.rho[i] * p.mass[j] * pij);
        scale_u += std::abs(p.rho[i] * p.mass[j] * pij) * norm(grad);
      }
      div += dot(uij, grad) * vj;
      flux += cij / p.rho[i] * jump * dot(e, grad) * vj;
      scale_u += std::abs(pi + eos.pressure(p.rho[j])) * norm(grad) * vj;
      scale_rho += (std::abs(dot(uij, grad)) + std::abs(cij / p.rho[i] * jump * dot(e, grad))) * vj;
    }
    const Vec<D> dudt = g - force * (1.0 / p.rho[i]);
    const double drhodt = -p.rho[i] * (div + flux);
    worst_u = std::max(worst_u, norm(dudt - r.dudt[i]) / (scale_u / p.rho[i]));
    worst_rho = std::max(worst_rho, std::abs(drhodt - r.drhodt[i]) / (p.rho[i] * scale_rho));
  }
  std::printf("[ measured ] %dD FluidRates vs brute-force scheme, alpha = %.2f: du %.2e, drho %.2e "
              "(relative to the sums of |terms|)\n",
              D, alpha, worst_u, worst_rho);
  // Tolerance 1e-13 of the sum of |terms|: the same sums in another order (plus sqrt, 1/r).
  EXPECT_LT(worst_u, 1e-13) << "alpha " << alpha;
  EXPECT_LT(worst_rho, 1e-13) << "alpha " << alpha;
  // The random velocities make about half the pairs approach: the viscous branch is exercised.
  EXPECT_GT(approaching, p.size());
}

TYPED_TEST(MomentumTest, RatesMatchSchemeFormulas) {
  for (const double alpha : {0.0, 0.1})
    rates_match_brute_force<TypeParam::value>(alpha);
}

// sum_i m_i du_i/dt = 0 to round-off for the free blob, without and with artificial viscosity.
TYPED_TEST(MomentumTest, TotalPressureForceVanishes) {
  constexpr int D = TypeParam::value;
  const auto p = random_blob<D>(3);
  const TruncatedGaussian<D> w(kEps);
  const TaitEos eos(kRho0, kC0);
  for (const double alpha : {0.0, 0.1}) {
    auto opt = houle_test::scheme_options(eos, kEps);
    opt.alpha_viscosity = alpha;
    const auto r = houle_test::evaluate_rates<D>(p, GhostSet<D>{}, w, eos, Vec<D>::zero(), opt);
    Vec<D> total = Vec<D>::zero();
    double scale = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      total += r.dudt[i] * p.mass[i];
      scale += p.mass[i] * norm(r.dudt[i]);
    }
    std::printf("[ measured ] %dD free blob (%zu particles), alpha = %.2f: |sum m du/dt| / sum m "
                "|du/dt| = %.2e\n",
                D, p.size(), alpha, norm(total) / scale);
    // Tolerance 1e-12 relative: the pair terms cancel pairwise up to the rounding of each
    // particle's sum (~50-250 terms of 1e-16) and of the total; 1e-12 leaves three orders of
    // margin.
    EXPECT_LT(norm(total), 1e-12 * scale) << "alpha " << alpha;
    EXPECT_GT(scale, 0.0);
  }
}

// 20 SSP-RK3 steps of the Solver on the free blob: total momentum constant to round-off, mass
// exactly unchanged (masses are never modified; the solver's reordering only permutes them);
// without and with artificial viscosity.
template <int D> void solver_conserves_momentum_and_mass(double alpha) {
  const auto p0 = random_blob<D>(4);
  SolverOptions opt;
  opt.alpha_viscosity = alpha;
  opt.dx = kDx;
  opt.eps = kEps;
  opt.rho0 = kRho0;
  opt.c0 = kC0;
  opt.integrator = "rk3";
  Solver<D> solver(p0, {}, Vec<D>::zero(), opt, houle_test::filled<D>(-100.0),
                   houle_test::filled<D>(100.0));

  auto momentum = [](const ParticleSet<D>& p, double& scale) {
    Vec<D> m = Vec<D>::zero();
    scale = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      m += p.vel[i] * p.mass[i];
      scale += p.mass[i] * norm(p.vel[i]);
    }
    return m;
  };
  // Sum of masses in id order: a fixed summation order, so "exactly unchanged" is meaningful.
  auto mass_by_id = [](const ParticleSet<D>& p) {
    std::vector<double> m(p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
      m[p.id[i]] = p.mass[i];
    double s = 0.0;
    for (double x : m)
      s += x;
    return s;
  };
  double scale0 = 0.0;
  const Vec<D> m0 = momentum(solver.particles(), scale0);
  const double mass0 = mass_by_id(solver.particles());
  double worst = 0.0, max_scale = scale0;
  for (int s = 0; s < 20; ++s) {
    solver.step(std::numeric_limits<double>::max());
    double scale = 0.0;
    const Vec<D> m = momentum(solver.particles(), scale);
    max_scale = std::max(max_scale, scale);
    worst = std::max(worst, norm(m - m0));
  }
  EXPECT_EQ(solver.step_count(), 20u);
  std::printf("[ measured ] %dD solver, alpha = %.2f, 20 RK3 steps (t = %.3e s): |P(t) - P(0)| / "
              "sum m|u| = %.2e\n",
              D, alpha, solver.time(), worst / max_scale);
  // Tolerance 1e-12 of sum_i m_i |u_i| (largest over the run): 60 stages each add ~1e-16 relative.
  EXPECT_LT(worst, 1e-12 * max_scale);
  // The blob did move: the test is not vacuous.
  double moved = 0.0;
  const auto& p = solver.particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    moved = std::max(moved, norm(p.pos[i] - p0.pos[p.id[i]]));
  EXPECT_GT(moved, 1e-3 * kDx);
  // Mass: exact (tolerance 0), and every particle keeps its own mass.
  ASSERT_EQ(p.size(), p0.size());
  EXPECT_EQ(mass_by_id(p), mass0);
  for (std::size_t i = 0; i < p.size(); ++i)
    EXPECT_EQ(p.mass[i], p0.mass[p.id[i]]);
}

TYPED_TEST(MomentumTest, SolverConservesMomentumAndMass) {
  for (const double alpha : {0.0, 0.1})
    solver_conserves_momentum_and_mass<TypeParam::value>(alpha);
}

} // namespace
