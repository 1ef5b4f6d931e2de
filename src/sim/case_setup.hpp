#pragma once
// From a validated case description to a ready solver: particles on their lattice with the
// hydrostatic initial density, walls with their motions, the sound speed and the domain.
#include <memory>
#include <string>
#include <vector>

#include "io/case_config.hpp"
#include "sim/solver.hpp"
#include "waves/damping_zone.hpp"

namespace houle {

/// Largest water depth H: highest fluid top minus lowest fluid bottom (vertical axis).
double water_depth(const CaseConfig& c);
/// |g|.
double gravity_magnitude(const CaseConfig& c);
/// c0 as given, or c0_factor * sqrt(g H).
double sound_speed(const CaseConfig& c);

template <int D> Vec<D> to_vec(const std::vector<double>& v) {
  Vec<D> r;
  for (int k = 0; k < D; ++k) r[k] = v[static_cast<std::size_t>(k)];
  return r;
}

/// The wall motion law of a spec, or null for a fixed wall; g = |gravity| for the wave-makers.
std::shared_ptr<const WallMotion> make_motion(const MotionSpec& m, double g = 9.81);

/// The damping zones of the case ([[damping]], src/waves/damping_zone.hpp).
std::vector<waves::DampingZone> make_damping_zones(const CaseConfig& c);
/// Installs the case's damping zones as the solver's acceleration hook (none: nothing changes).
/// make_solver calls it.
template <int D> void install_damping(Solver<D>& solver, const CaseConfig& c);

template <int D> ParticleSet<D> make_particles(const CaseConfig& c);
template <int D> std::vector<Wall<D>> make_walls(const CaseConfig& c);
template <int D> Solver<D> make_solver(const CaseConfig& c);
/// The box outside which a particle counts as escaped (domain.min/max, or automatic).
template <int D> void domain_box(const CaseConfig& c, Vec<D>& lo, Vec<D>& hi);

} // namespace houle
