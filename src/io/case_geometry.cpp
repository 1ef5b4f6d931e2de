#include "io/case_geometry.hpp"

#include <cmath>
#include <limits>

namespace houle::case_detail {

namespace {

double orientation(const std::vector<double>& a, const std::vector<double>& b,
                   const std::vector<double>& c) {
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

bool on_segment(const std::vector<double>& a, const std::vector<double>& b,
                const std::vector<double>& p) {
  return std::min(a[0], b[0]) <= p[0] && p[0] <= std::max(a[0], b[0]) &&
         std::min(a[1], b[1]) <= p[1] && p[1] <= std::max(a[1], b[1]);
}

/// Whether segments [a, b] and [c, d] share a point (touching counts).
bool segments_meet(const std::vector<double>& a, const std::vector<double>& b,
                   const std::vector<double>& c, const std::vector<double>& d) {
  const double o1 = orientation(a, b, c);
  const double o2 = orientation(a, b, d);
  const double o3 = orientation(c, d, a);
  const double o4 = orientation(c, d, b);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) {
    return true;
  }
  return (o1 == 0 && on_segment(a, b, c)) || (o2 == 0 && on_segment(a, b, d)) ||
         (o3 == 0 && on_segment(c, d, a)) || (o4 == 0 && on_segment(c, d, b));
}

} // namespace

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    s += a[i] * b[i];
  }
  return s;
}

double norm(const std::vector<double>& a) {
  return std::sqrt(dot(a, a));
}

Lattice make_lattice(const FluidSpec& f, double dx) {
  Lattice l;
  l.dx = dx;
  if (f.type == "box") {
    for (std::size_t a = 0; a < f.min.size(); ++a) {
      l.first.push_back(f.min[a] + 0.5 * dx);
      l.count.push_back(lattice_count(f.min[a], f.max[a], dx));
    }
    return l;
  }
  l.is_box = false;
  const Polygon poly{f.vertices};
  const auto lo = poly.lo();
  const auto hi = poly.hi();
  const long nx = lattice_count(lo[0], hi[0], dx);
  const long nz = lattice_count(lo[1], hi[1], dx);
  for (long j = 0; j < nz; ++j) {
    for (long i = 0; i < nx; ++i) {
      const double x = lo[0] + (static_cast<double>(i) + 0.5) * dx;
      const double z = lo[1] + (static_cast<double>(j) + 0.5) * dx;
      if (poly.contains(x, z, dx)) {
        l.points.push_back({x, z});
      }
    }
  }
  return l;
}

std::pair<double, std::vector<double>> nearest_to_plane(const Lattice& l,
                                                        const std::vector<double>& point,
                                                        const std::vector<double>& normal) {
  if (l.is_box) {
    // A linear function over a product lattice is smallest at a corner.
    std::vector<double> p(l.first.size());
    for (std::size_t a = 0; a < p.size(); ++a) {
      p[a] = normal[a] >= 0.0 ? l.first[a] : l.last(a);
    }
    std::vector<double> d = p;
    for (std::size_t a = 0; a < d.size(); ++a) {
      d[a] -= point[a];
    }
    return {dot(d, normal), p};
  }
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> best_p;
  for (const auto& p : l.points) {
    const double d = (p[0] - point[0]) * normal[0] + (p[1] - point[1]) * normal[1];
    if (d < best) {
      best = d;
      best_p = p;
    }
  }
  return {best, best_p};
}

bool block_contains(const FluidSpec& f, const std::vector<double>& p, double dx) {
  if (f.type == "polygon") {
    return Polygon{f.vertices}.contains(p[0], p[1], dx);
  }
  const double tol = lattice_tolerance * dx;
  for (std::size_t a = 0; a < p.size(); ++a) {
    if (p[a] <= f.min[a] + tol || p[a] >= f.max[a] - tol) {
      return false;
    }
  }
  return true;
}

std::optional<std::vector<double>> particle_inside(const Lattice& a, const FluidSpec& b,
                                                   double dx) {
  if (a.is_box && b.type == "box") {
    // Per axis, the first lattice coordinate beyond b's lower face must still be below its upper
    // face: the product structure makes this exact without visiting the points.
    const double tol = lattice_tolerance * dx;
    std::vector<double> p(a.first.size());
    for (std::size_t axis = 0; axis < p.size(); ++axis) {
      const double k = std::max(0.0, std::floor((b.min[axis] + tol - a.first[axis]) / dx) + 1.0);
      p[axis] = a.first[axis] + k * dx;
      if (k >= static_cast<double>(a.count[axis]) || p[axis] >= b.max[axis] - tol) {
        return std::nullopt;
      }
    }
    return p;
  }
  std::optional<std::vector<double>> found;
  a.any_point([&](const std::vector<double>& p) {
    if (block_contains(b, p, dx)) {
      found = p;
      return true;
    }
    return false;
  });
  return found;
}

std::optional<std::pair<std::size_t, std::size_t>> self_intersection(const Polygon& poly,
                                                                     bool adjacent_pairs) {
  const std::size_t n = poly.v.size();
  const auto& v = poly.v;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = v[i];
    const auto& b = v[(i + 1) % n];
    for (std::size_t j = i + 1; j < n; ++j) {
      const auto& c = v[j];
      const auto& d = v[(j + 1) % n];
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      if (adjacent != adjacent_pairs) {
        continue;
      }
      if (!adjacent) {
        if (segments_meet(a, b, c, d)) {
          return std::pair{i, j};
        }
        continue;
      }
      // Adjacent edges share a vertex; they only overlap if they fold back along each other.
      const auto& shared = (j == i + 1) ? b : a;
      const auto& p = (j == i + 1) ? a : b;
      const auto& q = (j == i + 1) ? d : c;
      const double cross = orientation(shared, p, q);
      const double along =
          (p[0] - shared[0]) * (q[0] - shared[0]) + (p[1] - shared[1]) * (q[1] - shared[1]);
      if (cross == 0.0 && along > 0.0) {
        return std::pair{i, j};
      }
    }
  }
  return std::nullopt;
}

std::pair<double, double> vertical_extent(const FluidSpec& f) {
  if (f.type == "polygon") {
    const Polygon poly{f.vertices};
    return {poly.lo()[1], poly.hi()[1]};
  }
  return {f.min.back(), f.max.back()};
}

VelocityScales velocity_scales(const CaseConfig& c) {
  double bottom = std::numeric_limits<double>::infinity();
  double top = -bottom;
  double speed = 0.0;
  for (const auto& f : c.fluids) {
    const auto [lo, hi] = vertical_extent(f);
    bottom = std::min(bottom, lo);
    top = std::max(top, hi);
    speed = std::max(speed, norm(f.velocity));
  }
  const double height = c.fluids.empty() ? 0.0 : top - bottom;
  return {std::sqrt(norm(c.simulation.gravity) * height), height, speed};
}

std::optional<std::size_t> probe_wall(const CaseConfig& c, const ProbeSpec& p, double* nearest) {
  std::optional<std::size_t> best;
  double best_d = INFINITY;
  for (std::size_t w = 0; w < c.walls.size(); ++w) {
    const WallSpec& wall = c.walls[w];
    std::vector<double> r(p.point.size());
    for (std::size_t k = 0; k < r.size() && k < wall.point.size(); ++k)
      r[k] = p.point[k] - wall.point[k];
    const double d = std::abs(dot(r, wall.normal)) / norm(wall.normal);
    if (d < best_d) {
      best_d = d;
      best = w;
    }
  }
  if (nearest) *nearest = best_d;
  if (best && best_d <= 0.5 * c.simulation.dx) return best;
  return std::nullopt;
}

double sensing_reach(const WallSpec& on, const WallSpec& other, double radius) {
  const double c = dot(on.normal, other.normal) / (norm(on.normal) * norm(other.normal));
  return radius * std::sqrt(std::max(0.0, 1.0 - c * c));
}

} // namespace houle::case_detail
