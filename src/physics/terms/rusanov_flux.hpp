#pragma once
// The Rusanov flux of the continuity equation (scheme.md 2; seed eq. 3; Ferrari, Dumbser, Toro &
// Armanini 2009):
//   D rho_i / Dt += -eta_F sum_j c_ij jump_ij e_ij . grad_i W_ij V_j,   c_ij = max(c_i, c_j),
// with e_ij . grad_i W_ij = r F: the loop's f V_j times -eta_F c_ij jump r. With F < 0 it adds
// c_ij jump |F| r V_j, a diffusion of the density; the jump is one of density_jump.hpp.
#include <cmath>

#include "physics/pair_state.hpp"

namespace houle::terms {

template <int D, template <int> class Jump> struct RusanovFlux {
  static constexpr bool kNeedsGradient = Jump<D>::kNeedsGradient;
  explicit RusanovFlux(const TermSetup<D>& t) : jump(t), eta(t.options.eta_flux) {}

  void add(const PairState<D>& s, PairShare& out) const {
    const double flux = eta * max_of(s.i.c, s.j.c) * jump(s) * std::sqrt(s.r2);
    out.rate_i -= flux;
    out.rate_j += flux;
  }
  Jump<D> jump;
  double eta;
};

} // namespace houle::terms
