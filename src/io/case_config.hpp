#pragma once
// The case description as read from a TOML case file (docs/case-file.md), before any particle
// exists. Vectors are stored with `dimension` components; the last one is vertical.
#include <optional>
#include <string>
#include <vector>

namespace houle {

/// Prescribed motion of a wall. `type` selects the law; its keys are documented per type
/// (docs/case-file.md, docs/wave-flume.md). Every law is a displacement s(t) along `direction`.
struct MotionSpec {
  std::string type = "fixed"; ///< "fixed" | "sinusoidal" | "piston_regular" | "piston_solitary"
                              ///< | "piston_focused" | "time_series"
  // sinusoidal: x_w(t) = x_w(0) + direction * amplitude * ramp(t) * sin(2 pi t / period)
  // piston_regular: s(t) = (S/2) ramp(t) sin(2 pi t / period), S from Biesel for height = 2 a
  double amplitude = 0.0;        ///< m (sinusoidal; piston_regular: the wave amplitude H/2)
  double period = 1.0;           ///< s
  double ramp_periods = 0.0;     ///< number of periods of the smooth start-up ramp (piston_regular:
                                 ///< the parser fills 3 when absent)
  std::vector<double> direction; ///< unit vector; defaults to the wall normal
  // wave-makers (src/waves/piston_wavemaker.hpp)
  std::optional<double> height; ///< wave height H (piston_regular), A (piston_solitary) (m)
  std::vector<double> heights;  ///< solitary wave heights A_n (piston_focused) (m)
  std::optional<double> depth;  ///< water depth h at the paddle (m); parser: water depth at wall
  std::optional<double> focus_distance; ///< x_f from the paddle (piston_focused) (m)
  std::optional<double> focus_time;     ///< t_f (piston_focused) (s)
  double start_time = 0.0;              ///< delay of the solitary wave (piston_solitary) (s)
  // time_series (src/waves/time_series_motion.hpp)
  std::string file; ///< two columns time, displacement; the parser makes it absolute
  std::vector<double> series_time, series_displacement; ///< the file's data, read by the parser
};

struct WallSpec {
  std::string name;
  std::vector<double> point;  ///< a point of the wall plane at t = 0 (m)
  std::vector<double> normal; ///< normal into the fluid (normalised by the parser)
  MotionSpec motion;
  int line = 0; ///< line of the [[wall]] table in the case file, for messages
};

/// A solid of any shape in the fluid (docs/geometry.md): an obstacle, a breakwater, a slope. It
/// acts through wall particles (scheme.wall_model = "particles").
struct SolidSpec {
  std::string name;
  std::string type = "box";                  ///< "box" | "polygon" (2D) | "stl" (3D)
  std::vector<double> min;                   ///< box corner (m)
  std::vector<double> max;                   ///< box corner (m)
  std::vector<std::vector<double>> vertices; ///< polygon vertices, in either order (m)
  std::string file;                          ///< STL file; absolute once read
  double scale = 1.0;                        ///< STL coordinates times scale, plus offset (m)
  std::vector<double> offset;                ///< (m); zero by default
  MotionSpec motion;                         ///< [solid.motion]; its direction is required
  int line = 0;
};

struct FluidSpec {
  std::string type = "box";                  ///< "box" | "polygon" (2D only)
  std::vector<double> min;                   ///< box corner (m)
  std::vector<double> max;                   ///< box corner (m)
  std::vector<std::vector<double>> vertices; ///< polygon vertices, counter-clockwise or not (m)
  std::vector<double> velocity;              ///< initial velocity (m/s); zero by default
  bool hydrostatic = true; ///< initial pressure rho0 g (z_top - z) if true, zero otherwise
  int line = 0;
};

struct ProbeSpec {
  std::string name;
  std::vector<double> point; ///< where the pressure is interpolated (m)
  double diameter = 0.0;  ///< sensing area on a wall (m): a disk (3D), a segment (2D); 0 = a point
  double filter_ms = 0.0; ///< moving-average window of the filtered column (ms); 0 = none
  int line = 0;
};

struct GaugeSpec {
  std::string name;
  std::vector<double> position; ///< horizontal coordinates (dimension - 1 values) (m)
  int line = 0;
};

struct SimulationSpec {
  int dimension = 2;
  double dx = 0.0;           ///< particle spacing (m), required
  double eps_over_dx = 1.33; ///< smoothing length over spacing
  double rho0 = 1000.0;      ///< reference density (kg/m^3)
  std::optional<double> c0;  ///< artificial sound speed (m/s); if unset, c0_factor sqrt(g H)
  double c0_factor = 10.0;
  std::vector<double> gravity;    ///< defaults to -9.81 along the last axis
  double t_end = 0.0;             ///< s, required
  double cfl = 0.3;               ///< acoustic Courant number C_cfl (scheme.md 4)
  double force_factor = 0.25;     ///< C_f of the force criterion (scheme.md 4)
  std::string integrator = "rk3"; ///< "rk3" | "rk2" (SSP Runge-Kutta) | "kdk" (kick-drift-kick)
  std::optional<double> dt_max;   ///< optional cap on the time step (s)
};

struct SchemeSpec {
  std::string preset = "houle";              ///< defaults of the other keys (io/case_schema.cpp)
  std::string density_diffusion = "rusanov"; ///< "rusanov" | "delta" | "riemann" | "none"
  double eta_flux = 1.0;                     ///< coefficient of the Rusanov flux (scheme.md 2)
  double delta = 0.1;                        ///< coefficient of delta-SPH (scheme.md 10)
  double riemann_limiter = 0.0;              ///< Riemann dissipation's limiter (scheme.md 10)
  double shifting = 0.0;                     ///< particle shift coefficient (scheme.md 2.2)
  double shifting_clumping = 0.0;            ///< its anti-clumping weight (scheme.md 2.2)
  double shifting_wall_gap = 0.25;           ///< the shift's gap off wall particles, in dx
  std::string shifting_surface = "none";     ///< "none" | "tangential": the surface band's shift
  std::string flux_jump = "hydrostatic";     ///< "hydrostatic" | "plain" | "linear" (scheme.md 2)
  bool ghost_hydrostatic = true;             ///< hydrostatic ghost density (scheme.md 3)
  std::string wall_model = "mirror";         ///< "mirror" | "particles" (scheme.md 3)
  std::string wall_velocity = "wall";        ///< "wall" | "mirror" | "no-slip" (wall particles)
  double artificial_viscosity = 0.0;         ///< Monaghan alpha; 0 = off
};

/// A wave-absorbing damping zone (src/waves/damping_zone.hpp) from `start` to `start + length`
/// along the horizontal axis `axis`.
struct DampingSpec {
  double start = 0.0;               ///< m
  double length = 0.0;              ///< m
  int axis = 0;                     ///< 0 = x (the flume axis); 1 = y in 3D
  std::optional<double> relaxation; ///< beta at the end (1/s); parser: sqrt(|g| / H)
  int line = 0;
};

struct DomainSpec {
  std::vector<double> min; ///< particles leaving [min, max] stop the run; empty = automatic
  std::vector<double> max;
};

struct OutputSpec {
  std::string dir = "out";
  double interval = 0.0;             ///< s between particle (VTU) outputs; 0 = t_end / 20
  std::vector<std::string> fields;   ///< empty = every field
  std::string compression = "none";  ///< "none" | "zlib": how the VTU snapshots' data is stored
  double probe_interval = 0.0;       ///< s between probe samples; 0 = every output interval / 10
  double gauge_interval = 0.0;       ///< s between gauge samples; 0 = like probe_interval
  double diagnostics_interval = 0.0; ///< s between diagnostics rows; 0 = like probe_interval
  double checkpoint_interval = 0.0;  ///< simulated s between checkpoints; 0 = none on that clock
  double checkpoint_wall_interval = 1800.0; ///< wall-clock s between checkpoints; 0 = none
  int checkpoint_keep = 3;                  ///< checkpoints kept in OUT_DIR/checkpoints, the newest
  bool forces = false;         ///< write forces.csv: wall forces, impulses, fluid momentum
  double force_interval = 0.0; ///< s between rows of forces.csv; 0 = like probe_interval
  /// "interpolated": series rows between the steps' ends (probes/sample_schedule.hpp); "exact":
  /// the steps land on every instant of every series
  std::string sampling = "interpolated";
};

/// How a run on several processes shares the work (src/parallel/, docs/cluster.md); ignored on
/// one process.
struct ParallelSpec {
  int rebalance_interval = 50;      ///< steps between checks of the load balance; 0 = never
  double rebalance_threshold = 1.1; ///< rebalance when max/mean cost of the processes exceeds it
};

struct CaseConfig {
  std::string source; ///< path of the case file, for messages
  SimulationSpec simulation;
  SchemeSpec scheme;
  DomainSpec domain;
  OutputSpec output;
  ParallelSpec parallel;
  std::vector<FluidSpec> fluids;
  std::vector<WallSpec> walls;
  std::vector<SolidSpec> solids;
  std::vector<ProbeSpec> probes;
  std::vector<GaugeSpec> gauges;
  std::vector<DampingSpec> dampings;
};

} // namespace houle
