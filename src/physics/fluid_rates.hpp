#pragma once
// Right-hand side of the weakly compressible Euler equations for a fluid particle i
// (scheme.md 2; seed eq. 3 with its typos corrected):
//   D u_i / Dt   = -(1/rho_i) sum_j (P_i + P_j) grad_i W_ij V_j + g            (momentum)
//   D rho_i / Dt = -rho_i sum_j u_ij . grad_i W_ij V_j                           (continuity)
//                  - eta_F sum_j c_ij (rho_j - rho_i - (rho0/c0^2) g.(x_j - x_i)) e_ij . grad_i
//                  W_ij V_j
// The second line is the Rusanov flux (Ferrari, Dumbser, Toro & Armanini 2009) with the
// hydrostatic correction of the jump (scheme.md 2), c_ij = max(c_i, c_j). With
// e_ij . grad_i W_ij = r F(r) and F < 0 it adds c_ij (rho_j - rho_i) |F| r V_j: a diffusion.
// An optional Monaghan artificial viscosity (off by default) adds -sum_j m_j Pi_ij grad_i W_ij.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/vec.hpp"
#include "neighbors/neighbor_view.hpp"
#include "neighbors/symmetric_pair_loop.hpp"

// GCC's default tuning for AVX-512 machines (-march=native on Sapphire Rapids and others)
// prefers 256-bit vectors, so an 8-lane loop becomes two 4-lane halves; the pair loop's vectors
// ask for 512-bit registers instead (half the instructions; docs/performance.md, Third round).
#if defined(__AVX512F__) && defined(__GNUC__) && !defined(__clang__)
#define HOULE_WIDE_VECTORS [[gnu::target("prefer-vector-width=512")]]
#else
#define HOULE_WIDE_VECTORS
#endif

namespace houle {

/// The density jump the Rusanov flux diffuses (scheme.md 2).
enum class FluxJump {
  plain,       ///< rho_j - rho_i (Ferrari et al. 2009, the paper's form)
  hydrostatic, ///< rho_j - rho_i - (rho0/c0^2) g.(x_j - x_i)
  linear,      ///< rho_j - rho_i - (<grad rho>_i + <grad rho>_j)/2 . (x_j - x_i): the jump between
               ///< the two states linearly reconstructed at the pair's midpoint (MUSCL-type)
};

struct FluidRatesOptions {
  double eta_flux = 1.0; ///< coefficient of the Rusanov flux; 0 switches it off
  FluxJump jump = FluxJump::hydrostatic;
  double compressibility = 0.0; ///< rho0 / c0^2
  double alpha_viscosity = 0.0; ///< Monaghan artificial viscosity coefficient
  double eps = 0.0;             ///< smoothing length, for the artificial viscosity
};

/// How the density jump of the flux is formed inside the pair loop (a compile-time choice, so the
/// loop carries no branch on the options).
enum class JumpForm {
  none,   ///< no Rusanov flux (eta_F = 0)
  affine, ///< rho_j - rho_i + h . x_ij: the plain (h = 0) and the hydrostatic jump
  linear, ///< the linearly reconstructed jump (needs NeighborView::grad_rho)
};

/// The rates of every pair, visited once (neighbors/symmetric_pair_loop.hpp): the pair's share is
/// added to both particles with the signs of the swapped pair, x_ji = -x_ij, u_ji = -u_ij,
/// jump_ji = -jump_ij, F and c_ij symmetric. Pressure and sound speed follow from the densities
/// (Tait EOS), the mass from V rho. Per view entry it sums kSums doubles:
/// * [0, D): sum_j (P_i + P_j) F x_ij V_j + rho_i sum_j m_j Pi_ij F x_ij, divided by -rho_i at
///   the end;
/// * D: D rho_i / Dt = sum_j F V_j (-rho_i u_ij . x_ij - eta_F c_ij jump_ij r);
/// and one tally, the pair interactions (every neighbour of every fluid particle counts once for
/// that particle: a fluid pair counts twice, a fluid-ghost pair once), which the loop returns.
template <int D, JumpForm J = JumpForm::affine, bool Viscosity = false> class FluidRates {
public:
  static constexpr int kSums = D + 1;
  static constexpr int kTallies = 1;

  FluidRates(const NeighborView<D>& v, const Vec<D>& gravity, const FluidRatesOptions& opt,
             std::vector<Vec<D>>& dudt, std::vector<double>& drhodt)
      : v_(v), g_(gravity), opt_(opt),
        hydro_g_(gravity * (opt.jump == FluxJump::hydrostatic ? opt.compressibility : 0.0)),
        dudt_(dudt), drhodt_(drhodt) {}

  /// One pair; si and sj index the sums (SumRef or double*), si with room for the tally.
  void pair(auto si, auto sj, std::uint32_t i, std::uint32_t j, const Vec<D>& xij, double r2,
            double f) const {
    const TaitEos& eos = v_.eos;
    const double vi = v_.vol[i], vj = v_.vol[j];
    const double rhoi = v_.rho[i], rhoj = v_.rho[j];
    const double pf = (eos.pressure(rhoi) + eos.pressure(rhoj)) * f;
    const Vec<D> uij = v_.velocity(j) - v_.velocity(i);
    const double uij_xij = dot(uij, xij);
    double rate_i = -rhoi * uij_xij, rate_j = -rhoj * uij_xij;
    if constexpr (J != JumpForm::none) {
      // jump = rho_j - rho_i - (rho0/c0^2) g . (x_j - x_i), and x_j - x_i = -x_ij
      // (hydro_g_ is zero for the plain jump).
      double jump = rhoj - rhoi + dot(hydro_g_, xij);
      if constexpr (J == JumpForm::linear) jump += 0.5 * dot(v_.grad_rho[i] + v_.grad_rho[j], xij);
      const double flux = opt_.eta_flux * std::max(eos.sound_speed(rhoi), eos.sound_speed(rhoj)) *
                          jump * std::sqrt(r2);
      rate_i -= flux;
      rate_j += flux;
    }
    double fi = pf * vj, fj = pf * vi;
    if constexpr (Viscosity) {
      if (uij_xij > 0.0) {
        // Approaching pair: v_ij . x_ij < 0 with v_ij = u_i - u_j = -u_ij (Monaghan 1992).
        const double h = opt_.eps;
        const double mu = -h * uij_xij / (r2 + 0.01 * h * h);
        const double cbar = 0.5 * (eos.sound_speed(rhoi) + eos.sound_speed(rhoj));
        const double rhobar = 0.5 * (rhoi + rhoj);
        const double pi_f = -opt_.alpha_viscosity * cbar * mu / rhobar * f;
        fi += v_.mass(j) * pi_f * rhoi;
        fj += v_.mass(i) * pi_f * rhoj;
      }
    }
    for (int k = 0; k < D; ++k) {
      si[k] += xij[k] * fi;
      sj[k] -= xij[k] * fj;
    }
    si[D] += f * vj * rate_i;
    sj[D] += f * vi * rate_j;
    si[D + 1] += (v_.is_ghost(i) ? 0.0 : 1.0) + (v_.is_ghost(j) ? 0.0 : 1.0);
  }

  /// pair() for every candidate l in [b, e) of entry i, vectorised over l: every candidate is
  /// evaluated and those outside the support contribute F = 0 (no branch). The same formulas as
  /// pair(), the sums of i per vector lane, added up at the end of the range; the sums of l are the
  /// arrays sums + m n (structure of arrays), read and written with plain vector loads and stores.
  /// The loop runs over whole vectors of kLanes consecutive entries: [b, e) is widened to a
  /// multiple of kLanes inside `reach` (entries no other thread touches meanwhile), the lanes
  /// outside [b, e) masked (F = 0: they add exact zeros). A fixed trip count of kLanes per vector
  /// lets GCC emit straight vector code with no scalar remainder (with a variable trip count it ran
  /// the scalar remainder for every range shorter than 15). Where `reach` is shorter than one
  /// vector, pair() runs on the neighbours. 2D and 3D: with the view's positions and velocities
  /// as a structure of arrays GCC vectorises the 3D loop too (it did not with stride-3 positions,
  /// when 3D used pair(); the vector loop takes half its time, docs/performance.md, Third round).
  template <class Kernel>
  void range(double* si, double* __restrict sums, std::size_t n, std::uint32_t i, std::uint32_t b,
             std::uint32_t e, typename CellGrid<D>::Range reach, const Kernel& kernel) const {
    const std::size_t m = e - b;
    const std::size_t width = (m + kLanes - 1) / kLanes * kLanes;
    if (reach.end - reach.begin < width) {
      const double radius2 = kernel.radius2();
      for (std::uint32_t l = b; l < e; ++l) {
        const Vec<D> xil = v_.position(i) - v_.position(l);
        const double r2 = norm2(xil);
        if (r2 < radius2)
          pair(SumRef{si, 1}, SumRef{sums + l, n}, i, l, xil, r2, kernel.gradient_factor(r2));
      }
      return;
    }
    // The widened span [first, first + width): from b, moved back where it would pass reach.
    const std::size_t first = std::min<std::size_t>(b, reach.end - width);
    vectors(si, sums, n, i, first, first + width, b, e, kernel);
  }

  void finish(std::uint32_t i, std::uint32_t fluid_index, SumRef s) {
    const double inv_rho = 1.0 / v_.rho[i];
    Vec<D> a;
    for (int k = 0; k < D; ++k)
      a[k] = g_[k] - s[k] * inv_rho;
    dudt_[fluid_index] = a;
    drhodt_[fluid_index] = s[D];
  }

private:
  static constexpr std::size_t kLanes = 8; ///< doubles per AVX-512 vector
  static constexpr double kBeyond = 1e300; ///< r^2 of a masked lane

  /// The vectors of range(): the entries of [first, last) (a multiple of kLanes), those outside
  /// [b, e) masked out. The sums of i are kept per lane over all the vectors and added up once at
  /// the end (not once per vector: the horizontal sums cost a quarter of a vector's instructions).
  template <class Kernel>
  HOULE_WIDE_VECTORS void vectors(double* si, double* __restrict sums, std::size_t n,
                                  std::uint32_t i, std::size_t first, std::size_t last,
                                  std::size_t b, std::size_t e, const Kernel& kernel) const {
    const TaitEos& eos = v_.eos;
    // Separate restrict pointers per component (the view is a structure of arrays): GCC then
    // loads each with plain vector loads. In 2D the third ones alias the second and are unused.
    const double* __restrict x0 = v_.x[0].data();
    const double* __restrict x1 = v_.x[1].data();
    const double* __restrict x2 = v_.x[D - 1].data();
    const double* __restrict u0 = v_.u[0].data();
    const double* __restrict u1 = v_.u[1].data();
    const double* __restrict u2 = v_.u[D - 1].data();
    const double* __restrict rho = v_.rho.data();
    const double* __restrict vol = v_.vol.data();
    const std::uint32_t* __restrict src = v_.source.data();
    const std::uint32_t nf = static_cast<std::uint32_t>(v_.num_fluid);
    [[maybe_unused]] const double* __restrict grad =
        v_.grad_rho.empty() ? nullptr : v_.grad_rho.data()->c.data();
    double* __restrict s0 = sums;
    double* __restrict s1 = sums + n;
    double* __restrict s2 = sums + (D - 1) * n;
    double* __restrict sd = sums + D * n;
    const double rhoi = rho[i], pi = eos.pressure(rhoi), vi = vol[i];
    [[maybe_unused]] const double ci = eos.sound_speed(rhoi), mi = vi * rhoi;
    const double fluid_i = src[i] < nf ? 1.0 : 0.0;
    const Vec<D> xi = v_.position(i), ui = v_.velocity(i);
    [[maybe_unused]] double gi[D], hg[D];
    for (int k = 0; k < D; ++k) {
      gi[k] = J == JumpForm::linear ? grad[std::size_t{i} * D + k] : 0.0;
      hg[k] = hydro_g_[k];
    }
    [[maybe_unused]] const double eta = opt_.eta_flux, h = opt_.eps, alpha = opt_.alpha_viscosity;
    // Per-lane sums of i: momentum (D), density rate, pair count.
    double acc[kSums + kTallies][kLanes] = {};
    for (std::size_t c = first; c < last; c += kLanes) {
      // The fluid flags of the lanes, read before the main loop: with a 32-bit load in it GCC
      // would size its vectors for 8 32-bit lanes (256 bits) and split every double in two.
      double fluid_j[kLanes];
      for (std::size_t q = 0; q < kLanes; ++q)
        fluid_j[q] = src[c + q] < nf ? 1.0 : 0.0;
#pragma omp simd
      for (std::size_t q = 0; q < kLanes; ++q) {
        const std::size_t j = c + q;
        double xij[D], uj[D], uij_xij = 0.0, r2 = 0.0;
        xij[0] = xi[0] - x0[j];
        xij[1] = xi[1] - x1[j];
        uj[0] = u0[j];
        uj[1] = u1[j];
        if constexpr (D == 3) {
          xij[D - 1] = xi[D - 1] - x2[j];
          uj[D - 1] = u2[j];
        }
        for (int k = 0; k < D; ++k) {
          r2 += xij[k] * xij[k];
          uij_xij += (uj[k] - ui[k]) * xij[k];
        }
        // A masked lane is given a distance beyond the support, hence F = 0.
        const double f = kernel.gradient_factor_or_zero(j >= b && j < e ? r2 : kBeyond);
        const double rhoj = rho[j], vj = vol[j];
        const double pf = (pi + eos.pressure(rhoj)) * f;
        double rate_i = -rhoi * uij_xij, rate_j = -rhoj * uij_xij;
        if constexpr (J != JumpForm::none) {
          double jump = rhoj - rhoi;
          for (int k = 0; k < D; ++k)
            jump += hg[k] * xij[k];
          if constexpr (J == JumpForm::linear)
            for (int k = 0; k < D; ++k)
              jump += 0.5 * (gi[k] + grad[j * D + k]) * xij[k];
          const double flux = eta * std::max(ci, eos.sound_speed(rhoj)) * jump * std::sqrt(r2);
          rate_i -= flux;
          rate_j += flux;
        }
        double fi = pf * vj, fj = pf * vi;
        if constexpr (Viscosity) {
          const double mu = -h * uij_xij / (r2 + 0.01 * h * h);
          const double pi_f = uij_xij > 0.0 ? -alpha * (0.5 * (ci + eos.sound_speed(rhoj))) * mu /
                                                  (0.5 * (rhoi + rhoj)) * f
                                            : 0.0;
          fi += vj * rhoj * pi_f * rhoi;
          fj += mi * pi_f * rhoj;
        }
        acc[0][q] += xij[0] * fi;
        acc[1][q] += xij[1] * fi;
        s0[j] -= xij[0] * fj;
        s1[j] -= xij[1] * fj;
        if constexpr (D == 3) {
          acc[D - 1][q] += xij[D - 1] * fi;
          s2[j] -= xij[D - 1] * fj;
        }
        acc[D][q] += f * vj * rate_i;
        sd[j] += f * vi * rate_j;
        // The tally: this pair counts once for i and once for j, for each that is a fluid particle.
        acc[D + 1][q] += f != 0.0 ? fluid_i + fluid_j[q] : 0.0;
      }
    }
    for (int m = 0; m < kSums + kTallies; ++m) {
      double t = 0.0;
      for (std::size_t q = 0; q < kLanes; ++q)
        t += acc[m][q];
      si[m] += t;
    }
  }

  const NeighborView<D>& v_;
  Vec<D> g_;
  FluidRatesOptions opt_;
  Vec<D> hydro_g_;
  std::vector<Vec<D>>& dudt_;
  std::vector<double>& drhodt_;
};

} // namespace houle
