#pragma once
// The processes of a run and the few collective operations the solver needs. Built with MPI
// (HOULE_HAVE_MPI, CMake found MPI) it wraps MPI_COMM_WORLD once MPI is initialised; otherwise,
// or when the program did not initialise MPI (the unit tests), it is the trivial communicator of
// one process and every operation is the identity. The solver therefore has one code path.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace houle::parallel {

class Communicator {
public:
  /// The processes of the run (MPI_COMM_WORLD, or one process).
  static Communicator& world();

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool is_root() const { return rank_ == 0; }

  /// Element-wise reductions over all processes, in place (the same result on every process).
  void max(std::span<double> v) const;
  void min(std::span<double> v) const;
  void sum(std::span<double> v) const;
  void sum(std::span<std::uint64_t> v) const;
  double max(double x) const;
  double sum(double x) const;
  std::uint64_t sum(std::uint64_t x) const;

  /// Personalised all-to-all of byte buffers: send[q] goes to process q; returns what every
  /// process sent to this one, received[q] from process q. send.size() must be size().
  std::vector<std::vector<std::byte>>
  all_to_all(const std::vector<std::vector<std::byte>>& send) const;

  /// The same exchange with `peers` only (processes other than this one, in any order): point-
  /// to-point messages, so its cost grows with the number of peers, not of processes. The
  /// relation must be symmetric (q lists this process when this process lists q) and send[q]
  /// empty for every q that is not a peer; received[q] is empty for those.
  std::vector<std::vector<std::byte>>
  exchange_with(std::span<const int> peers, const std::vector<std::vector<std::byte>>& send) const;

  /// Concatenation of every process's bytes, in rank order, on the root only (empty elsewhere).
  std::vector<std::byte> gather_to_root(std::span<const std::byte> mine) const;

  /// Whether `x` is true on any process (a stop flag agreed at a step boundary).
  bool any(bool x) const;

  /// The root's `bytes` on every process (a checkpoint read by the root).
  void broadcast(std::string& bytes) const;
  /// Returns when every process has called it (MPI_Barrier): e.g. every piece of a snapshot is
  /// on disk before the root writes the file that names them.
  void barrier() const;

  /// Ends every process of the run with `code` (MPI_Abort); returns when there is one process.
  void abort(int code) const;

private:
  Communicator();
  int rank_ = 0, size_ = 1;
};

/// MPI start-up and shut-down for the program's main (MPI_Init_thread, funneled: OpenMP threads
/// never call MPI). Without MPI it does nothing.
class Environment {
public:
  Environment(int& argc, char**& argv);
  ~Environment();
  Environment(const Environment&) = delete;
  Environment& operator=(const Environment&) = delete;
};

/// Whether this build can run on several processes.
bool built_with_mpi();

} // namespace houle::parallel
