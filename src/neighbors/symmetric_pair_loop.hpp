#pragma once
// The neighbour loop that visits each pair once and hands it to an interaction that adds to both
// particles' sums: a particle meets the entries after it in its own row of cells (its cell and
// x+1, the view being sorted by x within cells) and the rows of the half stencil after its cell,
// so each distance, kernel gradient and pair formula is computed once instead of twice as in the
// gather loop (pair_loop.hpp).
//
// Fewer candidates: the rows of cells are sorted by x as a whole (NeighborView, CellGrid::
// sort_cells_by_x), so of each row only the sub-range within w of the particle along x is
// scanned, w = sqrt(R^2 - g^2) with g the particle's distance to the row across x (R = 3 eps).
// The entries left out are all at r > R (margin below), so the pairs met are the same as with
// whole rows; in 2D this scans 2.6 R^2 of candidates per particle instead of 4.5 R^2.
//
// Thread safety without atomics or per-thread copies: cell colouring. A cell's half stencil writes
// to cells whose offsets lie in [-1, 1] x [0, 1] (2D) or [-1, 1]^2 x [0, 1] (3D); cells whose
// coordinates agree modulo (3, 2) in 2D or (3, 3, 2) in 3D therefore write to disjoint sets, and
// the cells of one colour run in parallel, colour after colour. Every entry then receives its
// contributions from at most one cell per colour, in colour order and in the fixed order of that
// cell's loop, whatever thread runs it: the sums are bit-identical for any number of threads.
//
// The sums are a structure of arrays (sum m of entry k at sums[m * n + k], n entries), so that a
// vectorised loop over consecutive entries reads and writes each sum with plain vector loads and
// stores. An interaction provides:
//   static constexpr int kSums;                          // doubles summed per view entry
//   static constexpr int kTallies;                       // optional: owner-only totals (below)
//   void pair(SumRef sk, SumRef sl, k, l, x_kl, r2, grad_factor) const;
//   void finish(std::uint32_t k, std::uint32_t fluid_index, SumRef sums);
// with grad_k W_kl = grad_factor * x_kl (scheme.md 1); `pair` adds the pair's share to the sums of
// k (sk, a local copy) and of l (sl, in the shared arrays). finish is called for every fluid entry
// (Owners::fluid) or every entry (Owners::all), in parallel. A tally is a quantity added only to
// the owner's local copy, at sk[kSums + t], and summed over all owners instead of being stored per
// entry; the loop returns the first one (FluidRates counts the pair interactions with it; it must
// be integer-valued, so that its sum does not depend on the order). Optionally, instead of pair():
//   void range(double* sk, double* sums, std::size_t n, k, begin, end, reach, const Kernel&)
// which does the same for every candidate l in [begin, end), distance test included, in its own
// (vectorised) loop; it may also visit the entries of `reach` (CellGrid::Row) with no effect.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "neighbors/neighbor_view.hpp"
#include "neighbors/pair_loop.hpp"

namespace houle {

/// Number of colours of the half-stencil colouring: 3 x 2 in 2D, 3 x 3 x 2 in 3D.
template <int D> inline constexpr int kHalfStencilColours = D == 2 ? 6 : 18;

/// The sums of one entry: sum m at p[m * stride] (stride n in the shared structure of arrays, 1
/// in an owner's local copy).
struct SumRef {
  double* p;
  std::size_t stride;
  double& operator[](int m) const { return p[static_cast<std::size_t>(m) * stride]; }
};

template <class Interaction> constexpr int tallies_of() {
  if constexpr (requires { Interaction::kTallies; })
    return Interaction::kTallies;
  else
    return 0;
}

namespace detail {

/// First l in [b, e) with below(l) false, for a predicate true on a prefix of [b, e) (bisection).
template <class Below>
std::uint32_t partition_point(std::uint32_t b, std::uint32_t e, Below below) {
  std::uint32_t n = e - b;
  while (n > 0) {
    const std::uint32_t half = n / 2;
    if (below(b + half)) {
      b += half + 1;
      n -= half + 1;
    } else {
      n = half;
    }
  }
  return b;
}

/// The same, from a guess g in [b, e]: a walk down or up to the partition point, exact like the
/// bisection. The window bounds of consecutive particles of a cell (x-sorted) lie a few entries
/// apart, so the walk takes a few predictable steps where the bisection takes log2 of the row.
template <class Below>
std::uint32_t partition_point_from(std::uint32_t b, std::uint32_t e, std::uint32_t g, Below below) {
  if (g > b && !below(g - 1)) {
    do
      --g;
    while (g > b && !below(g - 1));
    return g;
  }
  while (g < e && below(g))
    ++g;
  return g;
}

} // namespace detail

template <int D, Owners owners = Owners::fluid, class Kernel, class Interaction>
std::uint64_t for_each_pair_once(const NeighborView<D>& v, const Kernel& kernel,
                                 Interaction& interaction, std::vector<double>& sums) {
  constexpr int S = Interaction::kSums;
  constexpr int T = tallies_of<Interaction>();
  const CellGrid<D>& grid = v.grid;
  const std::size_t n = v.size();
  const double radius2 = kernel.radius2();
  const double radius = kernel.radius();
  // Margin of the x windows: an entry is left out only when it lies farther than R + 1e-7 R
  // (exact arithmetic), far beyond the round-off of the distance test r^2 < R^2, so that the
  // pairs met do not depend on the windows.
  const double margin = 1e-7 * radius;
  const double cell = grid.cell_size();
  const Vec<D>& origin = grid.origin();
  const std::array<int, D>& dims = grid.dims();
  constexpr std::array<int, 3> period{3, D == 2 ? 2 : 3, 2};
  sums.resize(n * S);
  double* const sum = sums.data();
  const double* const px = v.x[0].data();
  double tally = 0.0;
#pragma omp parallel reduction(+ : tally)
  {
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n * S; ++i)
      sum[i] = 0.0;
    for (int colour = 0; colour < kHalfStencilColours<D>; ++colour) {
      // Colour (a0, a1[, a2]): the cells whose coordinate k is a_k modulo period[k].
      std::array<int, D> first, count;
      std::size_t cells = 1;
      int rest = colour;
      for (int k = 0; k < D; ++k) {
        first[k] = rest % period[k];
        rest /= period[k];
        count[k] = dims[k] > first[k] ? (dims[k] - first[k] + period[k] - 1) / period[k] : 0;
        cells *= static_cast<std::size_t>(count[k]);
      }
#pragma omp for schedule(dynamic, 16)
      for (std::size_t m = 0; m < cells; ++m) {
        std::array<int, D> ic;
        std::size_t q = m;
        for (int k = 0; k < D; ++k) {
          ic[k] = first[k] + period[k] * static_cast<int>(q % static_cast<std::size_t>(count[k]));
          q /= static_cast<std::size_t>(count[k]);
        }
        const auto own = grid.cell_range(grid.linear_index(ic));
        if (own.begin == own.end) continue;
        std::array<typename CellGrid<D>::Row, CellGrid<D>::kHalfRows> rows;
        const int nr = grid.half_stencil_rows(ic, rows);
        // Each row's window bounds for the previous particle of the cell (0 if it skipped the
        // row): the next one's start there, clamped to the row (the first particle bisects).
        std::array<std::uint32_t, CellGrid<D>::kHalfRows> last_b{}, last_e{};
        for (std::uint32_t k = own.begin; k < own.end; ++k) {
          const Vec<D> xk = v.position(k);
          std::array<double, S + T> acc{};
          auto visit = [&](std::uint32_t l) {
            const Vec<D> xkl = xk - v.position(l);
            const double r2 = norm2(xkl);
            if (r2 >= radius2) return;
            interaction.pair(SumRef{acc.data(), 1}, SumRef{sum + l, n}, k, l, xkl, r2,
                             kernel.gradient_factor(r2));
          };
          for (int r = 0; r < nr; ++r) {
            const auto& row = rows[static_cast<std::size_t>(r)];
            // Distance g^2 from the particle to the row across x, the row's cells spanning
            // [origin + i cell, origin + (i + 1) cell) in each coordinate d > 0.
            double gap2 = 0.0;
            for (int d = 1; d < D; ++d) {
              const int o = row.offset[static_cast<std::size_t>(d - 1)];
              if (o == 0) continue;
              const double edge = origin[d] + (ic[d] + (o > 0 ? o : 0)) * cell;
              const double g = std::max((o > 0 ? edge - xk[d] : xk[d] - edge) - margin, 0.0);
              gap2 += g * g;
            }
            if (gap2 >= radius2) continue;
            const double w = std::sqrt(radius2 - gap2) + margin;
            const double x = xk[0];
            auto before_window = [&](std::uint32_t l) { return px[l] - x <= -w; };
            auto in_reach = [&](std::uint32_t l) { return px[l] - x < w; };
            const bool walk = k > own.begin;
            const auto ru = static_cast<std::size_t>(r);
            // Own row: the entries after k (those of k's cell before it are met from their side).
            const std::uint32_t b =
                r == 0 ? k + 1
                : walk ? detail::partition_point_from(
                             row.range.begin, row.range.end,
                             std::clamp(last_b[ru], row.range.begin, row.range.end), before_window)
                       : detail::partition_point(row.range.begin, row.range.end, before_window);
            const std::uint32_t e = walk ? detail::partition_point_from(
                                               b, row.range.end, std::max(last_e[ru], b), in_reach)
                                         : detail::partition_point(b, row.range.end, in_reach);
            last_b[ru] = b;
            last_e[ru] = e;
            if (b >= e) continue;
            if constexpr (requires {
                            interaction.range(acc.data(), sum, n, k, k, k, row.reach, kernel);
                          }) {
              // The interaction's own (vectorised) loop over a contiguous range of candidates.
              interaction.range(acc.data(), sum, n, k, b, e, row.reach, kernel);
            } else {
              for (std::uint32_t l = b; l < e; ++l)
                visit(l);
            }
          }
          for (int s = 0; s < S; ++s)
            sum[static_cast<std::size_t>(s) * n + k] += acc[static_cast<std::size_t>(s)];
          if constexpr (T > 0) tally += acc[S];
        }
      }
    }
#pragma omp for schedule(static)
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint32_t fi = v.fluid_index(k);
      if (owners == Owners::fluid && fi == NeighborView<D>::kGhost) continue;
      interaction.finish(static_cast<std::uint32_t>(k), fi, SumRef{sum + k, n});
    }
  }
  return static_cast<std::uint64_t>(tally);
}

} // namespace houle
