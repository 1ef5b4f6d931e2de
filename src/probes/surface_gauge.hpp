#pragma once
// Free-surface gauge: the elevation of the free surface above a horizontal position, found as the
// highest point of the vertical line where the kernel-interpolated fluid fraction
//   C(x) = sum_j W(x - x_j) V_j
// equals 1/2 (C is 1 inside the fluid and 0 outside). The line is scanned downwards from above
// the highest particle near it in steps of dx/4, and the crossing is interpolated linearly.
#include <cmath>
#include <limits>

#include "core/vec.hpp"
#include "kernels/truncated_gaussian.hpp"
#include "neighbors/neighbor_view.hpp"

namespace houle {

template <int D>
double fluid_fraction(const NeighborView<D>& v, const TruncatedGaussian<D>& w, const Vec<D>& x) {
  double sum = 0.0;
  v.for_each_near(x, w.radius2(), [&](std::uint32_t l, const Vec<D>&, double r2) {
    sum += w.value(r2) * v.vol[l];
  });
  return sum;
}

/// Elevation of the free surface at horizontal position `h` (D-1 coordinates). Returns NaN when
/// there is no fluid above that position. `z_lo`, `z_hi` bound the search.
template <int D>
double surface_elevation(const NeighborView<D>& v, const TruncatedGaussian<D>& w,
                         const double* horizontal, double dx, double z_lo, double z_hi) {
  constexpr int vert = kVertical<D>;
  // Highest particle within the kernel support of the vertical line.
  double top = -std::numeric_limits<double>::infinity();
  const double r2max = w.radius2();
  for (std::size_t l = 0; l < v.size(); ++l) {
    if (v.is_ghost(l)) continue;
    double d2 = 0.0;
    for (int k = 0; k < D - 1; ++k)
      d2 += (v.x[k][l] - horizontal[k]) * (v.x[k][l] - horizontal[k]);
    if (d2 < r2max) top = std::max(top, v.x[vert][l]);
  }
  if (!std::isfinite(top)) return std::numeric_limits<double>::quiet_NaN();
  Vec<D> x;
  for (int k = 0; k < D - 1; ++k)
    x[k] = horizontal[k];
  const double step = 0.25 * dx;
  double z = std::min(top + w.radius(), z_hi);
  x[vert] = z;
  double c_prev = fluid_fraction(v, w, x);
  while (z > z_lo) {
    const double z_next = z - step;
    x[vert] = z_next;
    const double c = fluid_fraction(v, w, x);
    if (c >= 0.5) {
      // Linear interpolation of the crossing between z_next (c >= 1/2) and z (c_prev < 1/2).
      const double s = (c - 0.5) / (c - c_prev);
      return z_next + s * (z - z_next);
    }
    z = z_next;
    c_prev = c;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

} // namespace houle
