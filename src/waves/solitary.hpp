#pragma once
// Solitary waves and their piston wave-makers (scheme.md 6).
//
// Frame: x is measured from the paddle's rest position (where it stands before it moves), towards
// the flume; t is the simulation time. Pure, std-only; SI units.

#include <cstddef>
#include <vector>

#include "waves/dispersion.hpp"

namespace houle::waves {

/// Boussinesq solitary wave (scheme.md 6): eta = A sech^2(kappa (x - x0 - c (t - t0))),
/// kappa = sqrt(3 A / (4 h^3)), c = sqrt(g (h + A)); its crest is at x0 at time t0.
class SolitaryWave {
public:
  /// Throws std::invalid_argument unless A > 0, h > 0 (both finite) and g > 0.
  SolitaryWave(double amplitude, double h, double g = kStandardGravity, double x0 = 0.0,
               double t0 = 0.0);

  double amplitude() const { return a_; }
  double depth() const { return h_; }
  double kappa() const { return kappa_; }
  double celerity() const { return c_; }
  double crest_position(double t) const { return x0_ + c_ * (t - t0_); }
  double crest_time() const { return t0_; } ///< time at which the crest is at x0

  /// Argument xi = kappa (x - x0 - c (t - t0)) of the sech^2.
  double xi(double x, double t) const { return kappa_ * (x - crest_position(t)); }
  double eta(double x, double t) const;
  /// Depth-averaged velocity u = c eta / (h + eta) (mass flux c eta through depth h + eta).
  double depth_averaged_velocity(double x, double t) const;

private:
  double a_, h_, g_, x0_, t0_, kappa_, c_;
};

/// Su & Mirie (1980) third-order maximum run-up on a vertical wall, R/h = 2e + e^2/2 + 3e^3/4 with
/// e = A/h (scheme.md 6; linear theory gives R = 2A).
double su_mirie_runup_ratio(double eps);
/// The same run-up R (m) for amplitude A and depth h.
double su_mirie_runup(double amplitude, double h);

/// Paddle position, velocity and acceleration at one time.
struct PistonState {
  double position;
  double velocity;
  double acceleration;
};

/// Goring's (1978) piston law for one solitary wave (scheme.md 6): dX/dt = c eta(X,t)/(h +
/// eta(X,t)) integrates exactly to the implicit equation
///   X(t) = (A / (kappa h)) tanh(kappa (c t' - X)) + S/2,  t' = t - T/2,
/// stroke S = 2A/(kappa h) = sqrt(16 A h / 3), duration T = 2 (3.80 + A/h) / (kappa c). The
/// generated wave has its crest at x = 0 at t = T/2 (its crest meets the moving paddle, at X = S/2,
/// at t = T/2 + S/(2c), which is when the paddle velocity peaks at c A / (h + A)).
/// The law holds for every t; over [0, T] it runs from X(0) <= S e^{-2(3.8 + A/h)} to
/// S - X(T) <= S e^{-2(3.8 - A/h)} (from 1 + tanh(-y) <= 2 e^{-2y}); a caller starting at rest at
/// t = 0 sees a velocity of relative size ~4 e^{-2(3.8 + A/h)} there.
class GoringPiston {
public:
  GoringPiston(double amplitude, double h, double g = kStandardGravity);

  double stroke() const { return stroke_; }
  double duration() const { return duration_; }
  /// The wave this paddle follows (crest at x = 0 at t = T/2).
  const SolitaryWave& wave() const { return wave_; }

  /// X(t): safeguarded Newton on the implicit equation (never integrates v dt), to round-off.
  double position(double t) const;
  /// dX/dt = c eta(X,t) / (h + eta(X,t)) at X = position(t).
  double velocity(double t) const;
  /// d2X/dt2 = c h (d eta/dt) / (h + eta)^2, d eta/dt taken along the paddle path (exact).
  double acceleration(double t) const;
  PistonState state(double t) const;

private:
  double a_, h_, stroke_, duration_;
  SolitaryWave wave_;
};

/// Several solitary waves focused into one (scheme.md 6). Wave n (height A_n, celerity c_n) has its
/// crest at x = 0 at the emission time t_n = t_f - x_f / c_n, so all crests would reach x_f
/// together at t_f if they did not interact. The paddle follows the Goring law applied to the
/// summed elevation, with the summed mass flux of the individual waves:
///   dX/dt = q(X,t) / (h + eta_sum(X,t)),  q = sum_n c_n eta_n,  eta_sum = sum_n eta_n,
/// i.e. c(X,t) = q / eta_sum, the elevation-weighted celerity. With one wave this is exactly
/// Goring's law (c = sqrt(g(h+A)) constant, not sqrt(g(h+eta)), which would not reproduce it).
/// No closed form: RK4 with a fixed step dt = 1 / (steps_per_time_scale * max_n kappa_n c_n) over
/// [start_time, end_time], stored at every step with the exact dX/dt, and read back by cubic
/// Hermite interpolation (global error O(dt^4); ~1e-10 S at the default, see
/// tests/test_solitary.cpp). Start value X(start_time) = sum_n of each wave's own Goring
/// X_n(start_time) (<= e^{-7.6} S_n each), so one wave reproduces GoringPiston exactly. Before
/// start_time the paddle holds X(start) at rest, after end_time it holds X(end) at rest.
class FocusedSolitaryPiston {
public:
  /// Throws std::invalid_argument on empty or non-positive heights, h <= 0, x_focus < 0 or
  /// steps_per_time_scale < 4.
  FocusedSolitaryPiston(std::vector<double> amplitudes, double h, double x_focus, double t_focus,
                        double g = kStandardGravity, int steps_per_time_scale = 64);

  const std::vector<SolitaryWave>& waves() const { return waves_; }
  std::vector<double> emission_times() const;
  double start_time() const { return t_begin_; }
  double end_time() const { return t_end_; }
  double time_step() const { return dt_; }
  std::size_t table_size() const { return x_.size(); }
  /// Net paddle travel X(end) - X(start) (close to sum_n S_n).
  double stroke() const { return x_.back() - x_.front(); }

  /// Summed elevation eta_sum(x, t) and summed mass flux q(x, t) = sum_n c_n eta_n.
  double eta(double x, double t) const;
  double flux(double x, double t) const;
  /// The paddle law dX/dt = q(X,t)/(h + eta_sum(X,t)) at any (X, t).
  double law(double x, double t) const;

  double position(double t) const;
  double velocity(double t) const;     ///< law(position(t), t) inside the table, 0 outside
  double acceleration(double t) const; ///< exact time derivative of the law along the path
  PistonState state(double t) const;

private:
  std::vector<SolitaryWave> waves_;
  double h_, t_begin_ = 0.0, t_end_ = 0.0, dt_ = 0.0;
  std::vector<double> x_, v_; // table at t_begin + j dt
};

} // namespace houle::waves
