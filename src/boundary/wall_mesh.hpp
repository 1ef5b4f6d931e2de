#pragma once
// The walls of a case as a mesh to look at (docs/running.md, "The tank in ParaView"): each plane
// clipped to the domain box and to the half-spaces in front of the other planes (the tank the
// water sees: a plane is infinite, the fluid region is in front of all of them, boundary/wall.hpp),
// each solid's whole surface where its motion puts it at time t. Lines in 2D, polygons in 3D, in
// VTK's cell layout (offsets, connectivity), with the wall of each cell; io/vtp_writer writes it.
#include <cmath>
#include <cstdint>
#include <vector>

#include "boundary/wall.hpp"

namespace houle {

template <int D> struct WallMesh {
  std::vector<Vec<D>> points;
  std::vector<std::uint32_t> connectivity; ///< the points of each cell, cell after cell
  std::vector<std::uint32_t> offsets;      ///< the end of each cell in connectivity (VTK's)
  std::vector<std::int32_t> wall; ///< the wall (case order: planes, then solids) of each cell

  void add_cell(const std::vector<Vec<D>>& corners, std::size_t w) {
    for (const Vec<D>& p : corners) {
      connectivity.push_back(static_cast<std::uint32_t>(points.size()));
      points.push_back(p);
    }
    offsets.push_back(static_cast<std::uint32_t>(connectivity.size()));
    wall.push_back(static_cast<std::int32_t>(w));
  }
  std::size_t cells() const { return offsets.size(); }
};

namespace detail {

/// A half-space m . (x - q) >= 0.
template <int D> struct HalfSpace {
  Vec<D> q, m;
  double value(const Vec<D>& x) const { return dot(x - q, m); }
};

/// Sutherland-Hodgman: the part of the convex polygon (3D) in the half-space; a polygon of two
/// points is a segment (2D), clipped as one.
template <int D>
std::vector<Vec<D>> clip(const std::vector<Vec<D>>& poly, const HalfSpace<D>& h, double tol) {
  std::vector<Vec<D>> out;
  const std::size_t n = poly.size();
  if (n == 2) {
    const double a = h.value(poly[0]), b = h.value(poly[1]);
    if (a < -tol && b < -tol) return out;
    Vec<D> p = poly[0], r = poly[1];
    if (a < -tol) p = poly[0] + (poly[1] - poly[0]) * (a / (a - b));
    if (b < -tol) r = poly[0] + (poly[1] - poly[0]) * (a / (a - b));
    return {p, r};
  }
  for (std::size_t k = 0; k < n; ++k) {
    const Vec<D>& p = poly[k];
    const Vec<D>& r = poly[(k + 1) % n];
    const double a = h.value(p), b = h.value(r);
    if (a >= -tol) out.push_back(p);
    if ((a >= -tol) != (b >= -tol)) out.push_back(p + (r - p) * (a / (a - b)));
  }
  return out;
}

} // namespace detail

/// The mesh of `walls` at time t, planes clipped to the box [lo, hi].
template <int D>
WallMesh<D> wall_mesh(const std::vector<Wall<D>>& walls, double t, const Vec<D>& lo,
                      const Vec<D>& hi) {
  WallMesh<D> mesh;
  std::vector<WallState<D>> states;
  for (const Wall<D>& w : walls)
    states.push_back(w.at(t));
  Vec<D> centre = (lo + hi) * 0.5;
  const double size = norm(hi - lo);
  const double tol = 1e-9 * size;
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const WallState<D>& s = states[w];
    if (walls[w].is_plane()) {
      std::vector<detail::HalfSpace<D>> keep;
      for (int k = 0; k < D; ++k) {
        Vec<D> e = Vec<D>::zero();
        e[k] = 1.0;
        keep.push_back({lo, e});
        keep.push_back({hi, e * -1.0});
      }
      for (std::size_t o = 0; o < walls.size(); ++o)
        if (o != w && walls[o].is_plane()) keep.push_back({states[o].point, states[o].normal});
      // A piece of the plane larger than the box, around the box's centre projected on it.
      const Vec<D> n = s.normal;
      const Vec<D> c = centre - n * dot(centre - s.point, n);
      std::vector<Vec<D>> poly;
      if constexpr (D == 2) {
        const Vec<2> tangent{{-n[1], n[0]}};
        poly = {c - tangent * size, c + tangent * size};
      } else {
        // Two unit vectors u, v of the plane: u across the axis n is least along.
        Vec<3> a = Vec<3>::zero();
        a[std::abs(n[0]) < std::abs(n[1]) ? (std::abs(n[0]) < std::abs(n[2]) ? 0 : 2)
                                          : (std::abs(n[1]) < std::abs(n[2]) ? 1 : 2)] = 1.0;
        Vec<3> u = a - n * dot(a, n);
        u *= 1.0 / norm(u);
        const Vec<3> v{
            {n[1] * u[2] - n[2] * u[1], n[2] * u[0] - n[0] * u[2], n[0] * u[1] - n[1] * u[0]}};
        poly = {c - u * size - v * size, c + u * size - v * size, c + u * size + v * size,
                c - u * size + v * size};
      }
      for (const auto& h : keep) {
        poly = detail::clip(poly, h, tol);
        if (poly.size() < static_cast<std::size_t>(D)) break;
      }
      if (poly.size() >= static_cast<std::size_t>(D)) mesh.add_cell(poly, w);
    } else {
      for (const auto& face : walls[w].solid->surface()) {
        std::vector<Vec<D>> corners(face.begin(), face.end());
        for (Vec<D>& p : corners)
          p += s.displacement;
        mesh.add_cell(corners, w);
      }
    }
  }
  return mesh;
}

} // namespace houle
