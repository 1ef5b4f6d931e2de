#pragma once
// Velocity divergence of the continuity equation (scheme.md 2; seed eq. 3):
//   D rho_i / Dt = -rho_i sum_j u_ij . grad_i W_ij V_j,   u_ij = u_j - u_i.
// u_ij . x_ij is unchanged by the swap (both change sign), so j's share is -rho_j u_ij . x_ij.
#include "physics/pair_state.hpp"

namespace houle::terms {

template <int D> struct VelocityDivergence {
  static constexpr bool kNeedsGradient = false;
  explicit VelocityDivergence(const TermSetup<D>&) {}

  void add(const PairState<D>& s, PairShare& out) const {
    out.rate_i += -s.i.rho * s.u_x;
    out.rate_j += -s.j.rho * s.u_x;
  }
};

} // namespace houle::terms
