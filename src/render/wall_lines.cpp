#include "render/wall_lines.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace houle::render {

namespace {

/// Relative tolerance for "in front of": corners of two walls lie exactly on both lines.
constexpr double kTolerance = 1e-9;

double side(const WallLine& w, double x, double z) {
  return (x - w.x) * w.nx + (z - w.z) * w.nz;
}

} // namespace

template <int D> std::vector<WallLine> wall_lines(const std::vector<Wall<D>>& walls, double t) {
  std::vector<WallLine> lines;
  for (const Wall<D>& w : walls) {
    if (!w.is_plane()) continue; // solid_outlines draws it
    const WallState<D> s = w.at(t);
    if constexpr (D == 2) {
      lines.push_back({s.point[0], s.point[1], s.normal[0], s.normal[1]});
    } else {
      if (std::abs(s.normal[1]) > 1e-6) continue; // not perpendicular to the x-z plane
      const double len = std::hypot(s.normal[0], s.normal[2]);
      lines.push_back({s.point[0], s.point[2], s.normal[0] / len, s.normal[2] / len});
    }
  }
  return lines;
}

template <int D> std::vector<Segment> solid_outlines(const std::vector<Wall<D>>& walls, double t) {
  std::vector<Segment> out;
  for (const Wall<D>& w : walls) {
    if (w.is_plane()) continue;
    const Vec<D> d = w.at(t).displacement;
    if constexpr (D == 2) {
      const std::vector<Vec<2>> v = w.solid->outline();
      for (std::size_t k = 0; k < v.size(); ++k) {
        const Vec<2> a = v[k] + d, b = v[(k + 1) % v.size()] + d;
        out.push_back({a[0], a[1], b[0], b[1]});
      }
    } else {
      const double x0 = w.solid->lo()[0] + d[0], x1 = w.solid->hi()[0] + d[0];
      const double z0 = w.solid->lo()[2] + d[2], z1 = w.solid->hi()[2] + d[2];
      out.push_back({x0, z0, x1, z0});
      out.push_back({x1, z0, x1, z1});
      out.push_back({x1, z1, x0, z1});
      out.push_back({x0, z1, x0, z0});
    }
  }
  return out;
}

std::vector<Segment> clip_walls(const std::vector<WallLine>& lines, const View& view) {
  const double size = std::max(view.x_max - view.x_min, view.z_max - view.z_min);
  const double tol = kTolerance * size;
  std::vector<Segment> out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const WallLine& w = lines[i];
    const double tx = -w.nz, tz = w.nx; // along the line: x = (w.x, w.z) + s (tx, tz)
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    // a + s b >= 0 for every constraint (Liang-Barsky).
    const auto keep = [&](double a, double b) {
      if (std::abs(b) < 1e-12) {
        if (a < 0) lo = hi = std::numeric_limits<double>::quiet_NaN();
      } else if (b > 0) {
        lo = std::max(lo, -a / b);
      } else {
        hi = std::min(hi, -a / b);
      }
    };
    keep(w.x - view.x_min, tx);
    keep(view.x_max - w.x, -tx);
    keep(w.z - view.z_min, tz);
    keep(view.z_max - w.z, -tz);
    for (std::size_t j = 0; j < lines.size(); ++j) {
      if (j == i) continue;
      const WallLine& o = lines[j];
      keep(side(o, w.x, w.z) + tol, tx * o.nx + tz * o.nz);
    }
    if (!(lo < hi)) continue; // empty (or NaN: behind a parallel wall)
    out.push_back({w.x + lo * tx, w.z + lo * tz, w.x + hi * tx, w.z + hi * tz});
  }
  return out;
}

std::vector<std::pair<double, double>> tank_corners(const std::vector<WallLine>& lines) {
  std::vector<std::pair<double, double>> corners;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    for (std::size_t j = i + 1; j < lines.size(); ++j) {
      const WallLine &a = lines[i], &b = lines[j];
      // n_a . x = n_a . p_a and n_b . x = n_b . p_b, by Cramer's rule.
      const double det = a.nx * b.nz - a.nz * b.nx;
      if (std::abs(det) < 1e-12) continue;
      const double ca = a.nx * a.x + a.nz * a.z, cb = b.nx * b.x + b.nz * b.z;
      const double x = (ca * b.nz - a.nz * cb) / det;
      const double z = (a.nx * cb - ca * b.nx) / det;
      const double tol = kTolerance * std::max({1.0, std::abs(x), std::abs(z)});
      bool inside = true;
      for (std::size_t k = 0; k < lines.size(); ++k)
        if (k != i && k != j && side(lines[k], x, z) < -tol) inside = false;
      if (inside) corners.emplace_back(x, z);
    }
  }
  return corners;
}

template std::vector<WallLine> wall_lines<2>(const std::vector<Wall<2>>&, double);
template std::vector<WallLine> wall_lines<3>(const std::vector<Wall<3>>&, double);
template std::vector<Segment> solid_outlines<2>(const std::vector<Wall<2>>&, double);
template std::vector<Segment> solid_outlines<3>(const std::vector<Wall<3>>&, double);

} // namespace houle::render
