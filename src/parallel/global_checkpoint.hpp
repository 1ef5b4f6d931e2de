#pragma once
// Checkpoints of a run on several processes (docs/cluster.md): the same single file as a serial
// run, so that a run continues on any number of processes. Writing, the root gathers the
// particles of every process, in the order of the processes and each process's particles in its
// own order (a restart on the same number of processes then continues bit for bit), and the
// counters summed over the processes. Restarting, the root finds and reads the checkpoint, every
// process verifies the same bytes (so that all take the same decisions and refuse the same
// files), keeps the particles of its slab in this run's decomposition and its share of the
// counters. With one process every function is what the serial run does.
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "io/checkpoint_file.hpp"
#include "parallel/communicator.hpp"
#include "parallel/gather_particles.hpp"
#include "parallel/slab_domain.hpp"
#include "sim/solver.hpp"

namespace houle::parallel {

/// The number of particles of all processes.
template <int D> std::uint64_t global_count(const Solver<D>& s) {
  const std::uint64_t n = s.particles().size();
  return s.domain() ? s.domain()->comm().sum(n) : n;
}

/// The solver's history with the counters of the processes summed (the largest ghost count: the
/// sum of the processes' largest, as run.json gives it) and the deepest penetration the deepest
/// of all: what the checkpoint stores. Time, dt, steps, right-hand-side evaluations and the
/// safeguard's impulse are the same on every process.
template <int D> typename Solver<D>::History global_history(const Solver<D>& s) {
  typename Solver<D>::History h = s.history();
  const SlabDomain<D>* dom = s.domain();
  if (!dom) return h;
  const Communicator& comm = dom->comm();
  std::vector<std::uint64_t> counts{h.pair_interactions, h.wall_crossings,
                                    std::uint64_t{h.max_ghosts}};
  counts.insert(counts.end(), h.crossing_stats.per_wall.begin(), h.crossing_stats.per_wall.end());
  comm.sum(counts);
  h.pair_interactions = counts[0];
  h.wall_crossings = counts[1];
  h.max_ghosts = counts[2];
  std::copy(counts.begin() + 3, counts.end(), h.crossing_stats.per_wall.begin());
  h.crossing_stats.max_depth = comm.max(h.crossing_stats.max_depth);
  return h;
}

/// This process's share of a restored global history: the root continues the global counters,
/// the others count from zero, so that the sums over the processes continue the checkpointed
/// totals (the deepest penetration, a maximum, and the global values are kept by all).
template <int D> void local_share(typename Solver<D>::History& h, const Communicator& comm) {
  if (comm.is_root()) return;
  h.pair_interactions = 0;
  h.wall_crossings = 0;
  h.max_ghosts = 0;
  std::fill(h.crossing_stats.per_wall.begin(), h.crossing_stats.per_wall.end(), 0);
}

/// Keeps the particles of `p` that this process's slab owns, in their order.
template <int D> void keep_owned(ParticleSet<D>& p, const SlabDomain<D>& dom) {
  std::vector<std::uint32_t> keep;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (dom.owns(p.pos[i])) keep.push_back(static_cast<std::uint32_t>(i));
  p.permute(keep);
  p.resize(keep.size());
}

/// The checkpoints a restart from `where` may use, best first (restart_candidates), as the root
/// finds them; the same list on every process. Throws CheckpointError (unreadable) on every
/// process when `where` does not exist or holds no checkpoint.
struct RestartCandidates {
  std::vector<std::filesystem::path> paths;
  bool named_file = false; ///< `where` is a file: it must be usable, no other is tried
};
RestartCandidates find_restart_candidates(const std::filesystem::path& where,
                                          const Communicator& comm);

/// The checkpoint `path`, read by the root and verified by every process (CheckpointReader);
/// throws the same CheckpointError on every process when it cannot be read or is refused.
CheckpointReader read_checkpoint(const std::filesystem::path& path, const Communicator& comm);

} // namespace houle::parallel
