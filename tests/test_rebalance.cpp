// Dynamic load balancing of the slabs (src/parallel/rebalance.hpp): the imbalance measure, the
// cost histogram and the bounds cut from it, checked without mpirun. The bounds must give every
// slab the same share of the cost to within one histogram bin.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "parallel/rebalance.hpp"
#include "parallel/slab_decomposition.hpp"

namespace hp = houle::parallel;

TEST(Rebalance, ImbalanceIsLargestOverMean) {
  const std::vector<std::uint64_t> even{5, 5, 5}, one{0, 9, 0}, none{0, 0};
  EXPECT_DOUBLE_EQ(hp::imbalance<std::uint64_t>(even), 1.0);
  EXPECT_DOUBLE_EQ(hp::imbalance<std::uint64_t>(one), 3.0); // one process does all of N = 3
  EXPECT_DOUBLE_EQ(hp::imbalance<std::uint64_t>(none), 1.0);
  const std::vector<std::uint64_t> skew{30, 10};
  EXPECT_DOUBLE_EQ(hp::imbalance<std::uint64_t>(skew), 1.5);
}

TEST(Rebalance, HistogramBinsCoverTheRange) {
  auto h = hp::CostHistogram::over(0.0, 1.0, 0.1);
  ASSERT_EQ(h.weight.size(), 10u);
  h.add(0.0, 1);  // first bin
  h.add(0.05, 2); // first bin
  h.add(1.0, 4);  // the upper end is in the last bin
  h.add(-3.0, 8); // clamped: never out of range
  EXPECT_EQ(h.weight.front(), 11u);
  EXPECT_EQ(h.weight.back(), 4u);
  EXPECT_DOUBLE_EQ(h.edge(10), 1.0);
  // Far too many bins asked: capped.
  EXPECT_EQ(hp::CostHistogram::over(0.0, 1.0, 1e-9, 1000).weight.size(), 1000u);
  // A range of zero width has one bin.
  EXPECT_EQ(hp::CostHistogram::over(2.0, 2.0, 0.1).weight.size(), 1u);
}

TEST(Rebalance, UniformCostGivesEqualSlabs) {
  auto h = hp::CostHistogram::over(0.0, 4.0, 0.01);
  for (std::size_t k = 0; k < h.weight.size(); ++k)
    h.weight[k] = 100;
  const auto b = hp::balanced_bounds(h, 4);
  ASSERT_EQ(b.size(), 5u);
  EXPECT_EQ(b.front(), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(b.back(), std::numeric_limits<double>::infinity());
  for (int r = 1; r < 4; ++r)
    EXPECT_NEAR(b[static_cast<std::size_t>(r)], r * 1.0, 1e-12);
  EXPECT_NEAR(hp::imbalance<double>(hp::slab_costs(h, b)), 1.0, 1e-12);
}

TEST(Rebalance, SkewedCostIsSharedEvenly) {
  // A dam-break-like load: the left quarter of the tank holds most of the cost (a deep column),
  // the rest a thin layer. Slabs by length would give process 0 almost everything.
  auto h = hp::CostHistogram::over(0.0, 4.0, 0.004);
  for (std::size_t k = 0; k < h.weight.size(); ++k)
    h.weight[k] = h.edge(k) < 1.0 ? 500 : 20;
  for (int N : {2, 3, 5}) {
    const auto b = hp::balanced_bounds(h, N);
    const auto cost = hp::slab_costs(h, b);
    // Each slab within one bin's weight (500) of total / N.
    double total = 0;
    for (double c : cost)
      total += c;
    for (double c : cost)
      EXPECT_NEAR(c, total / N, 500.0) << "N = " << N;
    for (std::size_t r = 1; r < b.size(); ++r)
      EXPECT_LE(b[r - 1], b[r]);
  }
  // Where the bound of two slabs must fall: half the cost 500 * 250 + 20 * 750 = 140000 is
  // reached at x = 70000 / 500 * 0.004 = 0.56 m.
  const auto b2 = hp::balanced_bounds(h, 2);
  EXPECT_NEAR(b2[1], 0.56, 0.004);
}

TEST(Rebalance, OneHeavyBinLeavesSlabsEmptyButValid) {
  // All the cost in one bin: the bounds cannot split it; they stay ordered and every position
  // still has exactly one owner.
  auto h = hp::CostHistogram::over(0.0, 1.0, 0.1);
  h.weight[3] = 1000;
  const auto b = hp::balanced_bounds(h, 3);
  for (std::size_t r = 1; r < b.size(); ++r)
    EXPECT_LE(b[r - 1], b[r]);
  EXPECT_GE(b[1], 0.3);
  EXPECT_LE(b[2], 0.4);
  for (double x : {-1.0, 0.0, 0.35, 0.99, 2.0}) {
    const int q = hp::slab_owner(b, x);
    EXPECT_GE(q, 0);
    EXPECT_LT(q, 3);
  }
  // No cost at all: the range is cut into equal lengths.
  auto empty = hp::CostHistogram::over(0.0, 3.0, 0.5);
  const auto e = hp::balanced_bounds(empty, 3);
  EXPECT_NEAR(e[1], 1.0, 1e-12);
  EXPECT_NEAR(e[2], 2.0, 1e-12);
}
