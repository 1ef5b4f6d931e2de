#pragma once
// Pressure gradient of the momentum equation (scheme.md 2; seed eq. 3):
//   D u_i / Dt = -(1/rho_i) sum_j (P_i + P_j) grad_i W_ij V_j + g.
// Symmetric in i and j, so the pair's forces on i and j are opposite: momentum is conserved.
#include "physics/pair_state.hpp"

namespace houle::terms {

template <int D> struct PressureGradient {
  static constexpr bool kNeedsGradient = false;
  explicit PressureGradient(const TermSetup<D>&) {}

  void add(const PairState<D>& s, PairShare& out) const {
    const double p = s.i.p + s.j.p;
    out.mom_i += p;
    out.mom_j += p;
  }
};

} // namespace houle::terms
