#pragma once
// Pressure probe: Shepard interpolation of the particle pressures at a point,
//   P(x) = sum_j P_j W(x - x_j) V_j / sum_j W(x - x_j) V_j,
// over fluid particles and their wall ghosts. The ghosts complete the kernel at a wall, so a probe
// placed on a wall reads the wall pressure without the half-kernel bias of fluid-only sums. A
// probe whose kernel is nearly empty of water (sum_j W V_j below kDryThreshold, over every entry
// but the fixed wall particles) is dry and reads 0: the wall particles are there with or without
// water, and one within the support of a single fluid particle takes its whole pressure
// (boundary/wall_particle_values.hpp), so counted in that sum they would make a probe above the
// water read the pressure of the water below it.
//
// A probe with a sensing area (a transducer's face on a wall, diameter d) reports the mean of
// that pressure over the area, sum_k w_k P(x_k) with the sample points and weights of
// sensor_samples: a point sampled every dx/2 or closer (docs/wall-forces.md).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/vec.hpp"
#include "kernels/truncated_gaussian.hpp"
#include "neighbors/neighbor_view.hpp"

namespace houle {

inline constexpr double kDryThreshold = 0.1;

template <int D>
double probe_pressure(const NeighborView<D>& v, const TruncatedGaussian<D>& w, const Vec<D>& x) {
  double sum_p = 0.0, sum_w = 0.0, water = 0.0;
  v.for_each_near(x, w.radius2(), [&](std::uint32_t l, const Vec<D>&, double r2) {
    const double wv = w.value(r2) * v.vol[l];
    sum_p += v.pressure(l) * wv;
    sum_w += wv;
    water += wv * v.diffuses[l]; // 0 for a fixed wall particle
  });
  return water < kDryThreshold ? 0.0 : sum_p / sum_w;
}

/// The points of a sensing area and their weights (summing to 1).
template <int D> struct SensorSamples {
  std::vector<Vec<D>> points;
  std::vector<double> weights;
};

/// Samples of the sensing area of diameter d centred at `centre` in the plane of unit normal
/// `normal`, at most dx/2 apart:
///  2D: the segment of length d along the wall, cut into n = max(2, ceil(2 d / dx)) equal parts,
///      sampled at their midpoints, weights 1/n;
///  3D: the disk of radius R = d/2 as n_r = max(1, ceil(d / dx)) rings of width R / n_r, ring k
///      at the mid radius r_k = (k + 1/2) R / n_r with the ring's exact share of the area,
///      2 r_k (R / n_r) / R^2, spread over m_k = max(6, ceil(2 pi r_k / (dx/2))) points equally
///      spaced in angle (every other ring turned by half a step).
/// Both rules average a linear field to its value at the centre exactly (to round-off), and a
/// quadratic one with an error of order (dx/2)^2 / d^2 of its curvature term. d = 0: the centre,
/// weight 1 (a point probe).
template <int D>
SensorSamples<D> sensor_samples(const Vec<D>& centre, const Vec<D>& normal, double diameter,
                                double dx) {
  SensorSamples<D> s;
  if (!(diameter > 0.0)) {
    s.points.push_back(centre);
    s.weights.push_back(1.0);
    return s;
  }
  if constexpr (D == 2) {
    const Vec<2> t = tangent_basis(normal)[0];
    const int n = std::max(2, static_cast<int>(std::ceil(2.0 * diameter / dx - 1e-9)));
    for (int k = 0; k < n; ++k) {
      s.points.push_back(centre + t * (diameter * ((k + 0.5) / n - 0.5)));
      s.weights.push_back(1.0 / n);
    }
  } else {
    const auto [t1, t2] = tangent_basis(normal);
    const double R = 0.5 * diameter;
    const int rings = std::max(1, static_cast<int>(std::ceil(diameter / dx - 1e-9)));
    const double dr = R / rings;
    for (int k = 0; k < rings; ++k) {
      const double r = (k + 0.5) * dr;
      const double share = 2.0 * r * dr / (R * R);
      const int m =
          std::max(6, static_cast<int>(std::ceil(2.0 * std::numbers::pi * r / (0.5 * dx) - 1e-9)));
      for (int j = 0; j < m; ++j) {
        const double a = 2.0 * std::numbers::pi * (j + 0.5 * (k % 2)) / m;
        s.points.push_back(centre + t1 * (r * std::cos(a)) + t2 * (r * std::sin(a)));
        s.weights.push_back(share / m);
      }
    }
  }
  return s;
}

} // namespace houle
