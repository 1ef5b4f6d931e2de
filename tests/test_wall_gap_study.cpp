// Study (disabled; docs/validation/wall-particles.md, "What draws the water onto the walls"): what
// holds a fluid particle off a wall of wall particles, by its distance to the wall. The 2D dam
// break (cases/dam_break_2d.toml) with the low-dissipation preset, at dx = $HOULE_GAP_DX (default
// 0.015 m) to t sqrt(g/H) = 8.6, with the extra overrides of $HOULE_STUDY_OVERRIDES (';'
// separated). It prints the safeguard's crossings per wall in 0.1 s bins, and, for the fluid
// particles within dx of the wall $HOULE_GAP_WALL (default "bottom") at the start of each step, by
// distance d/dx: the normal acceleration from the wall particles' and from the fluid's pressure
// (the pair sum -(1/rho_i) sum_j (P_i + P_j) grad_i W_ij V_j . n), the net with gravity, the
// pressure, the share in tension, the normal velocity, the fluid neighbours and the wall particles'
// Shepard mean pressure.
//   build/houle_tests --gtest_also_run_disabled_tests --gtest_filter=WallGap.DISABLED_Study
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <gtest/gtest.h>
#include <string>
#include <vector>

#include "scheme_variants.hpp"
#include "shipped_case.hpp"
#include "sim/case_setup.hpp"

namespace houle {
namespace {

TEST(WallGap, DISABLED_Study) {
  const char* dx_env = std::getenv("HOULE_GAP_DX");
  const char* wall_env = std::getenv("HOULE_GAP_WALL");
  const double dx = dx_env ? std::atof(dx_env) : 0.015;
  const std::string wall_name = wall_env ? wall_env : "bottom";
  constexpr double kG = 9.81, kH = 0.3, kRho0 = 1000.0;
  std::vector<std::string> o{"simulation.dx=" + std::to_string(dx),
                             "simulation.t_end=" + std::to_string(8.6 * std::sqrt(kH / kG)),
                             "scheme.preset=\"low-dissipation\""};
  if (std::getenv("HOULE_STUDY_OVERRIDES")) {
    const test::SchemeVariant v = test::study_variants().front();
    o.insert(o.end(), v.overrides.begin(), v.overrides.end());
  }
  const CaseConfig c = test::shipped_case("dam_break_2d.toml", o);
  Solver<2> s = make_solver<2>(c);
  std::size_t wall = s.walls().size();
  for (std::size_t k = 0; k < s.walls().size(); ++k)
    if (s.walls()[k].name == wall_name) wall = k;
  ASSERT_LT(wall, s.walls().size()) << "no wall named " << wall_name;
  const Vec<2> n = s.walls()[wall].normal;
  const auto& kernel = s.kernel();

  constexpr int kBins = 7;
  constexpr std::array<double, kBins + 1> kEdges{0.0, 0.1, 0.25, 0.4, 0.5, 0.6, 0.75, 1.0};
  struct Bin {
    double samples = 0, a_wall = 0, a_fluid = 0, p = 0, tension = 0, u_n = 0, neighbours = 0,
           p_wall = 0;
  };
  std::array<Bin, kBins> bins{};
  constexpr int kTimeBins = 15;
  std::vector<std::array<std::uint64_t, kTimeBins>> per_time(
      s.walls().size(), std::array<std::uint64_t, kTimeBins>{});
  std::vector<std::uint64_t> last(s.walls().size(), 0);
  double particle_steps = 0;

  while (s.time() < c.simulation.t_end) {
    s.step(c.simulation.t_end, [&](double t, double, const NeighborView<2>& v) {
      const WallState<2> w = s.walls()[wall].at(t);
      for (std::size_t k = 0; k < v.size(); ++k) {
        if (v.is_ghost(k)) continue;
        const double d = w.distance(v.position(k)) / dx;
        if (d >= 1.0) continue;
        int b = 0;
        while (b + 1 < kBins && d >= kEdges[static_cast<std::size_t>(b) + 1])
          ++b;
        const double pk = v.pressure(k);
        double a_wall = 0, a_fluid = 0, neighbours = 0, spw = 0, sw = 0;
        v.for_each_near(v.position(k), kernel.radius2(),
                        [&](std::uint32_t l, const Vec<2>& x, double r2) {
                          if (l == k) return;
                          const double a = -(pk + v.pressure(l)) * kernel.gradient_factor(r2) *
                                           v.vol[l] * dot(x, n) / v.rho[k];
                          if (v.is_ghost(l)) {
                            a_wall += a;
                            spw += v.pressure(l) * kernel.value(r2);
                            sw += kernel.value(r2);
                          } else {
                            a_fluid += a;
                            neighbours += 1;
                          }
                        });
        Bin& B = bins[static_cast<std::size_t>(b)];
        B.samples += 1;
        B.a_wall += a_wall / kG;
        B.a_fluid += a_fluid / kG;
        B.p += pk / (kRho0 * kG * dx);
        B.tension += pk < 0 ? 1 : 0;
        B.u_n += dot(v.velocity(k), n) / std::sqrt(kG * kH);
        B.neighbours += neighbours;
        B.p_wall += sw > 0 ? spw / sw / (kRho0 * kG * dx) : 0;
      }
    });
    particle_steps += static_cast<double>(s.particles().size());
    const auto& crossings = s.wall_crossings_per_wall();
    const auto tb =
        static_cast<std::size_t>(std::min<double>(kTimeBins - 1, std::floor(s.time() / 0.1)));
    for (std::size_t k = 0; k < crossings.size(); ++k) {
      per_time[k][tb] += crossings[k] - last[k];
      last[k] = crossings[k];
    }
  }

  std::printf("dx %.4f m: %llu crossings (%.2e of %.3g particle-steps), deepest %.3g dx\n", dx,
              static_cast<unsigned long long>(s.wall_crossings()),
              static_cast<double>(s.wall_crossings()) / particle_steps, particle_steps,
              s.max_wall_penetration() / dx);
  std::printf("crossings per 0.1 s:");
  for (const Wall<2>& w : s.walls())
    std::printf(" %10s", w.name.c_str());
  std::printf("\n");
  for (std::size_t b = 0; b < kTimeBins; ++b) {
    std::printf("  %.1f-%.1f s        ", 0.1 * static_cast<double>(b),
                0.1 * static_cast<double>(b + 1));
    for (std::size_t k = 0; k < s.walls().size(); ++k)
      std::printf(" %10llu", static_cast<unsigned long long>(per_time[k][b]));
    std::printf("\n");
  }
  std::printf("wall '%s', d/dx: samples, a_n/g from wall particles, from fluid, net with gravity;"
              " P/(rho g dx); share P < 0; u_n/sqrt(gH); fluid neighbours; wall P/(rho g dx)\n",
              wall_name.c_str());
  const double g_n = dot(s.gravity(), n) / kG;
  for (std::size_t b = 0; b < kBins; ++b) {
    const Bin& B = bins[b];
    const double m = std::max(B.samples, 1.0);
    std::printf("[%.2f, %.2f) %9.0f %8.3f %8.3f %8.3f %8.3f %6.3f %9.4f %6.1f %8.3f\n", kEdges[b],
                kEdges[b + 1], B.samples, B.a_wall / m, B.a_fluid / m,
                (B.a_wall + B.a_fluid) / m + g_n, B.p / m, B.tension / m, B.u_n / m,
                B.neighbours / m, B.p_wall / m);
  }
}

} // namespace
} // namespace houle
