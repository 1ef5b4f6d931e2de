#pragma once
// The momentum dissipation of the low-dissipation Riemann solver (scheme.md 10; Zhang, Hu & Adams
// 2017, J. Comput. Phys. 335): the pair's pressure P_i + P_j of the momentum equation becomes
// 2 P* with
//   P* = (P_i + P_j)/2 + (beta/2) rho_bar c_bar (U_L - U_R),  beta = min(k max(U_L - U_R, 0) /
//   c_bar, 1)
// where U_L - U_R = (u_i - u_j) . e_ij along e_ij = x_ji / r (from i to j), that is u_ij . x_ij /
// r: positive when the pair approaches. The limiter (k = 3 in the paper) keeps the dissipation in
// compression, scaled by how fast the pair closes, and switches it off in expansion, so a wave's
// smooth orbital motion is hardly damped while an impact is. rho_bar and c_bar are the pair's
// means; the term is symmetric in i and j, so momentum is conserved.
#include <cmath>

#include "physics/pair_state.hpp"

namespace houle::terms {

template <int D> struct RiemannDissipation {
  static constexpr bool kNeedsGradient = false;
  explicit RiemannDissipation(const TermSetup<D>& t) : k(t.options.riemann_limiter) {}

  void add(const PairState<D>& s, PairShare& out) const {
    // U_L - U_R; r2 = 0 only in a masked lane of the particle itself (u_x = 0 there).
    const double du = s.u_x / std::sqrt(max_of(s.r2, 1e-300));
    const double rho = 0.5 * (s.i.rho + s.j.rho), c = 0.5 * (s.i.c + s.j.c);
    const double beta = min_of(k * max_of(du, 0.0) / c, 1.0);
    const double m = beta * rho * c * du;
    out.mom_i += m;
    out.mom_j += m;
  }
  double k; ///< the limiter's slope
};

} // namespace houle::terms
