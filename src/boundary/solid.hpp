#pragma once
// Solids of any shape (docs/geometry.md): a closed region the fluid cannot enter, an obstacle on
// the floor, a breakwater, a caisson, a slope. A solid is filled once with wall particles
// (wall_particles.hpp, the model of Adami, Hu & Adams 2012, scheme.md 10) on a lattice inside it
// near its surface, and the safeguard sends back a fluid particle found inside it. The geometry
// queries (inside or not, the nearest point of the surface) are CGAL's (solid.cpp): a 2D solid is
// a simple polygon, a 3D one a closed triangulated surface (a box is one of 12 triangles, an STL
// file any). The queries cost an out-of-line call and are made outside the pair loop: when the
// particles are laid, and by the safeguard and the shift constraint for the particles within the
// solid's bounding box.
#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/vec.hpp"

namespace houle {

/// A geometry that cannot be a solid (a self-intersecting polygon, an open mesh, an unreadable
/// file): the message says what and where.
class SolidError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// The point of a solid's surface nearest to a point x.
template <int D> struct SurfacePoint {
  Vec<D> point;          ///< the nearest point of the surface (of its wetted part, see wetted())
  Vec<D> normal;         ///< unit normal out of the solid there, into the fluid
  double distance = 0.0; ///< signed distance of x from it: positive outside, negative inside
};

/// A plane (a point and a unit normal): a fixed wall that a solid may stand on.
template <int D> struct Plane { Vec<D> point, normal; };

namespace detail {
template <int D> struct SolidGeometry; // solid.cpp: CGAL's polygon (2D) or closed mesh (3D)
} // namespace detail

template <int D> class Solid;

/// The axis-aligned box [lo, hi] (lo < hi on every axis).
template <int D> Solid<D> box_solid(const Vec<D>& lo, const Vec<D>& hi);
/// A simple polygon, its vertices in either order. Throws SolidError naming the first two edges
/// that cross when it is not simple.
Solid<2> polygon_solid(const std::vector<Vec<2>>& vertices);
/// A closed triangulated surface: vertices and triangles (indices into the vertices), in any
/// consistent or inconsistent orientation. Throws SolidError naming a degenerate triangle, or one
/// on a border when the surface is not closed, or two that cross when it intersects itself.
Solid<3> mesh_solid(const std::vector<Vec<3>>& vertices,
                    const std::vector<std::array<std::size_t, 3>>& triangles);
/// The closed surface of an STL file (binary or ASCII), with the checks of mesh_solid();
/// `scale` multiplies its coordinates, then `offset` is added. Throws SolidError naming the file.
Solid<3> stl_solid(const std::string& path, double scale, const Vec<3>& offset);

template <int D> class Solid {
public:
  /// Whether x is strictly inside.
  bool contains(const Vec<D>& x) const;
  /// The nearest point of the wetted surface to x (the whole surface unless wetted() says less).
  SurfacePoint<D> nearest(const Vec<D>& x) const;
  /// The same solid whose faces lying on or behind one of `planes` (the fixed walls it stands on:
  /// the floor under an obstacle) are left out of nearest(): the fluid never touches them, and
  /// the nearest face of a point near the floor is the one the water sees. In 2D the edges are
  /// clipped exactly; in 3D a triangle is left out when none of its vertices is in front of a
  /// plane (one crossing a plane stays whole).
  Solid wetted(const std::vector<Plane<D>>& planes) const;

  const Vec<D>& lo() const; ///< corner of the bounding box
  const Vec<D>& hi() const;
  /// Whether x lies within `margin` of the bounding box.
  bool near_box(const Vec<D>& x, double margin) const {
    for (int k = 0; k < D; ++k)
      if (x[k] < lo()[k] - margin || x[k] > hi()[k] + margin) return false;
    return true;
  }
  /// The vertices of a 2D solid's polygon, counter-clockwise (to draw it); empty in 3D.
  std::vector<Vec<D>> outline() const;
  std::size_t faces() const; ///< edges (2D) or triangles (3D)
  /// Every face of the whole surface (the parts wetted() leaves out included), to draw it: the
  /// edges of a 2D solid (2 points each), the triangles of a 3D one (3 points, outward order).
  std::vector<std::array<Vec<D>, D>> surface() const;
  double measure() const; ///< area (2D) or volume (3D)

  explicit Solid(std::shared_ptr<const detail::SolidGeometry<D>> g) : g_(std::move(g)) {}

private:
  std::shared_ptr<const detail::SolidGeometry<D>> g_;
};

extern template class Solid<2>;
extern template class Solid<3>;

} // namespace houle
