#pragma once
// The energy budget of a run (scheme.md 2, docs/running.md "Energy budget"): the change of the
// fluid's energy E = kinetic + potential + elastic (probes/diagnostics.hpp) split into what the
// boundaries and forcings put in or took out and what the scheme itself created or dissipated,
//   E(t) - E(0) = W_walls(t) - D_damping(t) + R(t),
// where
//   W_walls   = int sum_w F_w . u_w dt, the work of the moving walls on the fluid: F_w the force
//               of wall w on the fluid (probes/wall_force.hpp), u_w its prescribed velocity;
//               plus the work of the crossing safeguard's reflections, J_w . u_w per kick;
//   D_damping = int sum_i m_i u_i . (a_i - a'_i) dt, the energy the acceleration hook (the
//               damping zones, waves/damping_zone.hpp) removed: a_i the acceleration the scheme
//               computed, a'_i the one the hook left;
//   R         = the rest: the scheme's own creation (R > 0) or dissipation (R < 0) of energy.
// The integrals use the Runge-Kutta stage weights b_s (integrate/ssp_runge_kutta.hpp) with each
// stage's power at the stage's own time t^n + c_s dt, as the wall impulse does: dt sum_s b_s P_s
// is the quadrature the update itself applies to the accelerations.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "boundary/wall.hpp"
#include "core/particles.hpp"
#include "core/vec.hpp"
#include "integrate/ssp_runge_kutta.hpp"

namespace houle {

/// Power of the walls on the fluid, sum_w F_w . u_w (W; W/m in 2D): `force` the force of every
/// wall on the fluid (or the momentum it gave, for the work of an impulse), `walls` their states.
template <int D>
double wall_power(const std::vector<Vec<D>>& force, const std::vector<WallState<D>>& walls) {
  double p = 0.0;
  for (std::size_t w = 0; w < force.size() && w < walls.size(); ++w)
    p += dot(force[w], walls[w].velocity);
  return p;
}

/// Power that a modification of the accelerations (a -> a', the damping zones) adds to the
/// kinetic energy, sum_i m_i u_i . (a'_i - a_i) (W; W/m in 2D): negative when it removes energy.
/// A serial sum in particle order: the same on any number of threads.
template <int D>
double forcing_power(const ParticleSet<D>& p, const std::vector<Vec<D>>& before,
                     const std::vector<Vec<D>>& after) {
  double sum = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    sum += p.mass[i] * dot(p.vel[i], after[i] - before[i]);
  return sum;
}

/// Bit mask of the walls that move (those whose work can be nonzero), in the order of `walls`.
template <int D> std::uint64_t moving_walls(const std::vector<Wall<D>>& walls) {
  std::uint64_t mask = 0;
  for (std::size_t w = 0; w < walls.size() && w < 64; ++w)
    if (walls[w].motion) mask |= std::uint64_t{1} << w;
  return mask;
}

/// Time integrals of the walls' power and the forcing's power with the Runge-Kutta stage weights:
/// observe() the powers of every stage, end_step(dt) after the step.
class EnergyBudgetMeter {
public:
  explicit EnergyBudgetMeter(std::span<const SspStage> stages)
      : stages_(stages), stage_(stages.size(), Power{}) {}

  struct Power {
    double walls = 0.0;   ///< sum_w F_w . u_w at the stage (W)
    double forcing = 0.0; ///< sum_i m_i u_i . (a'_i - a_i) at the stage (W), <= 0 for damping
  };
  /// The powers of stage s of the current step (a run on several processes sums them over the
  /// processes before end_step, so that the integrals are global).
  Power& stage(std::size_t s) { return stage_[s]; }

  void end_step(double dt) {
    for (std::size_t s = 0; s < stages_.size(); ++s) {
      const double b = ssp_stage_weight(stages_, s) * dt;
      wall_work_ += stage_[s].walls * b;
      damping_removed_ -= stage_[s].forcing * b;
    }
  }

  /// Work of the walls' ghost forces on the fluid since t = 0 (J; J/m in 2D).
  double wall_work() const { return wall_work_; }
  /// Energy removed by the damping zones since t = 0 (J; J/m in 2D), >= 0 for damping.
  double damping_removed() const { return damping_removed_; }
  /// Continues from checkpointed integrals (src/sim/runner.cpp).
  void restore(double wall_work, double damping_removed) {
    wall_work_ = wall_work;
    damping_removed_ = damping_removed;
  }

private:
  std::span<const SspStage> stages_;
  std::vector<Power> stage_;
  double wall_work_ = 0.0, damping_removed_ = 0.0;
};

/// The statement "the scheme never creates energy", checked on a series: the rest R(t) of the
/// budget must never rise above
///   allowance = kTransient * S + kRoundoff * (N particles) * E_abs,
/// S = the largest of kinetic(t) + elastic(t) - elastic(0), |W_walls(t)| and D_damping(t) over the
/// series (the energy the flow moves about), E_abs = |kinetic| + |potential| + |elastic| at
/// t = 0 (the size of the sums whose difference R is: their round-off is N eps E_abs at worst).
/// Feed the rows in time order with add(); the verdict is ok().
struct EnergyCheck {
  static constexpr double kTransient = 1e-3; ///< of the energy scale S (docs/running.md)
  static constexpr double kRoundoff = 4.0 * std::numeric_limits<double>::epsilon();

  double scheme_change_max = 0.0; ///< max over the series of R(t) (J), 0 before any row
  double time_of_max = 0.0;       ///< when it was reached (s)
  double scheme_change_min = 0.0; ///< min over the series of R(t) (J): the dissipation
  double energy_scale = 0.0;      ///< S (J)
  double roundoff = 0.0;          ///< kRoundoff N E_abs (J), set by the first row
  double elastic0 = 0.0;          ///< elastic energy at the first row
  bool started = false;

  struct Row {
    double time, kinetic, potential, elastic, wall_work, damping_removed, scheme_change;
  };
  void add(const Row& r, std::size_t particles) {
    if (!started) {
      started = true;
      elastic0 = r.elastic;
      roundoff = kRoundoff * static_cast<double>(particles) *
                 (std::abs(r.kinetic) + std::abs(r.potential) + std::abs(r.elastic));
    }
    energy_scale = std::max(
        {energy_scale, r.kinetic + r.elastic - elastic0, std::abs(r.wall_work), r.damping_removed});
    if (r.scheme_change > scheme_change_max) {
      scheme_change_max = r.scheme_change;
      time_of_max = r.time;
    }
    scheme_change_min = std::min(scheme_change_min, r.scheme_change);
  }
  double allowance() const { return kTransient * energy_scale + roundoff; }
  /// True when R never rose above the allowance.
  bool ok() const { return scheme_change_max <= allowance(); }
};

/// The check over a whole series (rows in time order).
inline EnergyCheck check_energy(std::span<const EnergyCheck::Row> rows, std::size_t particles) {
  EnergyCheck c;
  for (const auto& r : rows)
    c.add(r, particles);
  return c;
}

} // namespace houle
