// The loop that visits each pair once (neighbors/symmetric_pair_loop.hpp), against brute force in
// 2D and 3D: random points and ghosts of uneven density, with cells of several sizes across the
// grid. Every pair within the support must be met exactly once (each entry's neighbour count and
// the sum of its neighbours' indices equal the brute-force ones: exact integers), and the sums
// must be bit-identical with 1 and 2 threads (cell colouring fixes every summation order).
#include "kernels/truncated_gaussian.hpp"
#include "neighbors/symmetric_pair_loop.hpp"
#include "test_helpers.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <random>
#include <vector>

using namespace houle;
using houle_test::DimensionNames;
using houle_test::Dimensions;

namespace {

/// Per entry: the number of neighbours, the sum of their indices, and a floating-point sum whose
/// value depends on the summation order (for the thread test).
template <int D> struct PairCensus {
  static constexpr int kSums = 3;
  void pair(SumRef sk, SumRef sl, std::uint32_t k, std::uint32_t l, const Vec<D>& xkl, double r2,
            double f) const {
    sk[0] += 1.0;
    sl[0] += 1.0;
    sk[1] += l;
    sl[1] += k;
    sk[2] += f * xkl[0] + r2;
    sl[2] -= f * xkl[0] - r2;
  }
  void finish(std::uint32_t k, std::uint32_t, SumRef s) {
    for (int m = 0; m < kSums; ++m)
      out[std::size_t{k} * kSums + static_cast<std::size_t>(m)] = s[m];
  }
  std::vector<double> out;
};

template <int D> NeighborView<D> random_view(std::uint64_t seed, double eps) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  ParticleSet<D> p;
  GhostSet<D> g;
  // A dense block and a sparse cloud, so that cells hold from 0 to many points.
  const int n = D == 2 ? 1500 : 2500;
  for (int i = 0; i < n; ++i) {
    Vec<D> x;
    const bool dense = i % 3 != 0;
    for (int k = 0; k < D; ++k)
      x[k] = dense ? 0.1 * u(rng) : 0.3 * u(rng) - 0.1;
    p.push_back(x, Vec<D>::zero(), 1000.0, 1.0);
  }
  for (int i = 0; i < n / 10; ++i) {
    Vec<D> x;
    for (int k = 0; k < D; ++k)
      x[k] = 0.12 * u(rng) - 0.02;
    g.pos.push_back(x);
    g.vel.push_back(Vec<D>::zero());
    g.rho.push_back(1000.0);
    g.mass.push_back(1.0);
    g.source.push_back(0);
  }
  NeighborView<D> v;
  v.build(p, g, TaitEos(1000.0, 20.0), 3.0 * eps);
  return v;
}

template <int D>
std::vector<double> census(const NeighborView<D>& v, const TruncatedGaussian<D>& w, int threads) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  PairCensus<D> c;
  c.out.assign(v.size() * PairCensus<D>::kSums, -1.0);
  std::vector<double> sums;
  for_each_pair_once<D, Owners::all>(v, w, c, sums);
  omp_set_num_threads(before);
  return c.out;
}

/// Brute force over all pairs: per entry, the number of the others within the support and the
/// sum of their indices (what the census must give exactly), and the sum of those counts.
struct BruteForce {
  std::vector<double> count, index_sum;
  std::size_t pairs = 0;
};

template <int D> BruteForce brute_force(const NeighborView<D>& v, const TruncatedGaussian<D>& w) {
  BruteForce b;
  b.count.assign(v.size(), 0.0);
  b.index_sum.assign(v.size(), 0.0);
  for (std::size_t k = 0; k < v.size(); ++k) {
    for (std::size_t l = 0; l < v.size(); ++l)
      if (l != k && norm2(v.position(k) - v.position(l)) < w.radius2()) {
        b.count[k] += 1.0;
        b.index_sum[k] += static_cast<double>(l);
      }
    b.pairs += static_cast<std::size_t>(b.count[k]);
  }
  return b;
}

template <class T> class SymmetricPairLoopTest : public ::testing::Test {};
TYPED_TEST_SUITE(SymmetricPairLoopTest, Dimensions, DimensionNames);

TYPED_TEST(SymmetricPairLoopTest, EveryPairOnceAndThreadIndependent) {
  constexpr int D = TypeParam::value;
  for (double eps : {0.004, 0.011}) {
    const TruncatedGaussian<D> w(eps);
    const NeighborView<D> v = random_view<D>(7, eps);
    const std::vector<double> one = census(v, w, 1), two = census(v, w, 2);
    const BruteForce b = brute_force(v, w);
    for (std::size_t k = 0; k < v.size(); ++k) {
      // Exact (tolerance 0): integers below 2^53.
      ASSERT_EQ(one[3 * k], b.count[k]) << "entry " << k << ", eps " << eps;
      ASSERT_EQ(one[3 * k + 1], b.index_sum[k]) << "entry " << k << ", eps " << eps;
      for (int m = 0; m < 3; ++m)
        ASSERT_EQ(one[3 * k + static_cast<std::size_t>(m)],
                  two[3 * k + static_cast<std::size_t>(m)])
            << "entry " << k << ": 1 vs 2 threads";
    }
    EXPECT_GT(b.pairs, 3 * v.size()); // not vacuous: several to 100 neighbours per entry
  }
}

// An unjittered lattice of spacing R / 4 (R = 3 eps, the search radius and the cell size): many
// points lie on cell faces and many pairs at r = R to round-off, the case where the x windows of
// the loop (rows narrowed to |x_l - x_k| < w) could drop or add a pair. Every pair must still be
// met exactly once: the same exact counts against brute force as above.
TYPED_TEST(SymmetricPairLoopTest, LatticeAtTheSearchRadius) {
  constexpr int D = TypeParam::value;
  const double h = 1.0 / 128.0, eps = 4.0 * h / 3.0;
  const TruncatedGaussian<D> w(eps);
  ParticleSet<D> p;
  const int n = D == 2 ? 30 : 12;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int m = 0; m < (D == 3 ? n : 1); ++m) {
        Vec<D> x;
        x[0] = i * h;
        x[1] = j * h;
        if constexpr (D == 3) x[2] = m * h;
        p.push_back(x, Vec<D>::zero(), 1000.0, 1.0);
      }
  NeighborView<D> v;
  v.build(p, GhostSet<D>{}, TaitEos(1000.0, 20.0), w.radius());
  const std::vector<double> one = census(v, w, 1);
  const BruteForce b = brute_force(v, w);
  for (std::size_t k = 0; k < v.size(); ++k) {
    ASSERT_EQ(one[3 * k], b.count[k]) << "entry " << k;
    ASSERT_EQ(one[3 * k + 1], b.index_sum[k]) << "entry " << k;
  }
  EXPECT_GT(b.pairs, 20 * v.size()); // not vacuous: about 45 (2D) and 250 (3D) neighbours inside
}

} // namespace
