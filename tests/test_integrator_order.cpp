// Observed order of accuracy of the SSP Runge-Kutta schemes (src/integrate/ssp_runge_kutta.hpp)
// and of the kick-drift-kick (src/integrate/kick_drift_kick.hpp) as Solver::step applies them, with
// a fixed dt (simulation.dt_max below the adaptive step: every step is checked to be dt_max) halved
// three times:
//  - a particle in a known acceleration field, a forced oscillator
//    x'' = -omega^2 (x - x_c) + A cos(Omega t) in every component (2D and 3D), against its exact
//    solution; the time dependence checks the stages' times t^n + c_s dt as well as their
//    weights (the field is installed as the solver's acceleration hook, which replaces the
//    fluid's rates of the lone particle);
//  - the SPH equations themselves: the linear standing wave of tests/test_standing_wave.cpp
//    (2D, 8 x 12 particles, walls and their ghosts, gravity, the Rusanov flux with its
//    hydrostatic jump) for 0.05 s, against a reference run of SSP-RK3 at a 32 times smaller dt.
// Observed order between dt and dt/2: log2(e(dt) / e(dt/2)), e the largest position error.
//
// The SPH right-hand side is not smooth everywhere: the kernel vanishes at 3 eps but its
// gradient does not (F(3 eps) = -(2/eps^2) e^-9 / N_d), so the force jumps when a pair crosses
// the cut-off, and a Runge-Kutta step across a jump is first-order accurate. At the default
// eps = 1.33 dx the cut-off, 3.99 dx, lies 0.01 dx inside the lattice distance 4 dx, pairs cross
// it all the time, and the observed order of this standing wave is about 1 for both schemes
// (measured 0.94 to 1.35 for RK2, 0.99 to 1.27 for RK3, a = 1 cm, dt = 2.5e-4 s halved three
// times; the errors are small, 5e-8 m = 2e-6 dx at the largest dt). The test below therefore
// takes eps = 1.267 dx (cut-off 3.8 dx, 0.2 dx from the lattice distances sqrt(13) dx and 4 dx)
// and a = 1 mm (neighbours move by far less than 0.2 dx relative to each other), where no pair
// crosses the cut-off: then the scheme's own order shows.
#include "shipped_case.hpp"
#include "sim/case_setup.hpp"
#include "sim/solver.hpp"
#include "test_helpers.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace houle;
using houle_test::DimensionNames;
using houle_test::Dimensions;

namespace {

constexpr double kOmegaForcing = 3.7, kForcing = 0.8;

/// omega of component k of the oscillator.
double omega(int k) {
  return 2.0 * M_PI * (1.0 + 0.3 * k);
}

/// Exact position of component k: x_c + (x0 - B) cos(w t) + (v0 / w) sin(w t) + B cos(W t),
/// B = A / (w^2 - W^2), with x(0) - x_c = x0, x'(0) = v0.
double exact_position(int k, double x0, double v0, double t) {
  const double w = omega(k), b = kForcing / (w * w - kOmegaForcing * kOmegaForcing);
  return 0.5 + (x0 - b) * std::cos(w * t) + v0 / w * std::sin(w * t) +
         b * std::cos(kOmegaForcing * t);
}

/// Largest position error of the particle over n fixed steps of T / n (the largest over the
/// trajectory: the error at one instant can pass near zero as its phase turns).
template <int D> double oscillator_error(const std::string& integrator, int n, double t_end) {
  Vec<D> x0, v0;
  for (int k = 0; k < D; ++k) {
    x0[k] = 0.1 - 0.05 * k;
    v0[k] = 0.3 + 0.2 * k;
  }
  ParticleSet<D> p;
  p.push_back(houle_test::filled<D>(0.5) + x0, v0, 1000.0, 1e-3);
  SolverOptions opt;
  opt.dx = 0.01;
  opt.eps = 0.0133;
  opt.c0 = 20.0;
  opt.integrator = integrator;
  const double dt = t_end / n;
  // The lone particle has no acoustic or force constraint: both criteria lifted (C_cfl = C_f =
  // 1000, a step of 0.67 s and more) so that every step is dt_max (checked below).
  opt.limits = {1000.0, 1000.0};
  opt.dt_max = dt;
  Solver<D> s(p, {}, Vec<D>::zero(), opt, houle_test::filled<D>(-10.0),
              houle_test::filled<D>(10.0));
  s.set_acceleration_hook([](double t, const ParticleSet<D>& q, std::vector<Vec<D>>& dudt) {
    for (std::size_t i = 0; i < q.size(); ++i)
      for (int k = 0; k < D; ++k)
        dudt[i][k] =
            -omega(k) * omega(k) * (q.pos[i][k] - 0.5) + kForcing * std::cos(kOmegaForcing * t);
  });
  double err = 0.0;
  for (int step = 0; step < n; ++step) {
    s.step(1e9);
    EXPECT_EQ(s.last_dt(), dt);
    for (int k = 0; k < D; ++k)
      err = std::max(err,
                     std::abs(s.particles().pos[0][k] - exact_position(k, x0[k], v0[k], s.time())));
  }
  return err;
}

/// Observed orders between successive halvings.
std::vector<double> orders(const std::vector<double>& e) {
  std::vector<double> p;
  for (std::size_t k = 0; k + 1 < e.size(); ++k)
    p.push_back(std::log2(e[k] / e[k + 1]));
  return p;
}

void print_orders(const char* what, const std::vector<double>& e) {
  std::printf("[ measured ] %s: errors", what);
  for (double x : e)
    std::printf(" %.3e", x);
  std::printf(", observed orders");
  for (double x : orders(e))
    std::printf(" %.3f", x);
  std::printf("\n");
}

template <class T> class IntegratorOrderTest : public ::testing::Test {};
TYPED_TEST_SUITE(IntegratorOrderTest, Dimensions, DimensionNames);

// T = 1 s (1 to 1.6 periods of the components), 40, 80, 160 and 320 steps.
TYPED_TEST(IntegratorOrderTest, ForcedOscillatorConvergesAtTheNominalOrder) {
  constexpr int D = TypeParam::value;
  for (const auto& [integrator, nominal] :
       {std::pair{"rk2", 2.0}, std::pair{"rk3", 3.0}, std::pair{"kdk", 2.0}}) {
    std::vector<double> e;
    for (int n : {40, 80, 160, 320})
      e.push_back(oscillator_error<D>(integrator, n, 1.0));
    print_orders((std::to_string(D) + "D oscillator, " + integrator).c_str(), e);
    // Measured: RK2 2.015 2.008 2.004 (2D), 2.021 2.004 2.003 (3D); RK3 3.007 3.007 3.004 (2D),
    // 3.014 3.007 3.004 (3D); KDK 2.007 2.002 2.000 (2D), 2.002 2.003 2.001 (3D). Allowed:
    // within 0.05 of the nominal order.
    for (double p : orders(e))
      EXPECT_NEAR(p, nominal, 0.05) << integrator;
  }
}

/// Positions by particle id after n fixed steps of dt of the standing wave.
std::vector<Vec<2>> standing_wave_positions(const std::string& integrator, double dt, int n) {
  const double length = 0.2, depth = 0.3, amplitude = 0.001, g = 9.81;
  const double k = M_PI / length, w = std::sqrt(g * k * std::tanh(k * depth));
  const CaseConfig c = test::shipped_case(
      "hydrostatic_tank_2d.toml",
      {"simulation.dx=0.025", "simulation.t_end=1.0", "fluid.0.max=[0.2,0.3]",
       "wall.2.point=[0.2,0.0]", "probe=[]", "gauge=[]", "simulation.eps_over_dx=1.267",
       "simulation.integrator=\"" + integrator + "\"", fmt::format("simulation.dt_max={}", dt)});
  Solver<2> s = make_solver<2>(c);
  auto& p = s.particles();
  for (std::size_t i = 0; i < p.size(); ++i) { // u = grad phi of the linear standing wave
    const double x = p.pos[i][0], z = p.pos[i][1], sh = std::sinh(k * depth);
    p.vel[i][0] = -amplitude * w * std::sin(k * x) * std::cosh(k * z) / sh;
    p.vel[i][1] = amplitude * w * std::cos(k * x) * std::sinh(k * z) / sh;
  }
  for (int step = 0; step < n; ++step) {
    s.step(1e9);
    EXPECT_EQ(s.last_dt(), dt); // a fixed step: dt_max is below the adaptive step throughout
  }
  EXPECT_EQ(s.wall_crossings(), 0u); // no safeguard reflection: a smooth trajectory
  std::vector<Vec<2>> x(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    x[p.id[i]] = p.pos[i];
  return x;
}

// dt = 5e-4 s (0.9 of the adaptive step C_cfl eps / c0 = 5.5e-4 s) to 6.25e-5 s, 100 to 800
// steps to t = 0.05 s (0.1 wave period; sound crosses the depth 2.9 times, so the acoustic
// adjustment of the initial state is in the error too); reference: RK3 at dt / 32 (3200 steps).
TEST(IntegratorOrder, StandingWaveConvergesAtTheNominalOrder) {
  const double dt = 5e-4, t_end = 0.05;
  const int n = static_cast<int>(std::lround(t_end / dt));
  const std::vector<Vec<2>> ref = standing_wave_positions("rk3", dt / 32, 32 * n);
  for (const auto& [integrator, nominal] :
       {std::pair{"rk2", 2.0}, std::pair{"rk3", 3.0}, std::pair{"kdk", 2.0}}) {
    std::vector<double> e;
    for (int h = 1; h <= 8; h *= 2) {
      const std::vector<Vec<2>> x = standing_wave_positions(integrator, dt / h, n * h);
      double err = 0.0;
      for (std::size_t i = 0; i < x.size(); ++i)
        err = std::max(err, norm(x[i] - ref[i]));
      e.push_back(err);
    }
    print_orders((std::string("2D standing wave, ") + integrator).c_str(), e);
    // Measured: RK2 1.991 1.989 1.994, RK3 3.065 3.032 2.987, KDK 1.965 2.013 2.014 (errors
    // 1.8e-8 to 2.9e-10 m, 1.4e-9 to 2.6e-12 m, 4.5e-8 to 7.0e-10 m; KDK evaluated at u^{n+1/2}
    // instead of the predicted u*: 1.016 1.006 1.003, errors 1.5e-6 to 1.8e-7 m). Allowed: within 0.15 of the nominal order.
    // (Without the density flux: RK2 2.088 1.989 1.983, RK3 3.022 3.020 3.031. With it, from dt
    // = 2.5e-4 s, RK3 gives 3.02 2.90 2.40: below errors of 1e-12 m another non-smooth term shows,
    // most likely the kink of c_ij = max(c_i, c_j). With a = 1 cm pairs reach the cut-off again and
    // RK3 falls to 1.6 0.86 0.82.)
    for (double p : orders(e))
      EXPECT_NEAR(p, nominal, 0.15) << integrator;
  }
}

} // namespace
