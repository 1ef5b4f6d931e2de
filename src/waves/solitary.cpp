#include "waves/solitary.hpp"

#include "waves/sech2.hpp"
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace houle::waves {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
// Half-duration constant of Goring's paddle motion, T = 2 (3.80 + A/h) / (kappa c) (scheme.md 6).
constexpr double kGoringTail = 3.80;

// Logistic form of (1 + tanh y) / 2 = 1 / (1 + e^{-2y}): keeps full relative precision in the far
// tail, where 1 + tanh y cancels to 0 for y < -19.
double half_one_plus_tanh(double y) {
  return 1.0 / (1.0 + std::exp(-2.0 * y));
}

} // namespace

// ---------------------------------------------------------------------------------------------
SolitaryWave::SolitaryWave(double amplitude, double h, double g, double x0, double t0)
    : a_(amplitude), h_(h), g_(g), x0_(x0), t0_(t0) {
  if (!(a_ > 0.0) || !std::isfinite(a_)) throw std::invalid_argument("waves: A must be > 0");
  if (!(h_ > 0.0) || !std::isfinite(h_)) throw std::invalid_argument("waves: h must be > 0");
  if (!(g_ > 0.0)) throw std::invalid_argument("waves: g must be > 0");
  kappa_ = std::sqrt(3.0 * a_ / (4.0 * h_ * h_ * h_)); // scheme.md 6
  c_ = std::sqrt(g_ * (h_ + a_));
}

double SolitaryWave::eta(double x, double t) const {
  return a_ * sech2(xi(x, t));
}

double SolitaryWave::depth_averaged_velocity(double x, double t) const {
  const double e = eta(x, t);
  return c_ * e / (h_ + e);
}

double su_mirie_runup_ratio(double eps) {
  if (!(eps >= 0.0)) throw std::invalid_argument("waves: A/h must be non-negative");
  return eps * (2.0 + eps * (0.5 + 0.75 * eps)); // Su & Mirie 1980, scheme.md 6
}

double su_mirie_runup(double amplitude, double h) {
  if (!(h > 0.0)) throw std::invalid_argument("waves: h must be > 0");
  return h * su_mirie_runup_ratio(amplitude / h);
}

// ---------------------------------------------------------------------------------------------
GoringPiston::GoringPiston(double amplitude, double h, double g)
    : a_(amplitude), h_(h), stroke_(0.0), duration_(0.0), wave_(amplitude, h, g) {
  const double k = wave_.kappa();
  const double c = wave_.celerity();
  stroke_ = 2.0 * a_ / (k * h_); // = sqrt(16 A h / 3)
  duration_ = 2.0 * (kGoringTail + a_ / h_) / (k * c);
  wave_ = SolitaryWave(a_, h_, g, 0.0, 0.5 * duration_);
}

double GoringPiston::position(double t) const {
  // Implicit law X = S/2 (1 + tanh(kappa (c t' - X))), t' = t - T/2 (scheme.md 6), written as
  // G(X) = X - S sigma(kappa (c t' - X)) = 0 with sigma(y) = (1 + tanh y)/2. G(0) <= 0 <= G(S) and
  // G' = 1 + (A/h) sech^2 in [1, 1 + A/h], so the root is unique in [0, S] and Newton, kept inside
  // the bracket, converges quadratically.
  const double k = wave_.kappa();
  const double ct = wave_.celerity() * (t - 0.5 * duration_);
  const double s = stroke_;
  double lo = 0.0, hi = s;
  double x = s * half_one_plus_tanh(k * (ct - 0.5 * s)); // the solution with X frozen at S/2
  for (int it = 0; it < 100; ++it) {
    const double y = k * (ct - x);
    const double gx = x - s * half_one_plus_tanh(y);
    if (gx < 0.0)
      lo = x;
    else
      hi = x;
    double xn = x - gx / (1.0 + (a_ / h_) * sech2(y));
    if (!(xn >= lo && xn <= hi)) xn = 0.5 * (lo + hi);
    const double dx = std::abs(xn - x);
    x = xn;
    if (dx <= 2.0 * kEps * x || dx < std::numeric_limits<double>::min()) break;
  }
  return x;
}

double GoringPiston::velocity(double t) const {
  return wave_.depth_averaged_velocity(position(t), t);
}

double GoringPiston::acceleration(double t) const {
  return state(t).acceleration;
}

PistonState GoringPiston::state(double t) const {
  const double x = position(t);
  const double c = wave_.celerity();
  const double xi = wave_.xi(x, t);
  const double e = a_ * sech2(xi);
  const double v = c * e / (h_ + e);
  // d eta/dt along X(t): eta = A sech^2 xi, d xi/dt = kappa (dX/dt - c).
  const double deta = -2.0 * e * std::tanh(xi) * wave_.kappa() * (v - c);
  const double hp = h_ + e;
  return {x, v, c * h_ * deta / (hp * hp)};
}

// ---------------------------------------------------------------------------------------------
FocusedSolitaryPiston::FocusedSolitaryPiston(std::vector<double> amplitudes, double h,
                                             double x_focus, double t_focus, double g,
                                             int steps_per_time_scale)
    : h_(h) {
  if (amplitudes.empty()) throw std::invalid_argument("waves: no solitary wave heights given");
  if (!(x_focus >= 0.0) || !std::isfinite(x_focus))
    throw std::invalid_argument("waves: focus distance must be >= 0");
  if (steps_per_time_scale < 4) throw std::invalid_argument("waves: steps_per_time_scale < 4");
  double rate = 0.0, c_min = std::numeric_limits<double>::infinity(), stroke_sum = 0.0;
  double x0 = 0.0;
  t_begin_ = std::numeric_limits<double>::infinity();
  t_end_ = -std::numeric_limits<double>::infinity();
  std::vector<GoringPiston> singles;
  for (const double a : amplitudes) {
    const GoringPiston single(a, h, g); // validates a, h, g
    const double c = single.wave().celerity();
    const double t_n = t_focus - x_focus / c; // scheme.md 6
    const double half = 0.5 * single.duration();
    waves_.emplace_back(a, h, g, 0.0, t_n);
    singles.push_back(single);
    t_begin_ = std::min(t_begin_, t_n - half);
    t_end_ = std::max(t_end_, t_n + half);
    rate = std::max(rate, single.wave().kappa() * c);
    c_min = std::min(c_min, c);
    stroke_sum += single.stroke();
  }
  // The crests meet the displaced paddle later than x = 0: leave the slowest one time to pass.
  t_end_ += stroke_sum / c_min;
  for (std::size_t n = 0; n < waves_.size(); ++n)
    x0 += singles[n].position(t_begin_ - waves_[n].crest_time() + 0.5 * singles[n].duration());

  const double dt_max = 1.0 / (rate * steps_per_time_scale);
  const auto steps = static_cast<std::size_t>(std::ceil((t_end_ - t_begin_) / dt_max));
  dt_ = (t_end_ - t_begin_) / static_cast<double>(steps);
  x_.resize(steps + 1);
  v_.resize(steps + 1);
  x_[0] = x0;
  v_[0] = law(x0, t_begin_);
  // Classical RK4 on dX/dt = law(X, t); the time nodes are t_begin + j dt, not accumulated.
  for (std::size_t j = 0; j < steps; ++j) {
    const double t = t_begin_ + dt_ * static_cast<double>(j);
    const double x = x_[j];
    const double k1 = v_[j];
    const double k2 = law(x + 0.5 * dt_ * k1, t + 0.5 * dt_);
    const double k3 = law(x + 0.5 * dt_ * k2, t + 0.5 * dt_);
    const double k4 = law(x + dt_ * k3, t + dt_);
    x_[j + 1] = x + dt_ / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    v_[j + 1] = law(x_[j + 1], t_begin_ + dt_ * static_cast<double>(j + 1));
  }
}

std::vector<double> FocusedSolitaryPiston::emission_times() const {
  std::vector<double> t;
  for (const auto& w : waves_)
    t.push_back(w.crest_time());
  return t;
}

double FocusedSolitaryPiston::eta(double x, double t) const {
  double e = 0.0;
  for (const auto& w : waves_)
    e += w.eta(x, t);
  return e;
}

double FocusedSolitaryPiston::flux(double x, double t) const {
  double q = 0.0;
  for (const auto& w : waves_)
    q += w.celerity() * w.eta(x, t);
  return q;
}

double FocusedSolitaryPiston::law(double x, double t) const {
  return flux(x, t) / (h_ + eta(x, t));
}

double FocusedSolitaryPiston::position(double t) const {
  if (!(t >= t_begin_)) return x_.front();
  if (!(t <= t_end_)) return x_.back();
  const double s = (t - t_begin_) / dt_;
  const auto j = std::min(static_cast<std::size_t>(s), x_.size() - 2);
  const double u = s - static_cast<double>(j);
  // Cubic Hermite on [t_j, t_j+1] with the exact slopes v_j = law(X_j, t_j).
  const double u2 = u * u, u3 = u2 * u;
  const double h00 = 2.0 * u3 - 3.0 * u2 + 1.0, h10 = u3 - 2.0 * u2 + u;
  const double h01 = -2.0 * u3 + 3.0 * u2, h11 = u3 - u2;
  return h00 * x_[j] + h10 * dt_ * v_[j] + h01 * x_[j + 1] + h11 * dt_ * v_[j + 1];
}

double FocusedSolitaryPiston::velocity(double t) const {
  if (!(t >= t_begin_ && t <= t_end_)) return 0.0;
  return law(position(t), t);
}

double FocusedSolitaryPiston::acceleration(double t) const {
  return state(t).acceleration;
}

PistonState FocusedSolitaryPiston::state(double t) const {
  const double x = position(t);
  if (!(t >= t_begin_ && t <= t_end_)) return {x, 0.0, 0.0};
  double e = 0.0, q = 0.0;
  for (const auto& w : waves_) {
    const double en = w.eta(x, t);
    e += en;
    q += w.celerity() * en;
  }
  const double v = q / (h_ + e);
  // d/dt of q / (h + eta) along the path; d eta_n/dt = -2 eta_n tanh(xi_n) kappa_n (v - c_n).
  double de = 0.0, dq = 0.0;
  for (const auto& w : waves_) {
    const double xi = w.xi(x, t);
    const double den = -2.0 * w.eta(x, t) * std::tanh(xi) * w.kappa() * (v - w.celerity());
    de += den;
    dq += w.celerity() * den;
  }
  return {x, v, (dq - v * de) / (h_ + e)};
}

} // namespace houle::waves
