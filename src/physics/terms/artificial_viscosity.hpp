#pragma once
// Monaghan's artificial viscosity (Monaghan 1992; scheme.md 2, off by default):
//   D u_i / Dt += -sum_j m_j Pi_ij grad_i W_ij,
//   Pi_ij = -alpha c_bar mu_ij / rho_bar for an approaching pair (v_ij . x_ij < 0, v_ij = u_i - u_j
//   = -u_ij), else 0;  mu_ij = h v_ij . x_ij / (r^2 + 0.01 h^2).
// In the loop's form (f V_j times mom_i, the sum divided by -rho_i): mom_i = rho_i rho_j Pi_ij,
// symmetric, so momentum is conserved.
#include "physics/pair_state.hpp"

namespace houle::terms {

template <int D> struct ArtificialViscosity {
  static constexpr bool kNeedsGradient = false;
  explicit ArtificialViscosity(const TermSetup<D>& t)
      : alpha(t.options.alpha_viscosity), h(t.options.eps) {}

  void add(const PairState<D>& s, PairShare& out) const {
    const double mu = -h * s.u_x / (s.r2 + 0.01 * h * h);
    const double pi =
        s.u_x > 0.0 ? -alpha * (0.5 * (s.i.c + s.j.c)) * mu / (0.5 * (s.i.rho + s.j.rho)) : 0.0;
    const double m = s.i.rho * s.j.rho * pi;
    out.mom_i += m;
    out.mom_j += m;
  }
  double alpha, h;
};

} // namespace houle::terms
