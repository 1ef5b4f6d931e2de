#pragma once
// When a series (probes, gauges, diagnostics, wall forces) is sampled, and how its value at an
// instant between two time steps is found (docs/running.md, "Sampling between time steps").
//
// A series is sampled at t = k x interval, k = 0, 1, 2, ... In the interpolated mode (the
// default) the time steps do not land on those instants: the series' values are taken at the two
// ends t_a, t_b of the step that contains an instant t_k, and the value written is
//   v(t_k) = v(t_a) + (t_k - t_a) / (t_b - t_a) (v(t_b) - v(t_a)),
// whose error is at most (t_b - t_a)^2 / 8 max |v''| over the step. In the exact mode every
// step that would pass an instant is shortened to end on it, and the value is the one at t_k.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

namespace houle {

/// A periodic event (output, sampling) at t = k * interval, k = 0, 1, 2, ...
struct Schedule {
  double interval;
  std::uint64_t next = 0; ///< index of the next instant due
  /// The instant k x interval, as the decimal it stands for: the product rounded to 15
  /// significant digits (k x 0.001 is 0.23900000000000002 at k = 239; the series print 0.239).
  double next_time() const {
    const double t = static_cast<double>(next) * interval;
    return std::strtod(fmt::format("{:.15g}", t).c_str(), nullptr);
  }
  /// The time within which an instant counts as reached (round-off of a step landing on it).
  double tolerance() const { return 1e-9 * interval; }
  bool due(double t) const { return t >= next_time() - tolerance(); }
};

/// How the rows of a series are placed in time: interpolated between the steps' ends, or at
/// instants the steps land on (output.sampling).
enum class Sampling { interpolated, exact };

inline Sampling parse_sampling(const std::string& name) {
  return name == "exact" ? Sampling::exact : Sampling::interpolated;
}

/// One series' schedule and, in the interpolated mode, the values at the start of the step in
/// progress when an instant lies inside it.
class SeriesSampler {
public:
  SeriesSampler(double interval, Sampling mode) : schedule_{interval}, mode_(mode) {}

  Schedule& schedule() { return schedule_; }
  const Schedule& schedule() const { return schedule_; }
  Sampling mode() const { return mode_; }

  /// Columns of the values copied from the later end of the step instead of interpolated (a
  /// step count, the step's length: a row between two ends belongs to the step that ends later).
  void hold_from_later_end(std::vector<std::size_t> columns) { held_ = std::move(columns); }

  /// Whether the series needs its values at time t, the start of a step of length dt (dt = 0:
  /// the state at t is not stepped from, as at the end of the run or before a checkpoint).
  bool needs(double t, double dt) const {
    if (schedule_.due(t)) return true;
    if (mode_ == Sampling::exact) return false;
    return pending_ || (dt > 0.0 && schedule_.next_time() <= t + dt + schedule_.tolerance());
  }

  /// Takes the series' values at time t (a step of length dt starts there) and calls
  /// emit(time, values) for every instant reached: in the exact mode the one due at t (written at
  /// t); in the interpolated mode every instant up to t, between the held values and these, and
  /// the values are held when the next instant lies inside the coming step.
  template <class Emit> void take(double t, double dt, std::vector<double> values, Emit&& emit) {
    if (mode_ == Sampling::exact) {
      if (schedule_.due(t)) {
        emit(t, values);
        ++schedule_.next;
      }
      return;
    }
    const double tol = schedule_.tolerance();
    for (double tk = schedule_.next_time(); tk <= t + tol; tk = schedule_.next_time()) {
      // An instant on t, or one no held values reach (none is, but a late row beats none).
      if (tk >= t - tol || !pending_ || !(t > held_time_)) {
        emit(tk, values);
      } else {
        const double w = (tk - held_time_) / (t - held_time_);
        row_.resize(values.size());
        for (std::size_t c = 0; c < values.size(); ++c)
          row_[c] = held_values_[c] + w * (values[c] - held_values_[c]);
        for (std::size_t c : held_)
          if (c < values.size()) row_[c] = values[c];
        emit(tk, row_);
      }
      ++schedule_.next;
    }
    pending_ = dt > 0.0 && schedule_.next_time() <= t + dt + tol;
    if (pending_) {
      held_time_ = t;
      held_values_ = std::move(values);
    }
  }

  /// Whether values are held for an instant inside the step in progress.
  bool pending() const { return pending_; }
  /// The time of the held values.
  double held_time() const { return held_time_; }
  /// Forgets the held values (the state went back to their time: nothing between is to be
  /// written).
  void drop_pending() { pending_ = false; }

private:
  Schedule schedule_;
  Sampling mode_;
  std::vector<std::size_t> held_;
  bool pending_ = false;
  double held_time_ = 0.0;
  std::vector<double> held_values_, row_;
};

} // namespace houle
