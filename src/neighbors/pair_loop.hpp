#pragma once
// The gather neighbour loop. For every fluid entry k of the view it visits each neighbour l within
// the kernel support (l != k) and hands the pair to an interaction functor, which accumulates a
// per-particle sum (gather form: each thread writes only the particle it owns, so there are no
// atomics, and every sum runs in the same order whatever the number of threads). Each pair is
// met twice, once from each side; the rates use the loop that meets it once
// (symmetric_pair_loop.hpp), this one serves the tests' operator probes.
//
// An interaction provides:
//   using Accumulator = ...;                         // zero-initialisable per-particle sum
//   void pair(Accumulator&, k, l, const Vec<D>& x_kl, double r2, double grad_factor) const;
//   void finish(std::uint32_t k, std::uint32_t fluid_index, const Accumulator&);
// (fluid_index is NeighborView::kGhost for a ghost owner, with Owners::all).
// with grad_i W_kl = grad_factor * x_kl (scheme.md 1).
#include <cstdint>

#include "neighbors/neighbor_view.hpp"

namespace houle {

/// Which entries of the view own a sum: the fluid particles only (the rates), or every entry,
/// ghosts included (quantities the ghosts must carry too, such as the density gradient).
enum class Owners { fluid, all };

template <int D, class Kernel, class Interaction, Owners owners = Owners::fluid>
void for_each_fluid_pair(const NeighborView<D>& v, const Kernel& kernel, Interaction& interaction) {
  const CellGrid<D>& grid = v.grid;
  const std::size_t ncells = grid.num_cells();
  const double radius2 = kernel.radius2();
#pragma omp parallel for schedule(dynamic, 16)
  for (std::size_t c = 0; c < ncells; ++c) {
    const auto own = grid.cell_range(c);
    if (own.begin == own.end) continue;
    std::array<typename CellGrid<D>::Range, CellGrid<D>::kRows> ranges;
    const int nr = grid.neighbour_ranges(grid.coords_of_cell(c), ranges);
    for (std::uint32_t k = own.begin; k < own.end; ++k) {
      const std::uint32_t fi = v.fluid_index(k);
      if (owners == Owners::fluid && fi == NeighborView<D>::kGhost) continue;
      const Vec<D> xk = v.position(k);
      typename Interaction::Accumulator acc{};
      for (int r = 0; r < nr; ++r) {
        const auto rg = ranges[static_cast<std::size_t>(r)];
        for (std::uint32_t l = rg.begin; l < rg.end; ++l) {
          const Vec<D> xkl = xk - v.position(l);
          const double r2 = norm2(xkl);
          if (r2 >= radius2 || l == k) continue;
          interaction.pair(acc, k, l, xkl, r2, kernel.gradient_factor(r2));
        }
      }
      interaction.finish(k, fi, acc);
    }
  }
}

} // namespace houle
