#pragma once
// A wave-absorbing damping zone ("sponge layer", scheme.md 5) acting on the particle
// accelerations after each right-hand-side evaluation (Solver::set_acceleration_hook).
//
// Along the zone's axis, s = (x - start) / length clamped to [0, 1] is the progress into the zone
// (s = 0 before it, s = 1 at and beyond its end). With the smooth step q(s) = s^2 (3 - 2 s)
// (q = 0, q' = 0 at s = 0; q = 1, q' = 0 at s = 1; increasing),
//   factor  f(s)    = 1 - q(s)            (1 at the start, 0 at the end, decreasing),
//   rate    beta(s) = relaxation * q(s)   (0 at the start, `relaxation` at the end, 1/s),
// and the acceleration a of a particle of velocity u becomes
//   a' = f a + (1 - f) min(u.a, 0) u / |u|^2 - beta u.
// The first term cancels the acceleration progressively (scheme.md 5); the second keeps the part
// of a that decelerates the particle along its own velocity; the third relaxes the velocity
// towards rest. The power of the modification, u.(a' - a) = -(1 - f) max(u.a, 0) - beta |u|^2, is
// never positive: the zone can only remove kinetic energy, never inject it. (The bare product
// f a would add (1 - f) |u.a| whenever the pressure and gravity forces already slow a particle
// down.) A particle at rest (u = 0) gets a' = f a.
#include <algorithm>
#include <vector>

#include "core/particles.hpp"
#include "core/vec.hpp"

namespace houle::waves {

struct DampingZone {
  int axis = 0;            ///< horizontal axis of the zone (0 = x, the flume axis)
  double start = 0.0;      ///< coordinate where the zone begins (m)
  double length = 1.0;     ///< extent along +axis (m), > 0
  double relaxation = 0.0; ///< beta at the end of the zone (1/s), >= 0

  /// Progress s in [0, 1] of coordinate x into the zone.
  double progress(double x) const { return std::clamp((x - start) / length, 0.0, 1.0); }
  static double smooth_step(double s) { return s * s * (3.0 - 2.0 * s); }
  /// f(s) = 1 - s^2 (3 - 2 s).
  static double factor_at(double s) { return 1.0 - smooth_step(s); }
  double factor(double x) const { return factor_at(progress(x)); }
  /// beta(s) = relaxation s^2 (3 - 2 s) (1/s).
  double beta(double x) const { return relaxation * smooth_step(progress(x)); }

  /// The damped acceleration of one particle at coordinate x (along `axis`).
  template <int D> Vec<D> damp(double x, const Vec<D>& u, const Vec<D>& a) const {
    const double s = progress(x);
    if (s <= 0.0) return a;
    const double f = factor_at(s), b = relaxation * smooth_step(s);
    Vec<D> out = a * f - u * b;
    const double ua = dot(u, a), u2 = norm2(u);
    if (ua < 0.0 && u2 > 0.0) out += u * ((1.0 - f) * ua / u2);
    return out;
  }

  /// Applies the zone to every particle beyond `start`.
  template <int D> void apply(const ParticleSet<D>& p, std::vector<Vec<D>>& dudt) const {
    const std::size_t n = p.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const double x = p.pos[i][axis];
      if (x > start) dudt[i] = damp<D>(x, p.vel[i], dudt[i]);
    }
  }
};

/// Applies every zone in turn (zones that overlap compound).
template <int D>
void apply_damping(const std::vector<DampingZone>& zones, const ParticleSet<D>& p,
                   std::vector<Vec<D>>& dudt) {
  for (const auto& z : zones) z.apply(p, dudt);
}

} // namespace houle::waves
