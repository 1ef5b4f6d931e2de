#include "app/check.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <omp.h>

#include "app/progress.hpp"
#include "integrate/kick_drift_kick.hpp"
#include "integrate/time_step.hpp"
#include "parallel/communicator.hpp"
#include "sim/case_setup.hpp"
#include "sim/runner.hpp"

namespace houle::app {

namespace {

/// A run's wall time over its steps' right-hand sides timed at t = 0 (estimate<D>).
constexpr double kRunOverStages = 1.45;

/// Right-hand sides a step of the case's integrator evaluates.
double stages(const CaseConfig& c) {
  return rhs_per_step(c.simulation.integrator);
}

/// The run time of a case too large to build, from the pair interactions of one right-hand side
/// and a rate per thread: 6e7 pair interactions per second in 2D, 3.5e7 in 3D (a little below the
/// rates of bench/dambreak_2d_large.toml and the 3D pair loop benchmark, docs/performance.md).
void estimate_time(const CaseConfig& c, int dim, double pairs_per_step, CaseEstimate& e) {
  const double rate = dim == 2 ? 6e7 : 3.5e7;
  e.threads = omp_get_max_threads();
  e.estimated_seconds = e.steps * stages(c) * pairs_per_step / (rate * e.threads);
}

/// A case too large to build for a check (CaseEstimate::kBuildLimit): the figures of its
/// lattice. The neighbours within 3 eps of a lattice point inside the water (as pair interactions
/// per particle count them: each pair from both sides); the
/// time step of water at its blocks' largest speed under gravity alone.
template <int D> void estimate_from_lattice(const CaseConfig& c, CaseEstimate& e) {
  const SimulationSpec& s = c.simulation;
  e.built = false;
  e.dimension = D;
  e.fluid_particles = static_cast<std::size_t>(e.memory.fluid_particles);
  e.wall_model = c.scheme.wall_model;
  for (const auto& w : c.walls)
    e.boundaries.push_back({w.name, "plane", 0, 0, 0.0});
  for (const auto& solid : c.solids)
    e.boundaries.push_back({solid.name, solid.type, 0, 0, 0.0});
  e.dx = s.dx;
  e.eps = s.eps_over_dx * s.dx;
  e.c0 = sound_speed(c);
  e.water_depth = water_depth(c);
  const double r = 3.0 * s.eps_over_dx; // the support in dx
  const double pi = std::acos(-1.0);
  e.neighbours_per_particle = D == 2 ? pi * r * r : 4.0 / 3.0 * pi * r * r * r;
  double max_u = 0.0;
  for (const auto& f : c.fluids) {
    double u2 = 0.0;
    for (double v : f.velocity)
      u2 += v * v;
    max_u = std::max(max_u, std::sqrt(u2));
  }
  const TimeStepLimits limits{s.cfl, s.force_factor};
  e.initial_dt = adaptive_time_step(limits, e.eps, e.c0, max_u, gravity_magnitude(c));
  if (s.dt_max) e.initial_dt = std::min(e.initial_dt, *s.dt_max);
  e.t_end = s.t_end;
  e.steps = std::ceil(e.t_end / e.initial_dt);
  estimate_time(c, D, e.neighbours_per_particle * static_cast<double>(e.fluid_particles), e);
}

template <int D> CaseEstimate estimate(const CaseConfig& c) {
  CaseEstimate e;
  e.source = c.source;
  e.memory = estimate_memory(c, parallel::Communicator::world().size());
  e.memory_available = memory_available();
  e.compression = c.output.compression == "zlib";
  e.warnings = case_warnings(c);
  if (e.memory.fluid_particles > CaseEstimate::kBuildLimit) {
    estimate_from_lattice<D>(c, e);
    return e;
  }
  auto solver = make_solver<D>(c);
  const auto& o = solver.options();
  solver.compute_rates(0.0);
  // The cost of a right-hand side measured on this machine and thread count: the median of
  // three evaluations after the first (which allocates). A run's step costs more than its
  // stages' right-hand sides at t = 0 (the update, the walls' checks, the outputs, the particles
  // leaving the lattice's order, the steps shortening as the water speeds up): x 1.69 measured
  // on cases/dam_break_2d.toml (1 thread) and x 1.25 on cases/dam_break_3d.toml to t = 0.1 s
  // (2 threads); kRunOverStages is their middle (docs/running.md, "houle check").
  std::array<double, 3> seconds{};
  for (double& t : seconds) {
    const auto start = std::chrono::steady_clock::now();
    solver.compute_rates(0.0);
    t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  std::sort(seconds.begin(), seconds.end());
  const double rhs_seconds = seconds[1];
  double max_a = 0.0, max_u = 0.0;
  for (std::size_t i = 0; i < solver.particles().size(); ++i) {
    max_a = std::max(max_a, norm(solver.acceleration()[i]));
    max_u = std::max(max_u, norm(solver.particles().vel[i]));
  }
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
  const double pairs_per_step = static_cast<double>(solver.pair_interactions()) / 4.0;
  e.neighbours_per_particle =
      pairs_per_step / static_cast<double>(std::max<std::size_t>(1, e.fluid_particles));
  e.threads = omp_get_max_threads();
  e.rhs_seconds = rhs_seconds;
  e.estimated_seconds = e.steps * stages(c) * rhs_seconds * kRunOverStages;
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
  if (e.built)
    s += fmt::format("  {:<18}{} (at t = 0)\n", particles ? "wall particles" : "ghost particles",
                     e.ghost_particles);
  else
    s += fmt::format("  not built for the check (more than {} fluid particles): the figures "
                     "below are the lattice's\n",
                     CaseEstimate::kBuildLimit);
  for (const BoundaryInfo& b : e.boundaries) {
    std::string what = b.shape;
    if (b.shape != "plane" && e.built)
      what +=
          fmt::format(", {} {}, {} {:.6g} m{}", b.faces, e.dimension == 2 ? "edges" : "triangles",
                      e.dimension == 2 ? "area" : "volume", b.measure, e.dimension);
    s += fmt::format("    {:<16} {}", b.name, what);
    s += particles && e.built ? fmt::format(": {} wall particles laid\n", b.wall_particles) : "\n";
  }
  s += fmt::format("  dx = {} m, eps = {:.6g} m, support 3 eps = {:.6g} m\n", e.dx, e.eps,
                   3 * e.eps);
  s += fmt::format("  c0 = {:.4g} m/s, water depth H = {:.4g} m\n", e.c0, e.water_depth);
  s += fmt::format("  neighbours per particle {:.1f}\n", e.neighbours_per_particle);
  s += fmt::format("  initial dt = {:.3e} s, about {:.0f} steps to t_end = {} s\n", e.initial_dt,
                   e.steps, e.t_end);
  s += fmt::format(
      "  estimated run time {} on {} thread{}{}\n",
      ProgressReporter::format_seconds(e.estimated_seconds), e.threads, e.threads == 1 ? "" : "s",
      e.rhs_seconds > 0 ? fmt::format(" ({:.3g} s a right-hand side, measured here)", e.rhs_seconds)
                        : " (from a typical rate: the case is too large to build for a check)");
  const MemoryEstimate& m = e.memory;
  s += fmt::format("  memory about {}{}{}\n", format_bytes(m.run_bytes),
                   m.processes > 1 ? fmt::format(" per process ({} processes)", m.processes) : "",
                   e.memory_available ? fmt::format(" of the {} this machine has free",
                                                    format_bytes(*e.memory_available))
                                      : "");
  if (e.memory_available && m.run_bytes > *e.memory_available)
    s += "  NOT ENOUGH MEMORY: houle run refuses this case here (a larger dx, more processes "
         "under mpirun, or a machine with more memory)\n";
  s += fmt::format("  outputs up to {} on disk: {} snapshots of {}{}, {} checkpoint{} of {}\n",
                   format_bytes(m.disk_bytes()), m.snapshots, format_bytes(m.snapshot_bytes),
                   e.compression ? " before compression" : "", m.checkpoints_kept,
                   m.checkpoints_kept == 1 ? "" : "s", format_bytes(m.checkpoint_bytes));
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
          {"rhs_seconds", e.rhs_seconds},
          {"wall_model", e.wall_model},
          {"boundaries", boundaries},
          {"warnings", e.warnings},
          {"built", e.built},
          {"memory",
           {{"run_bytes", e.memory.run_bytes},
            {"processes", e.memory.processes},
            {"available_bytes",
             e.memory_available ? nlohmann::json(*e.memory_available) : nlohmann::json()},
            {"snapshot_bytes", e.memory.snapshot_bytes},
            {"snapshots", e.memory.snapshots},
            {"checkpoint_bytes", e.memory.checkpoint_bytes},
            {"checkpoints_kept", e.memory.checkpoints_kept},
            {"disk_bytes", e.memory.disk_bytes()}}}};
}

} // namespace houle::app
