#pragma once
// Right-hand side of the weakly compressible Euler equations for a fluid particle i
// (scheme.md 2; seed eq. 3 with its typos corrected):
//   D u_i / Dt   = -(1/rho_i) sum_j (P_i + P_j) grad_i W_ij V_j + g            (momentum)
//   D rho_i / Dt = -rho_i sum_j u_ij . grad_i W_ij V_j                           (continuity)
//                  - eta_F sum_j c_ij (rho_j - rho_i - (rho0/c0^2) g.(x_j - x_i)) e_ij . grad_i W_ij V_j
// The second line is the Rusanov flux (Ferrari, Dumbser, Toro & Armanini 2009) with the
// hydrostatic correction of the jump (scheme.md 2), c_ij = max(c_i, c_j). With
// e_ij . grad_i W_ij = r F(r) and F < 0 it adds c_ij (rho_j - rho_i) |F| r V_j: a diffusion.
// An optional Monaghan artificial viscosity (off by default) adds -sum_j m_j Pi_ij grad_i W_ij.
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/vec.hpp"
#include "neighbors/neighbor_view.hpp"

namespace houle {

/// The density jump the Rusanov flux diffuses (scheme.md 2).
enum class FluxJump {
  plain,       ///< rho_j - rho_i (Ferrari et al. 2009, the paper's form)
  hydrostatic, ///< rho_j - rho_i - (rho0/c0^2) g.(x_j - x_i)
  linear,      ///< rho_j - rho_i - (<grad rho>_i + <grad rho>_j)/2 . (x_j - x_i): the jump between
               ///< the two states linearly reconstructed at the pair's midpoint (MUSCL-type)
};

struct FluidRatesOptions {
  double eta_flux = 1.0;        ///< coefficient of the Rusanov flux; 0 switches it off
  FluxJump jump = FluxJump::hydrostatic;
  double compressibility = 0.0; ///< rho0 / c0^2
  double alpha_viscosity = 0.0; ///< Monaghan artificial viscosity coefficient
  double eps = 0.0;             ///< smoothing length, for the artificial viscosity
};

template <int D> class FluidRates {
public:
  struct Accumulator {
    Vec<D> pressure_force; ///< sum_j (P_i + P_j) F x_ij V_j
    Vec<D> viscous;        ///< sum_j m_j Pi_ij F x_ij
    double divergence;     ///< sum_j u_ij . x_ij F V_j
    double flux;           ///< sum_j c_ij jump_ij r F V_j
    std::uint32_t count;   ///< neighbours visited, for the interaction counters
  };

  FluidRates(const NeighborView<D>& v, const Vec<D>& gravity, const FluidRatesOptions& opt,
             std::vector<Vec<D>>& dudt, std::vector<double>& drhodt,
             std::vector<std::uint32_t>& neighbours)
      : v_(v), g_(gravity), opt_(opt),
        hydro_g_(gravity * (opt.jump == FluxJump::hydrostatic ? opt.compressibility : 0.0)), dudt_(dudt),
        drhodt_(drhodt), neighbours_(neighbours) {}

  void pair(Accumulator& a, std::uint32_t i, std::uint32_t j, const Vec<D>& xij, double r2,
            double f) const {
    const double vj = v_.vol[j];
    ++a.count;
    a.pressure_force += xij * ((v_.p[i] + v_.p[j]) * f * vj);
    const Vec<D> uij = v_.vel[j] - v_.vel[i];
    const double uij_xij = dot(uij, xij);
    a.divergence += uij_xij * f * vj;
    if (opt_.eta_flux != 0.0) {
      // jump = rho_j - rho_i - (rho0/c0^2) g . (x_j - x_i), and x_j - x_i = -x_ij
      // (hydro_g_ is zero for the plain jump).
      double jump = v_.rho[j] - v_.rho[i] + dot(hydro_g_, xij);
      if (opt_.jump == FluxJump::linear) jump += 0.5 * dot(v_.grad_rho[i] + v_.grad_rho[j], xij);
      const double cij = std::max(v_.c[i], v_.c[j]);
      a.flux += cij * jump * std::sqrt(r2) * f * vj;
    }
    if (opt_.alpha_viscosity > 0.0 && uij_xij > 0.0) {
      // Approaching pair: v_ij . x_ij < 0 with v_ij = u_i - u_j = -u_ij (Monaghan 1992).
      const double h = opt_.eps;
      const double mu = -h * uij_xij / (r2 + 0.01 * h * h);
      const double cbar = 0.5 * (v_.c[i] + v_.c[j]);
      const double rhobar = 0.5 * (v_.rho[i] + v_.rho[j]);
      const double pi_ij = -opt_.alpha_viscosity * cbar * mu / rhobar;
      a.viscous += xij * (v_.mass[j] * pi_ij * f);
    }
  }

  void finish(std::uint32_t i, std::uint32_t fluid_index, const Accumulator& a) {
    const double rho = v_.rho[i];
    dudt_[fluid_index] = g_ - a.pressure_force * (1.0 / rho) - a.viscous;
    drhodt_[fluid_index] = -rho * a.divergence - opt_.eta_flux * a.flux;
    neighbours_[fluid_index] = a.count;
  }

private:
  const NeighborView<D>& v_;
  Vec<D> g_;
  FluidRatesOptions opt_;
  Vec<D> hydro_g_;
  std::vector<Vec<D>>& dudt_;
  std::vector<double>& drhodt_;
  std::vector<std::uint32_t>& neighbours_;
};

} // namespace houle
