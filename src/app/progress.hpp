#pragma once
// Progress report of a run: a one-line bar on a terminal, a log line every few seconds otherwise.
#include <cstdio>
#include <fmt/format.h>
#include <string>

#include "sim/runner.hpp"

namespace houle::app {

class ProgressReporter {
public:
  explicit ProgressReporter(bool terminal) : terminal_(terminal) {}

  void operator()(const RunProgress& p) {
    const double interval = terminal_ ? 0.25 : 5.0;
    if (p.wall_seconds - last_ < interval && p.time < p.t_end) return;
    last_ = p.wall_seconds;
    const double frac = p.t_end > 0 ? p.time / p.t_end : 1.0;
    const double steps_per_s = p.wall_seconds > 0 ? static_cast<double>(p.steps) / p.wall_seconds : 0;
    const double mpairs = p.wall_seconds > 0 ? 1e-6 * static_cast<double>(p.pair_interactions) / p.wall_seconds : 0;
    // The rate since the first report: the first step (the first neighbour search, the memory
    // of every buffer) is several times slower than the others and would inflate the estimate.
    if (first_wall_ < 0) {
      first_wall_ = p.wall_seconds;
      first_frac_ = frac;
    }
    const double done = frac - first_frac_;
    const bool known = done > 0 && p.wall_seconds > first_wall_;
    const double eta = known ? (p.wall_seconds - first_wall_) * (1.0 - frac) / done : 0.0;
    const std::string eta_text = known ? format_seconds(eta) : std::string("-");
    if (terminal_) {
      constexpr int kWidth = 30;
      const int filled = static_cast<int>(frac * kWidth);
      std::string bar(static_cast<std::size_t>(filled), '#');
      bar.resize(kWidth, '.');
      fmt::print(stderr, "\r[{}] {:5.1f}%  t = {:.4f} s  {:.0f} steps/s  {:.1f} Mpairs/s  ETA {}   ",
                 bar, 100 * frac, p.time, steps_per_s, mpairs, eta_text);
      if (p.time >= p.t_end) fmt::print(stderr, "\n");
    } else {
      fmt::print(stderr, "t = {:.4f} / {:.4f} s ({:.1f}%), step {}, {:.0f} steps/s, {:.1f} Mpairs/s, ETA {}\n",
                 p.time, p.t_end, 100 * frac, p.steps, steps_per_s, mpairs, eta_text);
    }
    std::fflush(stderr);
  }

  static std::string format_seconds(double s) {
    if (s < 60) return fmt::format("{:.0f} s", s);
    if (s < 3600) return fmt::format("{:.0f} min {:02.0f} s", std::floor(s / 60), std::fmod(s, 60));
    return fmt::format("{:.0f} h {:02.0f} min", std::floor(s / 3600), std::fmod(s, 3600) / 60);
  }

private:
  bool terminal_;
  double last_ = -1e300;
  double first_wall_ = -1.0, first_frac_ = 0.0; ///< at the first report
};

} // namespace houle::app
