#include "sim/memory_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <sstream>
#include <sys/resource.h>

#include "core/fluid_lattice.hpp"

namespace houle {

namespace {

/// A number after `key` in a file of "key value" lines (/proc/meminfo, /proc/self/status: kB).
std::optional<double> field_kb(const char* file, const std::string& key) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key, 0) == 0) {
      std::istringstream s(line.substr(key.size()));
      double kb = 0.0;
      if (s >> kb) return kb * 1024.0;
    }
  return std::nullopt;
}

/// The first number of a file (cgroup's memory.max, memory.current); nullopt for "max" or none.
std::optional<double> file_number(const char* file) {
  std::ifstream in(file);
  double v = 0.0;
  if (in >> v) return v;
  return std::nullopt;
}

/// Bytes per particle of a snapshot (io/vtu_writer.hpp): the points (3 Float64 in 2D and 3D),
/// the vertex cells (Int32 connectivity and offset, UInt8 type) and each field (id: UInt32).
double snapshot_bytes_per_particle(const OutputSpec& o) {
  const auto wants = [&](const char* f) {
    return o.fields.empty() || std::find(o.fields.begin(), o.fields.end(), f) != o.fields.end();
  };
  double b = 24.0 + 9.0;
  for (const auto& [name, size] :
       {std::pair{"velocity", 24.0}, std::pair{"density", 8.0}, std::pair{"pressure", 8.0},
        std::pair{"mass", 8.0}, std::pair{"id", 4.0}})
    if (wants(name)) b += size;
  return b;
}

} // namespace

std::uint64_t fluid_particle_count(const CaseConfig& c) {
  const int dim = c.simulation.dimension;
  const double dx = c.simulation.dx;
  std::uint64_t n = 0;
  for (const FluidSpec& f : c.fluids) {
    if (f.type == "polygon") {
      for_each_lattice_point(f, dim, dx, [&](const std::vector<double>&) { ++n; });
      continue;
    }
    std::uint64_t block = 1;
    for (int k = 0; k < dim; ++k)
      block *= static_cast<std::uint64_t>(lattice_count(f.min[static_cast<std::size_t>(k)],
                                                        f.max[static_cast<std::size_t>(k)], dx));
    n += block;
  }
  return n;
}

MemoryEstimate estimate_memory(const CaseConfig& c, int processes) {
  MemoryEstimate e;
  const bool two = c.simulation.dimension == 2;
  e.fluid_particles = fluid_particle_count(c);
  e.processes = std::max(processes, 1);
  const double n = static_cast<double>(e.fluid_particles);
  const double per_process =
      e.processes == 1 ? n : n / e.processes * (1.0 + MemoryEstimate::kHaloShare);
  // The kick-drift-kick integrator's own arrays (sim/solver.hpp: the carried evaluation state,
  // the half-step velocity and density, the step's starting rates; 88 B a particle in 2D, 120 in
  // 3D) and its checkpoint records while one is written: measured +205 B a particle in 2D
  // (bench/dambreak_2d_large.toml, 0.01 s, 2 threads: peaks 82.6 against 58.2 MiB with rk3),
  // rounded up; 3D scaled from the array sizes (not measured).
  const double kdk = c.simulation.integrator == "kdk" ? (two ? 210.0 : 290.0) : 0.0;
  e.run_bytes =
      MemoryEstimate::kBaseBytes +
      per_process *
          ((two ? MemoryEstimate::kBytesPerParticle2D : MemoryEstimate::kBytesPerParticle3D) + kdk);
  const OutputSpec& o = c.output;
  const double t_end = c.simulation.t_end;
  const double interval = o.interval > 0.0 ? o.interval : t_end / 20.0;
  // t = 0, every interval, and t_end when it is not one of them (sim/runner.cpp).
  const double whole = std::floor(t_end / interval + 1e-9);
  e.snapshots = static_cast<std::uint64_t>(whole) + 1 + (t_end > whole * interval * (1 + 1e-9));
  e.snapshot_bytes = n * snapshot_bytes_per_particle(o);
  // A checkpoint: 52 B per particle in 2D, 68 in 3D (docs/running.md, "Checkpoint files"), and
  // the kick-drift-kick's carried rates and evaluation state, 8 doubles in 2D, 11 in 3D.
  e.checkpoint_bytes =
      n * ((two ? 52.0 : 68.0) + (c.simulation.integrator == "kdk" ? (two ? 64.0 : 88.0) : 0.0));
  const std::uint64_t written =
      o.checkpoint_interval > 0.0
          ? static_cast<std::uint64_t>(std::floor(t_end / o.checkpoint_interval)) + 1
          : 1;
  e.checkpoints_kept =
      std::min<std::uint64_t>(written, static_cast<std::uint64_t>(o.checkpoint_keep));
  return e;
}

std::optional<double> memory_available() {
  std::optional<double> least = field_kb("/proc/meminfo", "MemAvailable:");
  const auto take = [&](double v) { least = least ? std::min(*least, v) : v; };
  if (const auto max = file_number("/sys/fs/cgroup/memory.max")) {
    const double used = file_number("/sys/fs/cgroup/memory.current").value_or(0.0);
    take(std::max(*max - used, 0.0));
  }
  rlimit r{};
  if (getrlimit(RLIMIT_AS, &r) == 0 && r.rlim_cur != RLIM_INFINITY) {
    const double mapped = field_kb("/proc/self/status", "VmSize:").value_or(0.0);
    take(std::max(static_cast<double>(r.rlim_cur) - mapped, 0.0));
  }
  return least;
}

std::string format_bytes(double b) {
  if (b >= 1e12) return fmt::format("{:.3g} TB", b / 1e12);
  if (b >= 1e9) return fmt::format("{:.3g} GB", b / 1e9);
  if (b >= 1e6) return fmt::format("{:.3g} MB", b / 1e6);
  if (b >= 1e3) return fmt::format("{:.3g} kB", b / 1e3);
  return fmt::format("{:.0f} B", b);
}

} // namespace houle
