#pragma once
// Dynamic load balancing of a slab decomposition (pure arithmetic, no communication, unit-tested
// without mpirun; SlabDomain::rebalance does the communication). The cost of a process is
// measured, not modelled: the pair interactions it evaluated in the last time step plus one per
// particle (its update). When the largest cost exceeds the mean by the threshold, new bounds
// are cut from a histogram of the cost along the slab axis, so that every slab gets 1/N of it.
//
// Everything here works on integers where the processes must agree bit for bit (costs and
// histogram counts are summed exactly), so every process computes the same bounds.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace houle::parallel {

/// When and how eagerly the slab bounds are recomputed ([parallel] of the case file).
struct RebalanceOptions {
  /// Steps between two checks of the imbalance; 0 turns rebalancing off.
  int interval = 50;
  /// Rebalance when max(cost) / mean(cost) exceeds this (>= 1).
  double threshold = 1.1;
};

/// The imbalance max(cost) / mean(cost) of the processes' costs: 1 when perfectly balanced, N
/// when one process does all the work of N; 1 when there is no work at all.
template <class T> double imbalance(std::span<const T> costs) {
  if (costs.empty()) return 1.0;
  T total = 0, largest = 0;
  for (T c : costs) {
    total += c;
    largest = std::max(largest, c);
  }
  if (total == 0) return 1.0;
  return static_cast<double>(largest) * static_cast<double>(costs.size()) /
         static_cast<double>(total);
}

/// The histogram of the cost along the slab axis: `bins` equal bins over [lo, hi].
struct CostHistogram {
  double lo = 0.0, hi = 0.0;
  std::vector<std::uint64_t> weight; ///< cost of the particles of each bin

  /// Bins of width about `width` over [lo, hi] (at least one, at most `max_bins`).
  static CostHistogram over(double lo, double hi, double width, std::size_t max_bins = 1u << 16) {
    CostHistogram h;
    h.lo = lo;
    h.hi = hi;
    const double span = std::max(hi - lo, 0.0);
    const double n = width > 0.0 ? std::ceil(span / width) : 1.0;
    h.weight.assign(static_cast<std::size_t>(std::clamp(n, 1.0, static_cast<double>(max_bins))), 0);
    return h;
  }
  std::size_t bin(double x) const {
    const auto n = weight.size();
    if (!(hi > lo)) return 0;
    const double f = (x - lo) / (hi - lo) * static_cast<double>(n);
    return static_cast<std::size_t>(std::clamp(f, 0.0, static_cast<double>(n - 1)));
  }
  void add(double x, std::uint64_t w) { weight[bin(x)] += w; }
  double edge(std::size_t k) const {
    return lo + (hi - lo) * static_cast<double>(k) / static_cast<double>(weight.size());
  }
};

/// N + 1 slab bounds (the first -inf, the last +inf) that give each of the N slabs about 1/N of
/// the histogram's weight: bound r is the bin edge where the cumulative weight comes closest to
/// r/N of the total. Bounds fall on bin edges, not inside bins, because the particles are not
/// spread evenly inside a bin (a bin of half a spacing holds one lattice column or none), so a
/// cut inside it would promise a balance the particles cannot give. The bounds are
/// non-decreasing: a slab may be empty when one bin holds more than 1/N of the cost.
inline std::vector<double> balanced_bounds(const CostHistogram& h, int processes) {
  const double inf = std::numeric_limits<double>::infinity();
  const auto N = static_cast<std::size_t>(processes);
  std::vector<double> b(N + 1);
  b.front() = -inf;
  b.back() = inf;
  std::uint64_t total = 0;
  for (std::uint64_t w : h.weight)
    total += w;
  std::size_t k = 0;       // current bin
  std::uint64_t below = 0; // weight of the bins before k
  for (std::size_t r = 1; r < N; ++r) {
    // Target r/N of the total, in exact integer arithmetic up to the final division.
    const double target =
        static_cast<double>(total) * static_cast<double>(r) / static_cast<double>(N);
    // Advance to the bin k whose upper edge first reaches the target: the bound is edge k
    // (weight `below` on its left) or edge k + 1, whichever is nearer the target.
    while (k < h.weight.size() && static_cast<double>(below + h.weight[k]) < target) {
      below += h.weight[k];
      ++k;
    }
    double x;
    if (total == 0)
      x = h.edge(h.weight.size() * r / N);
    else if (k >= h.weight.size())
      x = h.hi;
    else {
      const double left = target - static_cast<double>(below);
      const double right = static_cast<double>(below + h.weight[k]) - target;
      x = left <= right ? h.edge(k) : h.edge(k + 1);
    }
    b[r] = std::max(x, b[r - 1]);
  }
  return b;
}

/// The cost of each process's slab under `bounds`, each bin counted whole in the slab of its
/// centre: the imbalance a rebalance can expect (bounds on bin edges split no bin).
inline std::vector<double> slab_costs(const CostHistogram& h, const std::vector<double>& bounds) {
  std::vector<double> c(bounds.size() - 1, 0.0);
  for (std::size_t k = 0; k < h.weight.size(); ++k) {
    const double centre = 0.5 * (h.edge(k) + h.edge(k + 1));
    const auto it = std::upper_bound(bounds.begin() + 1, bounds.end() - 1, centre);
    c[static_cast<std::size_t>(it - (bounds.begin() + 1))] += static_cast<double>(h.weight[k]);
  }
  return c;
}

} // namespace houle::parallel
