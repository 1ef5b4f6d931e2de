// Ping-pong between processes 0 and 1 (MPI_Send / MPI_Recv), the latency and bandwidth of the
// efficiency model of docs/performance.md: for each message size, the best and the median
// round-trip time over repetitions, one JSON object per size on process 0's standard output.
//   mpirun -np 2 build/houle_mpi_pingpong [repetitions]
// Run by houle_tools.bench.mpi_scaling (`make bench-mpi`).
#include <mpi.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (size < 2) {
    if (rank == 0) std::fprintf(stderr, "houle_mpi_pingpong: run it on 2 processes\n");
    MPI_Finalize();
    return 2;
  }
  const int repetitions = argc > 1 ? std::max(1, std::atoi(argv[1])) : 200;
  std::vector<char> buf(std::size_t{1} << 24);
  for (std::size_t bytes = 8; bytes <= buf.size(); bytes *= 8) {
    // Fewer round trips for the large messages: their time is transfer, not noise.
    const int reps = bytes >= (std::size_t{1} << 20) ? std::max(5, repetitions / 10) : repetitions;
    std::vector<double> rtt;
    const int n = static_cast<int>(bytes);
    for (int k = -2; k < reps; ++k) { // two warm-up round trips
      MPI_Barrier(MPI_COMM_WORLD);
      const double t0 = MPI_Wtime();
      if (rank == 0) {
        MPI_Send(buf.data(), n, MPI_BYTE, 1, 0, MPI_COMM_WORLD);
        MPI_Recv(buf.data(), n, MPI_BYTE, 1, 0, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      } else if (rank == 1) {
        MPI_Recv(buf.data(), n, MPI_BYTE, 0, 0, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        MPI_Send(buf.data(), n, MPI_BYTE, 0, 0, MPI_COMM_WORLD);
      }
      if (k >= 0) rtt.push_back(MPI_Wtime() - t0);
    }
    if (rank == 0) {
      std::sort(rtt.begin(), rtt.end());
      std::printf("{\"bytes\": %zu, \"repetitions\": %d, \"best_round_trip_s\": %.9g, "
                  "\"median_round_trip_s\": %.9g}\n",
                  bytes, reps, rtt.front(), rtt[rtt.size() / 2]);
    }
  }
  MPI_Finalize();
  return 0;
}
