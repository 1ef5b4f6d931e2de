#pragma once
// Fixed wall particles (dummy particles; Adami, Hu & Adams 2012, J. Comput. Phys. 231; scheme.md
// 10, "Walls of any shape"): instead of mirroring each fluid particle across a wall at every
// evaluation (ghosts.hpp), the solid behind each wall is filled once with particles on a square
// (cubic) lattice of spacing dx, in layers dx/2, 3 dx/2, ... behind the wall down to the kernel
// support 3 eps, and they move with their wall. A fluid particle coming to the wall therefore
// always meets full layers of particles whatever its distance: the push of a mirror ghost vanishes
// as the particle reaches the plane (the Gaussian's gradient is zero at r = 0), that of a fixed
// layer does not. Their values come from the fluid at every evaluation
// (wall_particle_values.hpp).
//
// Laying the layers of a tank of planar walls (the fluid in front of every wall): wall w's lattice
// is anchored at its point, dx/2 behind the plane and dx/2 off the point along the plane, and
// covers the domain box widened by the support. A point of it is kept where it is behind w by less
// than the support and within the support of the solid's face, that is, in front of or less than
// the support behind every other wall; where it is behind another wall too (a corner), it belongs
// to the first of the two in the order "fixed walls, then moving walls, each in case order", so
// that a corner is filled from one lattice, continued across the other wall's plane. A fixed wall
// is not cut by the moving ones (the bottom runs on under a piston, whatever its stroke); a
// moving wall keeps only what is in front of every fixed wall. A solid (solid.hpp) is filled from
// its own lattice, anchored at the corner of its bounding box, near its wetted surface.
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "boundary/wall.hpp"
#include "core/vec.hpp"

namespace houle {

/// How walls act on the fluid: mirror ghosts of the fluid particles (the paper's, ghosts.hpp) or
/// fixed wall particles (this file).
enum class WallModel { mirror, particles };

/// The velocity a wall particle is given (wall_particle_values.hpp).
enum class WallVelocity { wall, mirror, no_slip };

template <int D> struct WallParticles {
  std::vector<Vec<D>> offset;      ///< position less the wall's displacement: x = offset + s(t) e
  std::vector<Vec<D>> normal;      ///< unit normal of its wall, into the fluid
  std::vector<std::uint32_t> wall; ///< index of the wall it belongs to (and moves with)
  double volume = 0.0;             ///< dx^D, the volume of a lattice cell

  std::size_t size() const { return offset.size(); }
  void push_back(const Vec<D>& x, const Vec<D>& n, std::uint32_t w) {
    offset.push_back(x);
    normal.push_back(n);
    wall.push_back(w);
  }
};

namespace detail {

/// Whether wall a takes a corner point before wall b (fixed walls first, then in case order).
template <int D>
bool takes_corner_first(const std::vector<Wall<D>>& walls, std::size_t a, std::size_t b) {
  const bool ma = walls[a].motion != nullptr, mb = walls[b].motion != nullptr;
  return ma != mb ? !ma : a < b;
}

/// Calls f(x) for every point x0 - (k + 1/2) dx n + sum_a (m_a + 1/2) dx t_a of the lattice of
/// the wall at x0 with normal n whose layers k reach `depth` and whose points project within the
/// box [lo, hi] along the plane.
template <int D, class F>
void for_each_layer_point(const Vec<D>& x0, const Vec<D>& n, double dx, double depth,
                          const Vec<D>& lo, const Vec<D>& hi, F&& f) {
  const std::array<Vec<D>, D - 1> t = tangent_basis(n);
  // The range of m_a: the projections of the box's corners on t_a.
  std::array<long, D - 1> first{}, last{};
  for (int a = 0; a < D - 1; ++a) {
    double smin = INFINITY, smax = -INFINITY;
    for (int c = 0; c < (1 << D); ++c) {
      Vec<D> corner;
      for (int k = 0; k < D; ++k)
        corner[k] = (c >> k & 1) ? hi[k] : lo[k];
      const double s = dot(corner - x0, t[static_cast<std::size_t>(a)]);
      smin = std::min(smin, s);
      smax = std::max(smax, s);
    }
    first[static_cast<std::size_t>(a)] = static_cast<long>(std::floor(smin / dx - 0.5));
    last[static_cast<std::size_t>(a)] = static_cast<long>(std::ceil(smax / dx - 0.5));
  }
  const long layers = static_cast<long>(std::ceil(depth / dx - 0.5));
  for (long k = 0; k < layers; ++k) {
    const Vec<D> base = x0 - n * ((static_cast<double>(k) + 0.5) * dx);
    if constexpr (D == 2) {
      for (long m = first[0]; m <= last[0]; ++m)
        f(base + t[0] * ((static_cast<double>(m) + 0.5) * dx));
    } else {
      for (long m = first[0]; m <= last[0]; ++m)
        for (long q = first[1]; q <= last[1]; ++q)
          f(base + t[0] * ((static_cast<double>(m) + 0.5) * dx) +
            t[1] * ((static_cast<double>(q) + 0.5) * dx));
    }
  }
}

/// Lays the particles of the solid of wall w (at t = 0): the points x0 + (k + 1/2) dx (per axis,
/// x0 the corner of its bounding box) inside it within `depth` of its wetted surface, in front of
/// every fixed plane (behind one, that plane's own particles are there) and in the box [lo, hi];
/// their normal is that of the nearest point of the wetted surface.
template <int D>
void lay_solid_particles(const std::vector<Wall<D>>& walls, std::size_t w, double dx, double depth,
                         const Vec<D>& lo, const Vec<D>& hi, WallParticles<D>& out) {
  const Solid<D>& solid = *walls[w].solid;
  std::array<long, D> count{};
  for (int k = 0; k < D; ++k)
    count[static_cast<std::size_t>(k)] =
        static_cast<long>(std::ceil((solid.hi()[k] - solid.lo()[k]) / dx - 0.5));
  std::array<long, D> m{};
  while (true) {
    Vec<D> x;
    bool in_box = true;
    for (int k = 0; k < D; ++k) {
      x[k] = solid.lo()[k] + (static_cast<double>(m[static_cast<std::size_t>(k)]) + 0.5) * dx;
      in_box = in_box && x[k] >= lo[k] && x[k] <= hi[k];
    }
    bool keep = in_box && solid.contains(x);
    for (std::size_t v = 0; v < walls.size() && keep; ++v)
      keep = !(walls[v].is_plane() && walls[v].motion == nullptr &&
               walls[v].at(0.0).distance(x) < 0.0);
    if (keep) {
      const SurfacePoint<D> s = solid.nearest(x);
      if (-s.distance < depth) out.push_back(x, s.normal, static_cast<std::uint32_t>(w));
    }
    std::size_t a = 0;
    while (a < static_cast<std::size_t>(D) && ++m[a] >= count[a])
      m[a++] = 0;
    if (a == static_cast<std::size_t>(D)) break;
  }
}

} // namespace detail

/// The wall particles of the walls at t = 0, `depth` deep (the kernel support), in the domain
/// box [lo, hi] widened by `depth`; wall by wall in case order, each in lattice order.
template <int D>
WallParticles<D> lay_wall_particles(const std::vector<Wall<D>>& walls, double dx, double depth,
                                    Vec<D> lo, Vec<D> hi) {
  for (int k = 0; k < D; ++k) {
    lo[k] -= depth;
    hi[k] += depth;
  }
  WallParticles<D> out;
  out.volume = std::pow(dx, D);
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const Wall<D>& wall = walls[w];
    if (!wall.is_plane()) {
      detail::lay_solid_particles(walls, w, dx, depth, lo, hi, out);
      continue;
    }
    const WallState<D> sw = wall.at(0.0);
    detail::for_each_layer_point<D>(sw.point, sw.normal, dx, depth, lo, hi, [&](const Vec<D>& x) {
      for (int k = 0; k < D; ++k)
        if (x[k] < lo[k] || x[k] > hi[k]) return;
      for (std::size_t v = 0; v < walls.size(); ++v) {
        if (v == w || !walls[v].is_plane()) continue;
        const bool v_moves = walls[v].motion != nullptr;
        // A fixed wall ignores the moving ones; a moving one yields to every fixed one.
        if (v_moves && wall.motion == nullptr) continue;
        const double d = walls[v].at(0.0).distance(x);
        if (d >= 0.0) continue;                              // in front of v
        if (!v_moves && wall.motion != nullptr) return;      // behind a fixed wall: its own
        if (d < -depth) return;                              // beyond v's face's support
        if (detail::takes_corner_first(walls, v, w)) return; // a corner v fills
      }
      out.push_back(x - (sw.point - wall.point0), sw.normal, static_cast<std::uint32_t>(w));
    });
  }
  return out;
}

} // namespace houle
