#include "waves/flume_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <toml++/toml.h>

#include "waves/dispersion.hpp"

namespace houle::waves {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream s(line);
  while (std::getline(s, cell, ',')) {
    while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' ')) cell.pop_back();
    while (!cell.empty() && cell.front() == ' ') cell.erase(cell.begin());
    out.push_back(cell);
  }
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

double first_number(const toml::node* n) {
  if (!n) return kNaN;
  if (auto v = n->value<double>()) return *v;
  if (const auto* a = n->as_array(); a && !a->empty())
    if (auto v = a->get(0)->value<double>()) return *v;
  return kNaN;
}

double median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The samples of one gauge inside [t0, t1], NaN (dry) samples dropped; `dry` counts them.
void window_samples(const GaugeRecord& r, std::size_t g, GaugeWindow w, std::vector<double>& t,
                    std::vector<double>& eta, std::size_t& dry) {
  t.clear();
  eta.clear();
  dry = 0;
  for (std::size_t i = 0; i < r.time.size(); ++i) {
    if (r.time[i] < w.t_begin || r.time[i] > w.t_end) continue;
    if (!std::isfinite(r.eta[g][i])) {
      ++dry;
      continue;
    }
    t.push_back(r.time[i]);
    eta.push_back(r.eta[g][i]);
  }
}

std::optional<HarmonicFit> try_fit(const GaugeRecord& r, std::size_t g, GaugeWindow w,
                                   double omega, double min_periods, std::string& note) {
  const double period = 2.0 * std::numbers::pi / omega;
  if (!(w.t_end - w.t_begin >= min_periods * period - 1e-9)) {
    note = fmt::format("window [{:.3f}, {:.3f}] s shorter than {} periods", w.t_begin, w.t_end,
                       min_periods);
    return std::nullopt;
  }
  std::vector<double> t, eta;
  std::size_t dry = 0;
  window_samples(r, g, w, t, eta, dry);
  if (dry > 0) {
    note = fmt::format("{} dry (NaN) samples in the window", dry);
    return std::nullopt;
  }
  try {
    // The window end is inclusive of the last sample: harmonic_fit keeps t < t_begin + n T.
    return harmonic_fit(t, eta, omega, w.t_begin, w.t_end + 1e-9);
  } catch (const std::invalid_argument& e) {
    note = e.what();
    return std::nullopt;
  }
}

ReflectionEstimate reflection_over(const std::vector<double>& x,
                                   const std::vector<HarmonicFit>& fits,
                                   const std::vector<std::string>& names, double k,
                                   std::string window) {
  ReflectionEstimate e;
  e.window = std::move(window);
  e.gauges = names;
  if (x.size() >= 3) {
    try {
      e.mansard_funke = mansard_funke(x, fits, k);
    } catch (const std::invalid_argument& ex) {
      e.note = ex.what();
    }
  } else {
    e.note = fmt::format("{} gauge(s) in the reflection span: Mansard & Funke needs 3", x.size());
  }
  std::vector<double> kr;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j) {
      const double dl = x[j] - x[i];
      if (!goda_suzuki_spacing_ok(k, std::abs(dl))) continue;
      const auto r = dl > 0 ? goda_suzuki(fits[i], fits[j], k, dl) : goda_suzuki(fits[j], fits[i], k, -dl);
      kr.push_back(r.K_r);
    }
  e.goda_suzuki_pairs = kr.size();
  if (!kr.empty()) {
    e.goda_suzuki_median = median(kr);
    e.goda_suzuki_min = *std::min_element(kr.begin(), kr.end());
    e.goda_suzuki_max = *std::max_element(kr.begin(), kr.end());
  }
  return e;
}

nlohmann::ordered_json fit_json(const std::optional<HarmonicFit>& f) {
  if (!f) return nullptr;
  return {{"amplitude", f->amplitude}, {"phase", f->phase},   {"A", f->A},
          {"B", f->B},                 {"mean", f->mean},     {"t_begin", f->t_begin},
          {"t_end", f->t_end},         {"samples", f->samples}, {"rms_residual", f->rms_residual}};
}

nlohmann::ordered_json reflection_json(const std::optional<ReflectionEstimate>& r) {
  if (!r) return nullptr;
  nlohmann::ordered_json j;
  j["window"] = r->window;
  j["gauges"] = r->gauges;
  if (r->mansard_funke)
    j["mansard_funke"] = {{"K_r", r->mansard_funke->K_r},
                          {"a_I", r->mansard_funke->a_I},
                          {"a_R", r->mansard_funke->a_R},
                          {"rms_residual", r->mansard_funke->rms_residual}};
  else
    j["mansard_funke"] = nullptr;
  j["goda_suzuki"] = {{"pairs", r->goda_suzuki_pairs},
                      {"K_r_median", r->goda_suzuki_median},
                      {"K_r_min", r->goda_suzuki_min},
                      {"K_r_max", r->goda_suzuki_max}};
  if (!r->note.empty()) j["note"] = r->note;
  return j;
}

double rel(double a, double b) { return (a - b) / b; }

} // namespace

GaugeRecord read_gauges_csv(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot be read", csv.string()));
  GaugeRecord r;
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(fmt::format("{}: empty file", csv.string()));
  const auto header = split_commas(line);
  if (header.size() < 2 || header[0] != "time")
    throw std::runtime_error(
        fmt::format("{}:1: the header must be `time,gauge1,...`, got `{}`", csv.string(), line));
  r.names.assign(header.begin() + 1, header.end());
  r.x.assign(r.names.size(), kNaN);
  r.eta.assign(r.names.size(), {});
  std::size_t lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line == "\r") continue;
    const auto cells = split_commas(line);
    if (cells.size() != header.size())
      throw std::runtime_error(fmt::format("{}:{}: {} values, the header has {} columns",
                                           csv.string(), lineno, cells.size(), header.size()));
    std::vector<double> v(cells.size());
    for (std::size_t c = 0; c < cells.size(); ++c) {
      char* end = nullptr;
      v[c] = std::strtod(cells[c].c_str(), &end);
      if (cells[c].empty() || end != cells[c].c_str() + cells[c].size())
        throw std::runtime_error(fmt::format("{}:{}: `{}` (column {}) is not a number",
                                             csv.string(), lineno, cells[c], header[c]));
    }
    if (!r.time.empty() && !(v[0] > r.time.back()))
      throw std::runtime_error(fmt::format("{}:{}: times must increase", csv.string(), lineno));
    r.time.push_back(v[0]);
    for (std::size_t g = 0; g < r.names.size(); ++g) r.eta[g].push_back(v[g + 1]);
  }
  return r;
}

FlumeLayout read_flume_layout(const std::filesystem::path& toml_file) {
  toml::table root;
  try {
    root = toml::parse_file(toml_file.string());
  } catch (const toml::parse_error& e) {
    throw std::runtime_error(fmt::format("{}:{}: {}", toml_file.string(),
                                         e.source().begin.line, e.description()));
  }
  FlumeLayout l;
  if (const auto* g = root["simulation"]["gravity"].as_array(); g && !g->empty())
    if (auto v = g->back().value<double>()) l.gravity = std::abs(*v);
  if (const auto* gauges = root["gauge"].as_array()) {
    std::size_t i = 0;
    for (const auto& n : *gauges) {
      const auto* t = n.as_table();
      if (!t) continue;
      l.gauge_names.push_back((*t)["name"].value_or(fmt::format("gauge{}", i)));
      l.gauge_x.push_back(first_number((*t)["position"].node()));
      ++i;
    }
  }
  bool have_paddle = false;
  if (const auto* walls = root["wall"].as_array()) {
    for (const auto& n : *walls) {
      const auto* t = n.as_table();
      if (!t) continue;
      if (!have_paddle && (*t)["motion"]["type"].value_or(std::string()) == "piston_regular") {
        have_paddle = true;
        l.paddle_x = first_number((*t)["point"].node());
        l.ramp_periods = (*t)["motion"]["ramp_periods"].value_or(3.0);
        l.paddle_period = (*t)["motion"]["period"].value_or(kNaN);
        l.paddle_amplitude = (*t)["motion"]["amplitude"].value_or(kNaN);
        if (auto h = (*t)["motion"]["height"].value<double>(); h && !std::isfinite(l.paddle_amplitude))
          l.paddle_amplitude = 0.5 * *h;
      }
    }
    for (const auto& n : *walls) {
      const auto* t = n.as_table();
      if (!t) continue;
      const double nx = first_number((*t)["normal"].node());
      const double px = first_number((*t)["point"].node());
      if (nx < -0.5 && px > l.paddle_x) l.end_wall_x = std::min(l.end_wall_x, px);
    }
  }
  if (const auto* zones = root["damping"].as_array()) {
    for (const auto& n : *zones) {
      const auto* t = n.as_table();
      if (!t || (*t)["axis"].value_or(0) != 0) continue;
      const double s = (*t)["start"].value_or(kInf);
      if (s < l.damping_start) {
        l.damping_start = s;
        l.damping_length = (*t)["length"].value_or(0.0);
      }
    }
  }
  return l;
}

GaugeWindow incident_window(double x, const FlumeAnalysisOptions& o, double c_group) {
  const double T = o.period;
  const double xd = std::isfinite(o.damping_start) ? o.damping_start : o.end_wall_x;
  return {o.ramp_periods * T + (x - o.paddle_x) / c_group + o.margin_periods * T,
          (2.0 * xd - o.paddle_x - x) / c_group};
}

GaugeWindow reflected_window(double x, const FlumeAnalysisOptions& o, double c_group) {
  const double T = o.period;
  return {o.ramp_periods * T + (2.0 * o.end_wall_x - o.paddle_x - x) / c_group + o.margin_periods * T,
          kInf};
}

FlumeAnalysis analyze_flume(const GaugeRecord& r, const FlumeAnalysisOptions& o) {
  if (!(o.period > 0) || !(o.depth > 0) || !(o.amplitude > 0) || !(o.gravity > 0))
    throw std::invalid_argument("analyze_flume: period, depth, amplitude and gravity must be > 0");
  if (r.x.size() != r.names.size() || r.eta.size() != r.names.size())
    throw std::invalid_argument("analyze_flume: one position and one series per gauge needed");
  for (std::size_t g = 0; g < r.x.size(); ++g)
    if (!std::isfinite(r.x[g]))
      throw std::invalid_argument(fmt::format("analyze_flume: gauge {} has no position", r.names[g]));
  if (r.time.size() < 3) throw std::invalid_argument("analyze_flume: fewer than 3 samples");

  FlumeAnalysis a;
  a.options = o;
  if (!std::isfinite(a.options.evanescent_distance)) a.options.evanescent_distance = 2.0 * o.depth;
  const FlumeAnalysisOptions& op = a.options;
  a.omega = 2.0 * std::numbers::pi / o.period;
  a.k_linear = linear_wavenumber(a.omega, o.depth, o.gravity);
  a.L_linear = 2.0 * std::numbers::pi / a.k_linear;
  try {
    a.L_stokes3 = stokes3_wavelength(o.period, o.depth, o.amplitude, o.gravity);
  } catch (const std::domain_error&) {
    a.L_stokes3 = kNaN;
    a.warnings.push_back("no third-order Stokes wavelength for this steepness");
  }
  a.c_group = linear_group_velocity(a.k_linear, o.depth, o.gravity);
  const double t0 = r.time.front(), t1 = r.time.back();
  const double xd = std::isfinite(op.damping_start) ? op.damping_start : op.end_wall_x;

  // Per-gauge incident fits, in the order of the record; then sorted views by x.
  std::vector<std::size_t> order(r.names.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](auto i, auto j) { return r.x[i] < r.x[j]; });
  a.gauges.resize(r.names.size());
  for (std::size_t g = 0; g < r.names.size(); ++g) {
    GaugeAnalysis& ga = a.gauges[g];
    ga.name = r.names[g];
    ga.x = r.x[g];
    const GaugeWindow wi = incident_window(ga.x, op, a.c_group);
    const GaugeWindow wr = reflected_window(ga.x, op, a.c_group);
    ga.incident = {std::max(wi.t_begin, t0), std::min(wi.t_end, t1)};
    ga.reflected = {std::max(wr.t_begin, t0), std::min(wr.t_end, t1)};
    if (ga.x < op.paddle_x + op.evanescent_distance)
      ga.note = fmt::format("within {:.3g} m of the paddle (evanescent modes)", op.evanescent_distance);
    else if (ga.x >= xd)
      ga.note = "in the damping zone or beyond";
    else
      ga.incident_fit = try_fit(r, g, ga.incident, a.omega, op.min_window_periods, ga.note);
  }

  std::vector<std::size_t> used;
  for (const auto g : order)
    if (a.gauges[g].incident_fit) used.push_back(g);
  a.used_gauges = used.size();
  std::vector<double> ux, uphase, uamp;
  for (const auto g : used) {
    ux.push_back(a.gauges[g].x);
    uphase.push_back(a.gauges[g].incident_fit->phase);
    uamp.push_back(a.gauges[g].incident_fit->amplitude);
  }
  if (used.empty()) {
    a.warnings.push_back("no gauge has a steady incident window: run longer, or lengthen the "
                         "working section");
    return a;
  }
  a.mean_amplitude = std::accumulate(uamp.begin(), uamp.end(), 0.0) / static_cast<double>(uamp.size());
  try {
    a.L_stokes3_measured = stokes3_wavelength(o.period, o.depth, a.mean_amplitude, o.gravity);
  } catch (const std::exception&) {
  }

  // Wavelength from the phase slope (the primary L_s).
  for (std::size_t i = 1; i < ux.size(); ++i)
    if (ux[i] - ux[i - 1] >= 0.5 * a.L_linear)
      a.warnings.push_back(fmt::format("gauges {:.4g} m apart: the phases cannot be unwrapped "
                                       "(spacing must stay below L/2)", ux[i] - ux[i - 1]));
  if (ux.size() >= 3) {
    a.phase_fit = wavenumber_from_phases(ux, uphase);
    a.L_s = a.phase_fit->wavelength;
    const double n = static_cast<double>(ux.size());
    const double xm = std::accumulate(ux.begin(), ux.end(), 0.0) / n;
    double sxx = 0.0;
    for (const double x : ux) sxx += (x - xm) * (x - xm);
    const double se_k = a.phase_fit->rms_residual * std::sqrt(n / (n - 2.0)) / std::sqrt(sxx);
    a.L_phase_stderr = a.L_s * se_k / std::abs(a.phase_fit->k);
    a.decay = exponential_decay_fit(ux, uamp);
  } else {
    a.warnings.push_back("fewer than 3 used gauges: no phase-slope wavelength and no decay fit");
  }

  // Wavelength from crossings of eta(x) reconstructed from the gauges at fixed times.
  {
    CrossingWavelength& c = a.crossings;
    std::vector<std::size_t> prof = used;
    auto common = [&](const std::vector<std::size_t>& p) {
      GaugeWindow w{-kInf, kInf};
      for (const auto g : p) {
        w.t_begin = std::max(w.t_begin, a.gauges[g].incident_fit->t_begin);
        w.t_end = std::min(w.t_end, a.gauges[g].incident.t_end);
      }
      return w;
    };
    // The common window is set by the farthest gauge: drop far gauges until it is not empty,
    // as long as the profile still spans 1.5 L (three crossings).
    while (prof.size() >= 2 && !(common(prof).t_end > common(prof).t_begin) &&
           a.gauges[prof[prof.size() - 2]].x - a.gauges[prof.front()].x >= 1.5 * a.L_linear)
      prof.pop_back();
    const GaugeWindow w = prof.empty() ? GaugeWindow{0, 0} : common(prof);
    c.t_begin = w.t_begin;
    c.t_end = w.t_end;
    std::vector<double> px;
    double level = 0.0;
    for (const auto g : prof) {
      px.push_back(a.gauges[g].x);
      level += a.gauges[g].incident_fit->mean;
    }
    c.level = prof.empty() ? kNaN : level / static_cast<double>(prof.size());
    for (std::size_t i = 1; i < px.size(); ++i) c.max_spacing = std::max(c.max_spacing, px[i] - px[i - 1]);
    if (prof.size() < 4 || px.back() - px.front() < 1.0 * a.L_linear) {
      c.note = "the used gauges span less than one wavelength";
    } else if (c.max_spacing > a.L_linear / 8.0 * 1.001) {
      c.note = fmt::format("gauges up to {:.4g} m apart, more than L/8 = {:.4g} m: the profile "
                           "is not resolved", c.max_spacing, a.L_linear / 8.0);
    } else if (!(w.t_end > w.t_begin)) {
      c.note = "no common steady window over a profile spanning 1.5 wavelengths";
    } else {
      std::vector<double> Ls, eta(prof.size());
      for (std::size_t i = 0; i < r.time.size(); ++i) {
        if (r.time[i] < w.t_begin || r.time[i] > w.t_end) continue;
        bool dry = false;
        for (std::size_t p = 0; p < prof.size(); ++p) {
          eta[p] = r.eta[prof[p]][i];
          dry = dry || !std::isfinite(eta[p]);
        }
        if (dry) continue;
        try {
          Ls.push_back(wavelength_from_crossings(px, eta, c.level, Crossing::any));
        } catch (const std::invalid_argument&) {
        }
      }
      c.profiles = Ls.size();
      if (!Ls.empty()) {
        c.mean = std::accumulate(Ls.begin(), Ls.end(), 0.0) / static_cast<double>(Ls.size());
        double ss = 0.0;
        for (const double L : Ls) ss += (L - c.mean) * (L - c.mean);
        c.stddev = std::sqrt(ss / static_cast<double>(Ls.size()));
      } else {
        c.note = "no profile with three crossings";
      }
    }
  }

  // Reflection. Wave number: the measured one (phase slope) when available, else linear.
  const double k_refl = a.phase_fit ? std::abs(a.phase_fit->k) : a.k_linear;
  const double span = op.reflection_span_wavelengths * a.L_linear;
  {
    // Steady incident + reflected waves: gauges within `span` before the damping zone.
    std::vector<double> x;
    std::vector<HarmonicFit> fits;
    std::vector<std::string> names;
    for (const auto g : order) {
      GaugeAnalysis& ga = a.gauges[g];
      if (ga.x < op.paddle_x + op.evanescent_distance || ga.x >= xd || ga.x < xd - span) continue;
      if (!std::isfinite(op.end_wall_x)) continue;
      std::string note;
      ga.reflected_fit = try_fit(r, g, ga.reflected, a.omega, op.min_window_periods, note);
      if (!ga.reflected_fit) continue;
      x.push_back(ga.x);
      fits.push_back(*ga.reflected_fit);
      names.push_back(ga.name);
    }
    if (!x.empty()) a.reflection_reflected = reflection_over(x, fits, names, k_refl, "reflected");
  }
  {
    // Pre-reflection window: the last `span` of the used gauges. No reflected wave can be there
    // yet, so this K_r is the method's noise floor on this record (transients, non-linearity).
    std::vector<double> x;
    std::vector<HarmonicFit> fits;
    std::vector<std::string> names;
    for (const auto g : used) {
      if (a.gauges[g].x < ux.back() - span) continue;
      x.push_back(a.gauges[g].x);
      fits.push_back(*a.gauges[g].incident_fit);
      names.push_back(a.gauges[g].name);
    }
    a.reflection_incident = reflection_over(x, fits, names, k_refl, "incident");
  }
  if (!a.reflection_reflected)
    a.warnings.push_back("the record ends before a steady reflected wave: K_r of the absorber is "
                         "not measured (only the pre-reflection noise floor)");
  return a;
}

std::string flume_analysis_json(const FlumeAnalysis& a) {
  using J = nlohmann::ordered_json;
  const auto& o = a.options;
  J j;
  j["input"] = {{"period", o.period},
                {"frequency", 1.0 / o.period},
                {"depth", o.depth},
                {"amplitude", o.amplitude},
                {"gravity", o.gravity},
                {"paddle_x", o.paddle_x},
                {"ramp_periods", o.ramp_periods},
                {"damping_start", std::isfinite(o.damping_start) ? J(o.damping_start) : J(nullptr)},
                {"end_wall_x", std::isfinite(o.end_wall_x) ? J(o.end_wall_x) : J(nullptr)},
                {"margin_periods", o.margin_periods},
                {"min_window_periods", o.min_window_periods},
                {"evanescent_distance", o.evanescent_distance}};
  j["window_rule"] = {
      {"incident", "[t_ramp + (x - x_paddle)/c_g + margin, (2 x_damping - x_paddle - x)/c_g]: after "
                   "the end of the ramp has reached the gauge, before the first energy of the wave "
                   "train could return from the start of the damping zone"},
      {"reflected", "[t_ramp + (2 x_end - x_paddle - x)/c_g + margin, end of record]: once the fully "
                    "developed wave has come back from the end wall"},
      {"fits", "least squares eta = mean + A cos(omega t) + B sin(omega t) over whole periods from "
               "the window start; a gauge is used when x >= x_paddle + evanescent_distance, "
               "x < x_damping and its window holds min_window_periods"},
      {"c_group", a.c_group}};
  J theory = {{"omega", a.omega},
              {"k_linear", a.k_linear},
              {"kh", a.k_linear * o.depth},
              {"L_t", a.L_linear},
              {"L_t3", a.L_stokes3},
              {"c_group", a.c_group}};
  j["theory"] = theory;

  J gauges = J::array();
  for (const auto& g : a.gauges) {
    J gj = {{"name", g.name},
            {"x", g.x},
            {"used", g.incident_fit.has_value()},
            {"incident_window", {g.incident.t_begin, g.incident.t_end}},
            {"incident_fit", fit_json(g.incident_fit)}};
    if (g.reflected_fit) gj["reflected_fit"] = fit_json(g.reflected_fit);
    if (!g.note.empty()) gj["note"] = g.note;
    gauges.push_back(gj);
  }
  j["gauges"] = gauges;

  J wl;
  wl["L_s"] = a.L_s;
  wl["method"] = "slope of the unwrapped incident-window phases along x (wavenumber_from_phases)";
  if (a.phase_fit) {
    wl["phase_slope"] = {{"k", a.phase_fit->k},
                         {"L", a.phase_fit->wavelength},
                         {"L_stderr", a.L_phase_stderr},
                         {"phase_rms_residual", a.phase_fit->rms_residual},
                         {"gauges", a.used_gauges}};
  } else {
    wl["phase_slope"] = nullptr;
  }
  const auto& c = a.crossings;
  wl["crossings"] = {{"L_mean", c.mean},
                     {"L_stddev", c.stddev},
                     {"profiles", c.profiles},
                     {"t_window", {c.t_begin, c.t_end}},
                     {"level", c.level},
                     {"max_gauge_spacing", c.max_spacing},
                     {"method", "eta(x) at each sample time of the common window, linear between "
                                "gauges; mean distance between every other crossing of the mean level"}};
  if (!c.note.empty()) wl["crossings"]["note"] = c.note;
  wl["spread_between_methods"] =
      (std::isfinite(c.mean) && std::isfinite(a.L_s)) ? J(std::abs(c.mean - a.L_s) / a.L_s) : J(nullptr);
  wl["rel_error_linear"] = rel(a.L_s, a.L_linear);
  wl["rel_error_stokes3"] = rel(a.L_s, a.L_stokes3);
  wl["crossings_rel_error_linear"] = rel(c.mean, a.L_linear);
  wl["crossings_rel_error_stokes3"] = rel(c.mean, a.L_stokes3);
  wl["a_over_L_s"] = o.amplitude / a.L_s;
  wl["L_t3_measured_amplitude"] = a.L_stokes3_measured;
  wl["rel_error_stokes3_measured_amplitude"] = rel(a.L_s, a.L_stokes3_measured);
  j["wavelength"] = wl;

  J amp;
  amp["mean_amplitude"] = a.mean_amplitude;
  amp["mean_over_target"] = a.mean_amplitude / o.amplitude;
  if (a.decay)
    amp["decay"] = {{"a0", a.decay->a0},
                    {"rate_per_m", a.decay->rate},
                    {"rate_per_wavelength", a.decay->rate * a.L_linear},
                    {"rms_log_residual", a.decay->rms_log_residual}};
  else
    amp["decay"] = nullptr;
  j["amplitude"] = amp;

  j["reflection"] = {{"k_used", a.phase_fit ? std::abs(a.phase_fit->k) : a.k_linear},
                     {"reflected_window", reflection_json(a.reflection_reflected)},
                     {"incident_window_noise_floor", reflection_json(a.reflection_incident)}};
  j["warnings"] = a.warnings;
  std::string out = j.dump(2);
  // nlohmann writes non-finite numbers as null, which is what we want.
  out.push_back('\n');
  return out;
}

} // namespace houle::waves
