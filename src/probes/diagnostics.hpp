#pragma once
// Global diagnostics of the fluid (scheme.md 2, energy budget): kinetic, gravitational potential
// and elastic energy, total mass, the largest density deviation and speed. Sums run serially in
// particle order, so they do not depend on the number of threads.
#include <cmath>

#include "core/particles.hpp"
#include "physics/tait_eos.hpp"

namespace houle {

struct Diagnostics {
  double kinetic = 0.0;   ///< sum 1/2 m |u|^2 (J; J/m in 2D)
  double potential = 0.0; ///< sum -m g . x
  double elastic = 0.0;   ///< sum m int_{rho0}^{rho} P / rho^2 drho (closed form for Tait)
  double mass = 0.0;
  double max_density_error = 0.0; ///< max |rho / rho0 - 1|
  double max_speed = 0.0;
  double total() const { return kinetic + potential + elastic; }
};

template <int D>
Diagnostics compute_diagnostics(const ParticleSet<D>& p, const TaitEos& eos, const Vec<D>& g) {
  Diagnostics d;
  double max_u2 = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double m = p.mass[i];
    const double u2 = norm2(p.vel[i]);
    d.kinetic += 0.5 * m * u2;
    d.potential -= m * dot(g, p.pos[i]);
    d.elastic += m * eos.elastic_energy_per_mass(p.rho[i]);
    d.mass += m;
    d.max_density_error = std::max(d.max_density_error, std::abs(p.rho[i] / eos.rho0() - 1.0));
    max_u2 = std::max(max_u2, u2);
  }
  d.max_speed = std::sqrt(max_u2);
  return d;
}

} // namespace houle
