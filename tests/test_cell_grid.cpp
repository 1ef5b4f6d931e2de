// Tests of the cell grid (counting-sort binning, neighbour ranges) and of the neighbour view's
// point query, against brute force, in 2D and 3D: random points, lattices, points exactly on cell
// boundaries and pairs exactly at the search radius. All comparisons are of index sets: exact.
#include "neighbors/cell_grid.hpp"
#include "neighbors/neighbor_view.hpp"
#include "test_helpers.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <random>
#include <set>
#include <vector>

using namespace houle;
using houle_test::DimensionNames;
using houle_test::Dimensions;

namespace {

/// Input indices of the points within `radius` (strictly) of q, through neighbour_ranges.
template <int D>
std::vector<std::uint32_t> grid_query(const CellGrid<D>& g, const std::vector<Vec<D>>& x,
                                      const Vec<D>& q, double radius) {
  std::array<typename CellGrid<D>::Range, CellGrid<D>::kRows> ranges;
  const int nr = g.neighbour_ranges(g.cell_coords(q), ranges);
  EXPECT_LE(nr, CellGrid<D>::kRows);
  std::vector<std::uint32_t> out;
  for (int r = 0; r < nr; ++r)
    for (std::uint32_t k = ranges[static_cast<std::size_t>(r)].begin;
         k < ranges[static_cast<std::size_t>(r)].end; ++k) {
      const std::uint32_t i = g.order()[k];
      if (norm2(q - x[i]) < radius * radius) out.push_back(i);
    }
  std::sort(out.begin(), out.end());
  return out;
}

template <int D>
std::vector<std::uint32_t> brute_query(const std::vector<Vec<D>>& x, const Vec<D>& q,
                                       double radius) {
  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (norm2(q - x[i]) < radius * radius) out.push_back(static_cast<std::uint32_t>(i));
  return out;
}

/// Bins x with cells of size `cell` and checks, for every point and for the extra query points,
/// that the neighbours within `radius` (<= cell) found through the grid are the brute-force ones.
/// Returns the total number of neighbour pairs found, to show the test is not vacuous.
template <int D>
std::size_t check_against_brute_force(const std::vector<Vec<D>>& x, double cell, double radius,
                                      const std::vector<Vec<D>>& extra_queries = {}) {
  CellGrid<D> g;
  g.build(x.data(), x.size(), cell);
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const auto a = grid_query(g, x, x[i], radius);
    const auto b = brute_query(x, x[i], radius);
    EXPECT_EQ(a, b) << "point " << i;
    pairs += b.size();
  }
  for (std::size_t q = 0; q < extra_queries.size(); ++q)
    EXPECT_EQ(grid_query(g, x, extra_queries[q], radius), brute_query(x, extra_queries[q], radius))
        << "query " << q;
  return pairs;
}

/// Structural invariants of a built grid: the ranges partition the sorted order, every range
/// holds exactly the points of its cell (its coordinates are the points' cell_coords), and the sort
/// is stable (input order kept within a cell).
template <int D> void check_structure(const CellGrid<D>& g, const std::vector<Vec<D>>& x) {
  const auto& order = g.order();
  ASSERT_EQ(order.size(), x.size());
  std::vector<int> seen(x.size(), 0);
  std::uint32_t expected_begin = 0;
  for (std::size_t c = 0; c < g.num_cells(); ++c) {
    const auto r = g.cell_range(c);
    ASSERT_EQ(r.begin, expected_begin) << "cell " << c;
    ASSERT_LE(r.begin, r.end);
    expected_begin = r.end;
    for (std::uint32_t k = r.begin; k < r.end; ++k) {
      const std::uint32_t i = order[k];
      ++seen[i];
      // Stable: input indices increase within a cell.
      if (k > r.begin) {
        EXPECT_LT(order[k - 1], i) << "cell " << c;
      }
      // The cell's coordinates are those of the point.
      EXPECT_EQ(g.coords_of_cell(c), g.cell_coords(x[i])) << "point " << i;
    }
  }
  EXPECT_EQ(expected_begin, x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    EXPECT_EQ(seen[i], 1) << "point " << i;
  // Cell size at least the search radius covers the grid: every coordinate is inside the dims.
  for (const auto& p : x) {
    const auto ic = g.cell_coords(p);
    for (int k = 0; k < D; ++k) {
      EXPECT_GE(ic[static_cast<std::size_t>(k)], 0);
      EXPECT_LT(ic[static_cast<std::size_t>(k)], g.dims()[static_cast<std::size_t>(k)]);
    }
  }
}

template <class T> class CellGridTest : public ::testing::Test {};
TYPED_TEST_SUITE(CellGridTest, Dimensions, DimensionNames);

TYPED_TEST(CellGridTest, RandomPointsMatchBruteForce) {
  constexpr int D = TypeParam::value;
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::size_t n = D == 2 ? 2000 : 3000;
  std::vector<Vec<D>> x(n);
  for (auto& p : x)
    for (int k = 0; k < D; ++k)
      p[k] = -0.3 + 1.1 * u(rng);
  // Query points inside, outside and far outside the grid's bounds.
  std::vector<Vec<D>> q;
  for (int m = 0; m < 200; ++m) {
    Vec<D> p;
    for (int k = 0; k < D; ++k)
      p[k] = -0.8 + 2.1 * u(rng);
    q.push_back(p);
  }
  const double radius = D == 2 ? 0.07 : 0.12; // about 30 and 16 neighbours
  for (double cell : {radius, 1.37 * radius}) {
    const std::size_t pairs = check_against_brute_force(x, cell, radius, q);
    EXPECT_GT(pairs, 4 * n);
    CellGrid<D> g;
    g.build(x.data(), x.size(), cell);
    check_structure(g, x);
  }
}

// An unjittered lattice whose spacing divides the cell size exactly: many points lie exactly on
// cell faces and many pairs are exactly at the search radius (excluded: r < radius is strict).
TYPED_TEST(CellGridTest, PointsOnCellBoundariesMatchBruteForce) {
  constexpr int D = TypeParam::value;
  const double dx = 0.25, cell = 1.0; // binary fractions: positions - origin are exact multiples
  std::array<int, D> n;
  n.fill(D == 2 ? 30 : 13);
  std::vector<Vec<D>> x;
  houle_test::for_each_index<D>(
      n, [&](const std::array<int, D>& i) { x.push_back(houle_test::to_vec<D>(i, dx)); });
  std::vector<Vec<D>> q;
  for (int m = -2; m < 18; ++m)
    q.push_back(houle_test::filled<D>(m * 0.5));
  const std::size_t pairs = check_against_brute_force(x, cell, cell, q);
  EXPECT_GT(pairs, x.size());
  CellGrid<D> g;
  g.build(x.data(), x.size(), cell);
  check_structure(g, x);
  // Points on a face belong to the upper cell: x = 1.0 is in cell 1.
  EXPECT_EQ(g.cell_coords(houle_test::filled<D>(1.0))[0], 1);
}

// The solver's configuration: the lattice at dx/2 from the faces, eps = 1.33 dx, cells of 3 eps;
// and a lattice whose spacing does not divide the cell (dx = 0.1, cell 0.3, not binary fractions).
TYPED_TEST(CellGridTest, LatticesMatchBruteForce) {
  constexpr int D = TypeParam::value;
  std::array<int, D> n;
  n.fill(D == 2 ? 32 : 12);
  for (const auto& [dx, radius] : {std::pair{0.01, 3.0 * 1.33 * 0.01}, std::pair{0.1, 0.3}}) {
    const auto p = houle_test::make_block<D>(n, dx, 1000.0);
    const std::size_t pairs = check_against_brute_force(p.pos, radius, radius);
    EXPECT_GT(pairs, 10 * p.size());
    CellGrid<D> g;
    g.build(p.pos.data(), p.size(), radius);
    check_structure(g, p.pos);
  }
}

// Duplicated points (all in one cell) keep their input order, and a second build reuses nothing
// stale from the first.
TYPED_TEST(CellGridTest, CountingSortIsStableAndRebuildable) {
  constexpr int D = TypeParam::value;
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> cellpick(0, 4);
  std::vector<Vec<D>> x;
  for (int i = 0; i < 500; ++i) {
    Vec<D> p;
    for (int k = 0; k < D; ++k)
      p[k] = cellpick(rng) + 0.5; // only 5^D distinct points
    x.push_back(p);
  }
  CellGrid<D> g;
  g.build(x.data(), x.size(), 1.0);
  check_structure(g, x);
  EXPECT_EQ(g.num_cells(), static_cast<std::size_t>(D == 2 ? 25 : 125));
  // Rebuild with fewer, different points.
  std::vector<Vec<D>> y(x.begin(), x.begin() + 37);
  for (auto& p : y)
    p[0] *= 3.0;
  g.build(y.data(), y.size(), 1.0);
  check_structure(g, y);
  EXPECT_GT(check_against_brute_force(y, 1.0, 1.0), 0u);
  // Empty input.
  std::vector<Vec<D>> none;
  g.build(none.data(), 0, 1.0);
  EXPECT_EQ(g.order().size(), 0u);
}

// The counting sort runs on every thread, each counting and placing its own block of the input:
// the order must be the serial stable order (cells in order, input order within a cell) on any
// number of threads, including more threads than points and threads left with no point.
TYPED_TEST(CellGridTest, CountingSortOrderIsTheSameOnAnyThreadCount) {
  constexpr int D = TypeParam::value;
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0.0, 7.0);
  for (const std::size_t n : {std::size_t{0}, std::size_t{2}, std::size_t{1000}}) {
    std::vector<Vec<D>> x(n);
    for (auto& p : x)
      for (int k = 0; k < D; ++k)
        p[k] = u(rng);
    const int before = omp_get_max_threads();
    std::vector<std::vector<std::uint32_t>> orders;
    for (const int threads : {1, 2, 3, 5}) {
      omp_set_num_threads(threads);
      CellGrid<D> g;
      g.build(x.data(), x.size(), 1.0);
      orders.push_back(g.order());
      if (n > 0) check_structure(g, x);
    }
    omp_set_num_threads(before);
    // The serial stable order, by sorting the input indices on their cell.
    CellGrid<D> g;
    g.build(x.data(), x.size(), 1.0);
    std::vector<std::uint32_t> expected(n);
    for (std::size_t i = 0; i < n; ++i)
      expected[i] = static_cast<std::uint32_t>(i);
    std::stable_sort(expected.begin(), expected.end(), [&](std::uint32_t a, std::uint32_t b) {
      return g.linear_index(g.cell_coords(x[a])) < g.linear_index(g.cell_coords(x[b]));
    });
    for (const auto& o : orders)
      EXPECT_EQ(o, expected) << n << " points";
  }
}

// NeighborView::for_each_near over fluid + ghost entries equals brute force over the union.
TYPED_TEST(CellGridTest, NeighborViewQueryMatchesBruteForce) {
  constexpr int D = TypeParam::value;
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  ParticleSet<D> p;
  for (int i = 0; i < 800; ++i) {
    Vec<D> x;
    for (int k = 0; k < D; ++k)
      x[k] = u(rng);
    p.push_back(x, Vec<D>::zero(), 1000.0 + i, 1.0);
  }
  GhostSet<D> g;
  for (int i = 0; i < 200; ++i) {
    Vec<D> x;
    for (int k = 0; k < D; ++k)
      x[k] = u(rng);
    x[0] = -x[0] * 0.2; // a layer of ghosts behind x = 0
    g.pos.push_back(x);
    g.vel.push_back(Vec<D>::zero());
    g.rho.push_back(2000.0 + i);
    g.mass.push_back(1.0);
    g.source.push_back(0);
  }
  const TaitEos eos(1000.0, 20.0);
  const double radius = 0.09;
  NeighborView<D> v;
  v.build(p, g, eos, radius);
  ASSERT_EQ(v.size(), p.size() + g.size());
  std::vector<Vec<D>> all = p.pos;
  all.insert(all.end(), g.pos.begin(), g.pos.end());
  for (int m = 0; m < 300; ++m) {
    Vec<D> q;
    for (int k = 0; k < D; ++k)
      q[k] = -0.2 + 1.4 * u(rng);
    std::vector<double> found;
    v.for_each_near(q, radius * radius, [&](std::uint32_t l, const Vec<D>& d, double r2) {
      EXPECT_EQ(r2, norm2(d));
      EXPECT_TRUE(d == q - v.position(l));
      found.push_back(v.rho[l]); // rho identifies the entry (all distinct)
    });
    std::vector<double> expected;
    for (std::size_t i = 0; i < all.size(); ++i)
      if (norm2(q - all[i]) < radius * radius)
        expected.push_back(i < p.size() ? p.rho[i] : g.rho[i - p.size()]);
    std::sort(found.begin(), found.end());
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(found, expected) << "query " << m;
  }
  // The view copies each entry's fields from its source (fluid index or ghost marker).
  for (std::size_t k = 0; k < v.size(); ++k) {
    const double mass = v.is_ghost(k) ? g.mass[v.ghost_index(k)] : p.mass[v.fluid_index(k)];
    if (v.is_ghost(k)) {
      EXPECT_GE(v.rho[k], 2000.0);
      EXPECT_EQ(v.rho[k], g.rho[v.ghost_index(k)]);
    } else {
      EXPECT_EQ(v.rho[k], p.rho[v.fluid_index(k)]);
      EXPECT_TRUE(v.position(k) == p.pos[v.fluid_index(k)]);
    }
    EXPECT_EQ(v.pressure(k), eos.pressure(v.rho[k]));
    EXPECT_EQ(v.sound_speed(k), eos.sound_speed(v.rho[k]));
    EXPECT_EQ(v.vol[k], mass / v.rho[k]);
  }
}

} // namespace
