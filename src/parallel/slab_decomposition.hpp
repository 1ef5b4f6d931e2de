#pragma once
// Slab decomposition along one axis (pure geometry, no communication, unit-tested without
// mpirun). Process r owns the particles whose coordinate along the axis lies in
// [bounds[r], bounds[r+1]); the first and last bounds are -inf and +inf, so every position has
// exactly one owner. Boundaries are placed by particle count: each slab starts with n/N
// particles (a flume is long and thin, so slabs along its length keep the halo small).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace houle::parallel {

/// The axis to cut: the longest of the horizontal axes (0 .. dim-2) of the box [lo, hi]. The
/// vertical is never cut, so that a surface gauge, which scans a vertical line, lies in one slab.
/// In 1D (no horizontal axis) the only axis.
inline int slab_axis(const double* lo, const double* hi, int dim) {
  if (dim == 1) return 0;
  int best = 0;
  for (int k = 1; k < dim - 1; ++k)
    if (hi[k] - lo[k] > hi[best] - lo[best]) best = k;
  return best;
}

/// N + 1 slab bounds from the particles' coordinates along the axis: slab r gets about
/// particles [r n / N, (r+1) n / N) of the sorted order. A bound lies midway between two distinct
/// coordinates (two lattice columns), moved to the nearer end of a run of equal coordinates so
/// that no particle sits on a bound. With fewer particles than processes some slabs are empty.
inline std::vector<double> slab_bounds(std::vector<double> coords, int processes) {
  const double inf = std::numeric_limits<double>::infinity();
  const auto n = coords.size();
  const auto N = static_cast<std::size_t>(processes);
  std::vector<double> b(N + 1);
  b.front() = -inf;
  b.back() = inf;
  std::sort(coords.begin(), coords.end());
  for (std::size_t r = 1; r < N; ++r) {
    std::size_t k = r * n / N;
    if (k > 0 && k < n && coords[k - 1] == coords[k]) {
      // Inside a run of equal coordinates [lo, hi): split before or after it.
      const auto lo = static_cast<std::size_t>(
          std::lower_bound(coords.begin(), coords.end(), coords[k]) - coords.begin());
      const auto hi = static_cast<std::size_t>(
          std::upper_bound(coords.begin(), coords.end(), coords[k]) - coords.begin());
      k = (k - lo <= hi - k) ? lo : hi;
    }
    if (n == 0)
      b[r] = 0.0;
    else if (k == 0)
      b[r] = coords.front();
    else if (k >= n)
      b[r] = std::nextafter(coords.back(), inf);
    else
      b[r] = 0.5 * (coords[k - 1] + coords[k]);
    b[r] = std::max(b[r], b[r - 1]); // non-decreasing
  }
  return b;
}

/// The process owning coordinate x.
inline int slab_owner(const std::vector<double>& bounds, double x) {
  const auto it = std::upper_bound(bounds.begin() + 1, bounds.end() - 1, x);
  return static_cast<int>(it - (bounds.begin() + 1));
}

/// The processes other than `self` whose slab comes within `width` of slab `self` (ends
/// included): the only ones that exchange halo particles with it (for_each_halo_target finds
/// its targets among them), and those its particles reach by migrating less than `width`. The
/// relation is symmetric, as point-to-point exchanges need. Empty slabs are handled.
inline std::vector<int> slab_peers(const std::vector<double>& bounds, double width, int self) {
  std::vector<int> peers;
  const auto s = static_cast<std::size_t>(self);
  const double lo = bounds[s], hi = bounds[s + 1];
  for (std::size_t q = 0; q + 1 < bounds.size(); ++q)
    if (q != s && bounds[q] <= hi + width && bounds[q + 1] >= lo - width)
      peers.push_back(static_cast<int>(q));
  return peers;
}

/// Calls f(q) for every process q other than `self` whose slab extended by `width` on both
/// sides contains x: the processes that need a particle at x in their halo. Slabs thinner than
/// the width (or empty) are handled: the search is not limited to the next neighbours.
template <class F>
void for_each_halo_target(const std::vector<double>& bounds, double x, double width, int self,
                          F&& f) {
  const int first = slab_owner(bounds, x - width), last = slab_owner(bounds, x + width);
  for (int q = first; q <= last; ++q) {
    if (q == self) continue;
    const auto u = static_cast<std::size_t>(q);
    if (x >= bounds[u] - width && x < bounds[u + 1] + width) f(q);
  }
}

} // namespace houle::parallel
