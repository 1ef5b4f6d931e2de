#include "waves/stokes.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace houle::waves {

namespace {

// cosh(k(z+h))/sinh(kh) and sinh(k(z+h))/sinh(kh), computed as exponentials in deep water where
// the hyperbolic functions themselves overflow (kh > ~710) or lose nothing by the rewrite (kh >
// 20).
struct DepthFactors {
  double ch, sh;
};

DepthFactors depth_factors(double k, double z, double h) {
  const double kh = k * h;
  if (kh < 20.0) {
    const double s = std::sinh(kh);
    return {std::cosh(k * (z + h)) / s, std::sinh(k * (z + h)) / s};
  }
  const double e = std::exp(k * z);
  const double m = std::isinf(h) ? 0.0 : std::exp(-2.0 * k * (z + h));
  const double d = 1.0 - std::exp(-2.0 * kh);
  return {e * (1.0 + m) / d, e * (1.0 - m) / d};
}

} // namespace

RegularWave make_linear_wave(double height, double period, double h, double phase, double g) {
  if (!(height >= 0.0)) throw std::invalid_argument("waves: wave height must be non-negative");
  const double omega = 2.0 * std::numbers::pi / period;
  return {0.5 * height, linear_wavenumber(omega, h, g), omega, h, phase};
}

double wave_phase(const RegularWave& w, double x, double t) {
  return w.k * x - w.omega * t + w.phase;
}

double stokes2_second_harmonic_amplitude(double a, double k, double h) {
  const double kh = k * h;
  const double s = std::sinh(kh); // inf in deep water, and 3 / inf^2 = 0 as wanted
  return 0.25 * k * a * a * (2.0 + 3.0 / (s * s)) / std::tanh(kh);
}

double linear_eta(const RegularWave& w, double x, double t) {
  return w.a * std::cos(wave_phase(w, x, t));
}

double stokes2_eta(const RegularWave& w, double x, double t) {
  const double th = wave_phase(w, x, t);
  return w.a * std::cos(th) + stokes2_second_harmonic_amplitude(w.a, w.k, w.h) * std::cos(2.0 * th);
}

Velocity linear_velocity(const RegularWave& w, double x, double z, double t) {
  const double th = wave_phase(w, x, t);
  const DepthFactors f = depth_factors(w.k, z, w.h);
  const double aw = w.a * w.omega;
  return {aw * f.ch * std::cos(th), aw * f.sh * std::sin(th)};
}

} // namespace houle::waves
