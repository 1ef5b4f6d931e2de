#include "waves/time_series_motion.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <system_error>

namespace houle::waves {

namespace {

std::string at(const std::string& name, std::size_t line) {
  return name + ":" + std::to_string(line) + ": ";
}

/// Fields of a line split at commas, tabs and blanks (empty fields between two commas kept, so
/// that "1,,2" is reported as malformed).
std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool in_field = false, after_comma = false;
  for (const char c : line) {
    if (c == ',') {
      if (!in_field && after_comma) out.emplace_back(); // ",,"
      if (in_field) out.push_back(cur);
      cur.clear();
      in_field = false;
      after_comma = true;
    } else if (c == ' ' || c == '\t' || c == '\r') {
      if (in_field) {
        out.push_back(cur);
        cur.clear();
        in_field = false;
        after_comma = false;
      }
    } else {
      cur += c;
      in_field = true;
    }
  }
  if (in_field) out.push_back(cur);
  return out;
}

bool to_number(const std::string& s, double& v) {
  if (s.empty()) return false;
  const char* b = s.c_str();
  char* e = nullptr;
  errno = 0;
  v = std::strtod(b, &e);
  return e == b + s.size();
}

} // namespace

TimeSeries parse_time_series(const std::string& text, const std::string& name) {
  TimeSeries out;
  std::istringstream in(text);
  std::string raw;
  std::size_t line = 0;
  bool first_content = true;
  std::vector<std::size_t> lines;
  std::string previous; // the previous time as written
  while (std::getline(in, raw)) {
    ++line;
    if (const auto hash = raw.find('#'); hash != std::string::npos) raw.erase(hash);
    const auto fields = split_fields(raw);
    if (fields.empty()) continue;
    double t = 0.0, s = 0.0;
    const bool numeric = fields.size() == 2 && to_number(fields[0], t) && to_number(fields[1], s);
    if (!numeric) {
      const bool header = first_content && std::none_of(fields.begin(), fields.end(), [](auto& f) {
                            double v;
                            return to_number(f, v);
                          });
      first_content = false;
      if (header) continue;
      throw TimeSeriesError(at(name, line) + "expected two numbers 'time, displacement' (s, m), "
                                             "got '" + raw + "'");
    }
    first_content = false;
    if (!std::isfinite(t) || !std::isfinite(s))
      throw TimeSeriesError(at(name, line) + "values must be finite, got '" + raw + "'");
    if (!out.time.empty() && !(t > out.time.back())) {
      throw TimeSeriesError(at(name, line) + "times must increase strictly: t = " + fields[0] +
                            " s follows t = " + previous + " s (line " +
                            std::to_string(lines.back()) + ")");
    }
    out.time.push_back(t);
    out.value.push_back(s);
    lines.push_back(line);
    previous = fields[0];
  }
  if (out.time.size() < 2) {
    throw TimeSeriesError(name + ": needs at least 2 rows 'time, displacement', found " +
                          std::to_string(out.time.size()));
  }
  return out;
}

TimeSeries read_time_series(const std::filesystem::path& path, const std::string& name) {
  const std::string label = name.empty() ? path.string() : name;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw TimeSeriesError(label + ": no such file (looked for " + path.string() + ")");
  if (std::filesystem::is_directory(path, ec))
    throw TimeSeriesError(label + ": is a directory, not a time-series file");
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw TimeSeriesError(label + ": cannot open: " +
                          std::error_code(errno, std::generic_category()).message());
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw TimeSeriesError(label + ": read error");
  return parse_time_series(text.str(), label);
}

TimeSeriesMotion::TimeSeriesMotion(TimeSeries series) : s_(std::move(series)) {
  const auto& t = s_.time;
  const auto& v = s_.value;
  if (t.size() != v.size()) throw TimeSeriesError("time series: time and value sizes differ");
  if (t.size() < 2) throw TimeSeriesError("time series: needs at least 2 samples");
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i]) || !std::isfinite(v[i]))
      throw TimeSeriesError("time series: values must be finite");
    if (i > 0 && !(t[i] > t[i - 1]))
      throw TimeSeriesError("time series: times must increase strictly (sample " +
                            std::to_string(i) + ")");
  }
  const std::size_t n = t.size();
  m_.assign(n, 0.0);
  if (n == 2) {
    m_[0] = m_[1] = (v[1] - v[0]) / (t[1] - t[0]);
    return;
  }
  // Slope at t_i of the parabola through samples i-1, i, i+1 (Bessel); at the ends, the slope of
  // the parabola through the first (last) three samples at its end point.
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
    const double d0 = (v[i] - v[i - 1]) / h0, d1 = (v[i + 1] - v[i]) / h1;
    m_[i] = (h1 * d0 + h0 * d1) / (h0 + h1);
  }
  {
    const double h0 = t[1] - t[0], h1 = t[2] - t[1];
    const double d0 = (v[1] - v[0]) / h0, d1 = (v[2] - v[1]) / h1;
    m_[0] = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
  }
  {
    const double h0 = t[n - 2] - t[n - 3], h1 = t[n - 1] - t[n - 2];
    const double d0 = (v[n - 2] - v[n - 3]) / h0, d1 = (v[n - 1] - v[n - 2]) / h1;
    m_[n - 1] = ((2.0 * h1 + h0) * d1 - h1 * d0) / (h0 + h1);
  }
}

TimeSeriesMotion::Local TimeSeriesMotion::locate(double t) const {
  const auto& ts = s_.time;
  const auto it = std::upper_bound(ts.begin(), ts.end(), t);
  std::size_t j = static_cast<std::size_t>(it - ts.begin());
  j = std::clamp<std::size_t>(j, 1, ts.size() - 1) - 1;
  const double h = ts[j + 1] - ts[j];
  return {j, (t - ts[j]) / h, h};
}

double TimeSeriesMotion::position(double t) const {
  if (!(t > s_.time.front())) return s_.value.front();
  if (!(t < s_.time.back())) return s_.value.back();
  const auto [j, u, h] = locate(t);
  const double u2 = u * u, u3 = u2 * u;
  return (2.0 * u3 - 3.0 * u2 + 1.0) * s_.value[j] + (u3 - 2.0 * u2 + u) * h * m_[j] +
         (-2.0 * u3 + 3.0 * u2) * s_.value[j + 1] + (u3 - u2) * h * m_[j + 1];
}

double TimeSeriesMotion::velocity(double t) const {
  if (!(t > s_.time.front()) || !(t < s_.time.back())) return 0.0;
  const auto [j, u, h] = locate(t);
  const double u2 = u * u;
  return (6.0 * u2 - 6.0 * u) * (s_.value[j] - s_.value[j + 1]) / h +
         (3.0 * u2 - 4.0 * u + 1.0) * m_[j] + (3.0 * u2 - 2.0 * u) * m_[j + 1];
}

double TimeSeriesMotion::acceleration(double t) const {
  if (!(t > s_.time.front()) || !(t < s_.time.back())) return 0.0;
  const auto [j, u, h] = locate(t);
  return (12.0 * u - 6.0) * (s_.value[j] - s_.value[j + 1]) / (h * h) +
         ((6.0 * u - 4.0) * m_[j] + (6.0 * u - 2.0) * m_[j + 1]) / h;
}

} // namespace houle::waves
