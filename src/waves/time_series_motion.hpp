#pragma once
// A wall motion read from a measured or precomputed paddle signal: two columns `time,
// displacement` (s, m), interpolated by a cubic Hermite spline whose knot slopes are those of the
// parabola through each point and its two neighbours (Bessel's slopes, the non-uniform form of
// Catmull-Rom; one-sided parabolas at the ends, the chord when there are only two rows). The
// interpolant passes through every sample, reproduces quadratics exactly, and its velocity and
// acceleration are its exact first and second derivatives (the acceleration is piecewise linear,
// continuous inside each interval). Before the first sample and after the last the paddle is held
// at rest at the first / last displacement.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "boundary/wall_motion.hpp"

namespace houle::waves {

/// A time series that cannot be read or is not valid; the message starts with "file:line:" where
/// the line is known.
class TimeSeriesError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

struct TimeSeries {
  std::vector<double> time;
  std::vector<double> value;
};

/// Parses the text of a two-column file: one `time, displacement` pair per line, separated by a
/// comma and/or blanks; '#' starts a comment; blank lines are skipped; the first non-comment line
/// may be a header of non-numeric words (e.g. `time,displacement`). Requires at least 2 rows,
/// finite values and strictly increasing times. `name` is used in messages.
TimeSeries parse_time_series(const std::string& text, const std::string& name);
/// Reads and parses a file; `name` (defaults to the path) is used in messages.
TimeSeries read_time_series(const std::filesystem::path& path, const std::string& name = {});

class TimeSeriesMotion final : public WallMotion {
public:
  /// Throws TimeSeriesError on fewer than 2 samples, mismatched sizes, non-finite values or
  /// non-increasing times.
  explicit TimeSeriesMotion(TimeSeries series);

  const TimeSeries& series() const { return s_; }
  const std::vector<double>& slopes() const { return m_; }

  double position(double t) const override;
  double velocity(double t) const override;
  double acceleration(double t) const override;

private:
  struct Local {
    std::size_t j;
    double u, h;
  };
  Local locate(double t) const;
  TimeSeries s_;
  std::vector<double> m_; ///< knot slopes (m/s)
};

} // namespace houle::waves
