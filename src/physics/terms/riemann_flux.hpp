#pragma once
// The density flux of the Riemann solver in the continuity equation (scheme.md 10; Zhang, Hu &
// Adams 2017): D rho_i / Dt = 2 rho_i sum_j (u_i - v*) . grad_i W_ij V_j with the intermediate
// normal velocity U* = (U_L + U_R)/2 + (P_i - P_j) / (2 rho_bar c_bar). Its mean-velocity part is
// the velocity divergence (velocity_divergence.hpp); the rest is
//   rho_i r (P_i - P_j) / (rho_bar c_bar) F V_j,
// the Riemann form of the paper's Rusanov flux. The pressure jump is that of the density jump of
// density_jump.hpp at the pair's mean sound speed, P_j - P_i = c_bar^2 jump_ij (the acoustic
// linearisation; with the hydrostatic or linear jump it is the jump less the hydrostatic or
// linear part, as scheme.md 10 asks): the loop's f V_j times -(rho_i / rho_bar) c_bar r jump, and
// j's share with rho_j and the opposite jump.
#include <cmath>

#include "physics/pair_state.hpp"

namespace houle::terms {

template <int D, template <int> class Jump> struct RiemannFlux {
  static constexpr bool kNeedsGradient = Jump<D>::kNeedsGradient;
  explicit RiemannFlux(const TermSetup<D>& t) : jump(t) {}

  void add(const PairState<D>& s, PairShare& out) const {
    const double c = 0.5 * (s.i.c + s.j.c), rho = 0.5 * (s.i.rho + s.j.rho);
    const double flux = c * jump(s) * std::sqrt(s.r2) / rho;
    out.rate_i -= s.i.rho * flux;
    out.rate_j += s.j.rho * flux;
  }
  Jump<D> jump;
};

} // namespace houle::terms
