// Slabs that are empty from the start (src/parallel/slab_decomposition.hpp): bounds are placed by
// particle count between lattice columns, so a fluid with fewer columns than processes leaves
// processes without a particle at t = 0. The geometry behind the ctests mpi.narrow_column_2d and
// mpi.water_sheet_2d (tests/mpi/*.toml), checked without mpirun: every particle has one owner,
// and the halo of a particle reaches every slab within the halo width, across an empty one.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "parallel/slab_decomposition.hpp"

namespace hp = houle::parallel;

namespace {

/// x of a lattice of `columns` columns of `rows` particles, x = (c + 1/2) dx.
std::vector<double> columns_of(int columns, int rows, double dx) {
  std::vector<double> x;
  for (int c = 0; c < columns; ++c)
    for (int k = 0; k < rows; ++k)
      x.push_back((c + 0.5) * dx);
  return x;
}

std::vector<int> owned_counts(const std::vector<double>& b, const std::vector<double>& x) {
  std::vector<int> n(b.size() - 1, 0);
  for (double v : x)
    ++n[static_cast<std::size_t>(hp::slab_owner(b, v))];
  return n;
}

} // namespace

TEST(EmptySlabs, TwoColumnsOnThreeProcessesLeaveTheMiddleSlabWithoutWidth) {
  const double dx = 0.01, halo = 0.04;
  const auto x = columns_of(2, 30, dx);
  const auto b = hp::slab_bounds(x, 3);
  ASSERT_EQ(b.size(), 4u);
  EXPECT_EQ(b[1], b[2]);      // slab 1 is [b1, b1): no position is in it
  EXPECT_DOUBLE_EQ(b[1], dx); // midway between the two columns
  EXPECT_EQ(owned_counts(b, x), (std::vector<int>{30, 0, 30}));
  // A particle of the first column is within the halo of slab 2 across the empty slab 1, and
  // goes to both (slab_domain.hpp sends it to every process that needs it).
  std::vector<int> targets;
  hp::for_each_halo_target(b, 0.5 * dx, halo, 0, [&](int q) { targets.push_back(q); });
  EXPECT_EQ(targets, (std::vector<int>{1, 2}));
}

TEST(EmptySlabs, OneColumnIsTheCut) {
  const double dx = 0.01, x0 = 0.5 * dx;
  const auto x = columns_of(1, 30, dx);
  // Two processes: the root's slab ends at the column, so the root owns nothing.
  const auto b2 = hp::slab_bounds(x, 2);
  EXPECT_EQ(b2[1], x0);
  EXPECT_EQ(owned_counts(b2, x), (std::vector<int>{0, 30}));
  // Three: the column alone is slab 1, one rounding unit wide; any move to the right is slab 2,
  // any move to the left slab 0.
  const auto b3 = hp::slab_bounds(x, 3);
  EXPECT_EQ(b3[1], x0);
  EXPECT_EQ(b3[2], std::nextafter(x0, std::numeric_limits<double>::infinity()));
  EXPECT_EQ(owned_counts(b3, x), (std::vector<int>{0, 30, 0}));
  EXPECT_EQ(hp::slab_owner(b3, x0 + 1e-9), 2);
  EXPECT_EQ(hp::slab_owner(b3, x0 - 1e-9), 0);
}
