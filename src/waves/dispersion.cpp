#include "waves/dispersion.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "waves/sech2.hpp"

namespace houle::waves {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

void require_positive(double v, const char* what) {
  if (!(v > 0.0) || std::isnan(v))
    throw std::invalid_argument(std::string("waves: ") + what + " must be positive");
}

void require_positive_finite(double v, const char* what) {
  if (!(v > 0.0) || !std::isfinite(v))
    throw std::invalid_argument(std::string("waves: ") + what + " must be positive and finite");
}

// sech^2 x without overflow: cosh overflows to inf for x > ~710 and 1/inf^2 is 0, as wanted.
// Left side of the third-order relation in the variable x = kh, divided by g/h:
// P(x) = x tanh x (1 + alpha^2 x^2 F(x)), alpha = a/h (scheme.md 5). Also returns P'(x).
struct PValue {
  double p, dp;
};

PValue stokes3_p(double x, double alpha) {
  const double t = std::tanh(x);
  const double s = std::sinh(x);
  const double is2 = 1.0 / (s * s);
  const double f = 1.0 + is2 + 1.125 * is2 * is2;
  // dF/dx = -(2/s^2 + 9/(2 s^4)) / tanh x, from F = 1 + 1/s^2 + 9/(8 s^4).
  const double df = -(2.0 * is2 + 4.5 * is2 * is2) / t;
  const double a2 = alpha * alpha;
  const double corr = 1.0 + a2 * x * x * f;
  const double lin = x * t;
  const double dlin = t + x * sech2(x);
  return {lin * corr, dlin * corr + lin * a2 * (2.0 * x * f + x * x * df)};
}

} // namespace

double eckart_wavenumber(double omega, double h, double g) {
  require_positive_finite(omega, "omega");
  require_positive(h, "depth");
  require_positive_finite(g, "g");
  const double k0 = omega * omega / g; // deep-water wave number
  if (std::isinf(h)) return k0;
  const double y = k0 * h;
  return k0 / std::sqrt(std::tanh(y));
}

double linear_wavenumber(double omega, double h, double g) {
  const double k_guess = eckart_wavenumber(omega, h, g);
  if (std::isinf(h)) return k_guess; // omega^2 = g k exactly
  const double y = omega * omega * h / g;
  // f(x) = x tanh x - y is increasing and convex for x > 0, so Newton converges from any positive
  // start (monotonically after the first step); Eckart's guess makes it 3-5 iterations.
  double x = k_guess * h;
  for (int it = 0; it < 100; ++it) {
    const double t = std::tanh(x);
    const double dx = (x * t - y) / (t + x * sech2(x));
    x -= dx;
    if (std::abs(dx) <= 4.0 * kEps * x) return x / h;
  }
  throw std::runtime_error("waves: linear dispersion Newton did not converge");
}

double linear_wavelength(double period, double h, double g) {
  require_positive_finite(period, "period");
  return 2.0 * std::numbers::pi / linear_wavenumber(2.0 * std::numbers::pi / period, h, g);
}

double linear_omega(double k, double h, double g) {
  require_positive_finite(k, "wave number");
  require_positive(h, "depth");
  return std::sqrt(g * k * std::tanh(k * h)); // tanh(inf) = 1: deep water
}

double linear_phase_speed(double k, double h, double g) {
  return linear_omega(k, h, g) / k;
}

double linear_group_velocity(double k, double h, double g) {
  const double c = linear_phase_speed(k, h, g);
  const double x2 = 2.0 * k * h;
  // 2kh / sinh 2kh -> 1 as kh -> 0 (0/0 at exactly 0 is excluded by k, h > 0), -> 0 in deep water.
  const double ratio = std::isinf(x2) ? 0.0 : (x2 < 1e-8 ? 1.0 : x2 / std::sinh(x2));
  return 0.5 * c * (1.0 + ratio);
}

double stokes3_dispersion_factor(double kh) {
  require_positive(kh, "kh");
  const double s = std::sinh(kh);
  const double is2 = 1.0 / (s * s);
  return 1.0 + is2 + 1.125 * is2 * is2;
}

double stokes3_wavenumber(double omega, double h, double a, double g) {
  if (!(a >= 0.0) || !std::isfinite(a))
    throw std::invalid_argument("waves: amplitude must be non-negative and finite");
  const double k_lin = linear_wavenumber(omega, h, g);
  if (a == 0.0) return k_lin;
  if (std::isinf(h)) {
    // Deep water: F = 1, omega^2 = g k (1 + (ka)^2); increasing and convex in k, and the linear
    // root lies above the solution, so Newton from there decreases monotonically.
    double k = k_lin;
    const double w2 = omega * omega;
    for (int it = 0; it < 100; ++it) {
      const double ka2 = k * k * a * a;
      const double dk = (g * k * (1.0 + ka2) - w2) / (g * (1.0 + 3.0 * ka2));
      k -= dk;
      if (std::abs(dk) <= 4.0 * kEps * k) return k;
    }
    throw std::runtime_error("waves: Stokes-3 dispersion Newton did not converge");
  }
  const double y = omega * omega * h / g;
  const double alpha = a / h;
  // The correction is positive, so P(x_lin) >= y: walk down until P < y to bracket the root that is
  // closest to the linear one (P -> 9 alpha^2 / 8 as x -> 0, so there may be none).
  double hi = k_lin * h;
  double lo = 0.5 * hi;
  int halvings = 0;
  while (stokes3_p(lo, alpha).p >= y) {
    hi = lo;
    lo *= 0.5;
    if (++halvings > 60)
      throw std::domain_error("waves: no third-order Stokes wave number (wave too steep for the "
                              "depth: outside Stokes theory)");
  }
  // Safeguarded Newton in [lo, hi] with P(lo) < y <= P(hi).
  double x = hi;
  for (int it = 0; it < 200; ++it) {
    const PValue v = stokes3_p(x, alpha);
    const double f = v.p - y;
    if (f < 0.0)
      lo = x;
    else
      hi = x;
    double xn = (v.dp > 0.0) ? x - f / v.dp : 0.5 * (lo + hi);
    if (!(xn > lo && xn < hi)) xn = 0.5 * (lo + hi);
    const double dx = xn - x;
    x = xn;
    if (std::abs(dx) <= 4.0 * kEps * x || hi - lo <= 4.0 * kEps * hi) return x / h;
  }
  throw std::runtime_error("waves: Stokes-3 dispersion Newton did not converge");
}

double stokes3_wavelength(double period, double h, double a, double g) {
  require_positive_finite(period, "period");
  return 2.0 * std::numbers::pi / stokes3_wavenumber(2.0 * std::numbers::pi / period, h, a, g);
}

} // namespace houle::waves
