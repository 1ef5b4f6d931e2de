#include "waves/solitary_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <numeric>
#include <stdexcept>
#include <toml++/toml.h>

#include "waves/sech2.hpp"
#include "waves/solitary.hpp"

namespace houle::waves {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double number_at(const toml::node* n, std::size_t i) {
  if (!n) return kNoValue;
  if (const auto* a = n->as_array()) {
    if (a->size() <= i) return kNoValue;
    return (*a)[i].value<double>().value_or(kNoValue);
  }
  return i == 0 ? n->value<double>().value_or(kNoValue) : kNoValue;
}

double last_number(const toml::node* n) {
  if (const auto* a = n ? n->as_array() : nullptr; a && !a->empty())
    return a->back().value<double>().value_or(kNoValue);
  return number_at(n, 0);
}

/// Mean of the finite samples of e in [t0, t1]; NaN if none.
double window_mean(const std::vector<double>& t, const std::vector<double>& e, double t0,
                   double t1) {
  double s = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t0 && t[i] <= t1 && std::isfinite(e[i])) {
      s += e[i];
      ++n;
    }
  return n ? s / static_cast<double>(n) : kNoValue;
}

nlohmann::ordered_json num(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

} // namespace

// ---------------------------------------------------------------------------------------------
Crest find_crest(const std::vector<double>& t, const std::vector<double>& eta, double level,
                 double t_begin, double t_end, double top_fraction) {
  Crest c;
  const std::size_t n = std::min(t.size(), eta.size());
  auto inside = [&](std::size_t i) {
    return t[i] >= t_begin && t[i] <= t_end && std::isfinite(eta[i]);
  };
  std::size_t imax = n;
  for (std::size_t i = 0; i < n; ++i)
    if (inside(i) && (imax == n || eta[i] > eta[imax])) imax = i;
  if (imax == n) return c;
  const double top = eta[imax] - level;
  // The hump: the contiguous samples around the maximum above top_fraction of it.
  std::size_t lo = imax, hi = imax;
  if (top > 0.0) {
    while (lo > 0 && inside(lo - 1) && eta[lo - 1] - level >= top_fraction * top)
      --lo;
    while (hi + 1 < n && inside(hi + 1) && eta[hi + 1] - level >= top_fraction * top)
      ++hi;
  }
  if (hi - lo < 2) { // too narrow for a least-squares parabola: the three samples around the top
    if (imax > 0 && inside(imax - 1)) lo = imax - 1;
    if (imax + 1 < n && inside(imax + 1)) hi = imax + 1;
  }
  c.time = t[imax];
  c.elevation = top;
  c.samples = 1;
  if (hi - lo < 2) return c;
  // Least squares e = a0 + a1 s + a2 s^2, s = (t - t_max) / span (scaled for conditioning).
  const double span = std::max(t[hi] - t[lo], 1e-300);
  double m[3][4] = {};
  for (std::size_t i = lo; i <= hi; ++i) {
    const double s = (t[i] - t[imax]) / span, e = eta[i] - level;
    const double p[3] = {1.0, s, s * s};
    for (int r = 0; r < 3; ++r) {
      for (int k = 0; k < 3; ++k)
        m[r][k] += p[r] * p[k];
      m[r][3] += p[r] * e;
    }
  }
  for (int col = 0; col < 3; ++col) { // Gauss-Jordan with partial pivoting
    int piv = col;
    for (int r = col + 1; r < 3; ++r)
      if (std::abs(m[r][col]) > std::abs(m[piv][col])) piv = r;
    if (std::abs(m[piv][col]) < 1e-300) return c;
    for (int k = 0; k < 4; ++k)
      std::swap(m[col][k], m[piv][k]);
    for (int r = 0; r < 3; ++r) {
      if (r == col) continue;
      const double f = m[r][col] / m[col][col];
      for (int k = 0; k < 4; ++k)
        m[r][k] -= f * m[col][k];
    }
  }
  const double a0 = m[0][3] / m[0][0], a1 = m[1][3] / m[1][1], a2 = m[2][3] / m[2][2];
  if (!(a2 < 0.0)) return c;
  const double s_star = -a1 / (2.0 * a2);
  const double s_lo = (t[lo] - t[imax]) / span, s_hi = (t[hi] - t[imax]) / span;
  if (!(s_star >= s_lo && s_star <= s_hi)) return c;
  c.time = t[imax] + s_star * span;
  c.elevation = a0 + s_star * (a1 + a2 * s_star);
  c.samples = hi - lo + 1;
  return c;
}

double crest_profile_rms(const std::vector<double>& t, const std::vector<double>& eta, double level,
                         double amplitude, double kappa, double celerity, double t_crest,
                         double xi_max) {
  double s = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < std::min(t.size(), eta.size()); ++i) {
    const double xi = kappa * celerity * (t[i] - t_crest); // = kappa (c t_crest - ...) at fixed x
    if (std::abs(xi) > xi_max) continue;
    // A gauge that reads no water (NaN) where the theory has a crest counts as the whole crest.
    const double e = std::isfinite(eta[i]) ? eta[i] - level : 0.0;
    const double d = e - amplitude * sech2(xi);
    s += d * d;
    ++n;
  }
  return n ? std::sqrt(s / static_cast<double>(n)) / amplitude : kNoValue;
}

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  LineFit f;
  const std::size_t n = std::min(x.size(), y.size());
  f.points = n;
  if (n < 2) return f;
  const double mx = std::accumulate(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(n), 0.0) /
                    static_cast<double>(n);
  const double my = std::accumulate(y.begin(), y.begin() + static_cast<std::ptrdiff_t>(n), 0.0) /
                    static_cast<double>(n);
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  if (!(sxx > 0.0)) return f;
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  if (n >= 3) {
    double ss = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double r = y[i] - f.intercept - f.slope * x[i];
      ss += r * r;
    }
    f.slope_stderr = std::sqrt(ss / static_cast<double>(n - 2) / sxx);
  }
  return f;
}

// ---------------------------------------------------------------------------------------------
SolitaryAnalysis analyze_solitary(const GaugeRecord& rec, const SolitaryAnalysisOptions& opt) {
  if (!(opt.depth > 0.0) || !(opt.amplitude > 0.0))
    throw std::invalid_argument("analyze_solitary: depth and amplitude must be > 0");
  if (rec.x.size() != rec.names.size() || rec.eta.size() != rec.names.size())
    throw std::invalid_argument("analyze_solitary: one position and one column per gauge needed");
  SolitaryAnalysis a;
  a.options = opt;
  auto& o = a.options;
  const double h = o.depth, A = o.amplitude;
  if (!std::isfinite(o.x_begin)) o.x_begin = 5.0 * h;
  if (!std::isfinite(o.loss_distance)) o.loss_distance = 20.0 * h;
  const GoringPiston piston(A, h, o.gravity);
  a.kappa = piston.wave().kappa();
  a.celerity = piston.wave().celerity();
  a.emission_time = std::isfinite(o.emission_time) ? o.emission_time : 0.5 * piston.duration();
  const double k = a.kappa, c = a.celerity, kc = k * c;
  const double t_rec_end = rec.time.empty() ? 0.0 : rec.time.back();
  // A gauge must leave the reflected front off its crest region: see the header.
  const double wall_margin = (2.0 * o.crest_xi + o.front_xi) / (2.0 * k);

  std::vector<double> xs, tc, ac;
  for (std::size_t g = 0; g < rec.names.size(); ++g) {
    SolitaryGauge r;
    r.name = rec.names[g];
    r.x = rec.x[g];
    const auto& e = rec.eta[g];
    const double t_pred = a.emission_time + (r.x - o.paddle_x) / c;
    r.level = window_mean(rec.time, e, 0.0, t_pred - o.tail_xi / kc);
    if (!std::isfinite(r.level)) r.level = e.empty() ? kNoValue : e.front();
    const double back =
        std::isfinite(o.wall_x) ? (2.0 * (o.wall_x - r.x) - o.front_xi / k) / c : kInf;
    r.window_end = std::min(t_pred + back, t_rec_end);
    r.crest = find_crest(rec.time, e, r.level, 0.0, r.window_end, o.top_fraction);
    if (std::isfinite(r.crest.time)) {
      // The window follows the measured crest, not the prediction.
      r.window_end = std::min(r.crest.time + back, t_rec_end);
      r.amplitude_ratio = r.crest.elevation / A;
      r.profile_rms = crest_profile_rms(rec.time, e, r.level, A, k, c, r.crest.time, o.crest_xi);
      r.tail_t_begin = r.crest.time + o.tail_xi / kc;
      r.tail_t_end = r.window_end;
      double tmax = -kInf, tmin = kInf;
      for (std::size_t i = 0; i < rec.time.size(); ++i)
        if (rec.time[i] >= r.tail_t_begin && rec.time[i] <= r.tail_t_end && std::isfinite(e[i])) {
          tmax = std::max(tmax, e[i] - r.level);
          tmin = std::min(tmin, e[i] - r.level);
        }
      if (tmax > -kInf) {
        r.tail_max = tmax / A;
        r.tail_min = tmin / A;
      }
    }
    if (r.x - o.paddle_x < o.x_begin)
      r.note = fmt::format("closer than x_begin = {} m to the paddle", o.x_begin);
    else if (std::isfinite(o.wall_x) && o.wall_x - r.x < wall_margin)
      r.note = fmt::format("within {:.4g} m of the wall: the reflection reaches its crest region",
                           wall_margin);
    else if (!std::isfinite(r.crest.time))
      r.note = "no crest in the incident window";
    else if (r.crest.time + o.crest_xi / kc > r.window_end)
      r.note = "the record or the incident window ends inside the crest region";
    else if (r.crest.samples < 3)
      r.note = "fewer than 3 samples over the top of the crest";
    r.used = r.note.empty();
    if (r.used) {
      xs.push_back(r.x);
      tc.push_back(r.crest.time);
      ac.push_back(r.crest.elevation);
      a.profile_rms_max = std::isfinite(a.profile_rms_max)
                              ? std::max(a.profile_rms_max, r.profile_rms)
                              : r.profile_rms;
      if (std::isfinite(r.tail_max)) {
        a.tail_max = std::isfinite(a.tail_max) ? std::max(a.tail_max, r.tail_max) : r.tail_max;
        a.tail_min = std::isfinite(a.tail_min) ? std::min(a.tail_min, r.tail_min) : r.tail_min;
      }
    }
    a.gauges.push_back(r);
  }
  a.used_gauges = xs.size();
  if (!xs.empty()) {
    a.x_first = *std::min_element(xs.begin(), xs.end());
    a.x_last = *std::max_element(xs.begin(), xs.end());
    double s = 0.0;
    for (const auto& g : a.gauges)
      if (g.used) s += g.profile_rms;
    a.profile_rms_mean = s / static_cast<double>(xs.size());
    a.mean_amplitude = std::accumulate(ac.begin(), ac.end(), 0.0) / static_cast<double>(ac.size());
  }
  if (xs.size() >= 2) {
    a.arrival = fit_line(xs, tc);
    a.celerity_measured = 1.0 / a.arrival.slope;
    a.celerity_stderr = a.arrival.slope_stderr / (a.arrival.slope * a.arrival.slope);
    a.celerity_error = a.celerity_measured / c - 1.0;
    a.celerity_error_measured_a =
        a.celerity_measured / std::sqrt(o.gravity * (h + a.mean_amplitude)) - 1.0;
    a.amplitude_trend = fit_line(xs, ac);
    a.amplitude_first = a.amplitude_trend.intercept + a.amplitude_trend.slope * a.x_first;
    a.amplitude_loss = -a.amplitude_trend.slope * o.loss_distance / a.amplitude_first;
    if (std::isfinite(o.wall_x))
      a.amplitude_at_wall = a.amplitude_trend.intercept + a.amplitude_trend.slope * o.wall_x;
    if (a.x_last - a.x_first < o.loss_distance)
      a.warnings.push_back(fmt::format(
          "the used gauges span {:.4g} m, less than the loss distance {:.4g} m: the loss is "
          "extrapolated from the trend",
          a.x_last - a.x_first, o.loss_distance));
  } else {
    a.warnings.push_back("fewer than 2 used gauges: no celerity or amplitude trend");
  }

  // Run-up: the named gauge, else the gauge nearest to the wall (within 0.5 h of it).
  std::size_t wg = rec.names.size();
  if (!o.wall_gauge.empty()) {
    for (std::size_t g = 0; g < rec.names.size(); ++g)
      if (rec.names[g] == o.wall_gauge) wg = g;
    if (wg == rec.names.size())
      throw std::invalid_argument("analyze_solitary: no gauge named " + o.wall_gauge);
  } else if (std::isfinite(o.wall_x)) {
    double best = 0.5 * h;
    for (std::size_t g = 0; g < rec.names.size(); ++g)
      if (std::abs(rec.x[g] - o.wall_x) <= best) {
        best = std::abs(rec.x[g] - o.wall_x);
        wg = g;
      }
  }
  if (wg < rec.names.size()) {
    SolitaryRunup r;
    r.gauge = rec.names[wg];
    r.x = rec.x[wg];
    const auto& e = rec.eta[wg];
    const double level = a.gauges[wg].level;
    double best = -kInf;
    for (std::size_t i = 0; i < rec.time.size(); ++i)
      if (std::isfinite(e[i]) && e[i] - level > best) {
        best = e[i] - level;
        r.time = rec.time[i];
      }
    r.max_elevation = best;
    r.su_mirie = su_mirie_runup(A, h);
    if (std::isfinite(a.amplitude_at_wall) && a.amplitude_at_wall > 0.0)
      r.su_mirie_incident = su_mirie_runup(a.amplitude_at_wall, h);
    r.linear = 2.0 * A;
    if (std::isfinite(r.time) && r.time >= t_rec_end)
      a.warnings.push_back("the run-up is largest at the end of the record: run longer");
    a.runup = r;
  }
  return a;
}

// ---------------------------------------------------------------------------------------------
namespace {
/// Linear interpolation of the water level at time x, clamped to the ends; NaN (dry) reads -inf.
double level_at(const WaterLevel& w, double x) {
  const auto& t = w.time;
  const auto& v = w.level;
  if (t.empty()) return kInf;
  auto val = [&](std::size_t i) { return std::isfinite(v[i]) ? v[i] : -kInf; };
  if (x <= t.front()) return val(0);
  if (x >= t.back()) return val(t.size() - 1);
  const auto j = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), x) - t.begin());
  const double a = val(j - 1), b = val(j);
  if (!std::isfinite(a) || !std::isfinite(b)) return std::min(a, b);
  return a + (b - a) * (x - t[j - 1]) / (t[j] - t[j - 1]);
}
} // namespace

WallPressure wall_pressure_peaks(const GaugeRecord& probes, const std::vector<double>& z,
                                 double t_begin, double t_end, const WaterLevel& water) {
  if (water.time.size() != water.level.size())
    throw std::invalid_argument("wall_pressure_peaks: one water level per time needed");
  if (z.size() != probes.names.size())
    throw std::invalid_argument("wall_pressure_peaks: one height per probe needed");
  WallPressure w;
  for (std::size_t p = 0; p < probes.names.size(); ++p) {
    ProbePeak pk;
    pk.name = probes.names[p];
    pk.z = z[p];
    const auto& v = probes.eta[p];
    const auto& t = probes.time;
    double before = window_mean(t, v, -kInf, t_begin);
    if (!std::isfinite(before)) before = v.empty() ? 0.0 : v.front();
    std::size_t ip = t.size();
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t[i] >= t_begin && t[i] <= t_end && std::isfinite(v[i]) &&
          pk.z <= level_at(water, t[i]) - water.min_depth && (ip == t.size() || v[i] > v[ip]))
        ip = i;
    if (ip < t.size()) {
      pk.peak = v[ip];
      pk.time = t[ip];
      // Rise time: back from the peak to the last samples below 90 % and 10 % of the rise.
      const double rise = v[ip] - before;
      if (rise > 0.0) {
        std::size_t i90 = ip, i10 = ip;
        while (i90 > 0 && v[i90] > before + 0.9 * rise)
          --i90;
        i10 = i90;
        while (i10 > 0 && v[i10] > before + 0.1 * rise)
          --i10;
        pk.rise_time = t[i90] - t[i10];
      }
    }
    w.probes.push_back(pk);
    if (std::isfinite(pk.peak) &&
        (!std::isfinite(w.probes[w.peak_index].peak) || pk.peak > w.probes[w.peak_index].peak))
      w.peak_index = p;
  }
  return w;
}

SolitaryLayout read_solitary_layout(const std::filesystem::path& toml_file) {
  SolitaryLayout l;
  l.flume = read_flume_layout(toml_file); // throws on a parse error, naming the file
  const toml::table root = toml::parse_file(toml_file.string());
  l.dx = root["simulation"]["dx"].value_or(kNoValue);
  if (const auto* walls = root["wall"].as_array()) {
    for (const auto& n : *walls) {
      const auto* t = n.as_table();
      if (!t || (*t)["motion"]["type"].value_or(std::string()) != "piston_solitary") continue;
      l.paddle_x = number_at((*t)["point"].node(), 0);
      l.height = (*t)["motion"]["height"].value_or(kNoValue);
      l.depth = (*t)["motion"]["depth"].value_or(kNoValue);
      l.start_time = (*t)["motion"]["start_time"].value_or(0.0);
      break;
    }
    // The end wall as seen from this paddle.
    l.flume.end_wall_x = kInf;
    for (const auto& n : *walls) {
      const auto* t = n.as_table();
      if (!t) continue;
      const double nx = number_at((*t)["normal"].node(), 0);
      const double px = number_at((*t)["point"].node(), 0);
      if (nx < -0.5 && px > l.paddle_x) l.flume.end_wall_x = std::min(l.flume.end_wall_x, px);
    }
  }
  if (const auto* probes = root["probe"].as_array()) {
    std::size_t i = 0;
    for (const auto& n : *probes) {
      const auto* t = n.as_table();
      if (!t) continue;
      l.probe_names.push_back((*t)["name"].value_or(fmt::format("probe{}", i)));
      l.probe_x.push_back(number_at((*t)["point"].node(), 0));
      l.probe_z.push_back(last_number((*t)["point"].node()));
      ++i;
    }
  }
  return l;
}

std::string solitary_analysis_json(const SolitaryAnalysis& a,
                                   const std::optional<WallPressure>& pressure) {
  using J = nlohmann::ordered_json;
  const auto& o = a.options;
  J j;
  j["input"] = {{"depth", o.depth},
                {"amplitude", o.amplitude},
                {"A_over_h", o.amplitude / o.depth},
                {"gravity", o.gravity},
                {"paddle_x", o.paddle_x},
                {"wall_x", num(o.wall_x)},
                {"emission_time", a.emission_time},
                {"x_begin", o.x_begin},
                {"crest_xi", o.crest_xi},
                {"front_xi", o.front_xi},
                {"tail_xi", o.tail_xi},
                {"top_fraction", o.top_fraction},
                {"loss_distance", o.loss_distance}};
  j["rules"] = {
      {"crest", "vertex of the least-squares parabola through the samples above top_fraction of "
                "the highest sample in the incident window"},
      {"incident_window", "[0, t_crest + (2 (wall_x - x) - front_xi / kappa) / c]: before the "
                          "front of the reflected wave reaches the gauge"},
      {"profile", "RMS over |kappa c (t - t_crest)| <= crest_xi of (eta - level) - A sech^2(kappa "
                  "c (t - t_crest)), over A (target A, kappa, c)"},
      {"tail", "extremes of eta - level from t_crest + tail_xi / (kappa c) to the end of the "
               "incident window, over A"},
      {"used", "x - paddle_x >= x_begin, wall_x - x >= (2 crest_xi + front_xi) / (2 kappa), crest "
               "region inside the window, >= 3 samples over the crest top"}};
  j["theory"] = {{"kappa", a.kappa}, {"celerity", a.celerity}};
  J gauges = J::array();
  for (const auto& g : a.gauges)
    gauges.push_back({{"name", g.name},
                      {"x", g.x},
                      {"used", g.used},
                      {"note", g.note},
                      {"level", num(g.level)},
                      {"window_end", num(g.window_end)},
                      {"crest_time", num(g.crest.time)},
                      {"crest_elevation", num(g.crest.elevation)},
                      {"crest_samples", g.crest.samples},
                      {"amplitude_ratio", num(g.amplitude_ratio)},
                      {"profile_rms", num(g.profile_rms)},
                      {"tail_max", num(g.tail_max)},
                      {"tail_min", num(g.tail_min)},
                      {"tail_window", {num(g.tail_t_begin), num(g.tail_t_end)}}});
  j["gauges"] = gauges;
  j["propagation"] = {{"used_gauges", a.used_gauges},
                      {"x_first", num(a.x_first)},
                      {"x_last", num(a.x_last)},
                      {"celerity", num(a.celerity_measured)},
                      {"celerity_stderr", num(a.celerity_stderr)},
                      {"celerity_error", num(a.celerity_error)},
                      {"celerity_error_measured_amplitude", num(a.celerity_error_measured_a)},
                      {"mean_amplitude", num(a.mean_amplitude)},
                      {"mean_amplitude_ratio", num(a.mean_amplitude / o.amplitude)},
                      {"amplitude_first", num(a.amplitude_first)},
                      {"amplitude_slope", num(a.amplitude_trend.slope)},
                      {"amplitude_loss", num(a.amplitude_loss)},
                      {"amplitude_at_wall", num(a.amplitude_at_wall)},
                      {"profile_rms_max", num(a.profile_rms_max)},
                      {"profile_rms_mean", num(a.profile_rms_mean)},
                      {"tail_max", num(a.tail_max)},
                      {"tail_min", num(a.tail_min)}};
  if (a.runup) {
    const auto& r = *a.runup;
    j["runup"] = {{"gauge", r.gauge},
                  {"x", r.x},
                  {"R", num(r.max_elevation)},
                  {"R_over_h", num(r.max_elevation / o.depth)},
                  {"time", num(r.time)},
                  {"su_mirie", r.su_mirie},
                  {"su_mirie_incident", num(r.su_mirie_incident)},
                  {"linear", r.linear},
                  {"error", num(r.max_elevation / r.su_mirie - 1.0)},
                  {"error_incident", num(r.max_elevation / r.su_mirie_incident - 1.0)}};
  } else {
    j["runup"] = nullptr;
  }
  if (pressure) {
    J probes = J::array();
    for (const auto& p : pressure->probes)
      probes.push_back({{"name", p.name},
                        {"z", num(p.z)},
                        {"peak", num(p.peak)},
                        {"time", num(p.time)},
                        {"rise_time", num(p.rise_time)}});
    const auto& pk =
        pressure->probes.empty() ? ProbePeak{} : pressure->probes[pressure->peak_index];
    j["wall_pressure"] = {{"probes", probes},
                          {"peak",
                           {{"name", pk.name},
                            {"z", num(pk.z)},
                            {"value", num(pk.peak)},
                            {"time", num(pk.time)},
                            {"rise_time", num(pk.rise_time)}}}};
  }
  J w = J::array();
  for (const auto& s : a.warnings)
    w.push_back(s);
  j["warnings"] = w;
  return j.dump(2) + "\n";
}

} // namespace houle::waves
