#pragma once
// Adaptive time step (scheme.md 4):
//   dt = min( C_cfl eps / (c0 + max|u|),  C_f sqrt(eps / max|a|) ).
#include <cmath>
#include <limits>

namespace houle {

struct TimeStepLimits {
  double cfl = 0.3;          ///< C_cfl, acoustic criterion
  double force_factor = 0.25; ///< C_f, force criterion
};

inline double adaptive_time_step(const TimeStepLimits& lim, double eps, double c0, double max_speed,
                                 double max_accel) {
  const double acoustic = lim.cfl * eps / (c0 + max_speed);
  const double force = max_accel > 0.0 ? lim.force_factor * std::sqrt(eps / max_accel)
                                       : std::numeric_limits<double>::infinity();
  return std::min(acoustic, force);
}

} // namespace houle
