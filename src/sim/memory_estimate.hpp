#pragma once
// What a run will need before it allocates anything (docs/running.md, "Memory and disk"): its
// fluid particles counted on the lattice of the case's blocks, the peak memory of a process from
// the bytes per particle measured on the shipped dam breaks, the size of a snapshot and of a
// checkpoint, and the memory this process may still take on this machine.
#include <cstdint>
#include <optional>
#include <string>

#include "io/case_config.hpp"

namespace houle {

struct MemoryEstimate {
  /// Peak resident bytes per fluid particle of a run, measured (docs/running.md): the marginal
  /// peak of `houle run` (outputs and checkpoint written) between the 2D dam break at dx = 1 mm
  /// and 0.5 mm (343 B), and the 3D one at 4 and 3 mm (514 B), rounded up by 5 %.
  static constexpr double kBytesPerParticle2D = 360.0, kBytesPerParticle3D = 540.0;
  /// The program itself (code, libraries, OpenMP and MPI start-up): 20 MB resident, rounded up.
  static constexpr double kBaseBytes = 32e6;
  /// A process of a run on several holds its slab and a halo of neighbours (docs/cluster.md).
  static constexpr double kHaloShare = 0.2;

  std::uint64_t fluid_particles = 0;
  int processes = 1;
  double run_bytes = 0.0;        ///< peak resident memory of one process (B)
  double snapshot_bytes = 0.0;   ///< one particle snapshot, uncompressed (B)
  std::uint64_t snapshots = 0;   ///< snapshots the run writes
  double checkpoint_bytes = 0.0; ///< one checkpoint (B)
  std::uint64_t checkpoints_kept = 0;
  double disk_bytes() const {
    return static_cast<double>(snapshots) * snapshot_bytes +
           static_cast<double>(checkpoints_kept) * checkpoint_bytes;
  }
};

/// The fluid particles of the case: the lattice points of its blocks (core/fluid_lattice.hpp),
/// counted without making them (a box's count is the product of its axes').
std::uint64_t fluid_particle_count(const CaseConfig& c);

/// What the case needs on `processes` processes.
MemoryEstimate estimate_memory(const CaseConfig& c, int processes = 1);

/// The memory this process may still take (B): the smallest of the machine's available memory
/// (MemAvailable of /proc/meminfo), its control group's limit less its use (cgroup v2), and the
/// address-space limit (ulimit -v) less what the process maps already; nullopt when none can be
/// read.
std::optional<double> memory_available();

/// 1.23 GB, 456 MB, 789 kB, 12 B.
std::string format_bytes(double bytes);

} // namespace houle
