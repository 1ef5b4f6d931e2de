// The geometry behind Solid (solid.hpp), from CGAL: a 2D solid is a CGAL::Polygon_2 (its side of
// a point by CGAL's bounded_side, simplicity by is_simple), a 3D one a closed CGAL::Surface_mesh
// (oriented outward by Polygon_mesh_processing, its side of a point by Side_of_triangle_mesh, its
// nearest point by an AABB tree of the wetted triangles). All of CGAL stays in this file.
#include "boundary/solid.hpp"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/STL.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <limits>

namespace houle {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_face_graph_triangle_primitive<Mesh>>>;
using Side = CGAL::Side_of_triangle_mesh<Mesh, K>;
namespace PMP = CGAL::Polygon_mesh_processing;

/// A face lying on a plane is not in front of it: a tolerance of this fraction of the solid's
/// size absorbs the rounding of coordinates given in decimal.
constexpr double kOnPlane = 1e-9;

template <int D> double size_of(const Vec<D>& lo, const Vec<D>& hi) {
  return norm(hi - lo);
}
} // namespace

namespace detail {

template <> struct SolidGeometry<2> {
  struct Edge {
    Vec<2> a, b, n; ///< from a to b, n the unit normal out of the solid
  };
  CGAL::Polygon_2<K> polygon; ///< counter-clockwise
  std::vector<Edge> edges;    ///< all of them, in polygon order
  std::vector<Edge> wet;      ///< the parts nearest() looks at
  Vec<2> lo, hi;

  bool contains(const Vec<2>& x) const {
    return polygon.bounded_side(K::Point_2(x[0], x[1])) == CGAL::ON_BOUNDED_SIDE;
  }
  SurfacePoint<2> nearest(const Vec<2>& x) const {
    double best = std::numeric_limits<double>::infinity();
    SurfacePoint<2> out{};
    for (const Edge& e : wet) {
      const Vec<2> ab = e.b - e.a;
      const double t = std::clamp(dot(x - e.a, ab) / norm2(ab), 0.0, 1.0);
      const Vec<2> c = e.a + ab * t;
      const double d2 = norm2(x - c);
      if (d2 < best) {
        best = d2;
        out.point = c;
        out.normal = e.n;
      }
    }
    const bool inside = contains(x);
    const double d = std::sqrt(best);
    // Off the surface, the direction to the point is the normal (at a vertex, the face's is not).
    if (d > kOnPlane * size_of(lo, hi)) out.normal = (x - out.point) * ((inside ? -1.0 : 1.0) / d);
    out.distance = inside ? -d : d;
    return out;
  }
};

template <> struct SolidGeometry<3> {
  Mesh mesh;                         ///< closed, oriented outward
  std::vector<Mesh::Face_index> wet; ///< the triangles nearest() looks at (all when empty)
  Tree wet_tree;
  std::unique_ptr<Side> side;
  Vec<3> lo, hi;
  double volume = 0.0;

  SolidGeometry() = default;
  SolidGeometry(const SolidGeometry&) = delete; // the trees point into the meshes

  /// Builds the search structures once mesh and wet are set; queries are then read-only,
  /// safe on any number of threads.
  void build() {
    side = std::make_unique<Side>(mesh);
    // Side_of_triangle_mesh builds its tree at its first query: make it here, once.
    (void)(*side)(K::Point_3(0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])));
    if (wet.empty())
      wet_tree.insert(faces(mesh).first, faces(mesh).second, mesh);
    else
      wet_tree.insert(wet.begin(), wet.end(), mesh);
    wet_tree.build();
    wet_tree.accelerate_distance_queries();
  }
  bool contains(const Vec<3>& x) const {
    return (*side)(K::Point_3(x[0], x[1], x[2])) == CGAL::ON_BOUNDED_SIDE;
  }
  SurfacePoint<3> nearest(const Vec<3>& x) const {
    const K::Point_3 p(x[0], x[1], x[2]);
    const auto [c, face] = wet_tree.closest_point_and_primitive(p);
    SurfacePoint<3> out{};
    out.point = Vec<3>{{c.x(), c.y(), c.z()}};
    const K::Vector_3 n = PMP::compute_face_normal(face, mesh);
    out.normal = Vec<3>{{n.x(), n.y(), n.z()}};
    const bool inside = contains(x);
    const double d = norm(x - out.point);
    if (d > kOnPlane * size_of(lo, hi)) out.normal = (x - out.point) * ((inside ? -1.0 : 1.0) / d);
    out.distance = inside ? -d : d;
    return out;
  }
};

} // namespace detail

namespace {

using G2 = detail::SolidGeometry<2>;
using G3 = detail::SolidGeometry<3>;

std::string point_text(const Vec<3>& p) {
  return fmt::format("({}, {}, {})", p[0], p[1], p[2]);
}

/// Fills g's edges from its polygon (counter-clockwise), all wet.
void set_edges(G2& g) {
  g.edges.clear();
  const std::size_t n = g.polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const K::Point_2& p = g.polygon[static_cast<int>(i)];
    const K::Point_2& q = g.polygon[static_cast<int>((i + 1) % n)];
    const Vec<2> a{{p.x(), p.y()}}, b{{q.x(), q.y()}};
    const Vec<2> ab = b - a;
    // Counter-clockwise: the solid is on the left of a -> b, the outward normal on the right.
    g.edges.push_back({a, b, Vec<2>{{ab[1], -ab[0]}} * (1.0 / norm(ab))});
  }
  g.wet = g.edges;
  g.lo = g.hi = g.edges.front().a;
  for (const auto& e : g.edges)
    for (int k = 0; k < 2; ++k) {
      g.lo[k] = std::min(g.lo[k], e.a[k]);
      g.hi[k] = std::max(g.hi[k], e.a[k]);
    }
}

/// The mesh of a triangle soup, oriented outward, with its checks; `where` names the source.
std::shared_ptr<G3> make_mesh_geometry(const std::vector<Vec<3>>& vertices,
                                       const std::vector<std::array<std::size_t, 3>>& triangles,
                                       const std::string& where) {
  if (triangles.empty()) throw SolidError(fmt::format("{}: has no triangle", where));
  std::vector<K::Point_3> points;
  points.reserve(vertices.size());
  for (const Vec<3>& v : vertices)
    points.emplace_back(v[0], v[1], v[2]);
  std::vector<std::vector<std::size_t>> soup;
  soup.reserve(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& tri = triangles[t];
    for (std::size_t k = 0; k < 3; ++k)
      if (tri[k] >= vertices.size())
        throw SolidError(fmt::format("{}: triangle {} refers to vertex {}, of {}", where, t + 1,
                                     tri[k] + 1, vertices.size()));
    if (CGAL::collinear(points[tri[0]], points[tri[1]], points[tri[2]]))
      throw SolidError(fmt::format("{}: triangle {} is degenerate (vertices {}, {}, {} on one "
                                   "line)",
                                   where, t + 1, point_text(vertices[tri[0]]),
                                   point_text(vertices[tri[1]]), point_text(vertices[tri[2]])));
    soup.push_back({tri[0], tri[1], tri[2]});
  }
  PMP::orient_polygon_soup(points, soup);
  auto g = std::make_shared<G3>();
  PMP::polygon_soup_to_polygon_mesh(points, soup, g->mesh);
  for (auto h : halfedges(g->mesh)) {
    if (!is_border(h, g->mesh)) continue;
    const auto f = face(opposite(h, g->mesh), g->mesh);
    const K::Point_3& a = g->mesh.point(source(h, g->mesh));
    const K::Point_3& b = g->mesh.point(target(h, g->mesh));
    throw SolidError(fmt::format(
        "{}: the surface is not closed: triangle {} has no neighbour across its edge from "
        "({}, {}, {}) to ({}, {}, {}) (a solid must be a closed, manifold surface)",
        where, static_cast<std::size_t>(f.idx()) + 1, a.x(), a.y(), a.z(), b.x(), b.y(), b.z()));
  }
  // Every shell oriented so that the mesh bounds a volume (an STL of several bodies too).
  PMP::orient_to_bound_a_volume(g->mesh);
  std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> crossing;
  PMP::self_intersections(g->mesh, std::back_inserter(crossing));
  if (!crossing.empty())
    throw SolidError(fmt::format("{}: the surface intersects itself: triangles {} and {} cross "
                                 "(a solid must bound a volume; {} crossing pairs in all)",
                                 where, static_cast<std::size_t>(crossing.front().first.idx()) + 1,
                                 static_cast<std::size_t>(crossing.front().second.idx()) + 1,
                                 crossing.size()));
  g->volume = CGAL::to_double(PMP::volume(g->mesh));
  const auto box = CGAL::bbox_3(points.begin(), points.end());
  g->lo = Vec<3>{{box.xmin(), box.ymin(), box.zmin()}};
  g->hi = Vec<3>{{box.xmax(), box.ymax(), box.zmax()}};
  return g;
}

/// The wet faces of g: those not lying on or behind one of the planes, i.e. with a vertex in front
/// of every plane (a triangle that crosses a plane stays whole, so that no hole opens).
void set_wet_faces(G3& g, const std::vector<Plane<3>>& planes) {
  const double tol = kOnPlane * size_of(g.lo, g.hi);
  g.wet.clear();
  for (auto f : faces(g.mesh)) {
    const bool wet = std::all_of(planes.begin(), planes.end(), [&](const Plane<3>& pl) {
      for (auto v : vertices_around_face(halfedge(f, g.mesh), g.mesh)) {
        const K::Point_3& p = g.mesh.point(v);
        if (dot(Vec<3>{{p.x(), p.y(), p.z()}} - pl.point, pl.normal) > tol) return true;
      }
      return false;
    });
    if (wet) g.wet.push_back(f);
  }
  // Nothing wet (a solid buried behind the walls): the whole surface, so that queries answer.
}

} // namespace

template <int D> Solid<D> box_solid(const Vec<D>& lo, const Vec<D>& hi) {
  for (int k = 0; k < D; ++k)
    if (!(lo[k] < hi[k]))
      throw SolidError(
          fmt::format("a box needs min < max on every axis (axis {}: {} and {})", k, lo[k], hi[k]));
  if constexpr (D == 2) {
    return polygon_solid({lo, Vec<2>{{hi[0], lo[1]}}, hi, Vec<2>{{lo[0], hi[1]}}});
  } else {
    std::vector<Vec<3>> v;
    for (int c = 0; c < 8; ++c)
      v.push_back(
          Vec<3>{{(c & 1) ? hi[0] : lo[0], (c & 2) ? hi[1] : lo[1], (c & 4) ? hi[2] : lo[2]}});
    // Six faces, two triangles each (mesh_solid orients them).
    const std::size_t quads[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                                     {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
    std::vector<std::array<std::size_t, 3>> t;
    for (const auto& q : quads) {
      t.push_back({q[0], q[1], q[2]});
      t.push_back({q[0], q[2], q[3]});
    }
    return mesh_solid(v, t);
  }
}

Solid<2> polygon_solid(const std::vector<Vec<2>>& vertices) {
  if (vertices.size() < 3)
    throw SolidError(fmt::format("a polygon needs at least 3 vertices, not {}", vertices.size()));
  auto g = std::make_shared<G2>();
  for (const Vec<2>& v : vertices)
    g->polygon.push_back(K::Point_2(v[0], v[1]));
  if (!g->polygon.is_simple()) {
    // Name the first two edges that cross or touch (CGAL says only that some do).
    const std::size_t n = vertices.size();
    const auto seg = [&](std::size_t i) {
      return K::Segment_2(g->polygon[static_cast<int>(i)],
                          g->polygon[static_cast<int>((i + 1) % n)]);
    };
    for (std::size_t i = 0; i < n; ++i)
      if (seg(i).is_degenerate())
        throw SolidError(fmt::format("the polygon has two equal vertices in a row ({} and {}; "
                                     "the first vertex is not repeated at the end)",
                                     i + 1, (i + 1) % n + 1));
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) {
        const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
        if (!adjacent && CGAL::do_intersect(seg(i), seg(j)))
          throw SolidError(fmt::format("the polygon is not simple: edge {} (vertices {} to {}) "
                                       "meets edge {} (vertices {} to {})",
                                       i + 1, i + 1, (i + 1) % n + 1, j + 1, j + 1,
                                       (j + 1) % n + 1));
      }
    throw SolidError("the polygon is not simple: two adjacent edges fold back on each other");
  }
  if (g->polygon.orientation() == CGAL::CLOCKWISE) g->polygon.reverse_orientation();
  set_edges(*g);
  return Solid<2>(std::move(g));
}

Solid<3> mesh_solid(const std::vector<Vec<3>>& vertices,
                    const std::vector<std::array<std::size_t, 3>>& triangles) {
  auto g = make_mesh_geometry(vertices, triangles, "the triangulated surface");
  g->build();
  return Solid<3>(std::move(g));
}

Solid<3> stl_solid(const std::string& path, double scale, const Vec<3>& offset) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw SolidError(fmt::format("STL file '{}' does not exist or is not a file", path));
  std::vector<K::Point_3> points;
  std::vector<std::array<std::size_t, 3>> triangles;
  if (!CGAL::IO::read_STL(path, points, triangles) || triangles.empty())
    throw SolidError(fmt::format("STL file '{}' cannot be read as a binary or ASCII STL", path));
  std::vector<Vec<3>> v;
  v.reserve(points.size());
  for (const auto& p : points)
    v.push_back(Vec<3>{{p.x(), p.y(), p.z()}} * scale + offset);
  auto g = make_mesh_geometry(v, triangles, fmt::format("STL file '{}'", path));
  g->build();
  return Solid<3>(std::move(g));
}

template <int D> bool Solid<D>::contains(const Vec<D>& x) const {
  return g_->contains(x);
}
template <int D> SurfacePoint<D> Solid<D>::nearest(const Vec<D>& x) const {
  return g_->nearest(x);
}
template <int D> const Vec<D>& Solid<D>::lo() const {
  return g_->lo;
}
template <int D> const Vec<D>& Solid<D>::hi() const {
  return g_->hi;
}

template <int D> std::vector<Vec<D>> Solid<D>::outline() const {
  std::vector<Vec<D>> out;
  if constexpr (D == 2)
    for (const auto& e : g_->edges)
      out.push_back(e.a);
  return out;
}

template <int D> std::vector<std::array<Vec<D>, D>> Solid<D>::surface() const {
  std::vector<std::array<Vec<D>, D>> out;
  if constexpr (D == 2) {
    const auto& poly = g_->polygon;
    for (auto e = poly.edges_begin(); e != poly.edges_end(); ++e)
      out.push_back({Vec<2>{{CGAL::to_double(e->source().x()), CGAL::to_double(e->source().y())}},
                     Vec<2>{{CGAL::to_double(e->target().x()), CGAL::to_double(e->target().y())}}});
  } else {
    const Mesh& m = g_->mesh;
    for (const Mesh::Face_index f : m.faces()) {
      std::array<Vec<3>, 3> t{};
      std::size_t k = 0;
      for (const Mesh::Vertex_index v : CGAL::vertices_around_face(m.halfedge(f), m)) {
        if (k == 3) break;
        const K::Point_3& p = m.point(v);
        t[k++] = Vec<3>{{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
      }
      out.push_back(t);
    }
  }
  return out;
}

template <int D> std::size_t Solid<D>::faces() const {
  if constexpr (D == 2)
    return g_->edges.size();
  else
    return g_->mesh.number_of_faces();
}

template <int D> double Solid<D>::measure() const {
  if constexpr (D == 2)
    return CGAL::to_double(g_->polygon.area());
  else
    return g_->volume;
}

template <int D> Solid<D> Solid<D>::wetted(const std::vector<Plane<D>>& planes) const {
  const double tol = kOnPlane * size_of(g_->lo, g_->hi);
  if constexpr (D == 2) {
    auto g = std::make_shared<G2>(*g_);
    g->wet.clear();
    for (const auto& e : g->edges) {
      // The part of the edge in front of every plane: [t0, t1] of a + t (b - a).
      double t0 = 0.0, t1 = 1.0;
      for (const Plane<2>& pl : planes) {
        const double da = dot(e.a - pl.point, pl.normal) - tol;
        const double db = dot(e.b - pl.point, pl.normal) - tol;
        if (da <= 0.0 && db <= 0.0) {
          t1 = -1.0;
          break;
        }
        if (da < 0.0) t0 = std::max(t0, da / (da - db));
        if (db < 0.0) t1 = std::min(t1, da / (da - db));
      }
      if (t1 > t0) g->wet.push_back({e.a + (e.b - e.a) * t0, e.a + (e.b - e.a) * t1, e.n});
    }
    if (g->wet.empty()) g->wet = g->edges;
    return Solid<2>(std::move(g));
  } else {
    (void)tol;
    auto g = std::make_shared<G3>();
    g->mesh = g_->mesh;
    g->lo = g_->lo;
    g->hi = g_->hi;
    g->volume = g_->volume;
    set_wet_faces(*g, planes);
    g->build();
    return Solid<3>(std::move(g));
  }
}

template class Solid<2>;
template class Solid<3>;
template Solid<2> box_solid<2>(const Vec<2>&, const Vec<2>&);
template Solid<3> box_solid<3>(const Vec<3>&, const Vec<3>&);

} // namespace houle
