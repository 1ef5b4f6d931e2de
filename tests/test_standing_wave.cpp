// A linear standing wave in a closed 2D tank (the first sloshing mode, wavelength twice the tank
// length): the smallest experiment that measures the scheme's wave dispersion and damping without
// a wave-maker or an absorber. The flow starts from the linear potential solution at the instant
// the surface is flat (all energy kinetic, u = grad phi, phi from scheme.md 5's linear theory);
// the period of the kinetic-energy oscillation is compared with omega^2 = g k tanh(k h) and the
// decay of the wave energy gives the numerical damping per period.
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <string>
#include <vector>

#include "probes/diagnostics.hpp"
#include "scheme_variants.hpp"
#include "shipped_case.hpp"
#include "sim/case_setup.hpp"

namespace houle {
namespace {

constexpr double kG = 9.81;

struct StandingWaveResult {
  double period_ratio;             ///< measured period / linear period
  double energy_loss_per_period;   ///< 1 - W(T)/W(0), from a log fit of the wave energy
  double total_energy_change;      ///< (E(t_end) - E(0)) / W(0): what the scheme adds or removes
  double shift_inside, shift_band; ///< energy the particle shift moved (Solver::shift_energy) / W0
};

/// 2D: cases/hydrostatic_tank_2d.toml resized. 3D: the tank of cases/dam_break_3d.toml resized,
/// `width` wide (y), with slip side walls, so the 3D flow is the 2D one.
template <int D = 2>
StandingWaveResult run_standing_wave(double length, double depth, double amplitude, double dx,
                                     double periods, std::vector<std::string> extra = {},
                                     double width = 0.1) {
  const double k = M_PI / length;
  const double omega = std::sqrt(kG * k * std::tanh(k * depth));
  const double period = 2 * M_PI / omega;
  const double t_end = periods * period;
  auto num = [](double v) { return std::to_string(v); };
  std::vector<std::string> o{"simulation.dx=" + num(dx), "simulation.t_end=" + num(t_end)};
  if constexpr (D == 2) {
    o.insert(o.end(), {"fluid.0.max=[" + num(length) + "," + num(depth) + "]",
                       "wall.2.point=[" + num(length) + ",0.0]"});
  } else {
    o.insert(o.end(), {"fluid.0.max=[" + num(length) + "," + num(width) + "," + num(depth) + "]",
                       "wall.2.point=[" + num(length) + ",0.0,0.0]",
                       "wall.4.point=[0.0," + num(width) + ",0.0]", "simulation.c0_factor=10"});
  }
  o.insert(o.end(), {"probe=[]", "gauge=[]"}); // the case's are behind the moved walls
  o.insert(o.end(), extra.begin(), extra.end());
  const CaseConfig c =
      test::shipped_case(D == 2 ? "hydrostatic_tank_2d.toml" : "dam_break_3d.toml", o);
  Solver<D> s = make_solver<D>(c);
  auto& p = s.particles();
  // u = grad phi, phi = (a omega / k) cos(k x) cosh(k z) / sinh(k h): surface flat, elevation
  // a cos(k x) sin(omega t) (linear theory, scheme.md 5).
  constexpr int vert = kVertical<D>;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double x = p.pos[i][0], z = p.pos[i][vert];
    const double s_h = std::sinh(k * depth);
    p.vel[i][0] = -amplitude * omega * std::sin(k * x) * std::cosh(k * z) / s_h;
    p.vel[i][vert] = amplitude * omega * std::cos(k * x) * std::sinh(k * z) / s_h;
  }
  const Diagnostics d0 = compute_diagnostics(p, s.eos(), s.gravity());
  const double e_rest = d0.total() - d0.kinetic;
  std::vector<double> t, ke, w;
  while (s.time() < t_end) {
    s.step(t_end);
    const Diagnostics d = compute_diagnostics(s.particles(), s.eos(), s.gravity());
    t.push_back(s.time());
    ke.push_back(d.kinetic);
    w.push_back(d.total() - e_rest);
  }
  // Period: kinetic energy peaks twice per period; take the times of its maxima (parabolic fit).
  std::vector<double> peaks;
  for (std::size_t n = 1; n + 1 < ke.size(); ++n)
    if (ke[n] > ke[n - 1] && ke[n] >= ke[n + 1] && t[n] > 0.25 * period) {
      const double a = ke[n - 1], b = ke[n], cc = ke[n + 1];
      const double h = 0.5 * (t[n + 1] - t[n - 1]);
      const double denom = a - 2 * b + cc;
      peaks.push_back(t[n] + (denom != 0 ? 0.5 * h * (a - cc) / denom : 0.0));
    }
  StandingWaveResult r{};
  r.period_ratio = peaks.size() >= 2
                       ? 2 * (peaks.back() - peaks.front()) / double(peaks.size() - 1) / period
                       : NAN;
  // Damping: the kinetic-energy maxima (all the wave energy is kinetic there) decay as
  // exp(-2 gamma t); a least-squares line through their logarithms gives gamma.
  std::vector<double> peak_values;
  for (std::size_t n = 1; n + 1 < ke.size(); ++n)
    if (ke[n] > ke[n - 1] && ke[n] >= ke[n + 1] && t[n] > 0.25 * period)
      peak_values.push_back(ke[n]);
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double np = double(peaks.size());
  for (std::size_t i = 0; i < peaks.size(); ++i) {
    sx += peaks[i];
    sy += std::log(peak_values[i]);
    sxx += peaks[i] * peaks[i];
    sxy += peaks[i] * std::log(peak_values[i]);
  }
  const double slope = (np * sxy - sx * sy) / (np * sxx - sx * sx);
  r.energy_loss_per_period = 1 - std::exp(slope * period);
  r.total_energy_change = (w.back() - w.front()) / w.front();
  r.shift_inside = s.shift_energy()[0] / w.front();
  r.shift_band = s.shift_energy()[1] / w.front();
  std::printf(
      "[ measured ] %dD standing wave L = %.3f m, h = %.3f m, a = %.4f m, dx = %.5f m: "
      "T / T_linear = %.4f, wave energy lost per period %.2f %%, total energy change %+.2f W0; "
      "the shift moved %+.3f W0 inside, %+.3f W0 in the surface band\n",
      D, 2 * length, depth, amplitude, dx, r.period_ratio, 100 * r.energy_loss_per_period,
      r.total_energy_change, r.shift_inside, r.shift_band);
  return r;
}

// A tank 0.2 m long and 0.3 m deep: the mode has L = 0.4 m (the seed's 2 Hz wave, kh = 4.7),
// a = 0.01 m, 6 periods. At 12 and 24 layers (16 and 32 particles per wavelength) the period is
// long by 7.0 % and 2.1 % and 7.1 % and 3.4 % of the wave energy is lost per period (measured);
// the bounds below hold those figures with a margin, and require both errors to fall with dx.
TEST(StandingWave, PeriodAndDampingConvergeWithResolution) {
  const StandingWaveResult coarse = run_standing_wave(0.2, 0.3, 0.01, 0.025, 6.0);
  const StandingWaveResult fine = run_standing_wave(0.2, 0.3, 0.01, 0.0125, 6.0);
  EXPECT_LT(std::abs(fine.period_ratio - 1), 0.03);
  EXPECT_LT(std::abs(fine.period_ratio - 1), 0.5 * std::abs(coarse.period_ratio - 1));
  EXPECT_GT(fine.energy_loss_per_period, 0.0); // the scheme dissipates; it must not amplify
  EXPECT_LT(fine.energy_loss_per_period, 0.05);
  EXPECT_LT(fine.energy_loss_per_period, 0.7 * coarse.energy_loss_per_period);
}

// scheme.md 7's energy budget while sloshing: the total energy must not grow. The default
// (hydrostatic) flux jump does not hold it (the test above prints its gain, several times the
// wave energy over 6 periods: the drift of the long still-tank run); the linear jump should.
TEST(StandingWave, LinearJumpEnergyBudget) {
  const StandingWaveResult r =
      run_standing_wave(0.2, 0.3, 0.01, 0.0125, 6.0, {"scheme.flux_jump=\"linear\""});
  EXPECT_LE(r.total_energy_change, 0.0);
}

// The "low-dissipation" preset (delta-SPH 0.1 of the linear jump on fixed wall particles, the
// particle shift 0.5 away from the free surface; docs/validation/scheme-study.md) at 24 layers:
// measured 0.12 % of the wave energy lost per period (today's default 3.43 %), allowed the scheme
// issue's target of 0.5 %; the peaks must still fall and the total energy must not grow
// (measured -0.31 W0); the band at the surface is not shifted, so its shift energy is exactly 0.
TEST(StandingWave, LowDissipationPresetKeepsTheWave) {
  const StandingWaveResult r =
      run_standing_wave(0.2, 0.3, 0.01, 0.0125, 6.0, {"scheme.preset=\"low-dissipation\""});
  EXPECT_LT(r.energy_loss_per_period, 0.005);
  EXPECT_GT(r.energy_loss_per_period, 0.0);
  EXPECT_LE(r.total_energy_change, 0.0);
  EXPECT_EQ(r.shift_band, 0.0);
}

// Why the band at the surface is not shifted by default: Sun et al.'s tangential shift there
// feeds the wave. On mirror walls, delta-SPH of the linear jump with the shift 2.5: with the band
// shifted along the surface the wave loses 0.29 % per period, with the band left alone 2.30 %
// (measured); the difference is energy the band's shifts put in against gravity (shift_band > 0,
// measured +0.11 W0 over the 6 periods), not a cure of the loss. Asserted: the band's shift
// energy is positive with "tangential" and exactly 0 with "none", and the tangential band's loss
// is lower by more than 1 % per period.
TEST(StandingWave, TangentialSurfaceShiftFeedsTheWave) {
  const std::vector<std::string> scheme{"scheme.density_diffusion=\"delta\"",
                                        "scheme.flux_jump=\"linear\"", "scheme.shifting=2.5"};
  auto with = [&](const char* surface) {
    std::vector<std::string> o = scheme;
    o.push_back(std::string("scheme.shifting_surface=\"") + surface + "\"");
    return run_standing_wave(0.2, 0.3, 0.01, 0.0125, 6.0, o);
  };
  const StandingWaveResult tangential = with("tangential"), none = with("none");
  EXPECT_GT(tangential.shift_band, 0.0);
  EXPECT_EQ(none.shift_band, 0.0);
  EXPECT_LT(tangential.energy_loss_per_period, none.energy_loss_per_period - 0.01);
  EXPECT_LE(none.total_energy_change, 0.0);
}

// 3D: the coarse case of the test above (12 layers, 6 periods) in a tank 0.1 m wide (4 particles)
// with slip side walls: the flow is the 2D one, so period and damping must be those of the 2D run
// at the same resolution (one code path, with the 3D kernel and neighbourhoods). Measured at
// 80c697a: T / T_linear 1.0695 (2D) and 1.0740 (3D), allowed 1 % apart; energy lost per period
// 7.12 % and 7.97 %, allowed 25 % apart (the loss is a log fit through 12 kinetic-energy peaks;
// over 4 periods the same runs give 7.02 % and 5.06 %, too few peaks for a sharper bound).
TEST(StandingWave, ThreeDimensionalSlabMatchesTwoDimensions) {
  const StandingWaveResult r2 = run_standing_wave<2>(0.2, 0.3, 0.01, 0.025, 6.0);
  const StandingWaveResult r3 = run_standing_wave<3>(0.2, 0.3, 0.01, 0.025, 6.0);
  EXPECT_NEAR(r3.period_ratio, r2.period_ratio, 0.01);
  EXPECT_GT(r3.energy_loss_per_period, 0.0);
  EXPECT_NEAR(r3.energy_loss_per_period, r2.energy_loss_per_period,
              0.25 * r2.energy_loss_per_period);
}

// delta-SPH 0.1 of the linear jump on fixed wall particles (docs/scheme.md 3.1), no shift, at 24
// layers: measured 0.02 % of the wave energy lost per period (mirror ghosts, same scheme: 2.04 %),
// T / T_linear 1.0173, total energy -0.12 W0. Allowed the scheme issue's 0.5 %; the peaks must
// still fall and the total energy must not grow. The wall particles' density is left out of the
// diffusion: with it in, the same run creates 18.8 W0 and its period falls to 0.57 T_linear.
TEST(StandingWave, WallParticlesWithDeltaSphKeepTheWave) {
  const StandingWaveResult r =
      run_standing_wave(0.2, 0.3, 0.01, 0.0125, 6.0,
                        {"scheme.wall_model=\"particles\"", "scheme.density_diffusion=\"delta\"",
                         "scheme.flux_jump=\"linear\""});
  EXPECT_LT(r.energy_loss_per_period, 0.005);
  EXPECT_GT(r.energy_loss_per_period, 0.0);
  EXPECT_LE(r.total_energy_change, 0.0);
}

// The table of docs/validation/wave-flume.md ("Where the height goes"): resolution and scheme
// variants. About 15 min on one core:
//   build/houle_tests --gtest_also_run_disabled_tests --gtest_filter=StandingWave.DISABLED_*
TEST(StandingWave, DISABLED_ResolutionAndSchemeTable) {
  for (double dx : {0.025, 0.0125, 0.00625})
    run_standing_wave(0.2, 0.3, 0.01, dx, 6.0);
  run_standing_wave(0.2, 0.3, 0.02, 0.0125, 6.0);
  for (const char* v : {"scheme.flux_jump=\"linear\"", "scheme.flux_jump=\"plain\"",
                        "scheme.density_diffusion=\"none\"", "scheme.eta_flux=0.5",
                        "simulation.c0_factor=20", "simulation.eps_over_dx=1.0"}) {
    std::printf("variant %s:\n", v);
    run_standing_wave(0.2, 0.3, 0.01, 0.0125, 6.0, {v});
  }
}

// The standing-wave rows of docs/validation/scheme-study.md: every scheme variant at 24 layers
// (dx = 0.0125 m), a = 0.01 m, 6 periods. About 1 min per variant on one core:
//   build/houle_tests --gtest_also_run_disabled_tests
//   --gtest_filter=StandingWave.DISABLED_SchemeStudy
TEST(StandingWave, DISABLED_SchemeStudy) {
  for (const test::SchemeVariant& v : test::study_variants()) {
    std::printf("variant %s:\n", v.name);
    run_standing_wave(0.2, 0.3, 0.01, 0.0125, 6.0, v.overrides);
  }
}

} // namespace
} // namespace houle
