#pragma once
// The low-pass filter of a probe's series (docs/wall-forces.md, "Pressure probes"): a causal
// moving average over a window T, the mean of the samples at times t - T < t_k <= t. For N
// samples a spacing dt apart (T = N dt) its response to a sine of frequency f is
//   H(f) = exp(-i pi f (N - 1) dt) sin(pi f N dt) / (N sin(pi f dt)),
// a pure delay of (N - 1) dt / 2 (about T/2) times a real gain that falls to 1/sqrt(2) (-3 dB)
// at f_c; for large N, f_c = 0.4429 / T (sin(x)/x = 1/sqrt(2) at x = 1.3916): 443 Hz for the
// 1 ms window of wave-impact experiments. It keeps the mean exactly (a constant passes
// unchanged) and first zeroes 1/T. Before the first T of the series it averages the samples
// there are.
#include <cmath>
#include <cstddef>
#include <deque>
#include <numbers>

namespace houle {

class MovingAverage {
public:
  explicit MovingAverage(double window) : window_(window) {}

  /// Adds the sample (t, v), t increasing, and returns the mean over the window ending at t.
  /// The sum runs over the window's samples in time order, every time: the same value from the
  /// same samples, whatever came before them (a restart refills the window from the series).
  double add(double t, double v) {
    samples_.push_back({t, v});
    // t_k > t - T, with a margin of 1e-9 T so that a sample exactly T back is left out.
    while (!samples_.empty() && samples_.front().t <= t - window_ * (1.0 - 1e-9))
      samples_.pop_front();
    double sum = 0.0;
    for (const Sample& s : samples_)
      sum += s.v;
    return sum / static_cast<double>(samples_.size());
  }
  double window() const { return window_; }
  std::size_t size() const { return samples_.size(); }

  /// |H(f)| of N samples dt apart.
  static double gain(double f, std::size_t n, double dt) {
    const double x = std::numbers::pi * f * dt;
    if (x == 0.0) return 1.0;
    return std::abs(std::sin(static_cast<double>(n) * x) / (static_cast<double>(n) * std::sin(x)));
  }
  /// The -3 dB frequency f_c, |H(f_c)| = 1/sqrt(2), of N >= 2 samples dt apart (Hz): the root
  /// below the first zero 1/(N dt), by bisection.
  static double cutoff(std::size_t n, double dt) {
    double lo = 0.0, hi = 1.0 / (static_cast<double>(n) * dt);
    for (int k = 0; k < 200; ++k) {
      const double mid = 0.5 * (lo + hi);
      (gain(mid, n, dt) > std::numbers::sqrt2 / 2.0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }

private:
  struct Sample {
    double t, v;
  };
  double window_;
  std::deque<Sample> samples_;
};

} // namespace houle
