#include "app/check.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <omp.h>

#include "app/progress.hpp"
#include "sim/case_setup.hpp"
#include "sim/runner.hpp"

namespace houle::app {

namespace {

template <int D> CaseEstimate estimate(const CaseConfig& c) {
  auto solver = make_solver<D>(c);
  const auto& o = solver.options();
  solver.compute_rates(0.0);
  double max_a = 0.0, max_u = 0.0;
  for (std::size_t i = 0; i < solver.particles().size(); ++i) {
    max_a = std::max(max_a, norm(solver.acceleration()[i]));
    max_u = std::max(max_u, norm(solver.particles().vel[i]));
  }
  CaseEstimate e;
  e.source = c.source;
  e.dimension = D;
  e.fluid_particles = solver.particles().size();
  e.ghost_particles = solver.max_ghosts();
  e.wall_model = c.scheme.wall_model;
  std::vector<std::size_t> laid(solver.walls().size(), 0);
  for (std::uint32_t w : solver.wall_particles().wall)
    ++laid[w];
  for (std::size_t w = 0; w < solver.walls().size(); ++w) {
    const auto& wall = solver.walls()[w];
    BoundaryInfo b{wall.name, "plane", laid[w], 0, 0.0};
    if (!wall.is_plane()) {
      b.shape = c.solids[w - c.walls.size()].type;
      b.faces = wall.solid->faces();
      b.measure = wall.solid->measure();
    }
    e.boundaries.push_back(b);
  }
  e.dx = o.dx;
  e.eps = o.eps;
  e.c0 = o.c0;
  e.water_depth = water_depth(c);
  e.initial_dt = std::min(adaptive_time_step(o.limits, o.eps, o.c0, max_u, max_a), o.dt_max);
  e.t_end = c.simulation.t_end;
  e.steps = std::ceil(e.t_end / e.initial_dt);
  const double pairs_per_step = static_cast<double>(solver.pair_interactions());
  e.neighbours_per_particle =
      pairs_per_step / static_cast<double>(std::max<std::size_t>(1, e.fluid_particles));
  // A rough cost model, pair interactions per second and thread for a whole stage: 69 M measured
  // per CPU second on the 2D dam break of bench/dambreak_2d_large.toml, about 41 M in the 3D
  // pair loop benchmark (docs/performance.md); a little below, for ghosts and the update.
  const double stages = c.simulation.integrator == "rk3" ? 3.0 : 2.0;
  const double rate = D == 2 ? 6e7 : 3.5e7;
  e.threads = omp_get_max_threads();
  e.estimated_seconds = e.steps * stages * pairs_per_step / (rate * e.threads);
  e.warnings = case_warnings(c);
  return e;
}

} // namespace

CaseEstimate estimate_case(const CaseConfig& c) {
  return c.simulation.dimension == 2 ? estimate<2>(c) : estimate<3>(c);
}

std::string check_text(const CaseEstimate& e) {
  std::string s = fmt::format("case {}: {}D, valid\n", e.source, e.dimension);
  s += fmt::format("  fluid particles   {}\n", e.fluid_particles);
  const bool particles = e.wall_model == "particles";
  s += fmt::format("  {:<18}{} (at t = 0)\n", particles ? "wall particles" : "ghost particles",
                   e.ghost_particles);
  for (const BoundaryInfo& b : e.boundaries) {
    std::string what = b.shape;
    if (b.shape != "plane")
      what +=
          fmt::format(", {} {}, {} {:.6g} m{}", b.faces, e.dimension == 2 ? "edges" : "triangles",
                      e.dimension == 2 ? "area" : "volume", b.measure, e.dimension);
    s += fmt::format("    {:<16} {}", b.name, what);
    s += particles ? fmt::format(": {} wall particles laid\n", b.wall_particles) : "\n";
  }
  s += fmt::format("  dx = {} m, eps = {:.6g} m, support 3 eps = {:.6g} m\n", e.dx, e.eps,
                   3 * e.eps);
  s += fmt::format("  c0 = {:.4g} m/s, water depth H = {:.4g} m\n", e.c0, e.water_depth);
  s += fmt::format("  neighbours per particle {:.1f}\n", e.neighbours_per_particle);
  s += fmt::format("  initial dt = {:.3e} s, about {:.0f} steps to t_end = {} s\n", e.initial_dt,
                   e.steps, e.t_end);
  s += fmt::format("  estimated run time {} on {} thread{}\n",
                   ProgressReporter::format_seconds(e.estimated_seconds), e.threads,
                   e.threads == 1 ? "" : "s");
  return s;
}

nlohmann::json check_json(const CaseEstimate& e) {
  nlohmann::json boundaries = nlohmann::json::array();
  for (const BoundaryInfo& b : e.boundaries)
    boundaries.push_back({{"name", b.name},
                          {"shape", b.shape},
                          {"wall_particles", b.wall_particles},
                          {"faces", b.faces},
                          {"measure", b.measure}});
  return {{"format", 1},
          {"case", e.source},
          {"valid", true},
          {"dimension", e.dimension},
          {"fluid_particles", e.fluid_particles},
          {"ghost_particles", e.ghost_particles},
          {"dx", e.dx},
          {"eps", e.eps},
          {"support_radius", 3 * e.eps},
          {"c0", e.c0},
          {"water_depth", e.water_depth},
          {"neighbours_per_particle", e.neighbours_per_particle},
          {"initial_dt", e.initial_dt},
          {"steps", static_cast<long long>(e.steps)},
          {"t_end", e.t_end},
          {"threads", e.threads},
          {"estimated_seconds", e.estimated_seconds},
          {"wall_model", e.wall_model},
          {"boundaries", boundaries},
          {"warnings", e.warnings}};
}

} // namespace houle::app
