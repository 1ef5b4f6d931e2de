#pragma once
// The particles of every process gathered on the root, for the outputs that hold all of them:
// checkpoints (parallel/global_checkpoint.hpp, in the order of the processes) and snapshots
// (parallel/global_series.hpp, sorted by id). With one process, the solver's own particles.
#include <cstddef>
#include <vector>

#include "parallel/slab_domain.hpp"
#include "sim/solver.hpp"

namespace houle::parallel {

/// The particles of every process on the root, in the order of the processes, each process's
/// own order kept (empty on the other processes); with one process, the solver's particles
/// without a copy (`storage` unused).
template <int D>
const ParticleSet<D>& gather_in_process_order(const Solver<D>& s, ParticleSet<D>& storage) {
  const SlabDomain<D>* dom = s.domain();
  if (!dom) return s.particles();
  std::vector<std::byte> mine;
  const ParticleSet<D>& p = s.particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    append_record(mine, p, i);
  storage.resize(0);
  unpack_records(dom->comm().gather_to_root(mine), storage);
  return storage;
}

} // namespace houle::parallel
