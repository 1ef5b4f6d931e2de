#include "waves/piston_wavemaker.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "waves/piston_transfer.hpp"

namespace houle::waves {

SmoothRamp::Value SmoothRamp::operator()(double t) const {
  if (duration <= 0.0) return {t >= 0.0 ? 1.0 : 0.0, 0.0, 0.0};
  if (!(t > 0.0)) return {0.0, 0.0, 0.0};
  if (t >= duration) return {1.0, 0.0, 0.0};
  const double u = t / duration, w = 1.0 / duration;
  const double v = 1.0 - u;
  return {u * u * u * (10.0 - 15.0 * u + 6.0 * u * u), 30.0 * u * u * v * v * w,
          60.0 * u * v * (1.0 - 2.0 * u) * w * w};
}

PistonRegularMotion::PistonRegularMotion(double height, double period, double depth,
                                         double ramp_periods, double g) {
  const auto finite_positive = [](double v) { return v > 0.0 && std::isfinite(v); };
  if (!finite_positive(height)) throw std::invalid_argument("piston_regular: height must be > 0");
  if (!finite_positive(period)) throw std::invalid_argument("piston_regular: period must be > 0");
  if (!finite_positive(depth)) throw std::invalid_argument("piston_regular: depth must be > 0");
  if (!(ramp_periods >= 0.0) || !std::isfinite(ramp_periods))
    throw std::invalid_argument("piston_regular: ramp_periods must be >= 0");
  if (!finite_positive(g)) throw std::invalid_argument("piston_regular: gravity must be > 0");
  omega_ = 2.0 * std::numbers::pi / period;
  k_ = linear_wavenumber(omega_, depth, g);
  stroke_ = piston_stroke_for_wavenumber(height, k_, depth);
  ramp_.duration = ramp_periods * period;
}

double PistonRegularMotion::wavelength() const {
  return 2.0 * std::numbers::pi / k_;
}

double PistonRegularMotion::position(double t) const {
  if (!(t > 0.0)) return 0.0;
  return 0.5 * stroke_ * ramp_(t).r * std::sin(omega_ * t);
}

double PistonRegularMotion::velocity(double t) const {
  if (!(t > 0.0)) return 0.0;
  const auto r = ramp_(t);
  return 0.5 * stroke_ * (r.dr * std::sin(omega_ * t) + r.r * omega_ * std::cos(omega_ * t));
}

double PistonRegularMotion::acceleration(double t) const {
  if (!(t > 0.0)) return 0.0;
  const auto r = ramp_(t);
  const double s = std::sin(omega_ * t), c = std::cos(omega_ * t);
  return 0.5 * stroke_ * (r.ddr * s + 2.0 * r.dr * omega_ * c - r.r * omega_ * omega_ * s);
}

namespace {
double checked_start(double t0) {
  if (!(t0 >= 0.0) || !std::isfinite(t0))
    throw std::invalid_argument("piston_solitary: start_time must be >= 0");
  return t0;
}
} // namespace

PistonSolitaryMotion::PistonSolitaryMotion(double height, double depth, double start_time,
                                           double g)
    : piston_(height, depth, g), t0_(checked_start(start_time)), x0_(piston_.position(-t0_)) {}

double PistonSolitaryMotion::position(double t) const {
  return piston_.position(t - t0_) - x0_;
}
double PistonSolitaryMotion::velocity(double t) const {
  return piston_.velocity(t - t0_);
}
double PistonSolitaryMotion::acceleration(double t) const {
  return piston_.acceleration(t - t0_);
}

PistonFocusedMotion::PistonFocusedMotion(std::vector<double> heights, double depth,
                                         double focus_distance, double focus_time, double g)
    : piston_(std::move(heights), depth, focus_distance, focus_time, g),
      x0_(piston_.position(piston_.start_time())) {
  if (piston_.start_time() < 0.0) {
    throw std::invalid_argument(
        "piston_focused: the first wave would have to start before t = 0 (at t = " +
        std::to_string(piston_.start_time()) + " s); focus_time must be at least " +
        std::to_string(focus_time - piston_.start_time()) + " s");
  }
}

double PistonFocusedMotion::position(double t) const {
  return piston_.position(t) - x0_;
}
double PistonFocusedMotion::velocity(double t) const {
  return piston_.velocity(t);
}
double PistonFocusedMotion::acceleration(double t) const {
  return piston_.acceleration(t);
}

} // namespace houle::waves
