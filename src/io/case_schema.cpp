#include "io/case_schema.hpp"

#include <algorithm>
#include <fmt/format.h>

#include <cmath>
#include <type_traits>

namespace houle {

namespace {

// Storing a parsed value into a field of the matching C++ type. The parser has already checked
// the value against the key's kind, so std::get cannot fail for a consistent table.
void assign(double& field, const KeyValue& v) {
  field = std::get<double>(v);
}
void assign(int& field, const KeyValue& v) {
  field = static_cast<int>(std::get<std::int64_t>(v));
}
void assign(bool& field, const KeyValue& v) {
  field = std::get<bool>(v);
}
void assign(std::string& field, const KeyValue& v) {
  field = std::get<std::string>(v);
}
void assign(std::vector<double>& field, const KeyValue& v) {
  field = std::get<std::vector<double>>(v);
}
void assign(std::vector<std::vector<double>>& field, const KeyValue& v) {
  field = std::get<std::vector<std::vector<double>>>(v);
}
void assign(std::vector<std::string>& field, const KeyValue& v) {
  field = std::get<std::vector<std::string>>(v);
}
void assign(std::optional<double>& field, const KeyValue& v) {
  if (std::holds_alternative<std::monostate>(v)) {
    field.reset();
  } else {
    field = std::get<double>(v);
  }
}

KeyValue to_key_value(int v) {
  return static_cast<std::int64_t>(v);
}
KeyValue to_key_value(const std::optional<double>& v) {
  return v ? KeyValue{*v} : KeyValue{std::monostate{}};
}
template <class T> KeyValue to_key_value(const T& v) {
  return KeyValue{v};
}

template <class> struct MemberOf;
template <class S, class T> struct MemberOf<T S::*> { using Struct = S; };

template <auto Member> void set_member(KeyTarget target, const KeyValue& v) {
  using S = typename MemberOf<decltype(Member)>::Struct;
  assign(std::get<S*>(target)->*Member, v);
}

template <auto Member> KeyValue get_member(ConstKeyTarget target) {
  using S = typename MemberOf<decltype(Member)>::Struct;
  return to_key_value(std::get<const S*>(target)->*Member);
}

/// Fills the `set`/`get` pair of a key from a pointer to the member it is stored in.
template <auto Member> KeySpec bind(KeySpec spec) {
  spec.set = &set_member<Member>;
  spec.get = &get_member<Member>;
  return spec;
}

constexpr double inf = std::numeric_limits<double>::infinity();

// The table below uses designated initializers and leaves out the members whose defaults fit;
// GCC 12 still warns about them (GCC bug 96868) although every member has a default.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

KeyRange positive(std::string_view why) {
  return {.lo = 0.0, .lo_open = true, .why = why};
}
KeyRange non_negative(std::string_view why) {
  return {.lo = 0.0, .why = why};
}

std::vector<SectionSpec> make_sections() {
  return {
      {"simulation", false, true,
       "Physical and numerical parameters of the run: resolution, fluid, gravity, time stepping."},
      {"scheme", false, false,
       "Switches of the SPH scheme (docs/scheme.md sections 2 and 3). The defaults are the "
       "paper's scheme with houle's hydrostatic corrections."},
      {"domain", false, false,
       "The box particles must stay in: a particle leaving it stops the run. Give both `min` and "
       "`max`, or neither: the solver then chooses it."},
      {"output", false, false, "What is written, where, and how often."},
      {"parallel", false, false,
       "How a run on several processes (`mpirun -np N houle run`, docs/cluster.md) shares the "
       "work; ignored on one process. The domain is cut into slabs along its longest horizontal "
       "axis, first with equal particle counts; every `rebalance_interval` steps the processes "
       "compare their measured cost (the pair interactions of the last step plus one per "
       "particle) and, when the largest exceeds the mean by more than `rebalance_threshold`, "
       "the slab bounds are recut so that each slab gets an equal share of the cost."},
      {"fluid", true, true,
       "A block of fluid particles at rest on a square (cubic) lattice of spacing `dx`. A box "
       "holds the particles `min + (k + 1/2) dx` (per axis) that lie inside it; a polygon "
       "(2D only) holds the points of the same lattice, anchored at the lower corner of its "
       "bounding box, that lie inside it (a point within 1e-6 dx of an edge is outside, as one "
       "on a box's face is). Blocks must not overlap and no particle may lie behind a wall."},
      {"wall", true, false,
       "A plane slip wall, represented by ghost particles (docs/scheme.md section 3). The fluid "
       "is on the side the normal points to; for the lattice to fit, a block facing a wall "
       "should start at the wall so that its first particles are `dx/2` from it."},
      {"wall.motion", false, false,
       "Optional sub-table `[wall.motion]` of a `[[wall]]`: its prescribed motion, a "
       "displacement `s(t)` along `direction`, `x_w(t) = x_w(0) + direction * s(t)`. "
       "`sinusoidal`: `s = amplitude * ramp(t) * sin(2 pi t / period)`. The wave-makers "
       "(docs/wave-flume.md) start at `s(0) = 0`: `piston_regular` (keys `height` or `amplitude`, "
       "`period`, `depth`, `ramp_periods`): `s = (S/2) ramp(t) sin(2 pi t / period)` with Biesel's "
       "stroke `S`; `piston_solitary` (`height`, `depth`, `start_time`): Goring's trajectory; "
       "`piston_focused` (`heights`, `depth`, `focus_distance`, `focus_time`): solitary waves "
       "focused at one place and time; `time_series` (`file`): a two-column `time, displacement` "
       "file interpolated by a cubic Hermite spline. A key that the chosen type does not use is "
       "an error."},
      {"solid", true, false,
       "A solid of any shape standing in the fluid (docs/geometry.md): an obstacle, a step, a "
       "breakwater, a slope. It is filled once with wall particles on its own lattice (anchored "
       "at the corner of its bounding box, spacing `dx`) near its surface, and needs "
       "`scheme.wall_model = \"particles\"`. A box (2D or 3D), a simple polygon in the (x, z) "
       "plane (2D), or a closed triangulated surface from an STL file (3D). Its faces lying on a "
       "fixed [[wall]] (an obstacle on the floor) are not wetted. No fluid particle may start "
       "inside it; its force on the fluid is a column of forces.csv like a wall's."},
      {"solid.motion", false, false,
       "Optional sub-table `[solid.motion]` of a `[[solid]]`: its prescribed motion, the laws and "
       "keys of `[wall.motion]` (a piston wave-maker may be a solid), `direction` required: the "
       "solid and its wall particles are displaced by `direction * s(t)` and take its velocity."},
      {"probe", true, false,
       "A pressure probe: the pressure interpolated at a point, or averaged over a sensor's face "
       "on a wall (`diameter`), written to probes.csv, optionally with a low-pass filtered "
       "column (`filter_ms`; docs/wall-forces.md)."},
      {"gauge", true, false,
       "A free-surface elevation gauge: the height of the water column above a horizontal "
       "position, written to gauges.csv."},
      {"damping", true, false,
       "A wave-absorbing damping zone from `start` to `start + length` along the horizontal axis "
       "`axis` (docs/wave-flume.md): with `s` the progress into the zone (0 at its start, 1 at "
       "its end and beyond) and `q = s^2 (3 - 2 s)`, a particle's acceleration `a` becomes "
       "`(1 - q) a + q min(u.a, 0) u / |u|^2 - relaxation q u`: accelerations are cancelled "
       "progressively, decelerations along the velocity kept, and the velocity relaxed towards "
       "rest, so the zone only removes kinetic energy."},
  };
}

std::vector<KeySpec> make_listed_keys() {
  return {
      // [simulation]
      bind<&SimulationSpec::dimension>(
          {.section = "simulation",
           .key = "dimension",
           .kind = KeyKind::Int,
           .default_text = "2",
           .description = "2 for a vertical plane (x, z), 3 for (x, y, z)",
           .range = {.lo = 2, .hi = 3, .why = "houle simulates 2D and 3D flows only"}}),
      bind<&SimulationSpec::dx>({.section = "simulation",
                                 .key = "dx",
                                 .presence = Presence::Required,
                                 .default_text = "required",
                                 .units = "m",
                                 .description = "particle spacing of the initial lattice",
                                 .range = positive("the particle spacing in metres")}),
      bind<&SimulationSpec::eps_over_dx>(
          {.section = "simulation",
           .key = "eps_over_dx",
           .default_text = "1.33",
           .description = "smoothing length eps over dx; the kernel reaches 3 eps",
           .range = {.lo = 0.5,
                     .hi = 3.0,
                     .why = "below 0.5 a particle has too few neighbours for the kernel sums, "
                            "above 3 it has thousands and the run is needlessly slow"}}),
      bind<&SimulationSpec::rho0>({.section = "simulation",
                                   .key = "rho0",
                                   .default_text = "1000.0",
                                   .units = "kg/m^3",
                                   .description = "reference density of the fluid",
                                   .range = positive("a density must be positive")}),
      bind<&SimulationSpec::c0>(
          {.section = "simulation",
           .key = "c0",
           .presence = Presence::Computed,
           .default_text = "c0_factor * sqrt(g H)",
           .units = "m/s",
           .description = "artificial speed of sound; H is the height from the lowest fluid "
                          "bottom to the highest fluid top. It must be at least 3 sqrt(g H) and "
                          "3 times the largest initial speed (10 times is advised)",
           .range = positive("the speed of sound must be positive")}),
      bind<&SimulationSpec::c0_factor>(
          {.section = "simulation",
           .key = "c0_factor",
           .default_text = "10.0",
           .description = "c0 = c0_factor * sqrt(g H) when c0 is not given",
           .range = positive("c0 must be positive")}),
      bind<&SimulationSpec::gravity>({.section = "simulation",
                                      .key = "gravity",
                                      .kind = KeyKind::Vector,
                                      .presence = Presence::Computed,
                                      .default_text = "-9.81 along the last axis",
                                      .units = "m/s^2",
                                      .description = "gravity vector"}),
      bind<&SimulationSpec::t_end>({.section = "simulation",
                                    .key = "t_end",
                                    .presence = Presence::Required,
                                    .default_text = "required",
                                    .units = "s",
                                    .description = "simulated duration",
                                    .range = positive("the run must last some time")}),
      bind<&SimulationSpec::cfl>(
          {.section = "simulation",
           .key = "cfl",
           .default_text = "0.3",
           .description = "acoustic Courant number C_cfl of dt = C_cfl eps / (c0 + max |u|)",
           .range = {.lo = 0.0,
                     .hi = 1.0,
                     .lo_open = true,
                     .why = "the explicit scheme is unstable beyond 1 and never advances at 0"}}),
      bind<&SimulationSpec::force_factor>(
          {.section = "simulation",
           .key = "force_factor",
           .default_text = "0.25",
           .description = "C_f of the force criterion dt <= C_f sqrt(eps / max |a|)",
           .range = positive("the time step must be positive")}),
      bind<&SimulationSpec::integrator>(
          {.section = "simulation",
           .key = "integrator",
           .kind = KeyKind::Choice,
           .default_text = "\"rk3\"",
           .description = "time integrator: SSP Runge-Kutta 3 (Shu-Osher, 3 right-hand sides a "
                          "step), SSP Runge-Kutta 2 (2), or the symplectic kick-drift-kick "
                          "(velocity Verlet, 1; one process only so far; docs/scheme.md 4)",
           .choices = {"rk3", "rk2", "kdk"}}),
      bind<&SimulationSpec::dt_max>({.section = "simulation",
                                     .key = "dt_max",
                                     .presence = Presence::Computed,
                                     .default_text = "no cap",
                                     .units = "s",
                                     .description = "upper bound on the time step",
                                     .range = positive("the time step must be positive")}),
      // [scheme]
      bind<&SchemeSpec::preset>(
          {.section = "scheme",
           .key = "preset",
           .kind = KeyKind::Choice,
           .default_text = "\"houle\"",
           .description = "a named set of defaults for the other [scheme] keys, each of which a "
                          "case may still give: \"houle\" (the defaults listed here) or "
                          "\"paper\" (the seed paper's scheme: flux_jump = \"plain\", "
                          "ghost_hydrostatic = false) or \"low-dissipation\" (density_diffusion "
                          "= \"delta\", flux_jump = \"linear\", wall_model = \"particles\", "
                          "shifting = 0.5)",
           .choices = {"houle", "paper", "low-dissipation"}}),
      bind<&SchemeSpec::density_diffusion>(
          {.section = "scheme",
           .key = "density_diffusion",
           .kind = KeyKind::Choice,
           .default_text = "\"rusanov\"",
           .description = "density diffusion term: the Rusanov flux of the paper (eta_flux c_ij "
                          "r times the jump), delta-SPH (Antuono et al. 2010: 2 delta eps c0 "
                          "times the jump), the Riemann solver's flux (Zhang et al. 2017: "
                          "(rho_i/rho_bar) c_bar r times the jump), or none; each diffuses the "
                          "jump of flux_jump",
           .choices = {"rusanov", "delta", "riemann", "none"}}),
      bind<&SchemeSpec::eta_flux>(
          {.section = "scheme",
           .key = "eta_flux",
           .default_text = "1.0",
           .description = "coefficient of the Rusanov flux",
           .range = non_negative("a negative diffusion coefficient is anti-diffusion")}),
      bind<&SchemeSpec::delta>(
          {.section = "scheme",
           .key = "delta",
           .default_text = "0.1",
           .description = "coefficient of the delta-SPH diffusion (density_diffusion = "
                          "\"delta\"); 0.1 is the published value",
           .range = non_negative("a negative diffusion coefficient is anti-diffusion")}),
      bind<&SchemeSpec::riemann_limiter>(
          {.section = "scheme",
           .key = "riemann_limiter",
           .default_text = "0.0",
           .description = "slope k of the low-dissipation Riemann solver's limiter in the momentum "
                          "equation (Zhang et al. 2017: 3): the pair pressure gains beta rho_bar "
                          "c_bar du with beta = min(k max(du, 0) / c_bar, 1), du the approach "
                          "speed; 0 turns it off",
           .range = non_negative("a negative limiter would act in expansion")}),
      bind<&SchemeSpec::shifting>(
          {.section = "scheme",
           .key = "shifting",
           .default_text = "0.0",
           .description = "particle shifting coefficient beta (Lind et al. 2012, Sun et al. "
                          "2017): after each step a particle moves by -beta R U dt sum_j [1 + a "
                          "(W_ij/W(dx))^4] grad W_ij V_j (R the kernel support, U the largest "
                          "speed, a = shifting_clumping), not on and within R of the free surface "
                          "unless shifting_surface says so, not at all in a splash, at most 0.1 "
                          "dx; 2 matches "
                          "Sun et al.'s coefficient; 0 turns it off",
           .range = non_negative("a negative coefficient would gather the particles")}),
      bind<&SchemeSpec::shifting_clumping>(
          {.section = "scheme",
           .key = "shifting_clumping",
           .default_text = "0.0",
           .description = "anti-clumping weight a of the particle shift (Sun et al. 2017: 0.2); "
                          "0 is the Fickian shift of Lind et al. 2012",
           .range = non_negative("a negative weight would draw close pairs together")}),
      bind<&SchemeSpec::shifting_wall_gap>(
          {.section = "scheme",
           .key = "shifting_wall_gap",
           .default_text = "0.25",
           .description = "with wall particles: a particle nearer a wall than this many dx also "
                          "takes the part of its shift that leads away from the wall, up to that "
                          "distance, inside or in the surface band (else the shift moves it along "
                          "the wall only); 0 = along the wall only (docs/scheme.md 3.1)",
           .range = non_negative("a negative distance would lie behind the wall")}),
      bind<&SchemeSpec::shifting_surface>(
          {.section = "scheme",
           .key = "shifting_surface",
           .kind = KeyKind::Choice,
           .default_text = "\"none\"",
           .description = "how the particle shift treats the particles on and within R of the "
                          "free surface: \"none\" (not shifted: they move with the flow) or "
                          "\"tangential\" (Sun et al. 2017: the part along the surface only, "
                          "which feeds waves with potential energy no force supplied, "
                          "docs/validation/scheme-study.md)",
           .choices = {"none", "tangential"}}),
      bind<&SchemeSpec::flux_jump>(
          {.section = "scheme",
           .key = "flux_jump",
           .kind = KeyKind::Choice,
           .default_text = "\"hydrostatic\"",
           .description = "density jump the density diffusion diffuses: rho_j - rho_i less the "
                          "hydrostatic difference (rho0/c0^2) g.(x_j - x_i) (\"hydrostatic\"), "
                          "the plain jump of the paper (\"plain\"), or the jump between the "
                          "states linearly reconstructed at the pair midpoint with the "
                          "renormalised density gradient (\"linear\"; zero for any linear "
                          "density field, at the free surface too)",
           .choices = {"hydrostatic", "plain", "linear"}}),
      bind<&SchemeSpec::ghost_hydrostatic>(
          {.section = "scheme",
           .key = "ghost_hydrostatic",
           .kind = KeyKind::Bool,
           .default_text = "true",
           .description = "give ghost particles the hydrostatic density difference"}),
      bind<&SchemeSpec::wall_model>(
          {.section = "scheme",
           .key = "wall_model",
           .kind = KeyKind::Choice,
           .default_text = "\"mirror\"",
           .description = "how the walls act on the fluid: mirror ghosts of the fluid particles "
                          "near them at every evaluation (the paper's, docs/scheme.md 3), or "
                          "fixed wall particles laid once on the lattice behind every wall, 3 "
                          "eps deep, moving with it, their pressure extrapolated from the fluid "
                          "(Adami et al. 2012, docs/scheme.md 3.1)",
           .choices = {"mirror", "particles"}}),
      bind<&SchemeSpec::wall_velocity>(
          {.section = "scheme",
           .key = "wall_velocity",
           .kind = KeyKind::Choice,
           .default_text = "\"wall\"",
           .description = "velocity of the wall particles (wall_model = \"particles\"), which "
                          "the continuity equation sees: the wall's own (\"wall\", Adami et al. "
                          "2012), the fluid's mean with its normal part mirrored as a mirror "
                          "ghost's (\"mirror\"), or the whole relative velocity mirrored "
                          "(\"no-slip\"); docs/scheme.md 3.1",
           .choices = {"wall", "mirror", "no-slip"}}),
      bind<&SchemeSpec::artificial_viscosity>(
          {.section = "scheme",
           .key = "artificial_viscosity",
           .default_text = "0.0",
           .description = "Monaghan artificial viscosity alpha; 0 turns it off",
           .range = non_negative("a negative viscosity feeds energy into the flow")}),
      // [domain]
      bind<&DomainSpec::min>({.section = "domain",
                              .key = "min",
                              .kind = KeyKind::Vector,
                              .presence = Presence::Computed,
                              .default_text = "automatic",
                              .units = "m",
                              .description = "lower corner of the domain"}),
      bind<&DomainSpec::max>({.section = "domain",
                              .key = "max",
                              .kind = KeyKind::Vector,
                              .presence = Presence::Computed,
                              .default_text = "automatic",
                              .units = "m",
                              .description = "upper corner of the domain"}),
      // [parallel]
      bind<&ParallelSpec::rebalance_interval>(
          {.section = "parallel",
           .key = "rebalance_interval",
           .kind = KeyKind::Int,
           .default_text = "50",
           .description = "time steps between two checks of the load balance; 0 keeps the "
                          "first slab bounds for the whole run",
           .range = non_negative("a number of steps cannot be negative")}),
      bind<&ParallelSpec::rebalance_threshold>(
          {.section = "parallel",
           .key = "rebalance_threshold",
           .default_text = "1.1",
           .description = "the slab bounds are recut when the largest cost of a process "
                          "exceeds the mean cost by this factor",
           .range = {.lo = 1.0,
                     .why = "the largest cost is never below the mean (1 is perfect balance)"}}),
      // [output]
      bind<&OutputSpec::dir>({.section = "output",
                              .key = "dir",
                              .kind = KeyKind::String,
                              .default_text = "\"out\"",
                              .description = "output folder, relative to the working directory"}),
      bind<&OutputSpec::interval>(
          {.section = "output",
           .key = "interval",
           .presence = Presence::Computed,
           .default_text = "t_end / 20",
           .units = "s",
           .description = "time between particle outputs (VTU); 0 means the default",
           .range = non_negative("a time interval cannot be negative")}),
      bind<&OutputSpec::fields>(
          {.section = "output",
           .key = "fields",
           .kind = KeyKind::ChoiceList,
           .presence = Presence::Computed,
           .default_text = "every field",
           .description = "particle fields written besides the position (always written); an "
                          "empty list means every field",
           .choices = {"velocity", "density", "pressure", "mass", "id"}}),
      bind<&OutputSpec::compression>(
          {.section = "output",
           .key = "compression",
           .kind = KeyKind::Choice,
           .default_text = "\"none\"",
           .description = "how the particle snapshots (VTU) store their data: \"none\", raw "
                          "bytes, or \"zlib\", VTK's standard compressed blocks "
                          "(vtkZLibDataCompressor), which ParaView opens as it is: about 0.35 "
                          "(3D) to 0.6 (2D) of the size for several times the write time "
                          "(docs/running.md, \"Compressed snapshots\")",
           .choices = {"none", "zlib"}}),
      bind<&OutputSpec::probe_interval>(
          {.section = "output",
           .key = "probe_interval",
           .presence = Presence::Computed,
           .default_text = "interval / 10",
           .units = "s",
           .description = "time between probe samples; 0 means the default",
           .range = non_negative("a time interval cannot be negative")}),
      bind<&OutputSpec::gauge_interval>(
          {.section = "output",
           .key = "gauge_interval",
           .presence = Presence::Computed,
           .default_text = "probe_interval",
           .units = "s",
           .description = "time between gauge samples; 0 means the default",
           .range = non_negative("a time interval cannot be negative")}),
      bind<&OutputSpec::diagnostics_interval>(
          {.section = "output",
           .key = "diagnostics_interval",
           .presence = Presence::Computed,
           .default_text = "probe_interval",
           .units = "s",
           .description = "time between rows of diagnostics.csv; 0 means the default",
           .range = non_negative("a time interval cannot be negative")}),
      bind<&OutputSpec::checkpoint_interval>(
          {.section = "output",
           .key = "checkpoint_interval",
           .default_text = "0.0",
           .units = "s",
           .description = "simulated time between checkpoints (docs/running.md); 0 means none "
                          "on this clock. Checkpoints never shorten a time step",
           .range = non_negative("a time interval cannot be negative")}),
      bind<&OutputSpec::checkpoint_wall_interval>(
          {.section = "output",
           .key = "checkpoint_wall_interval",
           .default_text = "1800.0",
           .units = "s",
           .description = "wall-clock time between checkpoints; 0 means none on this clock. An "
                          "interrupt and the end of the run always write one",
           .range = non_negative("a time interval cannot be negative")}),
      bind<&OutputSpec::checkpoint_keep>(
          {.section = "output",
           .key = "checkpoint_keep",
           .kind = KeyKind::Int,
           .default_text = "3",
           .description = "number of checkpoints kept in OUT_DIR/checkpoints/: after each new "
                          "one, the oldest beyond this number are removed",
           .range = {.lo = 1, .hi = 1000000, .why = "the last checkpoint is always kept"}}),
      bind<&OutputSpec::forces>(
          {.section = "output",
           .key = "forces",
           .kind = KeyKind::Bool,
           .default_text = "false",
           .description = "write forces.csv: the force of every wall on the fluid (from its ghost "
                          "particles, docs/wall-forces.md), its time integral and the fluid "
                          "momentum"}),
      bind<&OutputSpec::force_interval>(
          {.section = "output",
           .key = "force_interval",
           .presence = Presence::Computed,
           .default_text = "probe_interval",
           .units = "s",
           .description = "time between rows of forces.csv; 0 means the default",
           .range = non_negative("a time interval cannot be negative")}),
      bind<&OutputSpec::sampling>(
          {.section = "output",
           .key = "sampling",
           .kind = KeyKind::Choice,
           .default_text = "\"interpolated\"",
           .description = "how the rows of probes.csv, gauges.csv, diagnostics.csv and "
                          "forces.csv are placed in time: \"interpolated\", linearly between the "
                          "ends of the time step that contains the instant (the steps do not "
                          "depend on the sampling rates; error at most dt^2 / 8 times the "
                          "largest second derivative of the series), or \"exact\", every step "
                          "shortened to end on the next instant (docs/running.md, \"Sampling "
                          "between time steps\")",
           .choices = {"interpolated", "exact"}}),
      // [[fluid]]
      bind<&FluidSpec::type>({.section = "fluid",
                              .key = "type",
                              .kind = KeyKind::Choice,
                              .default_text = "\"box\"",
                              .description = "shape of the block: an axis-aligned box, or a "
                                             "polygon in the (x, z) plane (2D only)",
                              .choices = {"box", "polygon"}}),
      bind<&FluidSpec::min>({.section = "fluid",
                             .key = "min",
                             .kind = KeyKind::Vector,
                             .presence = Presence::Computed,
                             .default_text = "required for box",
                             .units = "m",
                             .description = "lower corner of a box"}),
      bind<&FluidSpec::max>({.section = "fluid",
                             .key = "max",
                             .kind = KeyKind::Vector,
                             .presence = Presence::Computed,
                             .default_text = "required for box",
                             .units = "m",
                             .description = "upper corner of a box"}),
      bind<&FluidSpec::vertices>(
          {.section = "fluid",
           .key = "vertices",
           .kind = KeyKind::Points2,
           .presence = Presence::Computed,
           .default_text = "required for polygon",
           .units = "m",
           .description = "at least 3 [x, z] vertices of a simple polygon, in either order"}),
      bind<&FluidSpec::velocity>({.section = "fluid",
                                  .key = "velocity",
                                  .kind = KeyKind::Vector,
                                  .presence = Presence::Computed,
                                  .default_text = "zero",
                                  .units = "m/s",
                                  .description = "initial velocity"}),
      bind<&FluidSpec::hydrostatic>(
          {.section = "fluid",
           .key = "hydrostatic",
           .kind = KeyKind::Bool,
           .default_text = "true",
           .description = "initial pressure rho0 g (z_top - z) from the block's top if true, "
                          "zero if false"}),
      // [[wall]]
      bind<&WallSpec::name>({.section = "wall",
                             .key = "name",
                             .kind = KeyKind::String,
                             .presence = Presence::Computed,
                             .default_text = "wall0, wall1, ... by index",
                             .description = "unique name, used in messages and outputs "
                                            "(letters, digits, '_', '-', '.')"}),
      bind<&WallSpec::point>({.section = "wall",
                              .key = "point",
                              .kind = KeyKind::Vector,
                              .presence = Presence::Required,
                              .default_text = "required",
                              .units = "m",
                              .description = "a point of the wall plane at t = 0"}),
      bind<&WallSpec::normal>(
          {.section = "wall",
           .key = "normal",
           .kind = KeyKind::Vector,
           .presence = Presence::Required,
           .default_text = "required",
           .description = "normal pointing into the fluid; normalised by the parser"}),
      // [wall.motion]
      bind<&MotionSpec::type>({.section = "wall.motion",
                               .key = "type",
                               .kind = KeyKind::Choice,
                               .default_text = "\"fixed\"",
                               .description = "motion law",
                               .choices = {"fixed", "sinusoidal", "piston_regular",
                                           "piston_solitary", "piston_focused", "time_series"}}),
      bind<&MotionSpec::amplitude>({.section = "wall.motion",
                                    .key = "amplitude",
                                    .default_text = "0.0",
                                    .units = "m",
                                    .description = "amplitude of the displacement "
                                                   "(sinusoidal); wave amplitude H/2 "
                                                   "(piston_regular, instead of height)"}),
      bind<&MotionSpec::period>({.section = "wall.motion",
                                 .key = "period",
                                 .default_text = "1.0",
                                 .units = "s",
                                 .description = "period of the motion (sinusoidal) or of the "
                                                "waves (piston_regular)",
                                 .range = positive("a period must be positive")}),
      bind<&MotionSpec::ramp_periods>(
          {.section = "wall.motion",
           .key = "ramp_periods",
           .presence = Presence::Computed,
           .default_text = "0 (sinusoidal), 3 (piston_regular)",
           .description = "duration of the smooth start-up ramp, in periods; 0 = no ramp. "
                          "sinusoidal: (1 - cos(pi t / t_ramp)) / 2; piston_regular: "
                          "tau^3 (10 - 15 tau + 6 tau^2), tau = t / t_ramp (continuous "
                          "acceleration)",
           .range = non_negative("a ramp cannot last a negative time")}),
      bind<&MotionSpec::direction>(
          {.section = "wall.motion",
           .key = "direction",
           .kind = KeyKind::Vector,
           .presence = Presence::Computed,
           .default_text = "the wall normal",
           .description = "direction of the displacement; normalised by the parser"}),
      bind<&MotionSpec::height>(
          {.section = "wall.motion",
           .key = "height",
           .presence = Presence::Computed,
           .default_text = "2 amplitude (piston_regular); required for piston_solitary",
           .units = "m",
           .description = "wave height H, crest to trough (piston_regular), or the solitary "
                          "wave height A above still water (piston_solitary)",
           .range = positive("a wave height must be positive")}),
      bind<&MotionSpec::heights>(
          {.section = "wall.motion",
           .key = "heights",
           .kind = KeyKind::Numbers,
           .presence = Presence::Computed,
           .default_text = "required for piston_focused",
           .units = "m",
           .description = "heights A_n of the solitary waves focused together (piston_focused); "
                          "send them in increasing order so that they catch up",
           .range = positive("a wave height must be positive")}),
      bind<&MotionSpec::depth>(
          {.section = "wall.motion",
           .key = "depth",
           .presence = Presence::Computed,
           .default_text = "the water depth at the wall (piston types)",
           .units = "m",
           .description = "still-water depth h at the paddle, from the fluid blocks that reach "
                          "the wall when not given",
           .range = positive("a water depth must be positive")}),
      bind<&MotionSpec::focus_distance>(
          {.section = "wall.motion",
           .key = "focus_distance",
           .presence = Presence::Computed,
           .default_text = "required for piston_focused",
           .units = "m",
           .description = "distance x_f from the paddle's rest position where the crests meet",
           .range = non_negative("the focus is in front of the paddle")}),
      bind<&MotionSpec::focus_time>(
          {.section = "wall.motion",
           .key = "focus_time",
           .presence = Presence::Computed,
           .default_text = "required for piston_focused",
           .units = "s",
           .description = "time t_f at which the crests meet; wave n leaves the paddle at "
                          "t_f - x_f / c_n, which must leave it time to start after t = 0",
           .range = positive("the waves meet after the start")}),
      bind<&MotionSpec::start_time>(
          {.section = "wall.motion",
           .key = "start_time",
           .default_text = "0.0",
           .units = "s",
           .description = "delay of Goring's trajectory (piston_solitary); the crest passes the "
                          "paddle's rest position at start_time + T/2",
           .range = non_negative("the paddle cannot start before the run")}),
      bind<&MotionSpec::file>(
          {.section = "wall.motion",
           .key = "file",
           .kind = KeyKind::String,
           .presence = Presence::Computed,
           .default_text = "required for time_series",
           .description = "two-column file `time, displacement` (s, m; commas or blanks, '#' "
                          "comments, an optional header line), relative to the case file's "
                          "folder; times strictly increasing, at least 2 rows; held at the last "
                          "value after its end"}),
      // [[solid]]
      bind<&SolidSpec::name>({.section = "solid",
                              .key = "name",
                              .kind = KeyKind::String,
                              .presence = Presence::Computed,
                              .default_text = "solid0, solid1, ... by index",
                              .description = "unique name among the walls and solids, used in "
                                             "messages and outputs (letters, digits, '_', '-', "
                                             "'.')"}),
      bind<&SolidSpec::type>({.section = "solid",
                              .key = "type",
                              .kind = KeyKind::Choice,
                              .default_text = "\"box\"",
                              .description = "shape: an axis-aligned box, a polygon in the (x, z) "
                                             "plane (2D only), or the closed surface of an STL "
                                             "file (3D only)",
                              .choices = {"box", "polygon", "stl"}}),
      bind<&SolidSpec::min>({.section = "solid",
                             .key = "min",
                             .kind = KeyKind::Vector,
                             .presence = Presence::Computed,
                             .default_text = "required for box",
                             .units = "m",
                             .description = "lower corner of a box"}),
      bind<&SolidSpec::max>({.section = "solid",
                             .key = "max",
                             .kind = KeyKind::Vector,
                             .presence = Presence::Computed,
                             .default_text = "required for box",
                             .units = "m",
                             .description = "upper corner of a box"}),
      bind<&SolidSpec::vertices>(
          {.section = "solid",
           .key = "vertices",
           .kind = KeyKind::Points2,
           .presence = Presence::Computed,
           .default_text = "required for polygon",
           .units = "m",
           .description = "at least 3 [x, z] vertices of a simple polygon, in either order"}),
      bind<&SolidSpec::file>({.section = "solid",
                              .key = "file",
                              .kind = KeyKind::String,
                              .presence = Presence::Computed,
                              .default_text = "required for stl",
                              .description =
                                  "binary or ASCII STL file, relative to the case file's folder: a "
                                  "closed, manifold triangulated surface"}),
      bind<&SolidSpec::scale>({.section = "solid",
                               .key = "scale",
                               .kind = KeyKind::Float,
                               .default_text = "1.0",
                               .description = "factor applied to the STL file's coordinates "
                                              "(0.001 for a file in millimetres)",
                               .range = positive("a scale must be positive")}),
      bind<&SolidSpec::offset>({.section = "solid",
                                .key = "offset",
                                .kind = KeyKind::Vector,
                                .presence = Presence::Computed,
                                .default_text = "zero",
                                .units = "m",
                                .description = "added to the STL file's scaled coordinates"}),
      // [[probe]]
      bind<&ProbeSpec::name>({.section = "probe",
                              .key = "name",
                              .kind = KeyKind::String,
                              .presence = Presence::Computed,
                              .default_text = "probe0, probe1, ... by index",
                              .description = "unique name, the column of probes.csv "
                                             "(letters, digits, '_', '-', '.')"}),
      bind<&ProbeSpec::point>({.section = "probe",
                               .key = "point",
                               .kind = KeyKind::Vector,
                               .presence = Presence::Required,
                               .default_text = "required",
                               .units = "m",
                               .description = "where the pressure is measured: the centre of "
                                              "the sensing area when `diameter` > 0"}),
      bind<&ProbeSpec::diameter>(
          {.section = "probe",
           .key = "diameter",
           .default_text = "0.0",
           .units = "m",
           .description = "sensing area of a probe on a wall, as a pressure transducer's face: the "
                          "probe reports the mean pressure over the disk of this diameter on the "
                          "wall (3D), the segment of this length along the wall (2D), sampled at "
                          "points at most dx/2 apart (docs/wall-forces.md); `point` must be "
                          "within dx/2 of a wall's plane and the area in front of the other "
                          "walls; 0 is a point probe",
           .range = non_negative("a sensing area has a size >= 0")}),
      bind<&ProbeSpec::filter_ms>(
          {.section = "probe",
           .key = "filter_ms",
           .default_text = "0.0",
           .units = "ms",
           .description =
               "window of a low-pass filter: probes.csv gets a column "
               "`<name>_filtered` next to the raw one, the mean of the samples of the "
               "last filter_ms (a causal moving average: -3 dB at 0.443 / window for "
               "10 samples or more, a delay of half the window; docs/wall-forces.md); "
               "a window of fewer than 2 samples of `output.probe_interval` is a warning (the "
               "filtered column is then the raw one); 0 means no filter",
           .range = non_negative("a filter window is >= 0")}),
      // [[gauge]]
      bind<&GaugeSpec::name>({.section = "gauge",
                              .key = "name",
                              .kind = KeyKind::String,
                              .presence = Presence::Computed,
                              .default_text = "gauge0, gauge1, ... by index",
                              .description = "unique name, the column of gauges.csv "
                                             "(letters, digits, '_', '-', '.')"}),
      bind<&GaugeSpec::position>(
          {.section = "gauge",
           .key = "position",
           .kind = KeyKind::Horizontal,
           .presence = Presence::Required,
           .default_text = "required",
           .units = "m",
           .description = "horizontal coordinates: [x] (or just x) in 2D, [x, y] in 3D"}),
      // [[damping]]
      bind<&DampingSpec::start>({.section = "damping",
                                 .key = "start",
                                 .presence = Presence::Required,
                                 .default_text = "required",
                                 .units = "m",
                                 .description = "coordinate along `axis` where the zone begins"}),
      bind<&DampingSpec::length>({.section = "damping",
                                  .key = "length",
                                  .presence = Presence::Required,
                                  .default_text = "required",
                                  .units = "m",
                                  .description = "extent of the zone along +axis; about one "
                                                 "wavelength absorbs regular waves",
                                  .range = positive("the zone must have some length")}),
      bind<&DampingSpec::axis>(
          {.section = "damping",
           .key = "axis",
           .kind = KeyKind::Int,
           .default_text = "0",
           .description = "horizontal axis of the zone: 0 = x (the flume axis), 1 = y (3D only)",
           .range = {.lo = 0, .hi = 1, .why = "the zone runs along a horizontal axis"}}),
      bind<&DampingSpec::relaxation>(
          {.section = "damping",
           .key = "relaxation",
           .presence = Presence::Computed,
           .default_text = "sqrt(abs(g) / H), H the water depth",
           .units = "1/s",
           .description = "rate of the velocity relaxation at the end of the zone",
           .range = non_negative("a negative rate would accelerate the flow")}),
  };
}

/// The listed keys, and after the [[solid]] keys those of [solid.motion]: the keys of
/// [wall.motion], one motion law for both, a solid having no normal to default its direction to.
std::vector<KeySpec> make_keys() {
  std::vector<KeySpec> keys = make_listed_keys();
  std::vector<KeySpec> motion;
  for (const KeySpec& k : keys) {
    if (k.section != "wall.motion") {
      continue;
    }
    KeySpec m = k;
    m.section = "solid.motion";
    if (m.key == "direction") {
      m.default_text = "required for a moving solid";
      m.description = "direction of the displacement; normalised by the parser";
    } else if (m.key == "depth") {
      m.default_text = "the water depth at the solid's lower corner (piston types)";
      m.description = "still-water depth h at the paddle (a piston built as a solid), from the "
                      "fluid blocks that reach the lower corner of its bounding box when not "
                      "given";
    }
    motion.push_back(m);
  }
  auto last_solid = std::find_if(keys.rbegin(), keys.rend(),
                                 [](const KeySpec& k) { return k.section == "solid"; });
  keys.insert(last_solid.base(), motion.begin(), motion.end());
  return keys;
}

#pragma GCC diagnostic pop

std::string format_bound(double v) {
  return fmt::format("{}", v);
}

} // namespace

bool KeyRange::contains(double v) const {
  const bool above = lo_open ? v > lo : v >= lo;
  const bool below = hi_open ? v < hi : v <= hi;
  return above && below;
}

bool KeyRange::unbounded() const {
  return lo == -inf && hi == inf;
}

std::string KeyRange::describe() const {
  if (unbounded()) {
    return "";
  }
  if (hi == inf) {
    return fmt::format("{} {}", lo_open ? ">" : ">=", format_bound(lo));
  }
  if (lo == -inf) {
    return fmt::format("{} {}", hi_open ? "<" : "<=", format_bound(hi));
  }
  if (!lo_open && !hi_open && hi - lo == 1.0 && std::floor(lo) == lo) {
    return fmt::format("{} or {}", format_bound(lo), format_bound(hi)); // integer choices
  }
  if (!lo_open && !hi_open) {
    return fmt::format("{} to {}", format_bound(lo), format_bound(hi));
  }
  return fmt::format("{}{}, {}{}", lo_open ? "(" : "[", format_bound(lo), format_bound(hi),
                     hi_open ? ")" : "]");
}

const std::vector<SectionSpec>& case_sections() {
  static const std::vector<SectionSpec> sections = make_sections();
  return sections;
}

const std::vector<KeySpec>& case_keys() {
  static const std::vector<KeySpec> keys = make_keys();
  return keys;
}

const SectionSpec* find_section(std::string_view name) {
  for (const auto& s : case_sections()) {
    if (s.name == name) {
      return &s;
    }
  }
  return nullptr;
}

const KeySpec* find_key(std::string_view section, std::string_view key) {
  for (const auto& k : case_keys()) {
    if (k.section == section && k.key == key) {
      return &k;
    }
  }
  return nullptr;
}

std::vector<const KeySpec*> section_keys(std::string_view section) {
  std::vector<const KeySpec*> out;
  for (const auto& k : case_keys()) {
    if (k.section == section) {
      out.push_back(&k);
    }
  }
  return out;
}

const std::vector<SchemePreset>& scheme_presets() {
  // "houle" is the schema's defaults written out; "paper" is the scheme of the seed paper (Lu et
  // al. 2013): the Rusanov flux of the plain density jump, mirror ghosts with the source's density.
  static const std::vector<SchemePreset> presets{
      {"houle",
       "houle's default: the schema's defaults of every [scheme] key",
       {{"density_diffusion", "\"rusanov\""},
        {"eta_flux", "1.0"},
        {"delta", "0.1"},
        {"riemann_limiter", "0.0"},
        {"shifting", "0.0"},
        {"shifting_clumping", "0.0"},
        {"shifting_surface", "\"none\""},
        {"shifting_wall_gap", "0.25"},
        {"flux_jump", "\"hydrostatic\""},
        {"ghost_hydrostatic", "true"},
        {"wall_model", "\"mirror\""},
        {"wall_velocity", "\"wall\""},
        {"artificial_viscosity", "0.0"}}},
      {"paper",
       "the seed paper's scheme: Rusanov flux of the plain jump, eta_flux = 1, ghosts with the "
       "density of their source",
       {{"density_diffusion", "\"rusanov\""},
        {"eta_flux", "1.0"},
        {"delta", "0.1"},
        {"riemann_limiter", "0.0"},
        {"shifting", "0.0"},
        {"shifting_clumping", "0.0"},
        {"shifting_surface", "\"none\""},
        {"shifting_wall_gap", "0.25"},
        {"flux_jump", "\"plain\""},
        {"ghost_hydrostatic", "false"},
        {"wall_model", "\"mirror\""},
        {"wall_velocity", "\"wall\""},
        {"artificial_viscosity", "0.0"}}},
      {"low-dissipation",
       "delta-SPH 0.1 of the linear jump on fixed wall particles, with the particle shift 0.5 "
       "away from the free surface (the best of the scheme study, "
       "docs/validation/scheme-study.md)",
       {{"density_diffusion", "\"delta\""},
        {"eta_flux", "1.0"},
        {"delta", "0.1"},
        {"riemann_limiter", "0.0"},
        {"shifting", "0.5"},
        {"shifting_clumping", "0.0"},
        {"shifting_surface", "\"none\""},
        {"shifting_wall_gap", "0.25"},
        {"flux_jump", "\"linear\""},
        {"ghost_hydrostatic", "true"},
        {"wall_model", "\"particles\""},
        {"wall_velocity", "\"wall\""},
        {"artificial_viscosity", "0.0"}}},
  };
  return presets;
}

const SchemePreset* find_scheme_preset(std::string_view name) {
  for (const auto& p : scheme_presets()) {
    if (p.name == name) {
      return &p;
    }
  }
  return nullptr;
}

std::string describe_kind(const KeySpec& key) {
  switch (key.kind) {
  case KeyKind::Float:
    return "number";
  case KeyKind::Int:
    return "integer";
  case KeyKind::Bool:
    return "boolean";
  case KeyKind::String:
    return "string";
  case KeyKind::Choice:
    return "string";
  case KeyKind::ChoiceList:
    return "array of strings";
  case KeyKind::Vector:
    return "vector";
  case KeyKind::Horizontal:
    return "horizontal vector";
  case KeyKind::Points2:
    return "array of [x, z]";
  case KeyKind::Numbers:
    return "array of numbers";
  }
  return "?";
}

} // namespace houle
