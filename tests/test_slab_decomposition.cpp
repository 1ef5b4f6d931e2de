// Slab decomposition (src/parallel/slab_decomposition.hpp) and the one-process communicator:
// the geometry every parallel run relies on, checked without mpirun.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <vector>

#include "parallel/communicator.hpp"
#include "parallel/slab_decomposition.hpp"
#include "parallel/slab_domain.hpp"

namespace hp = houle::parallel;

TEST(SlabDecomposition, AxisIsTheLongestHorizontal) {
  const double lo3[3] = {0, 0, 0}, hi3[3] = {1, 3, 10};
  EXPECT_EQ(hp::slab_axis(lo3, hi3, 3), 1); // the vertical (10 m) is never cut
  const double lo2[2] = {0, 0}, hi2[2] = {0.5, 2};
  EXPECT_EQ(hp::slab_axis(lo2, hi2, 2), 0);
}

TEST(SlabDecomposition, BoundsSplitTheParticlesEvenly) {
  // A lattice of 10 columns of 7 particles: 3 processes get whole columns, within one column of
  // n / N particles each, and each bound lies midway between two columns.
  std::vector<double> x;
  for (int c = 0; c < 10; ++c)
    for (int k = 0; k < 7; ++k)
      x.push_back(0.1 * c + 0.05);
  const auto b = hp::slab_bounds(x, 3);
  ASSERT_EQ(b.size(), 4u);
  EXPECT_EQ(b[0], -std::numeric_limits<double>::infinity());
  EXPECT_EQ(b[3], std::numeric_limits<double>::infinity());
  std::vector<int> count(3, 0);
  for (double v : x)
    ++count[static_cast<std::size_t>(hp::slab_owner(b, v))];
  for (int c : count)
    EXPECT_NEAR(c, 70.0 / 3.0, 7.0); // within one column of n / N
  int total = 0;
  for (int c : count)
    total += c;
  EXPECT_EQ(total, 70); // every particle has exactly one owner
  for (std::size_t r = 1; r < 3; ++r) {
    const double f = (b[r] - 0.05) / 0.1; // column index of the bound: k + 1/2
    EXPECT_NEAR(f - std::floor(f), 0.5, 1e-12);
  }
}

TEST(SlabDecomposition, MoreProcessesThanParticlesLeavesEmptySlabs) {
  const auto b = hp::slab_bounds({1.0, 2.0}, 5);
  std::set<int> owners{hp::slab_owner(b, 1.0), hp::slab_owner(b, 2.0)};
  EXPECT_EQ(owners.size(), 2u);
  for (std::size_t r = 1; r < b.size(); ++r)
    EXPECT_LE(b[r - 1], b[r]);
}

TEST(SlabDecomposition, HaloTargetsAreTheSlabsWithinTheWidth) {
  // Slabs [-inf,1) [1,1.1) [1.1,3) [3,inf): a thin slab between two wide ones.
  const std::vector<double> b{-INFINITY, 1.0, 1.1, 3.0, INFINITY};
  auto targets = [&](double x, int self) {
    std::vector<int> t;
    hp::for_each_halo_target(b, x, 0.3, self, [&](int q) { t.push_back(q); });
    return t;
  };
  // A particle of slab 0 at 0.85 is within 0.3 of slabs 1 and 2 (the thin slab does not hide
  // slab 2), not of slab 3.
  EXPECT_EQ(targets(0.85, 0), (std::vector<int>{1, 2}));
  EXPECT_EQ(targets(0.5, 0), std::vector<int>{});
  EXPECT_EQ(targets(2.8, 2), (std::vector<int>{3}));
  EXPECT_EQ(targets(1.05, 1), (std::vector<int>{0, 2}));
}

TEST(SlabDecomposition, OneProcessCommunicatorIsTheIdentity) {
  // The unit tests do not start MPI: the world is one process whatever the build.
  const auto& c = hp::Communicator::world();
  EXPECT_EQ(c.size(), 1);
  EXPECT_EQ(c.rank(), 0);
  std::vector<double> v{1.5, -2.0};
  c.sum(v);
  c.max(v);
  EXPECT_EQ(v, (std::vector<double>{1.5, -2.0}));
  std::vector<std::vector<std::byte>> send(1, std::vector<std::byte>(3, std::byte{7}));
  EXPECT_EQ(c.all_to_all(send), send);
}

TEST(SlabDecomposition, ParticlesSurviveTheirPacking) {
  // What migration and the halo send: a particle must arrive bit for bit.
  houle::ParticleSet<2> p, q;
  p.push_back({{0.125, -3.5}}, {{1e-17, 2.0}}, 1000.0625, 0.1);
  p.push_back({{1.0 / 3.0, 7.0}}, {{-1.0, 0.0}}, 999.0, 0.2);
  p.id[1] = 42;
  std::vector<std::byte> buf;
  hp::append_record(buf, p, 1);
  hp::append_record(buf, p, 0);
  hp::unpack_records(buf, q);
  ASSERT_EQ(q.size(), 2u);
  EXPECT_EQ(q.id[0], 42u);
  EXPECT_EQ(q.pos[0][0], 1.0 / 3.0);
  EXPECT_EQ(q.vel[1][0], 1e-17);
  EXPECT_EQ(q.rho[1], 1000.0625);
  EXPECT_EQ(q.mass[0], 0.2);
}

TEST(SlabDecomposition, PeersAreSymmetricAndHoldEveryHaloTarget) {
  // Slabs of very different widths, an empty one (two equal bounds) and some thinner than the
  // halo width: the peers of p must be exactly the q that have p as a peer, and every process a
  // particle of p is sent to in the halo must be a peer of p.
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> b{-inf, 0.0, 0.05, 0.05, 0.12, 1.0, inf};
  const double width = 0.1;
  const int N = static_cast<int>(b.size()) - 1;
  for (int p = 0; p < N; ++p) {
    const auto peers = hp::slab_peers(b, width, p);
    const std::set<int> mine(peers.begin(), peers.end());
    EXPECT_EQ(mine.count(p), 0u);
    for (int q = 0; q < N; ++q) {
      const auto theirs = hp::slab_peers(b, width, q);
      const bool p_in_q = std::find(theirs.begin(), theirs.end(), p) != theirs.end();
      EXPECT_EQ(mine.count(q) == 1, p_in_q) << "p " << p << " q " << q;
    }
    // Positions across slab p (finite part), every halo target a peer.
    const double lo = std::max(b[static_cast<std::size_t>(p)], -1.0);
    const double hi = std::min(b[static_cast<std::size_t>(p) + 1], 2.0);
    for (double x = lo; x < hi; x += 0.001)
      hp::for_each_halo_target(
          b, x, width, p, [&](int q) { EXPECT_EQ(mine.count(q), 1u) << "p " << p << " q " << q; });
  }
  // Far apart slabs are not peers: slab 0 (x < 0) and slab 5 (x >= 1).
  const auto first = hp::slab_peers(b, width, 0);
  EXPECT_EQ(std::count(first.begin(), first.end(), 5), 0);
  EXPECT_EQ(std::count(first.begin(), first.end(), 4), 0); // [0.12, 1) starts 0.12 from x = 0
}
