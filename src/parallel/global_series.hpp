#pragma once
// Global values of the run when the particles are spread over several processes: probes and
// gauges (each read by the process owning its point, whose halo covers the kernel support on
// both sides of a slab boundary), diagnostics (sums and maxima over the processes), and the
// particles gathered on the root for output. With one process every function returns what the
// serial code computes, from the same data.
#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

#include "parallel/communicator.hpp"
#include "parallel/gather_particles.hpp"
#include "probes/diagnostics.hpp"
#include "probes/pressure_probe.hpp"
#include "probes/surface_gauge.hpp"
#include "sim/solver.hpp"

namespace houle::parallel {

/// Pressure at each point (pressure_probe.hpp) read from view `v` of the solver's state. In
/// parallel the process owning a point computes it, the others contribute 0 to a sum.
template <int D>
std::vector<double> probe_values(const Solver<D>& s, const NeighborView<D>& v,
                                 const std::vector<Vec<D>>& points) {
  const SlabDomain<D>* dom = s.domain();
  std::vector<double> out(points.size(), 0.0);
  for (std::size_t k = 0; k < points.size(); ++k)
    if (!dom || dom->owns(points[k])) out[k] = probe_pressure(v, s.kernel(), points[k]);
  if (dom) dom->comm().sum(out);
  return out;
}

/// Free-surface elevation at each horizontal position (surface_gauge.hpp). In parallel the
/// process owning the position (the vertical is never cut) reads it from a view of its own and
/// its halo particles as fluid, so that the search for the highest particle sees both sides
/// of a slab boundary as the serial run does. `work` is reused storage.
template <int D>
std::vector<double> gauge_values(const Solver<D>& s, const NeighborView<D>& v,
                                 const std::vector<std::vector<double>>& horizontal, double dx,
                                 double z_lo, double z_hi, double t, NeighborView<D>& work) {
  const SlabDomain<D>* dom = s.domain();
  std::vector<double> out(horizontal.size(), 0.0);
  if (!dom) {
    for (std::size_t k = 0; k < horizontal.size(); ++k)
      out[k] = surface_elevation(v, s.kernel(), horizontal[k].data(), dx, z_lo, z_hi);
    return out;
  }
  Vec<D> x{};
  bool any = false;
  for (const auto& h : horizontal) {
    x[dom->axis()] = h[static_cast<std::size_t>(dom->axis())];
    any = any || dom->owns(x);
  }
  if (any) {
    ParticleSet<D> fluid = s.particles();
    const ParticleSet<D>& halo = dom->halo();
    append_particles(fluid, halo);
    const auto& o = s.options();
    GhostSet<D> ghosts;
    build_ghosts(fluid, s.wall_states(t), s.gravity(),
                 GhostOptions{s.kernel().radius(), o.ghost_hydrostatic, o.rho0 / (o.c0 * o.c0)},
                 ghosts);
    work.build(fluid, ghosts, s.eos(), s.kernel().radius());
  }
  for (std::size_t k = 0; k < horizontal.size(); ++k) {
    x[dom->axis()] = horizontal[k][static_cast<std::size_t>(dom->axis())];
    if (dom->owns(x))
      out[k] = surface_elevation(work, s.kernel(), horizontal[k].data(), dx, z_lo, z_hi);
  }
  dom->comm().sum(out); // NaN (no fluid) on the owner stays NaN: NaN + 0 = NaN
  return out;
}

/// Diagnostics of all particles: energies and mass summed over the processes (in a different
/// order than the serial sum: equal to round-off), maxima exact.
template <int D> Diagnostics global_diagnostics(const Solver<D>& s) {
  Diagnostics d = compute_diagnostics(s.particles(), s.eos(), s.gravity());
  if (const SlabDomain<D>* dom = s.domain()) {
    double sums[4] = {d.kinetic, d.potential, d.elastic, d.mass};
    double maxima[2] = {d.max_density_error, d.max_speed};
    dom->comm().sum(sums);
    dom->comm().max(maxima);
    d.kinetic = sums[0];
    d.potential = sums[1];
    d.elastic = sums[2];
    d.mass = sums[3];
    d.max_density_error = maxima[0];
    d.max_speed = maxima[1];
  }
  return d;
}

/// The traffic of all processes (slab_domain.hpp): particles and bytes summed (what was sent in
/// all), exchange counts those of one process (all take part in each), the time in the
/// exchanges as its mean and largest value over the processes. Zero with one process.
struct GlobalTraffic {
  Traffic total;
  double mean_exchange_seconds = 0.0, max_exchange_seconds = 0.0;
};

template <int D> GlobalTraffic global_traffic(const Solver<D>& s) {
  GlobalTraffic g;
  const SlabDomain<D>* dom = s.domain();
  if (!dom) return g;
  const Traffic& t = dom->traffic();
  std::uint64_t sums[4] = {t.halo_particles, t.halo_bytes, t.migrated_particles, t.migration_bytes};
  dom->comm().sum(sums);
  g.total = t;
  g.total.halo_particles = sums[0];
  g.total.halo_bytes = sums[1];
  g.total.migrated_particles = sums[2];
  g.total.migration_bytes = sums[3];
  g.mean_exchange_seconds = dom->comm().sum(t.exchange_seconds) / dom->comm().size();
  g.max_exchange_seconds = dom->comm().max(t.exchange_seconds);
  g.total.exchange_seconds = g.mean_exchange_seconds * dom->comm().size();
  return g;
}

/// The particles of every process on the root, sorted by id (empty on the other processes);
/// with one process, the solver's particles as they are, without a copy (`storage` unused).
template <int D>
const ParticleSet<D>& gather_particles(const Solver<D>& s, ParticleSet<D>& storage) {
  if (!s.domain()) return s.particles();
  gather_in_process_order(s, storage);
  std::vector<std::uint32_t> order(storage.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(),
            [&storage](std::uint32_t a, std::uint32_t b) { return storage.id[a] < storage.id[b]; });
  storage.permute(order);
  return storage;
}

} // namespace houle::parallel
