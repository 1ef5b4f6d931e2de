#pragma once
// Geometry of the initial lattice of a case, shared by the checks of the reader and by
// case_warnings (the rules are in docs/case-file.md, section [[fluid]]).
#include <algorithm>
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "core/fluid_lattice.hpp"
#include "io/case_config.hpp"

namespace houle::case_detail {

// Positions closer than this fraction of dx are treated as equal: the lattice is built from
// sums of dx, so exact comparisons would turn rounding into spurious errors.
inline constexpr double lattice_tolerance = kLatticeTolerance;

double dot(const std::vector<double>& a, const std::vector<double>& b);
double norm(const std::vector<double>& a);

/// A polygon block (2D): its vertices in order, as (x, z).
struct Polygon {
  std::vector<std::vector<double>> v;

  [[nodiscard]] std::vector<double> lo() const {
    std::vector<double> out = v.front();
    for (const auto& p : v) {
      out = {std::min(out[0], p[0]), std::min(out[1], p[1])};
    }
    return out;
  }
  [[nodiscard]] std::vector<double> hi() const {
    std::vector<double> out = v.front();
    for (const auto& p : v) {
      out = {std::max(out[0], p[0]), std::max(out[1], p[1])};
    }
    return out;
  }
  [[nodiscard]] double signed_area() const {
    double a = 0.0;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const auto& p = v[i];
      const auto& q = v[(i + 1) % v.size()];
      a += p[0] * q[1] - q[0] * p[1];
    }
    return 0.5 * a;
  }
  /// Inside and farther than lattice_tolerance dx from every edge: the particle generator's rule
  /// (core/fluid_lattice.hpp).
  [[nodiscard]] bool contains(double x, double z, double dx) const {
    return polygon_contains(v, x, z, lattice_tolerance * dx);
  }
};

/// The particles of one block: a box is a product of per-axis lattices (kept implicit, since a
/// 3D box may hold millions); a polygon lists its points.
struct Lattice {
  bool is_box = true;
  std::vector<double> first;               ///< box: first coordinate per axis
  std::vector<long> count;                 ///< box: points per axis
  std::vector<std::vector<double>> points; ///< polygon
  double dx = 0.0;

  [[nodiscard]] bool empty() const {
    if (!is_box) {
      return points.empty();
    }
    return std::any_of(count.begin(), count.end(), [](long n) { return n <= 0; });
  }
  [[nodiscard]] double last(std::size_t axis) const {
    return first[axis] + (static_cast<double>(count[axis]) - 1.0) * dx;
  }
  /// Calls f(point) for every point; stops early when f returns true. Returns whether it did.
  template <class F> bool any_point(F&& f) const {
    if (empty()) {
      return false;
    }
    if (!is_box) {
      return std::any_of(points.begin(), points.end(), f);
    }
    std::vector<long> k(count.size(), 0);
    std::vector<double> p(count.size());
    while (true) {
      for (std::size_t a = 0; a < k.size(); ++a) {
        p[a] = first[a] + static_cast<double>(k[a]) * dx;
      }
      if (f(p)) {
        return true;
      }
      std::size_t a = 0;
      while (a < k.size() && ++k[a] == count[a]) {
        k[a++] = 0;
      }
      if (a == k.size()) {
        return false;
      }
    }
  }
};

Lattice make_lattice(const FluidSpec& f, double dx);

/// The particle nearest to (or furthest behind) the plane through `point` with unit `normal`,
/// and its signed distance.
std::pair<double, std::vector<double>> nearest_to_plane(const Lattice& l,
                                                        const std::vector<double>& point,
                                                        const std::vector<double>& normal);

/// Whether point `p` lies strictly inside block `f` (within the lattice tolerance for a box).
bool block_contains(const FluidSpec& f, const std::vector<double>& p, double dx);

/// A particle of block `a` lying inside block `b`, if any.
std::optional<std::vector<double>> particle_inside(const Lattice& a, const FluidSpec& b, double dx);

/// The first pair of edges (i, j) of a polygon that cross or touch (`adjacent` false), or that
/// share a vertex and fold back along each other (`adjacent` true), if any.
std::optional<std::pair<std::size_t, std::size_t>> self_intersection(const Polygon& poly,
                                                                     bool adjacent_pairs);

/// Bottom and top of a block along the vertical (last) axis.
std::pair<double, double> vertical_extent(const FluidSpec& f);

struct VelocityScales {
  double gravity_wave = 0.0; ///< sqrt(g H)
  double height = 0.0;       ///< H
  double initial_speed = 0.0;
};

/// The velocity scales of the initial state: the gravity-wave speed over the fluid's height
/// and the fastest initial velocity of a block.
VelocityScales velocity_scales(const CaseConfig& c);

/// The wall a probe's sensing area lies on (ProbeSpec::diameter, docs/wall-forces.md): the wall
/// whose plane at t = 0 is nearest to the probe point, if within dx/2 of it. `nearest` receives
/// that distance (infinity without walls).
std::optional<std::size_t> probe_wall(const CaseConfig& c, const ProbeSpec& p, double* nearest);

/// How far a sensing area of radius `radius` centred on the plane of `on` reaches towards the
/// wall `other`: radius sqrt(1 - (n_on . n_other)^2), the extent of a disk (segment) of that
/// plane along the other wall's normal.
double sensing_reach(const WallSpec& on, const WallSpec& other, double radius);

} // namespace houle::case_detail
