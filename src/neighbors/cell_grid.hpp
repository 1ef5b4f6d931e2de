#pragma once
// Uniform cell grid with cells at least as large as the search radius, filled by a stable counting
// sort: the points of a cell occupy one contiguous range of the sorted order, and the cells are
// numbered with x fastest, so the three cells of a row along x are one contiguous range too.
// A neighbour query therefore scans 3 ranges in 2D and 9 in 3D, with no neighbour lists.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <omp.h>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/vec.hpp"

namespace houle {

template <int D> class CellGrid {
public:
  static constexpr int kRows = D == 2 ? 3 : 9;     ///< contiguous ranges per neighbourhood
  static constexpr int kHalfRows = D == 2 ? 2 : 5; ///< rows of a half stencil, own row included

  struct Range {
    std::uint32_t begin, end;
  };

  /// Bins n points. `order()[k]` is the input index of the k-th sorted point.
  void build(const Vec<D>* x, std::size_t n, double cell_size) {
    build_by([x](std::size_t i) -> const Vec<D>& { return x[i]; }, n, cell_size);
  }

  /// The same, with the points given by x_of(i), so that the caller need not copy them into one
  /// array first.
  template <class PointOf> void build_by(PointOf&& x_of, std::size_t n, double cell_size) {
    cell_size_ = cell_size;
    inv_cell_ = 1.0 / cell_size;
    Vec<D> lo, hi;
    for (int k = 0; k < D; ++k) {
      lo[k] = std::numeric_limits<double>::max();
      hi[k] = std::numeric_limits<double>::lowest();
    }
    // The bounding box, on every thread (min and max are exact in any order).
#pragma omp parallel
    {
      Vec<D> tlo = lo, thi = hi;
#pragma omp for schedule(static) nowait
      for (std::size_t i = 0; i < n; ++i)
        for (int k = 0; k < D; ++k) {
          tlo[k] = std::min(tlo[k], x_of(i)[k]);
          thi[k] = std::max(thi[k], x_of(i)[k]);
        }
#pragma omp critical(houle_cell_grid_box)
      for (int k = 0; k < D; ++k) {
        lo[k] = std::min(lo[k], tlo[k]);
        hi[k] = std::max(hi[k], thi[k]);
      }
    }
    if (n == 0) lo = hi = Vec<D>::zero();
    std::size_t ncells = 1;
    for (int k = 0; k < D; ++k) {
      origin_[k] = lo[k];
      const double cells = std::floor((hi[k] - lo[k]) * inv_cell_) + 1.0;
      if (!(cells < 1e8)) throw std::runtime_error("cell grid too large: particles spread too far");
      dims_[k] = static_cast<int>(cells);
      ncells *= static_cast<std::size_t>(dims_[k]);
    }
    if (ncells > 400'000'000)
      throw std::runtime_error("cell grid too large: particles spread too far");
    start_.assign(ncells + 1, 0);
    order_.resize(n);
    // A stable counting sort on every thread. Thread t of T counts the points of its block
    // [n t / T, n (t + 1) / T) of the input in its own row of counts_; the rows become each
    // thread's first slot in every cell (cells in order, and within a cell the threads in order);
    // then every thread places its block. The points of a cell keep their input order, as in a
    // serial sort, so the order does not depend on the thread count. The cell of each point is
    // computed twice (count, then place) rather than stored: 4 bytes per point less for a floor
    // and a multiply per coordinate.
#pragma omp parallel
    {
      const auto threads = static_cast<std::size_t>(omp_get_num_threads());
      const auto t = static_cast<std::size_t>(omp_get_thread_num());
#pragma omp single
      counts_.assign(threads * ncells, 0);
      std::uint32_t* const mine = counts_.data() + t * ncells;
      const std::size_t b = n * t / threads, e = n * (t + 1) / threads;
      for (std::size_t i = b; i < e; ++i)
        ++mine[linear_cell(cell_coords(x_of(i)))];
#pragma omp barrier
#pragma omp for schedule(static)
      for (std::size_t c = 0; c < ncells; ++c) {
        std::uint32_t total = 0;
        for (std::size_t r = 0; r < threads; ++r)
          total += counts_[r * ncells + c];
        start_[c + 1] = total;
      }
#pragma omp single
      for (std::size_t c = 0; c < ncells; ++c)
        start_[c + 1] += start_[c];
#pragma omp for schedule(static)
      for (std::size_t c = 0; c < ncells; ++c) {
        std::uint32_t slot = start_[c];
        for (std::size_t r = 0; r < threads; ++r) {
          const std::uint32_t k = counts_[r * ncells + c];
          counts_[r * ncells + c] = slot;
          slot += k;
        }
      }
      for (std::size_t i = b; i < e; ++i)
        order_[mine[linear_cell(cell_coords(x_of(i)))]++] = static_cast<std::uint32_t>(i);
    }
  }

  /// Sorts the points of every cell by their first coordinate (a stable insertion sort: equal
  /// coordinates keep the input order). A row of cells along x is then sorted by x as a whole, so
  /// the candidates of a row within a distance w of a point along x are one contiguous sub-range
  /// (x_window), found by bisection. Deterministic and independent of the thread count.
  template <class PointOf> void sort_cells_by_x(PointOf&& x_of) {
    const std::size_t ncells = num_cells();
#pragma omp parallel for schedule(static)
    for (std::size_t c = 0; c < ncells; ++c)
      for (std::uint32_t k = start_[c] + 1; k < start_[c + 1]; ++k) {
        const std::uint32_t i = order_[k];
        const double xi = x_of(i)[0];
        std::uint32_t m = k;
        for (; m > start_[c] && x_of(order_[m - 1])[0] > xi; --m)
          order_[m] = order_[m - 1];
        order_[m] = i;
      }
  }

  /// Hands the sorted order over to the caller (the neighbour view keeps it as its entries'
  /// sources); order() is empty afterwards.
  std::vector<std::uint32_t> take_order() {
    return std::move(order_);
  }

  /// Bytes of the per-cell arrays: the cell starts and one row of counts per thread of the
  /// last build.
  std::size_t cell_bytes() const {
    return (start_.size() + counts_.size()) * sizeof(std::uint32_t);
  }

  std::size_t num_cells() const {
    return start_.empty() ? 0 : start_.size() - 1;
  }
  const std::array<int, D>& dims() const {
    return dims_;
  }
  const std::vector<std::uint32_t>& order() const {
    return order_;
  }
  const Vec<D>& origin() const {
    return origin_;
  }
  Range cell_range(std::size_t c) const {
    return {start_[c], start_[c + 1]};
  }
  double cell_size() const {
    return cell_size_;
  }

  /// Integer cell coordinates of a point (may fall outside the grid for query points).
  std::array<int, D> cell_coords(const Vec<D>& p) const {
    std::array<int, D> ic;
    for (int k = 0; k < D; ++k) {
      ic[k] = static_cast<int>(std::floor((p[k] - origin_[k]) * inv_cell_));
    }
    return ic;
  }

  /// The contiguous ranges of sorted indices covering the cells around cell `ic` (clipped to the
  /// grid). Returns how many ranges were written (at most kRows).
  int neighbour_ranges(const std::array<int, D>& ic, std::array<Range, kRows>& out) const {
    int count = 0;
    const int x0 = std::max(ic[0] - 1, 0);
    const int x1 = std::min(ic[0] + 1, dims_[0] - 1);
    if (x0 > x1) return 0;
    auto row = [&](std::uint32_t base) {
      out[count++] = {start_[base + static_cast<std::uint32_t>(x0)],
                      start_[base + static_cast<std::uint32_t>(x1) + 1]};
    };
    if constexpr (D == 2) {
      for (int y = std::max(ic[1] - 1, 0); y <= std::min(ic[1] + 1, dims_[1] - 1); ++y)
        row(static_cast<std::uint32_t>(y) * static_cast<std::uint32_t>(dims_[0]));
    } else {
      for (int z = std::max(ic[2] - 1, 0); z <= std::min(ic[2] + 1, dims_[2] - 1); ++z)
        for (int y = std::max(ic[1] - 1, 0); y <= std::min(ic[1] + 1, dims_[1] - 1); ++y)
          row((static_cast<std::uint32_t>(z) * static_cast<std::uint32_t>(dims_[1]) +
               static_cast<std::uint32_t>(y)) *
              static_cast<std::uint32_t>(dims_[0]));
    }
    return count;
  }

  /// A row of cells along x, and its offset (dy[, dz]) from the cell whose stencil it is part of.
  struct Row {
    Range range;
    std::array<int, D - 1> offset;
    /// The entries a vectorised loop may visit with its lanes masked (they receive exact zeros):
    /// the row itself, and for the own row also cell x-1, which no cell of the same colour of
    /// the pair loop's colouring writes to.
    Range reach;
  };

  /// The half stencil of cell `ic` as rows along x (inside the grid): first the own row, from the
  /// cell itself to x+1 (offset 0; the pair loop starts it after the particle), then the rows
  /// x-1..x+1 after it, so that every pair of neighbouring cells is met once: y+1 in 2D; (y+1, z)
  /// and (y-1..y+1, z+1) in 3D. Returns how many rows were written (at most kHalfRows).
  int half_stencil_rows(const std::array<int, D>& ic, std::array<Row, kHalfRows>& out) const {
    const std::uint32_t c = linear_index(ic);
    const std::uint32_t row_end = start_[ic[0] + 1 < dims_[0] ? c + 2 : c + 1];
    out[0] = {{start_[c], row_end}, {}, {start_[ic[0] > 0 ? c - 1 : c], row_end}};
    int count = 1;
    const int x0 = std::max(ic[0] - 1, 0);
    const int x1 = std::min(ic[0] + 1, dims_[0] - 1);
    auto row = [&](int dy, int dz) {
      const int y = ic[1] + dy, z = D == 3 ? ic[D - 1] + dz : 0;
      if (y < 0 || y >= dims_[1]) return;
      if constexpr (D == 3)
        if (z >= dims_[2]) return;
      const std::uint32_t base =
          (static_cast<std::uint32_t>(z) * static_cast<std::uint32_t>(dims_[1]) +
           static_cast<std::uint32_t>(y)) *
          static_cast<std::uint32_t>(dims_[0]);
      Row& r = out[static_cast<std::size_t>(count++)];
      r.range = {start_[base + static_cast<std::uint32_t>(x0)],
                 start_[base + static_cast<std::uint32_t>(x1) + 1]};
      r.offset[0] = dy;
      if constexpr (D == 3) r.offset[1] = dz;
      r.reach = r.range;
    };
    row(1, 0);
    if constexpr (D == 3)
      for (int dy = -1; dy <= 1; ++dy)
        row(dy, 1);
    return count;
  }

  /// Linear index of the cell with coordinates ic (inside the grid).
  std::uint32_t linear_index(const std::array<int, D>& ic) const {
    std::uint32_t c = 0;
    for (int k = D - 1; k >= 0; --k)
      c = c * static_cast<std::uint32_t>(dims_[k]) + static_cast<std::uint32_t>(ic[k]);
    return c;
  }

  /// Unravels a linear cell index.
  std::array<int, D> coords_of_cell(std::size_t c) const {
    std::array<int, D> ic;
    for (int k = 0; k < D; ++k) {
      ic[k] = static_cast<int>(c % static_cast<std::size_t>(dims_[k]));
      c /= static_cast<std::size_t>(dims_[k]);
    }
    return ic;
  }

private:
  std::uint32_t linear_cell(const std::array<int, D>& ic) const {
    std::uint32_t c = 0;
    for (int k = D - 1; k >= 0; --k) {
      const int v = std::clamp(ic[k], 0, dims_[k] - 1);
      c = c * static_cast<std::uint32_t>(dims_[k]) + static_cast<std::uint32_t>(v);
    }
    return c;
  }

  double cell_size_ = 1.0, inv_cell_ = 1.0;
  Vec<D> origin_{};
  std::array<int, D> dims_{};
  std::vector<std::uint32_t> start_, order_, counts_;
};

} // namespace houle
