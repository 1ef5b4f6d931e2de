#include "waves/piston_transfer.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace houle::waves {

double biesel_height_to_stroke(double kh) {
  if (!(kh > 0.0)) throw std::invalid_argument("waves: kh must be positive");
  // 2 (cosh 2x - 1) / (sinh 2x + 2x) = 4 s^2 / (2 s c + 2x) = 2 tanh x / (1 + 2x / sinh 2x),
  // using cosh 2x - 1 = 2 sinh^2 x and sinh 2x = 2 sinh x cosh x.
  const double x2 = 2.0 * kh;
  const double ratio = (x2 < 1e-8) ? 1.0 - x2 * x2 / 6.0 : x2 / std::sinh(x2); // inf -> 0
  return 2.0 * std::tanh(kh) / (1.0 + ratio);
}

double piston_stroke_for_wavenumber(double height, double k, double h) {
  if (!(height >= 0.0)) throw std::invalid_argument("waves: wave height must be non-negative");
  return height / biesel_height_to_stroke(k * h);
}

double piston_stroke(double height, double period, double h, double g) {
  const double k = linear_wavenumber(2.0 * std::numbers::pi / period, h, g);
  return piston_stroke_for_wavenumber(height, k, h);
}

} // namespace houle::waves
