#pragma once
// Prescribed wall motions. A motion is a scalar displacement s(t) along a fixed direction, with
// its exact velocity and acceleration; a new law (a wave-maker, a measured paddle signal) is one
// new type implementing this interface. Motions are evaluated once per Runge-Kutta stage, never
// inside the particle loop, so the virtual call costs nothing.
#include <cmath>
#include <memory>
#include <numbers>

namespace houle {

class WallMotion {
public:
  virtual ~WallMotion() = default;
  virtual double position(double t) const = 0;     ///< s(t) (m)
  virtual double velocity(double t) const = 0;     ///< ds/dt (m/s)
  virtual double acceleration(double t) const = 0; ///< d2s/dt2 (m/s^2)
};

/// s(t) = amplitude * ramp(t) * sin(omega t), with the smooth ramp
/// ramp = (1 - cos(pi t / t_ramp)) / 2 for t < t_ramp (t_ramp = ramp_periods * period), 1 after.
class SinusoidalMotion final : public WallMotion {
public:
  SinusoidalMotion(double amplitude, double period, double ramp_periods)
      : a_(amplitude), omega_(2.0 * std::numbers::pi / period), t_ramp_(ramp_periods * period) {}

  double position(double t) const override {
    const auto [r, dr, ddr] = ramp(t);
    (void)dr;
    (void)ddr;
    return a_ * r * std::sin(omega_ * t);
  }
  double velocity(double t) const override {
    const auto [r, dr, ddr] = ramp(t);
    (void)ddr;
    return a_ * (dr * std::sin(omega_ * t) + r * omega_ * std::cos(omega_ * t));
  }
  double acceleration(double t) const override {
    const auto [r, dr, ddr] = ramp(t);
    const double s = std::sin(omega_ * t), c = std::cos(omega_ * t);
    return a_ * (ddr * s + 2.0 * dr * omega_ * c - r * omega_ * omega_ * s);
  }

private:
  struct Ramp {
    double r, dr, ddr;
  };
  Ramp ramp(double t) const {
    if (t_ramp_ <= 0.0 || t >= t_ramp_) return {1.0, 0.0, 0.0};
    if (t <= 0.0) return {0.0, 0.0, 0.0};
    const double w = std::numbers::pi / t_ramp_;
    return {0.5 * (1.0 - std::cos(w * t)), 0.5 * w * std::sin(w * t),
            0.5 * w * w * std::cos(w * t)};
  }
  double a_, omega_, t_ramp_;
};

} // namespace houle
