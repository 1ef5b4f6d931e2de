#pragma once
// Piston wave-makers as wall motions (scheme.md 5 and 6): each one is a scalar paddle displacement
// s(t) along the wall's motion direction, with its exact velocity and acceleration, built on the
// pure wave theory of waves/piston_transfer.hpp and waves/solitary.hpp. Every law starts at
// s(0) = 0, so the paddle stands at its [[wall]] point at t = 0.
#include <vector>

#include "boundary/wall_motion.hpp"
#include "waves/dispersion.hpp"
#include "waves/solitary.hpp"

namespace houle::waves {

/// The C2 start-up ramp r(tau) = tau^3 (10 - 15 tau + 6 tau^2), tau = t / t_ramp clamped to
/// [0, 1] ("smootherstep"): r, r' and r'' are 0 at t = 0 and r = 1, r' = r'' = 0 at t = t_ramp, so
/// the paddle acceleration is continuous everywhere. t_ramp = 0 means no ramp (r = 1 for t >= 0).
struct SmoothRamp {
  double duration = 0.0; ///< t_ramp (s)

  struct Value {
    double r, dr, ddr; ///< r(t), dr/dt (1/s), d2r/dt2 (1/s^2)
  };
  Value operator()(double t) const;
};

/// Regular waves from a piston (scheme.md 5):
///   s(t) = (S/2) r(t) sin(omega t),  omega = 2 pi / T,  r = SmoothRamp over ramp_periods * T,
/// with the full stroke S from Biesel's transfer function for the wave height H at depth h
/// (waves::piston_stroke, k from linear dispersion). s = 0 for t < 0.
class PistonRegularMotion final : public WallMotion {
public:
  /// Throws std::invalid_argument unless H > 0, T > 0, h > 0, ramp_periods >= 0 and g > 0.
  PistonRegularMotion(double height, double period, double depth, double ramp_periods,
                      double g = kStandardGravity);

  double stroke() const { return stroke_; }       ///< S (m, peak to peak)
  double wavenumber() const { return k_; }        ///< k (rad/m), linear dispersion
  double wavelength() const;                      ///< L = 2 pi / k (m)
  double omega() const { return omega_; }         ///< rad/s
  double ramp_duration() const { return ramp_.duration; } ///< s

  double position(double t) const override;
  double velocity(double t) const override;
  double acceleration(double t) const override;

private:
  double stroke_, omega_, k_;
  SmoothRamp ramp_;
};

/// One solitary wave from a piston following Goring's trajectory X (waves::GoringPiston),
/// delayed by start_time t0 and shifted so that the paddle starts at 0:
///   s(t) = X(t - t0) - X(-t0).
/// The crest of the generated wave passes the paddle's rest position at t0 + T/2 (T = duration()).
class PistonSolitaryMotion final : public WallMotion {
public:
  /// Throws std::invalid_argument unless A > 0, h > 0, start_time >= 0 (finite) and g > 0.
  PistonSolitaryMotion(double height, double depth, double start_time = 0.0,
                       double g = kStandardGravity);

  const GoringPiston& piston() const { return piston_; }
  double start_time() const { return t0_; }

  double position(double t) const override;
  double velocity(double t) const override;
  double acceleration(double t) const override;

private:
  GoringPiston piston_;
  double t0_, x0_;
};

/// Several solitary waves focused at x_f at t_f (waves::FocusedSolitaryPiston, scheme.md 6),
/// shifted so that the paddle starts at 0: s(t) = X(t) - X(start_time()). The paddle is at rest
/// before the table's start time, which must not be negative.
class PistonFocusedMotion final : public WallMotion {
public:
  /// Throws std::invalid_argument on invalid heights/depth/focus, and when the first wave would
  /// have to be emitted before t = 0 (the message gives the smallest valid focus_time).
  PistonFocusedMotion(std::vector<double> heights, double depth, double focus_distance,
                      double focus_time, double g = kStandardGravity);

  const FocusedSolitaryPiston& piston() const { return piston_; }

  double position(double t) const override;
  double velocity(double t) const override;
  double acceleration(double t) const override;

private:
  FocusedSolitaryPiston piston_;
  double x0_;
};

} // namespace houle::waves
