#pragma once
// The solver's part of a checkpoint (io/checkpoint_file.hpp): the particles in their current
// order (every field of ParticleSet::for_each_named_field), the time, the last dt, the step and
// the accumulated counters, and the wall positions at the checkpoint time. The wall motions are
// pure functions of time (boundary/wall_motion.hpp): restoring the time restores them; their
// stored positions only verify that the case still moves them the same way.
#include <algorithm>
#include <fmt/format.h>
#include <string>
#include <type_traits>
#include <vector>

#include "io/checkpoint_file.hpp"
#include "parallel/global_checkpoint.hpp"
#include "sim/solver.hpp"

namespace houle {

namespace detail {

template <int D> std::vector<double> flatten(const std::vector<Vec<D>>& v) {
  std::vector<double> flat;
  flat.reserve(v.size() * D);
  for (const Vec<D>& x : v)
    for (int k = 0; k < D; ++k)
      flat.push_back(x[k]);
  return flat;
}

template <int D> void put_field(CheckpointWriter& w, const std::string& name, const auto& v) {
  using T = typename std::decay_t<decltype(v)>::value_type;
  if constexpr (std::is_same_v<T, Vec<D>>)
    w.put(name, std::span<const double>(flatten<D>(v)));
  else
    w.put(name, std::span<const T>(v));
}

template <int D>
void get_field(const CheckpointReader& r, const std::string& name, std::size_t n, auto& v) {
  using T = typename std::decay_t<decltype(v)>::value_type;
  const auto check = [&](std::size_t got, std::size_t want) {
    if (got != want)
      r.fail(CheckpointError::Kind::damaged,
             fmt::format("record '{}' has {} values, expected {}", name, got, want));
  };
  if constexpr (std::is_same_v<T, Vec<D>>) {
    const std::vector<double> flat = r.f64(name);
    check(flat.size(), n * D);
    v.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < D; ++k)
        v[i][k] = flat[i * D + static_cast<std::size_t>(k)];
  } else if constexpr (std::is_same_v<T, double>) {
    v = r.f64(name);
    check(v.size(), n);
  } else {
    static_assert(std::is_same_v<T, std::uint32_t>, "a particle field of a new type");
    v = r.u32(name);
    check(v.size(), n);
  }
}

template <int D> std::vector<double> wall_points(const Solver<D>& s, double t, bool velocity) {
  std::vector<Vec<D>> v;
  for (const auto& w : s.wall_states(t))
    v.push_back(velocity ? w.velocity : w.point);
  return flatten<D>(v);
}

} // namespace detail

/// The solver's records, of `particles` and history `h` (a run on several processes passes the
/// particles gathered from every process and the summed counters, src/parallel/
/// global_checkpoint.hpp); the walls from `s`.
template <int D>
void save_solver(CheckpointWriter& w, const Solver<D>& s, const ParticleSet<D>& particles,
                 const typename Solver<D>::History& h) {
  w.put("dimension", std::uint64_t{D});
  w.put("solver.time", h.time);
  w.put("solver.dt", h.dt);
  w.put("solver.steps", h.steps);
  w.put("solver.pair_interactions", h.pair_interactions);
  w.put("solver.rhs_evaluations", h.rhs_evaluations);
  w.put("solver.wall_crossings", h.wall_crossings);
  w.put("solver.max_ghosts", std::uint64_t{h.max_ghosts});
  w.put("solver.crossings_per_wall", std::span<const std::uint64_t>(h.crossing_stats.per_wall));
  w.put("solver.max_penetration", h.crossing_stats.max_depth);
  w.put("solver.safeguard_impulse",
        std::span<const double>(detail::flatten<D>(h.safeguard_impulse)));
  w.put("solver.safeguard_work", h.safeguard_work);
  w.put("solver.shift_energy", std::span<const double>(h.shift_energy));
  w.put("particles.count", std::uint64_t{particles.size()});
  particles.for_each_named_field([&w](const char* name, const auto& v) {
    detail::put_field<D>(w, std::string("particles.") + name, v);
  });
  if (s.carries_rates()) { // kick-drift-kick: what the next step starts from (one process)
    detail::put_field<D>(w, "kdk.acceleration", s.acceleration());
    detail::put_field<D>(w, "kdk.density_rate", s.density_rate());
    detail::put_field<D>(w, "kdk.position", s.carried().position);
    detail::put_field<D>(w, "kdk.velocity", s.carried().velocity);
    detail::put_field<D>(w, "kdk.density", s.carried().density);
    w.put("kdk.forcing_power", s.carried().forcing_power);
  }
  std::string names;
  for (const auto& wall : s.walls())
    names += wall.name + "\n";
  w.put_text("walls.names", names);
  w.put("walls.point", std::span<const double>(detail::wall_points(s, s.time(), false)));
  w.put("walls.velocity", std::span<const double>(detail::wall_points(s, s.time(), true)));
  // On several processes, the slab bounds of the moment: a restart on as many processes keeps
  // them, and continues bit for bit even after the bounds were rebalanced.
  if (const parallel::SlabDomain<D>* dom = s.domain())
    w.put("parallel.slab_bounds", std::span<const double>(dom->bounds()));
}

template <int D> void save_solver(CheckpointWriter& w, const Solver<D>& s) {
  save_solver<D>(w, s, s.particles(), s.history());
}

/// Restores what save_solver wrote into a solver built from the same case. Throws
/// CheckpointError (incompatible) when the checkpoint does not fit the solver's case. On several
/// processes (every one calls it, with the same checkpoint) each keeps the particles of its slab
/// and its share of the counters, whatever the number of processes that wrote the checkpoint.
template <int D> void restore_solver(const CheckpointReader& r, Solver<D>& s) {
  using Kind = CheckpointError::Kind;
  const std::uint64_t dim = r.u64_scalar("dimension");
  if (dim != D) r.fail(Kind::incompatible, fmt::format("a {}D run, this case is {}D", dim, D));
  const std::size_t n = r.u64_scalar("particles.count");
  const std::uint64_t here = parallel::global_count(s);
  if (n != here) r.fail(Kind::incompatible, fmt::format("{} particles, this case has {}", n, here));
  std::string names;
  for (const auto& wall : s.walls())
    names += wall.name + "\n";
  if (r.text("walls.names") != names) r.fail(Kind::incompatible, "other walls than this case's");
  ParticleSet<D> p;
  p.for_each_named_field([&](const char* name, auto& v) {
    detail::get_field<D>(r, std::string("particles.") + name, n, v);
  });
  typename Solver<D>::History h;
  h.time = r.f64_scalar("solver.time");
  h.dt = r.f64_scalar("solver.dt");
  h.steps = r.u64_scalar("solver.steps");
  h.pair_interactions = r.u64_scalar("solver.pair_interactions");
  h.rhs_evaluations = r.u64_scalar("solver.rhs_evaluations");
  h.wall_crossings = r.u64_scalar("solver.wall_crossings");
  h.max_ghosts = r.u64_scalar("solver.max_ghosts");
  h.crossing_stats.per_wall = r.u64("solver.crossings_per_wall");
  h.crossing_stats.max_depth = r.f64_scalar("solver.max_penetration");
  {
    const std::vector<double> kick = r.f64("solver.safeguard_impulse");
    if (kick.size() != s.walls().size() * D)
      r.fail(Kind::damaged, "record 'solver.safeguard_impulse' does not have one vector per wall");
    h.safeguard_impulse.assign(s.walls().size(), Vec<D>::zero());
    for (std::size_t k = 0; k < kick.size(); ++k)
      h.safeguard_impulse[k / D][static_cast<int>(k % D)] = kick[k];
  }
  // Checkpoints written before the energy budget of diagnostics.csv (docs/running.md) lack the
  // safeguard's work: their continuation could not account for the energy, so they are refused.
  r.require("solver.safeguard_work", "without the energy budget");
  h.safeguard_work = r.f64_scalar("solver.safeguard_work");
  // Checkpoints written before the shift's energy was counted lack it (and their diagnostics.csv
  // lacks its columns): refused, as those without the energy budget are.
  r.require("solver.shift_energy", "that did not count the particle shift's energy");
  const std::vector<double> shifted = r.f64("solver.shift_energy");
  if (shifted.size() != h.shift_energy.size())
    r.fail(Kind::damaged, "record 'solver.shift_energy' does not have two values");
  std::copy(shifted.begin(), shifted.end(), h.shift_energy.begin());
  if (h.crossing_stats.per_wall.size() != s.walls().size())
    r.fail(Kind::damaged, "record 'solver.crossings_per_wall' does not have one value per wall");
  // The walls must stand where they stood: a changed motion or time-series file would not be
  // caught by the particle count.
  const std::vector<double> point = r.f64("walls.point"), vel = r.f64("walls.velocity");
  const std::vector<double> now_point = detail::wall_points(s, h.time, false),
                            now_vel = detail::wall_points(s, h.time, true);
  for (std::size_t k = 0; k < s.walls().size(); ++k)
    for (int d = 0; d < D; ++d) {
      const std::size_t i = k * D + static_cast<std::size_t>(d);
      if (i >= point.size() || i >= vel.size() || point[i] != now_point[i] || vel[i] != now_vel[i])
        r.fail(Kind::incompatible,
               fmt::format("wall '{}' moves otherwise in this case than in the checkpoint (at t = "
                           "{} s): its motion or its time-series file changed",
                           s.walls()[k].name, h.time));
    }
  if (parallel::SlabDomain<D>* dom = s.domain()) {
    // The slabs: the checkpoint's when it was written on as many processes, else cut by particle
    // count from the checkpoint's particles (not from the case's initial lattice: the flow has
    // moved since).
    const std::size_t N = static_cast<std::size_t>(dom->comm().size());
    std::vector<double> bounds;
    if (r.has("parallel.slab_bounds")) bounds = r.f64("parallel.slab_bounds");
    if (bounds.size() != N + 1) {
      std::vector<double> coords;
      coords.reserve(p.size());
      for (const Vec<D>& x : p.pos)
        coords.push_back(x[dom->axis()]);
      bounds = parallel::slab_bounds(std::move(coords), dom->comm().size());
    }
    dom->set_bounds(std::move(bounds));
    parallel::keep_owned(p, *dom);
    parallel::local_share<D>(h, dom->comm());
  }
  s.restore(std::move(p), h);
  // Kick-drift-kick: the rates and evaluation state the next step starts from. A checkpoint of
  // a Runge-Kutta run has none: the continuation starts from the rates of the state itself.
  if (s.options().integrator == "kdk" && r.has("kdk.acceleration")) {
    typename Solver<D>::Carried c;
    detail::get_field<D>(r, "kdk.acceleration", n, c.acceleration);
    detail::get_field<D>(r, "kdk.density_rate", n, c.density_rate);
    detail::get_field<D>(r, "kdk.position", n, c.position);
    detail::get_field<D>(r, "kdk.velocity", n, c.velocity);
    detail::get_field<D>(r, "kdk.density", n, c.density);
    c.forcing_power = r.f64_scalar("kdk.forcing_power");
    s.restore_carried(std::move(c));
  }
}

} // namespace houle
