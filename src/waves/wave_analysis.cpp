#include "waves/wave_analysis.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>

namespace houle::waves {

namespace {

using cplx = std::complex<double>;

// Solves the 3x3 system m y = r by Gaussian elimination with partial pivoting; false if singular
// relative to the largest pivot.
bool solve3(std::array<std::array<double, 3>, 3> m, std::array<double, 3>& r) {
  double scale = 0.0;
  for (const auto& row : m)
    for (const double v : row)
      scale = std::max(scale, std::abs(v));
  for (int c = 0; c < 3; ++c) {
    int p = c;
    for (int i = c + 1; i < 3; ++i)
      if (std::abs(m[i][c]) > std::abs(m[p][c])) p = i;
    if (!(std::abs(m[p][c]) > 1e-12 * scale)) return false;
    std::swap(m[p], m[c]);
    std::swap(r[p], r[c]);
    for (int i = c + 1; i < 3; ++i) {
      const double f = m[i][c] / m[c][c];
      for (int j = c; j < 3; ++j)
        m[i][j] -= f * m[c][j];
      r[i] -= f * r[c];
    }
  }
  for (int c = 2; c >= 0; --c) {
    double s = r[c];
    for (int j = c + 1; j < 3; ++j)
      s -= m[c][j] * r[j];
    r[c] = s / m[c][c];
  }
  return true;
}

// Least-squares line y = a + b x; returns {a, b, rms residual}.
std::array<double, 3> line_fit(std::span<const double> x, std::span<const double> y) {
  const auto n = static_cast<double>(x.size());
  const double xm = std::accumulate(x.begin(), x.end(), 0.0) / n;
  const double ym = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - xm) * (x[i] - xm);
    sxy += (x[i] - xm) * (y[i] - ym);
  }
  if (!(sxx > 0.0)) throw std::invalid_argument("waves: line fit needs two distinct positions");
  const double b = sxy / sxx;
  const double a = ym - b * xm;
  double ss = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i)
    ss += std::pow(y[i] - a - b * x[i], 2);
  return {a, b, std::sqrt(ss / n)};
}

ReflectionResult finish(cplx zi, cplx zr, double rms) {
  const double ai = std::abs(zi), ar = std::abs(zr);
  return {zi, zr, ai, ar, ar / ai, rms};
}

} // namespace

HarmonicFit harmonic_fit(std::span<const double> t, std::span<const double> eta, double omega,
                         double t_start, double t_end) {
  if (t.size() != eta.size()) throw std::invalid_argument("harmonic_fit: t and eta sizes differ");
  if (!(omega > 0.0) || !std::isfinite(omega))
    throw std::invalid_argument("harmonic_fit: omega must be positive");
  const double period = 2.0 * std::numbers::pi / omega;
  // Whole periods only (scheme.md 8); the small slack absorbs t_end = t_start + n T rounding.
  const double periods = std::floor((t_end - t_start) / period + 1e-9);
  if (!(periods >= 1.0)) throw std::invalid_argument("harmonic_fit: window shorter than a period");
  const double w_end = t_start + periods * period;
  const double tol = 1e-9 * period;
  std::array<std::array<double, 3>, 3> m{};
  std::array<double, 3> r{};
  std::size_t used = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < t_start - tol || t[i] >= w_end - tol) continue;
    const std::array<double, 3> b{1.0, std::cos(omega * t[i]), std::sin(omega * t[i])};
    for (int p = 0; p < 3; ++p) {
      for (int q = 0; q < 3; ++q)
        m[p][q] += b[p] * b[q];
      r[p] += b[p] * eta[i];
    }
    ++used;
  }
  if (used < 3 || !solve3(m, r))
    throw std::invalid_argument("harmonic_fit: too few samples in the window");
  HarmonicFit f{};
  f.mean = r[0];
  f.A = r[1];
  f.B = r[2];
  f.amplitude = std::hypot(f.A, f.B);
  f.phase = std::atan2(f.B, f.A);
  f.t_begin = t_start;
  f.t_end = w_end;
  f.samples = used;
  double ss = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < t_start - tol || t[i] >= w_end - tol) continue;
    const double model = f.mean + f.A * std::cos(omega * t[i]) + f.B * std::sin(omega * t[i]);
    ss += (eta[i] - model) * (eta[i] - model);
  }
  f.rms_residual = std::sqrt(ss / static_cast<double>(used));
  return f;
}

ReflectionResult goda_suzuki(cplx c1, cplx c2, double k, double dl) {
  const double s = std::sin(k * dl);
  if (!(std::abs(s) >= 1e-6))
    throw std::invalid_argument("goda_suzuki: gauge spacing is a multiple of half a wavelength");
  // C_1 = Z_I + Z_R, C_2 = Z_I e^{i k dl} + Z_R e^{-i k dl} (scheme.md 8, C = A + i B).
  const cplx e = std::polar(1.0, k * dl);
  const cplx d(0.0, 2.0 * s);
  return finish((c2 - c1 * std::conj(e)) / d, (c1 * e - c2) / d, 0.0);
}

ReflectionResult goda_suzuki(const HarmonicFit& g1, const HarmonicFit& g2, double k, double dl) {
  return goda_suzuki(g1.complex_amplitude(), g2.complex_amplitude(), k, dl);
}

bool goda_suzuki_spacing_ok(double k, double dl) {
  const double r = std::abs(k * dl) / (2.0 * std::numbers::pi);
  return r > 0.05 && r < 0.45;
}

ReflectionResult mansard_funke(std::span<const double> x, std::span<const cplx> c, double k) {
  if (x.size() != c.size()) throw std::invalid_argument("mansard_funke: sizes differ");
  if (x.size() < 2) throw std::invalid_argument("mansard_funke: needs at least two gauges");
  // Normal equations of min sum |C_p - Z_I e_p - Z_R conj(e_p)|^2, e_p = e^{i k (x_p - x_1)}:
  //   [ n        sum e^-2 ] [Z_I]   [ sum C conj(e) ]
  //   [ sum e^2  n        ] [Z_R] = [ sum C e       ]
  const auto n = static_cast<double>(x.size());
  cplx s2(0.0, 0.0), ri(0.0, 0.0), rr(0.0, 0.0);
  for (std::size_t p = 0; p < x.size(); ++p) {
    const cplx e = std::polar(1.0, k * (x[p] - x[0]));
    s2 += e * e;
    ri += c[p] * std::conj(e);
    rr += c[p] * e;
  }
  const double det = n * n - std::norm(s2);
  if (!(det > 1e-10 * n * n))
    throw std::invalid_argument("mansard_funke: gauge spacings are multiples of half a wavelength");
  const cplx zi = (n * ri - std::conj(s2) * rr) / det;
  const cplx zr = (n * rr - s2 * ri) / det;
  double ss = 0.0;
  for (std::size_t p = 0; p < x.size(); ++p) {
    const cplx e = std::polar(1.0, k * (x[p] - x[0]));
    ss += std::norm(c[p] - zi * e - zr * std::conj(e));
  }
  return finish(zi, zr, std::sqrt(ss / n));
}

ReflectionResult mansard_funke(std::span<const double> x, std::span<const HarmonicFit> fits,
                               double k) {
  std::vector<cplx> c;
  c.reserve(fits.size());
  for (const auto& f : fits)
    c.push_back(f.complex_amplitude());
  return mansard_funke(x, std::span<const cplx>(c), k);
}

std::vector<double> unwrap_phase(std::span<const double> phase) {
  std::vector<double> out(phase.begin(), phase.end());
  constexpr double two_pi = 2.0 * std::numbers::pi;
  for (std::size_t i = 1; i < out.size(); ++i) {
    double d = std::remainder(phase[i] - phase[i - 1], two_pi); // in [-pi, pi]
    if (d <= -std::numbers::pi) d += two_pi;
    out[i] = out[i - 1] + d;
  }
  return out;
}

WavenumberFit wavenumber_from_phases(std::span<const double> x, std::span<const double> phase) {
  if (x.size() != phase.size() || x.size() < 2)
    throw std::invalid_argument("wavenumber_from_phases: needs >= 2 gauges, sizes equal");
  std::vector<std::size_t> order(x.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
  std::vector<double> xs, ps;
  for (const auto i : order) {
    xs.push_back(x[i]);
    ps.push_back(phase[i]);
  }
  const std::vector<double> pu = unwrap_phase(ps);
  const auto [a, b, rms] = line_fit(xs, pu);
  return {b, 2.0 * std::numbers::pi / std::abs(b), a, rms};
}

std::vector<double> level_crossings(std::span<const double> x, std::span<const double> eta,
                                    double level, Crossing kind) {
  if (x.size() != eta.size()) throw std::invalid_argument("level_crossings: sizes differ");
  std::vector<double> out;
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    const double e0 = eta[i] - level, e1 = eta[i + 1] - level;
    const bool up = e0 < 0.0 && e1 >= 0.0;
    const bool down = e0 > 0.0 && e1 <= 0.0;
    if ((kind == Crossing::up && up) || (kind == Crossing::down && down) ||
        (kind == Crossing::any && (up || down)))
      out.push_back(x[i] + (x[i + 1] - x[i]) * e0 / (e0 - e1));
  }
  return out;
}

double wavelength_from_crossings(std::span<const double> x, std::span<const double> eta,
                                 double level, Crossing kind) {
  const std::vector<double> c = level_crossings(x, eta, level, kind);
  if (kind != Crossing::any) {
    if (c.size() < 2) throw std::invalid_argument("wavelength_from_crossings: < 2 crossings");
    return (c.back() - c.front()) / static_cast<double>(c.size() - 1);
  }
  if (c.size() < 3) throw std::invalid_argument("wavelength_from_crossings: < 3 crossings");
  double sum = 0.0;
  for (std::size_t i = 0; i + 2 < c.size(); ++i)
    sum += c[i + 2] - c[i];
  return sum / static_cast<double>(c.size() - 2);
}

DecayFit exponential_decay_fit(std::span<const double> x, std::span<const double> amplitude) {
  if (x.size() != amplitude.size() || x.size() < 2)
    throw std::invalid_argument("exponential_decay_fit: needs >= 2 points, sizes equal");
  std::vector<double> la;
  for (const double a : amplitude) {
    if (!(a > 0.0)) throw std::invalid_argument("exponential_decay_fit: amplitudes must be > 0");
    la.push_back(std::log(a));
  }
  const auto [c0, slope, rms] = line_fit(x, la);
  return {std::exp(c0), -slope, rms};
}

} // namespace houle::waves
