#pragma once
// delta-SPH density diffusion (scheme.md 10; Antuono, Colagrossi, Marrone & Molteni 2010,
// Comput. Phys. Commun. 181; Marrone et al. 2011):
//   D rho_i / Dt += delta h c0 sum_j psi_ij . grad_i W_ij V_j,
//   psi_ij = 2 (rho_j - rho_i) x_ji / r^2 - (<grad rho>_i + <grad rho>_j).
// With grad_i W_ij = F x_ij and x_ji . x_ij = -r^2, psi_ij . grad_i W_ij = -2 F jump_ij for the
// linearly reconstructed jump (density_jump.hpp): the loop's f V_j times -2 delta h c0 jump. It is
// the Rusanov flux with c_ij r replaced by 2 delta h c0 (about five times weaker at delta = 0.1)
// and, like it, zero for a linear density field with the linear jump. With the hydrostatic jump
// it is the form of Fourtakas et al. 2019; with the plain jump that of Molteni & Colagrossi 2009.
#include "physics/pair_state.hpp"

namespace houle::terms {

template <int D, template <int> class Jump> struct DeltaSph {
  static constexpr bool kNeedsGradient = Jump<D>::kNeedsGradient;
  explicit DeltaSph(const TermSetup<D>& t)
      : jump(t), k(2.0 * t.options.delta * t.options.eps * t.eos.c0()) {}

  void add(const PairState<D>& s, PairShare& out) const {
    const double flux = k * jump(s);
    out.rate_i -= flux;
    out.rate_j += flux;
  }
  Jump<D> jump;
  double k; ///< 2 delta h c0
};

} // namespace houle::terms
