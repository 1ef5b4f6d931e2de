#pragma once
// Symplectic kick-drift-kick (velocity Verlet) with the density advanced as the velocity is
// (docs/scheme.md 4): one right-hand side a step, whose rates are those the next step starts
// from. From U^n = (x, u, rho) at t^n and the rates a^n, D^n:
//   u^{n+1/2}   = u^n + dt/2 a^n,          rho^{n+1/2} = rho^n + dt/2 D^n,
//   x^{n+1}     = x^n + dt u^{n+1/2},
//   u*, rho*    = u^{n+1/2} + dt/2 a^n, rho^{n+1/2} + dt/2 D^n   (predicted at t^n + dt),
//   a^{n+1}, D^{n+1} = L(x^{n+1}, u*, rho*, t^n + dt),
//   u^{n+1}     = u^{n+1/2} + dt/2 a^{n+1}, rho^{n+1} = rho^{n+1/2} + dt/2 D^{n+1}.
// Second order. The rates see the predicted u* and rho*, off the state by O(dt^2): evaluated at
// u^{n+1/2} instead, the continuity equation (D depends on the velocity) would lose a
// -dt^2/4 dD/du (a^n + a^{n+1}) every step, a first-order error.
#include <array>
#include <span>

#include "integrate/ssp_runge_kutta.hpp"

namespace houle {

/// The step's quadrature for the time integrals of quantities known at the two ends (the wall
/// impulse, the walls' work): the trapezoid, dt (F^n + F^{n+1}) / 2, the weights the update
/// gives the two accelerations. Written as the Shu-Osher table whose weights b_s
/// (ssp_stage_weight) are 1/2 and 1/2 at t^n and t^n + dt: the integrals of the meters
/// (probes/wall_force.hpp, probes/energy_budget.hpp) then match the update exactly, as for RK.
inline constexpr std::array<SspStage, 2> kKickDriftKickEnds{{{0.0, 0.0}, {0.5, 1.0}}};

/// Right-hand sides a step of the named integrator evaluates ("rk3", "rk2", "kdk").
inline int rhs_per_step(const std::string& integrator) {
  if (integrator == "kdk") return 1;
  return static_cast<int>(ssp_stages(integrator).size());
}

} // namespace houle
