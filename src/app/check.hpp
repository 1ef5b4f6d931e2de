#pragma once
// `houle check CASE [--set ...] [--json]`: the case validated, its particle counts, resolution,
// initial time step and a rough run-time estimate, as text or as one JSON object for the tools
// (docs/running.md, "houle check --json").
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "io/case_file.hpp"
#include "sim/memory_estimate.hpp"

namespace houle::app {

/// A wall or solid of the case, as `houle check` lists it.
struct BoundaryInfo {
  std::string name;
  std::string shape;              ///< "plane", "box", "polygon" or "stl"
  std::size_t wall_particles = 0; ///< laid at t = 0 (wall_model = "particles"; 0 otherwise)
  std::size_t faces = 0;          ///< a solid's edges (2D) or triangles (3D); 0 for a plane
  double measure = 0.0;           ///< a solid's area (2D, m^2) or volume (3D, m^3)
};

/// What `houle check` reports of a valid case.
struct CaseEstimate {
  std::string source; ///< the case file
  int dimension = 0;  ///< 2 or 3
  std::size_t fluid_particles = 0;
  std::size_t ghost_particles = 0;      ///< at t = 0: mirror ghosts, or the wall particles in use
  std::string wall_model;               ///< "mirror" or "particles"
  std::vector<BoundaryInfo> boundaries; ///< the walls, then the solids, in case order
  double dx = 0.0;                      ///< particle spacing (m)
  double eps = 0.0;                     ///< smoothing length (m)
  double c0 = 0.0;                      ///< numerical speed of sound (m/s)
  double water_depth = 0.0;             ///< H (m)
  double neighbours_per_particle = 0.0;
  double initial_dt = 0.0; ///< s
  double steps = 0.0;      ///< about t_end / initial_dt
  double t_end = 0.0;      ///< s
  int threads = 1;         ///< OpenMP threads of the estimate
  double estimated_seconds = 0.0;
  double rhs_seconds = 0.0; ///< one right-hand side of the case timed here; 0 when not built
  std::vector<std::string> warnings; ///< case_warnings()
  MemoryEstimate memory;             ///< sim/memory_estimate.hpp
  std::optional<double> memory_available;
  /// false: the case was too large to build for a check (kBuildLimit): the ghosts, neighbours
  /// and time step are those of the lattice, not measured on the built case.
  bool built = true;
  bool compression = false; ///< output.compression = "zlib": the snapshots are smaller
  /// Above this many fluid particles `houle check` does not build the case (it would take the
  /// set-up's time and memory): it counts the lattice and estimates from it.
  static constexpr std::uint64_t kBuildLimit = 4'000'000;
};

/// Builds the case's solver at t = 0 and estimates its cost.
CaseEstimate estimate_case(const CaseConfig& c);

/// The text `houle check` prints.
std::string check_text(const CaseEstimate& e);

/// The object `houle check --json` prints (keys in docs/running.md).
nlohmann::json check_json(const CaseEstimate& e);

} // namespace houle::app
