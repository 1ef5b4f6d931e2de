#pragma once
// Ghost particles for slip walls (scheme.md 3). Every fluid particle closer than the kernel
// support to a wall gets its mirror image across the wall; a particle near several walls also gets
// the mirrors of its mirrors (a 2D corner: 3 ghosts; a 3D corner: 7). Ghosts carry the mass of
// their source, the mirrored normal velocity (relative to the wall) and, by default, the
// hydrostatically corrected density rho_g = rho_i + (rho0 / c0^2) (g - a_w) . (x_g - x_i).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <omp.h>

#include "boundary/wall.hpp"
#include "core/particles.hpp"

namespace houle {

/// The source index of a ghost entry that mirrors no owned fluid particle: a fixed wall particle
/// (wall_particles.hpp), a halo particle or its ghost (parallel/slab_domain.hpp).
inline constexpr std::uint32_t kNoMirrorSource = 0xffffffffu;

template <int D> struct GhostSet {
  std::vector<Vec<D>> pos, vel;
  std::vector<double> rho, mass;
  std::vector<std::uint32_t> source; ///< index of the fluid particle mirrored
  std::vector<std::uint64_t> walls;  ///< bit w set if mirrored across wall w (walls 0 to 63)

  std::size_t size() const { return pos.size(); }
  void clear() {
    for_each_field(*this, *this, [](auto&, auto& v) { v.clear(); });
  }
  void resize(std::size_t n) {
    for_each_field(*this, *this, [n](auto&, auto& v) { v.resize(n); });
  }
  /// Copies this set's ghosts into `to` from position `at` on (to holds at least at + size()).
  void copy_into(GhostSet& to, std::size_t at) const {
    for_each_field(*this, to, [at](const auto& from, auto& v) {
      std::copy(from.begin(), from.end(), v.begin() + static_cast<std::ptrdiff_t>(at));
    });
  }

private:
  /// Calls f(a's field, b's field) for every per-ghost field: the one list of the fields.
  template <class F> static void for_each_field(const GhostSet& a, GhostSet& b, F&& f) {
    f(a.pos, b.pos);
    f(a.vel, b.vel);
    f(a.rho, b.rho);
    f(a.mass, b.mass);
    f(a.source, b.source);
    f(a.walls, b.walls);
  }
};

struct GhostOptions {
  double radius = 0.0;          ///< kernel support, 3 eps
  bool hydrostatic = true;      ///< hydrostatic ghost density (scheme.md 3)
  double compressibility = 0.0; ///< rho0 / c0^2
};

/// Walls meeting at an interior angle above 135 degrees (inward normals with n_a . n_b > cos 45
/// deg; a foreshore slope rising from a flat bottom, 174 degrees at 1:10) are nearly one plane: a
/// particle near both would get one ghost from each almost on the same spot, and feel the wall
/// twice over, and their double mirror would land in the fluid's own half-space. Of every such
/// pair among the walls `near` (count of them) a particle at x keeps only the nearer wall (the
/// plane it faces; ties: the first), so it sees one plane as scheme.md 3 assumes; the error is of
/// the order of the angle between the planes. Orthogonal and acute corners are unchanged.
/// Returns the new count, the kept walls first in `near`, in their order.
template <int D>
int keep_nearer_of_nearly_one_plane(const std::vector<WallState<D>>& walls, const Vec<D>& x,
                                    int* near, int count) {
  constexpr double kNearlyOnePlane = 0.70710678118654752; // cos 45 deg
  constexpr int kMax = 8;
  int all[kMax];
  count = std::min(count, kMax);
  std::copy(near, near + count, all);
  int kept = 0;
  for (int a = 0; a < count; ++a) {
    const WallState<D>& wa = walls[static_cast<std::size_t>(all[a])];
    const double da = wa.distance(x);
    bool farther = false;
    for (int b = 0; b < count && !farther; ++b) {
      if (b == a) continue;
      const WallState<D>& wb = walls[static_cast<std::size_t>(all[b])];
      const double db = wb.distance(x);
      farther = dot(wa.normal, wb.normal) > kNearlyOnePlane && (da > db || (da == db && a > b));
    }
    if (!farther) near[kept++] = all[a];
  }
  return kept;
}

namespace detail {

/// Appends the ghosts of fluid particles [begin, end) to out, in particle order.
template <int D>
void append_ghosts(const ParticleSet<D>& p, const std::vector<WallState<D>>& walls,
                   const Vec<D>& gravity, const GhostOptions& opt, std::size_t begin,
                   std::size_t end, GhostSet<D>& out) {
  constexpr int kMaxNear = 8;
  for (std::size_t i = begin; i < end; ++i) {
    int near[kMaxNear];
    int count = 0;
    for (int w = 0; w < static_cast<int>(walls.size()) && count < kMaxNear; ++w) {
      const WallState<D>& ws = walls[static_cast<std::size_t>(w)];
      // A solid has no mirror: it acts through wall particles only (wall_particles.hpp).
      if (!ws.solid && ws.distance(p.pos[i]) < opt.radius) near[count++] = w;
    }
    if (count == 0) continue;
    if (count > 1) count = keep_nearer_of_nearly_one_plane(walls, p.pos[i], near, count);
    // Every non-empty subset of the nearby walls gives one ghost: reflect successively.
    for (unsigned mask = 1; mask < (1u << count); ++mask) {
      Vec<D> x = p.pos[i], u = p.vel[i];
      double rho = p.rho[i];
      std::uint64_t wall_bits = 0;
      for (int b = 0; b < count; ++b) {
        if (!(mask & (1u << b))) continue;
        if (near[b] < 64) wall_bits |= std::uint64_t{1} << near[b];
        const WallState<D>& w = walls[static_cast<std::size_t>(near[b])];
        const Vec<D> x_new = x - w.normal * (2.0 * w.distance(x));
        u -= w.normal * (2.0 * dot(u - w.velocity, w.normal));
        if (opt.hydrostatic) rho += opt.compressibility * dot(gravity - w.acceleration, x_new - x);
        x = x_new;
      }
      // A multiple mirror can land far from every fluid particle: keep it only if it is within
      // the support of its source's neighbourhood (its distance to the source bounds that).
      if (norm2(x - p.pos[i]) >= 4.0 * opt.radius * opt.radius) continue;
      out.pos.push_back(x);
      out.vel.push_back(u);
      out.rho.push_back(rho);
      out.mass.push_back(p.mass[i]);
      out.source.push_back(static_cast<std::uint32_t>(i));
      out.walls.push_back(wall_bits);
    }
  }
}

} // namespace detail

/// The ghosts of all fluid particles, on every thread: thread t of T mirrors the particles of its
/// block [n t / T, n (t + 1) / T) into its own buffer (kept between calls, so no allocation once
/// warm), and the buffers are joined in thread order. The ghosts come in particle order, the same
/// on any thread count.
template <int D>
void build_ghosts(const ParticleSet<D>& p, const std::vector<WallState<D>>& walls,
                  const Vec<D>& gravity, const GhostOptions& opt, GhostSet<D>& out) {
  const std::size_t n = p.size();
  std::vector<std::size_t> first; // first ghost of each thread's block, then the total
#pragma omp parallel
  {
    const auto threads = static_cast<std::size_t>(omp_get_num_threads());
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    static thread_local GhostSet<D> mine;
    mine.clear();
    detail::append_ghosts(p, walls, gravity, opt, n * t / threads, n * (t + 1) / threads, mine);
#pragma omp single
    first.assign(threads + 1, 0);
    first[t + 1] = mine.size();
#pragma omp barrier
#pragma omp single
    {
      for (std::size_t r = 0; r < threads; ++r)
        first[r + 1] += first[r];
      out.resize(first[threads]);
    }
    mine.copy_into(out, first[t]);
  }
}

/// What the wall safeguard caught: crossings per wall and the deepest penetration (m).
struct CrossingStats {
  std::vector<std::uint64_t> per_wall;
  double max_depth = 0.0;
};

/// Whether x is behind the wall w: behind its plane, or inside its solid.
template <int D> bool behind_wall(const WallState<D>& w, const Vec<D>& x) {
  if (!w.solid) return w.distance(x) < 0.0;
  const Vec<D> y = x - w.displacement;
  return w.solid->near_box(y, 0.0) && w.solid->contains(y);
}

/// Safeguard of scheme.md 3: a particle found behind a wall is mirrored back in front of it (out
/// of a solid: across the nearest point of its wetted surface), its normal velocity relative to
/// the wall reversed (if it still points into the wall). Returns the number of such crossings;
/// `stats`, when given, accumulates them per wall with the deepest one; `impulse`, when given
/// (one entry per wall), accumulates the momentum m du each wall gave.
template <int D>
std::size_t reflect_crossings(ParticleSet<D>& p, const std::vector<WallState<D>>& walls,
                              CrossingStats* stats = nullptr,
                              std::vector<Vec<D>>* impulse = nullptr) {
  // Crossings are rare (none in most steps): look for one on every thread, and correct in one
  // serial pass only when there is one, so that the sums of the impulse keep their order.
  bool any = false;
  const std::size_t n = p.size();
#pragma omp parallel for schedule(static) reduction(|| : any)
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < walls.size(); ++k)
      any = any || behind_wall(walls[k], p.pos[i]);
  if (!any) return 0;
  std::size_t crossings = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t k = 0; k < walls.size(); ++k) {
      const WallState<D>& w = walls[k];
      if (!behind_wall(w, p.pos[i])) continue;
      double d = 0.0;
      Vec<D> normal = w.normal;
      if (w.solid) {
        const SurfacePoint<D> s = w.solid->nearest(p.pos[i] - w.displacement);
        d = s.distance;
        normal = s.normal;
      } else {
        d = w.distance(p.pos[i]);
      }
      p.pos[i] -= normal * (2.0 * d);
      const double un = dot(p.vel[i] - w.velocity, normal);
      if (un < 0.0) {
        p.vel[i] -= normal * (2.0 * un);
        if (impulse) (*impulse)[k] -= normal * (2.0 * un * p.mass[i]);
      }
      ++crossings;
      if (stats) {
        ++stats->per_wall[k];
        stats->max_depth = std::max(stats->max_depth, -d);
      }
    }
  }
  return crossings;
}

} // namespace houle
