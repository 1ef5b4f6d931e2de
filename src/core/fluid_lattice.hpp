#pragma once
// Initial particle lattice of a fluid block: a Cartesian lattice of spacing dx whose points sit at
// dx/2 from the block's faces, x = min + (k + 1/2) dx (scheme.md 2: the lattice must fit the
// walls). Polygons (2D) take the points of their bounding box's lattice that lie inside.
#include <algorithm>
#include <cmath>
#include <vector>

#include "io/case_config.hpp"

namespace houle {

/// Points closer than this fraction of dx are treated as equal when counting lattice points.
inline constexpr double kLatticeTolerance = 1e-6;

/// Number of lattice points lo + (k + 1/2) dx strictly below hi (docs/case-file.md, [[fluid]]);
/// the one rule used both to generate particles and to check blocks at parse time.
inline long lattice_count(double lo, double hi, double dx) {
  const double q = (hi - lo) / dx - 0.5 - kLatticeTolerance;
  return q > 0.0 ? static_cast<long>(std::ceil(q)) : 0;
}

/// True when the 2D point (x, y) is inside the polygon (even-odd rule) and farther than `tol` from
/// every edge. A lattice point on an edge (the 45 deg face of a triangle through the lattice's
/// diagonal) is thus outside whatever the rounding of the crossing test, as a point within
/// kLatticeTolerance dx of a box's face is (docs/case-file.md, [[fluid]]).
inline bool polygon_contains(const std::vector<std::vector<double>>& poly, double x, double y,
                             double tol) {
  bool inside = false;
  const std::size_t n = poly.size();
  for (std::size_t a = 0, b = n - 1; a < n; b = a++) {
    const double xa = poly[a][0], ya = poly[a][1], xb = poly[b][0], yb = poly[b][1];
    // Distance to the edge [a, b]: the nearest point a + s (b - a), s clamped to [0, 1].
    const double ex = xb - xa, ey = yb - ya, len2 = ex * ex + ey * ey;
    const double s =
        len2 > 0.0 ? std::clamp(((x - xa) * ex + (y - ya) * ey) / len2, 0.0, 1.0) : 0.0;
    const double rx = xa + s * ex - x, ry = ya + s * ey - y;
    if (rx * rx + ry * ry <= tol * tol) return false;
    if ((ya > y) != (yb > y) && x < (xb - xa) * (y - ya) / (yb - ya) + xa) inside = !inside;
  }
  return inside;
}

/// Bounding box of a fluid block.
inline void fluid_bounds(const FluidSpec& f, int dim, std::vector<double>& lo,
                         std::vector<double>& hi) {
  if (f.type != "polygon") {
    lo = f.min;
    hi = f.max;
    return;
  }
  lo.assign(static_cast<std::size_t>(dim), INFINITY);
  hi.assign(static_cast<std::size_t>(dim), -INFINITY);
  for (const auto& v : f.vertices)
    for (std::size_t k = 0; k < 2; ++k) {
      lo[k] = std::min(lo[k], v[k]);
      hi[k] = std::max(hi[k], v[k]);
    }
}

/// Calls emit(point) for every lattice point of the block, in a fixed order (x fastest).
template <class Emit>
void for_each_lattice_point(const FluidSpec& f, int dim, double dx, Emit&& emit) {
  std::vector<double> lo, hi;
  fluid_bounds(f, dim, lo, hi);
  std::vector<long> n(static_cast<std::size_t>(dim));
  for (std::size_t k = 0; k < n.size(); ++k)
    n[k] = lattice_count(lo[k], hi[k], dx);
  std::vector<double> x(static_cast<std::size_t>(dim));
  const long nz = dim == 3 ? n[2] : 1;
  for (long kz = 0; kz < nz; ++kz)
    for (long ky = 0; ky < n[1]; ++ky)
      for (long kx = 0; kx < n[0]; ++kx) {
        x[0] = lo[0] + (static_cast<double>(kx) + 0.5) * dx;
        x[1] = lo[1] + (static_cast<double>(ky) + 0.5) * dx;
        if (dim == 3) x[2] = lo[2] + (static_cast<double>(kz) + 0.5) * dx;
        if (f.type == "polygon" &&
            !polygon_contains(f.vertices, x[0], x[1], kLatticeTolerance * dx))
          continue;
        emit(x);
      }
}

} // namespace houle
