#include "parallel/communicator.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#ifdef HOULE_HAVE_MPI
#include <mpi.h>
#endif

namespace houle::parallel {

namespace {
#ifdef HOULE_HAVE_MPI
bool mpi_running() {
  int init = 0, fin = 0;
  MPI_Initialized(&init);
  MPI_Finalized(&fin);
  return init && !fin;
}

int checked_int(std::size_t n) {
  if (n > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw std::length_error("MPI message larger than 2 GiB");
  return static_cast<int>(n);
}
#endif
} // namespace

bool built_with_mpi() {
#ifdef HOULE_HAVE_MPI
  return true;
#else
  return false;
#endif
}

Communicator::Communicator() {
#ifdef HOULE_HAVE_MPI
  if (mpi_running()) {
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
#endif
}

Communicator& Communicator::world() {
  static Communicator c;
  return c;
}

#ifdef HOULE_HAVE_MPI
namespace {
void reduce(std::span<double> v, MPI_Op op) {
  MPI_Allreduce(MPI_IN_PLACE, v.data(), checked_int(v.size()), MPI_DOUBLE, op, MPI_COMM_WORLD);
}
} // namespace
#endif

void Communicator::max([[maybe_unused]] std::span<double> v) const {
#ifdef HOULE_HAVE_MPI
  if (size_ > 1) reduce(v, MPI_MAX);
#endif
}

void Communicator::min([[maybe_unused]] std::span<double> v) const {
#ifdef HOULE_HAVE_MPI
  if (size_ > 1) reduce(v, MPI_MIN);
#endif
}

void Communicator::sum([[maybe_unused]] std::span<double> v) const {
#ifdef HOULE_HAVE_MPI
  if (size_ > 1) reduce(v, MPI_SUM);
#endif
}

void Communicator::sum([[maybe_unused]] std::span<std::uint64_t> v) const {
#ifdef HOULE_HAVE_MPI
  if (size_ > 1)
    MPI_Allreduce(MPI_IN_PLACE, v.data(), checked_int(v.size()), MPI_UINT64_T, MPI_SUM,
                  MPI_COMM_WORLD);
#endif
}

double Communicator::max(double x) const {
  max(std::span<double>(&x, 1));
  return x;
}

double Communicator::sum(double x) const {
  sum(std::span<double>(&x, 1));
  return x;
}

std::uint64_t Communicator::sum(std::uint64_t x) const {
  sum(std::span<std::uint64_t>(&x, 1));
  return x;
}

bool Communicator::any(bool x) const {
  if (size_ == 1) return x;
  return max(x ? 1.0 : 0.0) > 0.0;
}

void Communicator::broadcast([[maybe_unused]] std::string& bytes) const {
#ifdef HOULE_HAVE_MPI
  if (size_ == 1) return;
  // The size first, then the bytes in pieces below 2 GiB (MPI counts are int).
  std::uint64_t n = bytes.size();
  MPI_Bcast(&n, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
  bytes.resize(n);
  constexpr std::size_t kPiece = std::size_t{1} << 30;
  for (std::size_t at = 0; at < n; at += kPiece)
    MPI_Bcast(bytes.data() + at, checked_int(std::min<std::size_t>(kPiece, n - at)), MPI_BYTE, 0,
              MPI_COMM_WORLD);
#endif
}

std::vector<std::vector<std::byte>>
Communicator::all_to_all(const std::vector<std::vector<std::byte>>& send) const {
  if (send.size() != static_cast<std::size_t>(size_))
    throw std::invalid_argument("all_to_all: one buffer per process is needed");
  if (size_ == 1) return send;
#ifdef HOULE_HAVE_MPI
  const auto n = static_cast<std::size_t>(size_);
  std::vector<int> scount(n), rcount(n), sdispl(n), rdispl(n);
  std::vector<std::byte> sbuf;
  for (std::size_t q = 0; q < n; ++q) {
    sdispl[q] = checked_int(sbuf.size());
    scount[q] = checked_int(send[q].size());
    sbuf.insert(sbuf.end(), send[q].begin(), send[q].end());
  }
  MPI_Alltoall(scount.data(), 1, MPI_INT, rcount.data(), 1, MPI_INT, MPI_COMM_WORLD);
  std::size_t total = 0;
  for (std::size_t q = 0; q < n; ++q) {
    rdispl[q] = checked_int(total);
    total += static_cast<std::size_t>(rcount[q]);
  }
  std::vector<std::byte> rbuf(total);
  MPI_Alltoallv(sbuf.data(), scount.data(), sdispl.data(), MPI_BYTE, rbuf.data(), rcount.data(),
                rdispl.data(), MPI_BYTE, MPI_COMM_WORLD);
  std::vector<std::vector<std::byte>> received(n);
  for (std::size_t q = 0; q < n; ++q)
    received[q].assign(rbuf.begin() + rdispl[q], rbuf.begin() + rdispl[q] + rcount[q]);
  return received;
#else
  return send;
#endif
}

std::vector<std::vector<std::byte>>
Communicator::exchange_with([[maybe_unused]] std::span<const int> peers,
                            const std::vector<std::vector<std::byte>>& send) const {
  if (send.size() != static_cast<std::size_t>(size_))
    throw std::invalid_argument("exchange_with: one buffer per process is needed");
  if (size_ == 1) return send;
#ifdef HOULE_HAVE_MPI
  // Sizes first, then the bytes; the two tags keep a pair's messages apart.
  constexpr int kSizeTag = 7301, kDataTag = 7302;
  const std::size_t m = peers.size();
  std::vector<std::uint64_t> out_size(m), in_size(m);
  std::vector<MPI_Request> req(2 * m);
  for (std::size_t k = 0; k < m; ++k) {
    MPI_Irecv(&in_size[k], 1, MPI_UINT64_T, peers[k], kSizeTag, MPI_COMM_WORLD, &req[k]);
    out_size[k] = send[static_cast<std::size_t>(peers[k])].size();
    MPI_Isend(&out_size[k], 1, MPI_UINT64_T, peers[k], kSizeTag, MPI_COMM_WORLD, &req[m + k]);
  }
  MPI_Waitall(checked_int(req.size()), req.data(), MPI_STATUSES_IGNORE);
  std::vector<std::vector<std::byte>> received(static_cast<std::size_t>(size_));
  for (std::size_t k = 0; k < m; ++k) {
    auto& in = received[static_cast<std::size_t>(peers[k])];
    in.resize(in_size[k]);
    MPI_Irecv(in.data(), checked_int(in.size()), MPI_BYTE, peers[k], kDataTag, MPI_COMM_WORLD,
              &req[k]);
    const auto& out = send[static_cast<std::size_t>(peers[k])];
    MPI_Isend(out.data(), checked_int(out.size()), MPI_BYTE, peers[k], kDataTag, MPI_COMM_WORLD,
              &req[m + k]);
  }
  MPI_Waitall(checked_int(req.size()), req.data(), MPI_STATUSES_IGNORE);
  return received;
#else
  return send;
#endif
}

std::vector<std::byte> Communicator::gather_to_root(std::span<const std::byte> mine) const {
  if (size_ == 1) return {mine.begin(), mine.end()};
#ifdef HOULE_HAVE_MPI
  const int count = checked_int(mine.size());
  std::vector<int> counts(static_cast<std::size_t>(size_)), displ(counts.size());
  MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<std::byte> all;
  if (rank_ == 0) {
    std::size_t total = 0;
    for (std::size_t q = 0; q < counts.size(); ++q) {
      displ[q] = checked_int(total);
      total += static_cast<std::size_t>(counts[q]);
    }
    all.resize(total);
  }
  MPI_Gatherv(mine.data(), count, MPI_BYTE, all.data(), counts.data(), displ.data(), MPI_BYTE, 0,
              MPI_COMM_WORLD);
  return all;
#else
  return {mine.begin(), mine.end()};
#endif
}

void Communicator::barrier() const {
#ifdef HOULE_HAVE_MPI
  if (size_ > 1) MPI_Barrier(MPI_COMM_WORLD);
#endif
}

void Communicator::abort([[maybe_unused]] int code) const {
#ifdef HOULE_HAVE_MPI
  if (size_ > 1) MPI_Abort(MPI_COMM_WORLD, code);
#endif
}

Environment::Environment([[maybe_unused]] int& argc, [[maybe_unused]] char**& argv) {
#ifdef HOULE_HAVE_MPI
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
#endif
}

Environment::~Environment() {
#ifdef HOULE_HAVE_MPI
  if (mpi_running()) MPI_Finalize();
#endif
}

} // namespace houle::parallel
