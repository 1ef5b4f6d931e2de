#pragma once
// sech^2 x, the profile of a solitary wave and the derivative of tanh in the dispersion relation.
#include <cmath>

namespace houle::waves {

/// 1 / cosh^2 x; 0 for |x| beyond ~710, where cosh overflows to inf.
inline double sech2(double x) {
  const double c = std::cosh(x);
  return 1.0 / (c * c);
}

} // namespace houle::waves
