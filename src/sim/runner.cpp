#include "sim/runner.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <omp.h>
#include <optional>
#include <sys/resource.h>

#include "boundary/wall_mesh.hpp"
#include "houle/version.hpp"
#include "io/atomic_file.hpp"
#include "io/case_file.hpp"
#include "io/case_geometry.hpp"
#include "io/checkpoint_file.hpp"
#include "io/checkpoint_store.hpp"
#include "io/crc32.hpp"
#include "io/csv_series.hpp"
#include "io/pvd_series.hpp"
#include "io/pvtu_writer.hpp"
#include "io/run_manifest.hpp"
#include "io/vtp_writer.hpp"
#include "io/vtu_writer.hpp"
#include "parallel/communicator.hpp"
#include "parallel/global_checkpoint.hpp"
#include "parallel/global_series.hpp"
#include "parallel/vector_sum.hpp"
#include "probes/diagnostics.hpp"
#include "probes/energy_budget.hpp"
#include "probes/pressure_probe.hpp"
#include "probes/probe_filter.hpp"
#include "probes/run_health.hpp"
#include "probes/sample_schedule.hpp"
#include "probes/surface_gauge.hpp"
#include "probes/wall_force.hpp"
#include "sim/case_fingerprint.hpp"
#include "sim/case_setup.hpp"
#include "sim/solver_checkpoint.hpp"

namespace houle {

namespace {

/// CPU seconds of this process so far, all its threads (getrusage).
double process_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  const auto sec = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + 1e-6 * t.tv_usec;
  };
  return sec(u.ru_utime) + sec(u.ru_stime);
}

/// The rows of a series' text (CsvSeries::text(): a header line, then rows of numbers), those with
/// `columns` fields; the numbers read back exactly as written (shortest round-trip form).
std::vector<std::vector<double>> csv_rows(const std::string& text, std::size_t columns) {
  std::vector<std::vector<double>> rows;
  std::size_t at = text.find('\n') + 1; // past the header
  while (at > 0 && at < text.size()) {
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    std::vector<double> v;
    const char* c = text.c_str() + at;
    const char* stop = text.c_str() + end;
    while (c < stop) {
      char* next = nullptr;
      v.push_back(std::strtod(c, &next));
      c = next < stop && *next == ',' ? next + 1 : stop;
    }
    at = end + 1;
    if (v.size() == columns) rows.push_back(std::move(v));
  }
  return rows;
}

bool wants(const OutputSpec& o, const std::string& field) {
  if (o.fields.empty()) return true;
  for (const auto& f : o.fields)
    if (f == field) return true;
  return false;
}

template <int D> class CaseRun {
public:
  CaseRun(const CaseConfig& c, const RunOptions& opt)
      : c_(c), opt_(opt), solver_(make_solver<D>(c)),
        field_(c.output.interval > 0 ? c.output.interval : c.simulation.t_end / 20.0),
        probe_(c.output.probe_interval > 0 ? c.output.probe_interval : field_.interval / 10.0,
               parse_sampling(c.output.sampling)),
        gauge_(c.output.gauge_interval > 0 ? c.output.gauge_interval : probe_.schedule().interval,
               probe_.mode()),
        diag_(c.output.diagnostics_interval > 0 ? c.output.diagnostics_interval
                                                : probe_.schedule().interval,
              probe_.mode()),
        checkpoint_{c.output.checkpoint_interval, 1},
        force_(c.output.force_interval > 0 ? c.output.force_interval : probe_.schedule().interval,
               probe_.mode()) {
    CaseConfig resolved = c;
    resolved.output.interval = field_.interval;
    resolved.output.probe_interval = probe_.schedule().interval;
    resolved.output.gauge_interval = gauge_.schedule().interval;
    resolved.output.diagnostics_interval = diag_.schedule().interval;
    // A diagnostics row between two steps' ends: the step count and the step's length are those
    // of the step that ends later (the columns step and dt).
    diag_.hold_from_later_end({0, 1});
    case_text_ = restart_case_text(resolved);
    // The output folder and a restart checkpoint are read and checked before anything is
    // written: a refused folder or checkpoint leaves the output folder as it was.
    read_folder_manifest();
    if (!opt.restart_from.empty()) load_restart();
    settle_folder();
    ensure_directory(opt.out_dir);
    if (root_) manifest_.write(opt.out_dir); // the run's first output (io/run_manifest.hpp)
    for (const auto& p : c.probes)
      add_probe(p);
    for (const auto& g : c.gauges)
      gauge_positions_.push_back(g.position);
    // Vertical search range of the gauges: the domain box.
    Vec<D> lo, hi;
    domain_box<D>(c, lo, hi);
    z_lo_ = lo[D - 1];
    z_hi_ = hi[D - 1];
    box_lo_ = lo;
    box_hi_ = hi;
    if (c.output.forces) start_force_meter(); // every process: the wall forces are global sums
    start_energy_meter();
    particles_start_ =
        parallel::Communicator::world().sum(std::uint64_t{solver_.particles().size()});
    install_stage_observer();
    // parallel: the root process writes every file (docs/cluster.md); a restart it refuses
    // while restoring the series is refused by every process.
    std::exception_ptr refused;
    if (root_) {
      try {
        open_outputs();
      } catch (const CheckpointError&) {
        refused = std::current_exception();
      }
    }
    if (parallel::Communicator::world().any(refused != nullptr)) {
      if (refused) std::rethrow_exception(refused);
      throw CheckpointError(CheckpointError::Kind::incompatible,
                            "the restart checkpoint was refused by the first process");
    }
    restart_.reset(); // everything is restored; free the checkpoint's memory
  }

  /// The output files of the root process: parameters, snapshot index, series.
  void open_outputs() {
    const CaseConfig& c = c_;
    const RunOptions& opt = opt_;
    write_file_atomic(opt.out_dir / "used-parameters.toml", to_toml(c));
    if (restart_) {
      pvd_.emplace(PvdSeries::restore(opt.out_dir / "particles.pvd", restart_pvd()));
      if (!pvd_->entries().empty()) last_snapshot_time_ = pvd_->entries().back().time;
      remove_later_snapshots();
      write_scene();
      // The states an earlier part of the run left at its blow-up: this part replaces them.
      std::error_code ec;
      for (const char* f : {"blow-up-failing.vtu", "blow-up-last-good.vtu"})
        std::filesystem::remove(opt.out_dir / f, ec);
    } else {
      pvd_.emplace(opt.out_dir / "particles.pvd");
    }
    std::vector<std::string> cols{"time"};
    for (const auto& p : c.probes) {
      cols.push_back(p.name);
      if (p.filter_ms > 0.0) cols.push_back(p.name + "_filtered");
    }
    if (!c.probes.empty()) {
      open_series(probes_csv_, "probes.csv", cols);
      if (restart_) refill_probe_filters();
    }
    cols = {"time"};
    for (const auto& g : c.gauges)
      cols.push_back(g.name);
    if (!c.gauges.empty()) open_series(gauges_csv_, "gauges.csv", cols);
    open_series(diag_csv_, "diagnostics.csv",
                {"time", "step", "dt", "kinetic", "potential", "elastic", "total_energy", "mass",
                 "max_density_error", "max_speed", "wall_crossings", "energy_change", "wall_work",
                 "safeguard_work", "damping_removed", "scheme_change", "shift_inside",
                 "shift_band"});
    if (restart_) follow_restored_health();
    if (c.output.forces) start_wall_forces();
  }

  RunSummary run() {
    start_ = std::chrono::steady_clock::now();
    const double cpu_start = process_cpu_seconds();
    last_checkpoint_wall_ = start_;
    const double t_end = c_.simulation.t_end;
    auto sample = [this](double t, double dt, const NeighborView<D>& v) {
      sample_series(t, dt, v);
    };
    bool interrupted = false;
    try {
      // The initial state: t = 0 is the first instant of the schedule (a restart has written
      // every snapshot due up to its checkpoint, so nothing is due here).
      if (field_.due(solver_.time())) write_snapshot();
      while (solver_.time() < t_end) {
        // parallel: a signal reaches one process or all; they stop at the same step boundary.
        if (parallel::Communicator::world().any(opt_.stop_requested && opt_.stop_requested())) {
          interrupted = true;
          break;
        }
        // The step lands on the next snapshot and, with exact sampling, on the next instant of
        // every series (interpolated series are sampled between the steps' ends instead, so the
        // steps do not depend on their rates). A schedule whose interval is shorter than the step
        // falls behind (it samples at every step instead) and must not hold the others back: its
        // instant, already past, would otherwise make t_stop the current time and the step run
        // unbounded past the next snapshot.
        const auto upcoming = [&](const Schedule& s) {
          return s.due(solver_.time()) ? t_end : s.next_time();
        };
        const auto landing = [&](const SeriesSampler& s) {
          return s.mode() == Sampling::exact ? upcoming(s.schedule()) : t_end;
        };
        const double t_stop = std::min({t_end, upcoming(field_), landing(probe_), landing(gauge_),
                                        landing(diag_), force_meter_ ? landing(force_) : t_end});
        // A zero-length step would loop forever; due events are handled before stepping.
        solver_.step(t_stop > solver_.time() ? t_stop : t_end, sample);
        if (force_meter_) force_meter_->end_step(solver_.last_dt());
        if (energy_meter_) energy_meter_->end_step(solver_.last_dt());
        if (field_.due(solver_.time())) write_snapshot();
        if (checkpoint_due()) write_checkpoint();
        progress();
      }
      if (!interrupted) {
        // Final state: sample what is due at t_end, write the last snapshot.
        const NeighborView<D>& v = solver_.start_view();
        sample_series(solver_.time(), 0.0, v);
        if (!(last_snapshot_time_ >= solver_.time())) write_snapshot();
      }
    } catch (const BlowUp& b) {
      try {
        flush_series();
        record_blow_up(b.what(), cpu_start);
      } catch (const BlowUp&) {
        throw; // the same blow-up, met again while recording it: report it as it is
      } catch (...) {
        // The blow-up is the error to report; a failure to record it most likely has the
        // same cause.
      }
      throw;
    } catch (...) {
      try {
        flush_series();
      } catch (...) {
        // The first error is the one to report; this one most likely has the same cause.
      }
      throw;
    }
    // Interrupted or done, the run ends with a checkpoint: to resume, or to extend t_end.
    write_checkpoint();
    RunSummary s = summarize(interrupted, cpu_start);
    // parallel: the root's verdict, so that every process exits with the same code
    s.suspect = parallel::Communicator::world().any(root_ && !s.health.ok());
    return s;
  }

private:
  /// The summary of the run (and its run.json, written by the root): at its end, when it was
  /// interrupted, or after a blow-up (`failure` the reason).
  RunSummary summarize(bool interrupted, double cpu_start, const std::string& failure = {}) {
    RunSummary s;
    s.interrupted = interrupted;
    s.failure = failure;
    s.checkpoint = last_checkpoint_;
    // parallel: counts summed over the processes (max_ghosts: the sum of their maxima)
    const auto& comm = parallel::Communicator::world();
    s.fluid_particles = comm.sum(std::uint64_t{solver_.particles().size()});
    s.max_ghosts = comm.sum(std::uint64_t{solver_.max_ghosts()});
    s.steps = solver_.step_count();
    s.rhs_evaluations = solver_.rhs_evaluations();
    s.pair_interactions = comm.sum(solver_.pair_interactions());
    s.wall_crossings = comm.sum(solver_.wall_crossings());
    crossings_per_wall_ = solver_.wall_crossings_per_wall();
    comm.sum(crossings_per_wall_);
    max_penetration_ = comm.max(solver_.max_wall_penetration());
    s.simulated_time = solver_.time();
    s.wall_seconds = wall_seconds();
    s.threads = omp_get_max_threads();
    s.out_dir = opt_.out_dir;
    cpu_seconds_ = comm.sum(process_cpu_seconds() - cpu_start);
    traffic_ = parallel::global_traffic(solver_);
    if (solver_.domain()) { // the particles of each process at the end
      particles_per_process_.assign(static_cast<std::size_t>(comm.size()), 0);
      particles_per_process_[static_cast<std::size_t>(comm.rank())] = solver_.particles().size();
      comm.sum(particles_per_process_);
    }
    if (root_) {
      s.energy = energy_summary();
      s.health = health_verdict(s);
      s.health_known = true;
      write_run_json(s);
    }
    return s;
  }

  /// After a blow-up of one process (docs/running.md, "Blow-ups"): the failing state with the
  /// particles that failed marked, the state at the start of the failed step (the last good
  /// one) with the same marks, a checkpoint of it, and run.json with status "failed" and the
  /// reason. On several processes the others wait in a collective, so nothing is written.
  void record_blow_up(const std::string& reason, double cpu_start) {
    if (parallel::Communicator::world().size() > 1) return;
    const std::vector<double> marks = solver_.blow_up_marks();
    write_state("blow-up-failing.vtu", marks);
    solver_.return_to_step_start();
    write_state("blow-up-last-good.vtu", marks);
    write_checkpoint();
    summarize(false, cpu_start, reason);
  }

  /// One VTU of the particles now, outside the series (not in particles.pvd), with every field
  /// of the snapshots and `blow_up`.
  void write_state(const std::string& name, const std::vector<double>& marks) {
    const ParticleSet<D>& p = solver_.particles();
    std::vector<VtuField> fields = snapshot_fields();
    fields.push_back(VtuField::scalar("blow_up", marks.data()));
    own_file(name);
    write_vtu(opt_.out_dir / name, p.size(), D, p.pos.empty() ? nullptr : p.pos.data()->c.data(),
              fields, solver_.time(), compression());
  }

  void progress() {
    if (!opt_.on_progress) return;
    RunProgress p;
    p.time = solver_.time();
    p.t_end = c_.simulation.t_end;
    p.steps = solver_.step_count();
    p.pair_interactions = solver_.pair_interactions();
    p.wall_seconds = wall_seconds();
    p.particles = solver_.particles().size();
    opt_.on_progress(p);
  }

  /// Samples every series that needs its values at time t, the start of a step of length dt
  /// (0 at the end of the run and before a checkpoint), from the neighbour view of the state at
  /// t: rows at the instants reached (probes/sample_schedule.hpp).
  void sample_series(double t, double dt, const NeighborView<D>& v) {
    // parallel: every process takes part in the global values, the root writes them.
    if (probe_.needs(t, dt)) {
      std::vector<double> values;
      if (!probe_points_.empty()) {
        const std::vector<double> at_points = parallel::probe_values(solver_, v, probe_points_);
        for (const auto& probe : probes_)
          values.push_back(probe_reading(probe, at_points));
      }
      probe_.take(t, dt, std::move(values), [&](double tk, const std::vector<double>& p) {
        if (p.empty()) return;
        std::vector<double> row{tk};
        for (std::size_t k = 0; k < probes_.size(); ++k) {
          row.push_back(p[k]);
          if (probes_[k].filter) row.push_back(probes_[k].filter->add(tk, p[k]));
        }
        if (probes_csv_) probes_csv_->append(row);
      });
    }
    if (gauge_.needs(t, dt)) {
      std::vector<double> values;
      if (!gauge_positions_.empty())
        values = parallel::gauge_values(solver_, v, gauge_positions_, c_.simulation.dx, z_lo_,
                                        z_hi_, t, gauge_view_);
      gauge_.take(t, dt, std::move(values), [&](double tk, const std::vector<double>& z) {
        if (z.empty()) return;
        std::vector<double> row{tk};
        row.insert(row.end(), z.begin(), z.end());
        if (gauges_csv_) gauges_csv_->append(row);
      });
    }
    if (diag_.needs(t, dt)) {
      const Diagnostics d = parallel::global_diagnostics(solver_);
      const double crossings =
          static_cast<double>(parallel::Communicator::world().sum(solver_.wall_crossings()));
      // The energy budget (probes/energy_budget.hpp): E - E(0) = W_walls - D_damping + R.
      const double change = d.total() - energy0_;
      const double safeguard = solver_.safeguard_work();
      const double work = (energy_meter_ ? energy_meter_->wall_work() : 0.0) + safeguard;
      const double damped = energy_meter_ ? energy_meter_->damping_removed() : 0.0;
      const std::array<double, 2>& shifted = solver_.shift_energy(); // global already
      std::vector<double> values{static_cast<double>(solver_.step_count()),
                                 solver_.last_dt(),
                                 d.kinetic,
                                 d.potential,
                                 d.elastic,
                                 d.total(),
                                 d.mass,
                                 d.max_density_error,
                                 d.max_speed,
                                 crossings,
                                 change,
                                 work,
                                 safeguard,
                                 damped,
                                 change - work + damped,
                                 shifted[0],
                                 shifted[1]};
      diag_.take(t, dt, std::move(values), [&](double tk, const std::vector<double>& d_row) {
        if (!diag_csv_) return;
        std::vector<double> row{tk};
        row.insert(row.end(), d_row.begin(), d_row.end());
        // The sums and differences of an interpolated row made again from its interpolated
        // parts, so that they hold to the bit as in a row at a step's end (row[0] is the time).
        row[6] = row[3] + row[4] + row[5];     // total = kinetic + potential + elastic
        row[11] = row[6] - energy0_;           // energy_change
        row[15] = row[11] - row[12] + row[14]; // scheme_change = change - work + damped
        diag_csv_->append(row);
        follow_health(row);
      });
    }
    if (force_meter_ && force_.needs(t, dt)) {
      force_.take(t, dt, wall_force_values(v), [&](double tk, const std::vector<double>& f) {
        std::vector<double> row{tk};
        row.insert(row.end(), f.begin(), f.end());
        if (forces_csv_) forces_csv_->append(row);
      });
    }
  }

  /// Before a checkpoint: the rows between the held values of a step's start and the state now
  /// (a continuation from the checkpoint starts with nothing held). After a blow-up the state is
  /// back at the held values' time and nothing lies between.
  void sample_pending() {
    bool between = false;
    for (SeriesSampler* s : {&probe_, &gauge_, &diag_, &force_}) {
      if (!s->pending()) continue;
      if (s->held_time() < solver_.time())
        between = true;
      else
        s->drop_pending();
    }
    if (!between) return;
    const NeighborView<D>& v = solver_.start_view();
    sample_series(solver_.time(), 0.0, v);
  }

  /// A probe of the case: its sample points (one for a point probe, the sensing area's otherwise:
  /// probes/pressure_probe.hpp) appended to probe_points_, and its filter.
  void add_probe(const ProbeSpec& p) {
    Probe probe;
    probe.first = probe_points_.size();
    Vec<D> normal = Vec<D>::zero();
    if (p.diameter > 0.0) { // the case reader has checked that the probe is on a wall
      const auto wall = case_detail::probe_wall(c_, p, nullptr);
      if (!wall) throw std::invalid_argument("probe '" + p.name + "' is on no wall");
      normal = to_vec<D>(c_.walls[*wall].normal);
      normal *= 1.0 / norm(normal);
    }
    const SensorSamples<D> s =
        sensor_samples<D>(to_vec<D>(p.point), normal, p.diameter, c_.simulation.dx);
    probe_points_.insert(probe_points_.end(), s.points.begin(), s.points.end());
    probe.weights = s.weights;
    if (p.filter_ms > 0.0) probe.filter.emplace(1e-3 * p.filter_ms);
    probes_.push_back(std::move(probe));
  }

  /// The probe's reading from the pressures at every sample point: the point's value, or the
  /// weighted mean over its sensing area (summed in sample order: the same on any process count).
  static double probe_reading(const auto& probe, const std::vector<double>& at_points) {
    if (probe.weights.size() == 1) return at_points[probe.first];
    double sum = 0.0;
    for (std::size_t k = 0; k < probe.weights.size(); ++k)
      sum += probe.weights[k] * at_points[probe.first + k];
    return sum;
  }

  /// A restart: the filters' windows refilled from the raw columns of the restored probes.csv
  /// (the same samples, read back exactly: the filtered column continues bit for bit).
  void refill_probe_filters() {
    const auto rows = csv_rows(probes_csv_->text(), probes_csv_->columns().size());
    for (const auto& row : rows) {
      std::size_t col = 1;
      for (auto& probe : probes_) {
        if (probe.filter) probe.filter->add(row[0], row[col]);
        col += probe.filter ? 2 : 1;
      }
    }
  }

  /// forces.csv (src/probes/wall_force.hpp, docs/wall-forces.md): time, the force of every wall
  /// on the fluid, its impulse since t = 0 (ghost force and safeguard), the safeguard's part, and
  /// the fluid momentum; axes x, z in 2D and x, y, z in 3D. Written by the root process.
  void start_wall_forces() {
    const char* axes = D == 2 ? "xz" : "xyz";
    std::vector<std::string> cols{"time"};
    for (const char* what : {"_f", "_impulse_", "_safeguard_"})
      for (const auto& w : solver_.walls())
        for (int k = 0; k < D; ++k)
          cols.push_back(w.name + what + axes[k]);
    for (int k = 0; k < D; ++k)
      cols.push_back(std::string("momentum_") + axes[k]);
    open_series(forces_csv_, "forces.csv", cols);
  }

  /// The wall force meter of this process's particles (every process: in parallel each one
  /// integrates the forces on its own particles, wall_force_values sums them).
  void start_force_meter() {
    force_meter_.emplace(solver_.walls().size(), solver_.stages());
    if (!restart_impulse_.empty()) {
      std::vector<Vec<D>> impulse(solver_.walls().size(), Vec<D>::zero());
      for (std::size_t k = 0; k < restart_impulse_.size() && k / D < impulse.size(); ++k)
        impulse[k / D][static_cast<int>(k % D)] = restart_impulse_[k];
      force_meter_->set_impulse(std::move(impulse));
    }
  }

  /// The energy budget's meter (probes/energy_budget.hpp), where something can put energy in or
  /// take it out: a moving wall, a damping zone. Without either its integrals are exactly 0.
  void start_energy_meter() {
    if (!restart_) energy0_ = parallel::global_diagnostics(solver_).total(); // every process
    moving_walls_ = moving_walls(solver_.walls());
    if (moving_walls_ == 0 && c_.dampings.empty()) return;
    energy_meter_.emplace(solver_.stages());
    energy_meter_->restore(restart_energy_[0], restart_energy_[1]);
  }

  /// After the rates of every Runge-Kutta stage: the wall force meter and the energy meter.
  void install_stage_observer() {
    if (!force_meter_ && !energy_meter_) return;
    solver_.set_stage_observer([this](std::size_t s, const NeighborView<D>& v) {
      const auto& comm = parallel::Communicator::world();
      if (force_meter_) {
        force_meter_->observe(s, v, solver_.ghosts(), solver_.walls(), solver_.kernel(),
                              solver_.gravity(), solver_.fluid_rates_options());
        // parallel: the forces on all processes' particles: the impulse is global, the same on
        // every process (a checkpoint stores it as it is).
        parallel::sum_over_processes(comm, force_meter_->stage_force(s));
      }
      if (energy_meter_) {
        EnergyBudgetMeter::Power& p = energy_meter_->stage(s);
        p.walls = 0.0;
        if (moving_walls_ != 0) { // the moving walls' ghosts only, at the stage's time
          wall_forces(v, solver_.ghosts(), solver_.walls(), solver_.kernel(), solver_.gravity(),
                      solver_.fluid_rates_options(), energy_force_, moving_walls_);
          p.walls = wall_power(energy_force_, solver_.wall_states(solver_.rates_time()));
        }
        p.forcing = solver_.forcing_power();
        // parallel: the powers of all processes: the integrals are global (as the impulse).
        double both[2] = {p.walls, p.forcing};
        if (comm.size() > 1) comm.sum(both);
        p.walls = both[0];
        p.forcing = both[1];
      }
    });
  }

  /// The index of a column of diagnostics.csv.
  std::size_t diag_column(const char* name) const {
    const std::vector<std::string>& cols = diag_csv_->columns();
    return static_cast<std::size_t>(std::find(cols.begin(), cols.end(), name) - cols.begin());
  }

  /// A row of diagnostics.csv for the health monitor (probes/run_health.hpp), which holds the
  /// energy check of the whole series (the rows restored from a checkpoint included).
  void follow_health(const std::vector<double>& v) {
    if (health_columns_.empty()) // found once: the columns of the series never change
      for (const char* name : {"time", "step", "max_density_error", "kinetic", "potential",
                               "elastic", "wall_work", "damping_removed", "scheme_change"})
        health_columns_.push_back(diag_column(name));
    const auto at = [&](std::size_t k) { return v[health_columns_[k]]; };
    RunHealthMonitor::Row r;
    r.time = at(0);
    r.step = at(1);
    r.max_density_error = at(2);
    r.energy = {at(0), at(3), at(4), at(5), at(6), at(7), at(8)};
    health_.add(r, particles_start_);
  }
  void follow_restored_health() {
    for (const auto& v : csv_rows(diag_csv_->text(), diag_csv_->columns().size()))
      follow_health(v);
  }

  /// The health verdict of the run so far (probes/run_health.hpp); the root process's.
  RunHealth health_verdict(const RunSummary& s) const {
    RunHealthMonitor::Totals t;
    t.wall_crossings = s.wall_crossings;
    t.particle_steps = static_cast<std::uint64_t>(s.fluid_particles) * s.steps;
    t.particles_start = particles_start_;
    t.particles_end = s.fluid_particles;
    return health_.verdict(t);
  }

  /// The energy check of the whole diagnostics series (the rows restored from a checkpoint
  /// included): probes/energy_budget.hpp's EnergyCheck, held by the health monitor.
  RunSummary::Energy energy_summary() const {
    RunSummary::Energy e;
    if (!diag_csv_) return e;
    const std::size_t k_w = diag_column("wall_work"), k_d = diag_column("damping_removed"),
                      k_r = diag_column("scheme_change"), k_e = diag_column("energy_change"),
                      k_si = diag_column("shift_inside"), k_sb = diag_column("shift_band");
    const std::vector<std::vector<double>> table =
        csv_rows(diag_csv_->text(), diag_csv_->columns().size());
    if (table.empty()) return e;
    const std::vector<double>& last = table.back();
    const EnergyCheck& check = health_.energy();
    e.available = true;
    e.energy_change = last[k_e];
    e.wall_work = last[k_w];
    e.damping_removed = last[k_d];
    e.scheme_change = last[k_r];
    e.shift_inside = last[k_si];
    e.shift_band = last[k_sb];
    e.scheme_change_max = check.scheme_change_max;
    e.scheme_change_max_time = check.time_of_max;
    e.scheme_change_min = check.scheme_change_min;
    e.energy_scale = check.energy_scale;
    e.allowance = check.allowance();
    e.creates_energy = !check.ok();
    return e;
  }

  /// The values of a forces.csv row (after its time) for the state of the view.
  std::vector<double> wall_force_values(const NeighborView<D>& v) {
    wall_forces(v, solver_.ghosts(), solver_.walls(), solver_.kernel(), solver_.gravity(),
                solver_.fluid_rates_options(), force_now_);
    // parallel: the forces on every process's particles (the ghosts of its halo particles act on
    // them: slab_domain.hpp), summed; the impulses are global already.
    const auto& comm = parallel::Communicator::world();
    parallel::sum_over_processes(comm, force_now_);
    std::vector<double> row;
    for (const auto& f : force_now_)
      for (int k = 0; k < D; ++k)
        row.push_back(f[k]);
    // The impulse is the wall's whole action: its ghosts' force integrated, and the momentum its
    // safeguard reflections gave (also in its own columns).
    const auto& kicks = solver_.safeguard_impulse();
    for (std::size_t w = 0; w < kicks.size(); ++w)
      for (int k = 0; k < D; ++k)
        row.push_back(force_meter_->impulse()[w][k] + kicks[w][k]);
    for (const auto& kick : kicks)
      for (int k = 0; k < D; ++k)
        row.push_back(kick[k]);
    const auto& p = solver_.particles();
    std::vector<Vec<D>> momentum{Vec<D>::zero()};
    for (std::size_t i = 0; i < p.size(); ++i)
      momentum[0] += p.vel[i] * p.mass[i];
    parallel::sum_over_processes(comm, momentum);
    for (int k = 0; k < D; ++k)
      row.push_back(momentum[0][k]);
    return row;
  }

  /// The fields of a snapshot (output.fields) of the particles now.
  std::vector<VtuField> snapshot_fields() {
    const ParticleSet<D>& p = solver_.particles();
    const std::size_t n = p.size();
    pressure_.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      pressure_[i] = solver_.eos().pressure(p.rho[i]);
    std::vector<VtuField> fields;
    const auto& o = c_.output;
    // A process may own no particle: no element to take the address of.
    const auto flat = [](const std::vector<Vec<D>>& v) {
      return v.empty() ? nullptr : v.data()->c.data();
    };
    if (wants(o, "velocity")) fields.push_back(VtuField::vector("velocity", flat(p.vel), D));
    if (wants(o, "density")) fields.push_back(VtuField::scalar("density", p.rho.data()));
    if (wants(o, "pressure")) fields.push_back(VtuField::scalar("pressure", pressure_.data()));
    if (wants(o, "mass")) fields.push_back(VtuField::scalar("mass", p.mass.data()));
    if (wants(o, "id")) fields.push_back(VtuField::scalar("id", p.id.data()));
    return fields;
  }

  void write_snapshot() {
    // parallel: every process writes the piece of its own particles, the root the .pvtu that
    // names the pieces (docs/cluster.md); one process writes one .vtu.
    const ParticleSet<D>& p = solver_.particles();
    last_snapshot_time_ = solver_.time();
    const std::size_t n = p.size();
    const std::vector<VtuField> fields = snapshot_fields();
    const auto flat = [](const std::vector<Vec<D>>& v) {
      return v.empty() ? nullptr : v.data()->c.data();
    };
    std::string name = snapshot_name(field_.next);
    const auto& comm = parallel::Communicator::world();
    if (comm.size() == 1) {
      own_file(name);
      write_vtu(opt_.out_dir / name, n, D, flat(p.pos), fields, solver_.time(), compression());
    } else {
      std::vector<std::string> pieces;
      for (int r = 0; r < comm.size(); ++r)
        pieces.push_back(piece_name(field_.next, r));
      // The root lists every process's piece in the manifest before any of them is written.
      for (const auto& piece : pieces)
        own_file(piece);
      own_file(pvtu_name(field_.next));
      comm.barrier();
      write_vtu(opt_.out_dir / pieces[static_cast<std::size_t>(comm.rank())], n, D, flat(p.pos),
                fields, solver_.time(), compression());
      comm.barrier(); // every piece is on disk before the .pvtu names it
      name = pvtu_name(field_.next);
      if (root_) write_pvtu(opt_.out_dir / name, fields, pieces);
    }
    if (root_) {
      pvd_->add(solver_.time(), name);
      write_walls(field_.next);
    }
    ++field_.next;
    flush_series();
  }

  /// The walls at the time of snapshot k (boundary/wall_mesh.hpp): walls_k.vtp, and scene.pvd,
  /// particles and walls a time step (docs/running.md, "The tank in ParaView"). The root's.
  void write_walls(std::uint64_t k) {
    const WallMesh<D> mesh = wall_mesh(solver_.walls(), solver_.time(), box_lo_, box_hi_);
    std::vector<double> xyz;
    for (const Vec<D>& p : mesh.points)
      for (int a = 0; a < 3; ++a)
        xyz.push_back(a < D ? p[a] : 0.0);
    const std::string name = walls_name(k);
    own_file(name);
    write_vtp(opt_.out_dir / name,
              {xyz, mesh.connectivity, mesh.offsets, mesh.wall, "wall", D == 2}, solver_.time());
    write_scene();
  }
  void write_scene() {
    std::vector<std::string> walls;
    for (std::size_t k = 0; k < pvd_->entries().size(); ++k)
      walls.push_back(walls_name(k));
    own_file("scene.pvd");
    write_scene_pvd(opt_.out_dir / "scene.pvd", pvd_->entries(), walls);
  }
  static std::string walls_name(std::uint64_t k) { return fmt::format("walls_{:06d}.vtp", k); }

  VtuCompression compression() const {
    return c_.output.compression == "zlib" ? VtuCompression::zlib : VtuCompression::none;
  }

  void flush_series() {
    for (CsvSeries* s : series_)
      s->flush();
  }

  /// Wall-clock seconds of the run, those before its restarts included.
  double wall_seconds() const {
    return wall_before_ +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

  // --- checkpoints and restart (docs/running.md) ----------------------------------------------

  /// Starts a series, or continues it from the restart checkpoint's copy of it: every series
  /// opened here is checkpointed, so a restart neither repeats nor loses a row.
  void open_series(std::optional<CsvSeries>& s, const std::string& file,
                   std::vector<std::string> columns) {
    const std::filesystem::path path = opt_.out_dir / file;
    own_file(file);
    if (restart_) {
      try {
        s.emplace(CsvSeries::restore(path, std::move(columns), restart_->text("csv." + file)));
      } catch (const std::invalid_argument& e) {
        restart_->fail(CheckpointError::Kind::incompatible, e.what());
      }
    } else {
      s.emplace(path, std::move(columns));
    }
    series_.push_back(&*s);
  }

  bool checkpoint_due() {
    if (!opt_.checkpoints) return false;
    bool due = false;
    if (checkpoint_.interval > 0 && checkpoint_.due(solver_.time())) {
      due = true;
      checkpoint_.next = next_index(checkpoint_.interval, solver_.time());
    }
    const double wall = c_.output.checkpoint_wall_interval;
    const auto now = std::chrono::steady_clock::now();
    // parallel: the processes' clocks differ; one that is due makes the checkpoint due for all.
    if (wall > 0 && parallel::Communicator::world().any(
                        std::chrono::duration<double>(now - last_checkpoint_wall_).count() >= wall))
      due = true;
    return due;
  }

  /// The index of the first instant k * interval after t.
  static std::uint64_t next_index(double interval, double t) {
    return static_cast<std::uint64_t>(std::floor(t / interval + 1e-9)) + 1;
  }

  void write_checkpoint() {
    sample_pending();
    flush_series(); // the series on disk then hold exactly the checkpoint's rows
    if (!opt_.checkpoints) return;
    // parallel: every process gives its particles and counters, the root writes the one file
    // (src/parallel/global_checkpoint.hpp); the same file as a serial run.
    ParticleSet<D> storage;
    const ParticleSet<D>& particles = parallel::gather_in_process_order(solver_, storage);
    const auto history = parallel::global_history(solver_);
    if (!root_) return;
    CheckpointWriter w;
    w.put_text("program.version", kVersion);
    w.put_text("program.git_revision", kGitRevision);
    w.put_text("run.id", manifest_.run_id); // a resume takes only its folder's run's checkpoints
    w.put_text("case.text", case_text_);
    w.put("case.crc32", std::uint64_t{crc32(case_text_)});
    save_solver<D>(w, solver_, particles, history);
    w.put("run.next_snapshot", field_.next);
    w.put("run.next_probe", probe_.schedule().next);
    w.put("run.next_gauge", gauge_.schedule().next);
    w.put("run.next_diagnostics", diag_.schedule().next);
    w.put("run.next_force", force_.schedule().next);
    if (force_meter_) {
      std::vector<double> flat; // global: the same on every process
      for (const auto& f : force_meter_->impulse())
        for (int k = 0; k < D; ++k)
          flat.push_back(f[k]);
      w.put("run.wall_impulse", std::span<const double>(flat));
    }
    {
      // The energy budget: E(0) and the integrals of the wall work and the damping (global: the
      // same on every process); the safeguard's work is the solver's.
      const double energy[3] = {energy0_, energy_meter_ ? energy_meter_->wall_work() : 0.0,
                                energy_meter_ ? energy_meter_->damping_removed() : 0.0};
      w.put("run.energy", std::span<const double>(energy));
    }
    w.put("run.wall_seconds", wall_seconds());
    std::vector<double> times;
    std::string files;
    for (const auto& e : pvd_->entries()) {
      times.push_back(e.time);
      files += e.file + "\n";
    }
    w.put("pvd.times", std::span<const double>(times));
    w.put_text("pvd.files", files);
    for (const CsvSeries* s : series_)
      w.put_text("csv." + s->path().filename().string(), s->text());
    const std::filesystem::path dir = checkpoint_dir(opt_.out_dir);
    own_file("checkpoints/" + checkpoint_name(solver_.step_count()).string());
    ensure_directory(dir);
    const std::filesystem::path path = dir / checkpoint_name(solver_.step_count());
    w.write(path);
    prune_checkpoints(dir, static_cast<std::size_t>(c_.output.checkpoint_keep));
    last_checkpoint_ = path;
    last_checkpoint_wall_ = std::chrono::steady_clock::now();
  }

  void note(const std::string& message) const {
    if (opt_.on_note) opt_.on_note(message);
  }

  // --- the output folder (io/run_manifest.hpp, docs/running.md "The run manifest") -------------

  /// The agreement of the processes on the root's verdict: `verdict` is empty (go on), or "F"
  /// (the folder is refused) or "I" (an I/O failure) and the message; every process throws.
  static void agree(std::string verdict) {
    parallel::Communicator::world().broadcast(verdict);
    if (verdict.empty()) return;
    if (verdict[0] == 'I') throw IoError(verdict.substr(1));
    throw RunFolderError(verdict.substr(1));
  }

  /// Up to eight names of `files`, then how many more.
  static std::string name_some(const std::vector<std::string>& files) {
    std::string s;
    for (std::size_t k = 0; k < files.size() && k < 8; ++k)
      s += (k ? ", " : "") + files[k];
    if (files.size() > 8) s += fmt::format(" and {} more", files.size() - 8);
    return s;
  }

  /// The root reads the folder's manifest; for --resume (or a restart from a run folder) it names
  /// the run whose checkpoints may be used: only those that carry its run id.
  void read_folder_manifest() {
    namespace fs = std::filesystem;
    std::string verdict;
    if (root_) {
      try {
        const fs::path& out = opt_.out_dir;
        folder_manifest_ = RunManifest::read(out);
        std::error_code ec;
        if (opt_.resume && !folder_manifest_) {
          const bool ckpts = !list_checkpoints(checkpoint_dir(out)).empty();
          verdict = "F";
          if (!fs::exists(out, ec))
            verdict +=
                fmt::format("no checkpoint to resume from: '{}' does not exist", out.string());
          else if (ckpts)
            verdict += fmt::format(
                "no checkpoint of a run to resume in '{}': it has no run manifest ({}), so its "
                "checkpoints cannot be told from another run's; continue one into a new folder "
                "with --restart {} --out NEW_FOLDER",
                out.string(), RunManifest::kFileName,
                (checkpoint_dir(out) / "checkpoint_SSSSSSSSSS.houle").string());
          else
            verdict += fmt::format("no checkpoint to resume from: '{}' holds no run (no {})",
                                   out.string(), RunManifest::kFileName);
        } else if (opt_.resume) {
          restart_run_filter_ = folder_manifest_->run_id;
        } else if (!opt_.restart_from.empty() && fs::is_directory(opt_.restart_from, ec)) {
          if (const auto m = RunManifest::read(opt_.restart_from)) restart_run_filter_ = m->run_id;
        }
      } catch (const RunFolderError& e) {
        verdict = std::string("F") + e.what();
      }
    }
    agree(verdict);
    parallel::Communicator::world().broadcast(restart_run_filter_);
  }

  /// The root decides whether this run may write into its folder and prepares the manifest it
  /// writes: the same run continued keeps its manifest; a new run needs a folder that is empty
  /// (or missing, or holding only its --own files) or, with --overwrite, one whose files its
  /// manifest accounts for, which are then removed.
  void settle_folder() {
    std::string verdict;
    if (root_) {
      try {
        verdict = decide_folder();
      } catch (const IoError& e) {
        verdict = std::string("I") + e.what();
      } catch (const RunFolderError& e) {
        verdict = std::string("F") + e.what();
      }
    }
    agree(verdict);
  }

  std::string decide_folder() {
    const std::filesystem::path& out = opt_.out_dir;
    const int processes = parallel::Communicator::world().size();
    for (const std::string& o : opt_.own) {
      const std::filesystem::path p(o);
      if (o.empty() || p.is_absolute() || o.find("..") != std::string::npos)
        return fmt::format("F--own '{}': give a path inside the output folder, relative to it", o);
    }
    const RunManifest* old = folder_manifest_ ? &*folder_manifest_ : nullptr;
    const std::string fingerprint = fmt::format("{:08x}", crc32(case_text_));
    const std::string from =
        restart_ ? fmt::format("{} from {} (t = {} s, step {}, on {} process{})", utc_now(),
                               restart_checkpoint_.string(), solver_.time(), solver_.step_count(),
                               processes, processes == 1 ? "" : "es")
                 : std::string();
    if (restart_ && old && !restart_run_id_.empty() && restart_run_id_ == old->run_id) {
      manifest_ = *old; // the same run, continued in its own folder
      manifest_.continuations.push_back(from);
      for (const std::string& o : opt_.own)
        manifest_.add(o);
      return {};
    }
    const std::vector<std::string> unknown = unaccounted_files(out, old, opt_.own);
    const char* what = restart_ ? "a restart into" : "a new run into";
    if (old && !opt_.overwrite) {
      const bool same_case = old->case_fingerprint == fingerprint;
      return fmt::format(
          "F{} '{}' refused: the folder holds run {} of {} ({}, started {}{}); {}add --overwrite "
          "to replace it (removes the {} files its manifest lists{}), or choose another folder "
          "with --out",
          what, out.string(), old->run_id, same_case ? "this case" : "another case", old->case_path,
          old->started,
          unknown.empty() ? "" : fmt::format(", and {} files no run accounts for", unknown.size()),
          same_case && !restart_ ? "add --resume to continue it, " : "", old->files.size(),
          unknown.empty() ? "" : "; those other files must be moved away first");
    }
    if (!unknown.empty()) {
      if (old)
        return fmt::format("F--overwrite refused: '{}' holds {} file{} that the manifest of run {} "
                           "does not list, which houle never removes: {}; move {} away, or "
                           "choose another folder with --out",
                           out.string(), unknown.size(), unknown.size() == 1 ? "" : "s",
                           old->run_id, name_some(unknown), unknown.size() == 1 ? "it" : "them");
      return fmt::format("F{} '{}' refused: the folder is not empty and holds no run manifest "
                         "({}), so no run accounts for its {} file{} ({}); choose another folder "
                         "with --out, or empty this one",
                         what, out.string(), RunManifest::kFileName, unknown.size(),
                         unknown.size() == 1 ? "" : "s", name_some(unknown));
    }
    if (old) {
      remove_run_files(out, *old, opt_.own);
      note(fmt::format("--overwrite: removed the {} files of run {} from {}/", old->files.size(),
                       old->run_id, out.string()));
    }
    manifest_ = RunManifest{};
    manifest_.run_id = new_run_id();
    manifest_.started = utc_now();
    manifest_.version = kVersion;
    manifest_.git_revision = kGitRevision;
    manifest_.case_path = opt_.case_path;
    manifest_.case_fingerprint = fingerprint;
    manifest_.processes = processes;
    if (restart_) manifest_.continuations.push_back(from);
    for (const std::string& o : opt_.own)
      manifest_.add(o);
    // The files every run writes, listed with the manifest's first write.
    for (const char* f : {"used-parameters.toml", "particles.pvd", "diagnostics.csv", "run.json"})
      manifest_.add(f);
    return {};
  }

  /// `name` (relative to the output folder) is this run's: listed in the manifest before the
  /// file is first written (the root's; the others write only their snapshot pieces, which the
  /// root lists for them).
  void own_file(const std::string& name) {
    if (root_ && manifest_.add(name)) manifest_.write(opt_.out_dir);
  }

  /// Finds the checkpoint to restart from, checks it against this case and restores the
  /// solver and the schedules from it. A damaged checkpoint of a folder is passed over for the
  /// one before; a named file must be usable. With a run to take them from (--resume: the run of
  /// the folder's manifest), the checkpoints of other runs are passed over, and named.
  /// A checkpoint past t_end is refused: a run does not go back in time.
  /// parallel: the root finds and reads the checkpoint, every process verifies and restores the
  /// same bytes, so all take the same decisions (src/parallel/global_checkpoint.hpp).
  void load_restart() {
    const auto& comm = parallel::Communicator::world();
    const auto [candidates, named_file] =
        parallel::find_restart_candidates(opt_.restart_from, comm);
    std::vector<std::string> passed_over;
    for (const auto& path : candidates) {
      try {
        restart_.emplace(parallel::read_checkpoint(path, comm));
        const std::string id = restart_->has("run.id") ? restart_->text("run.id") : "";
        if (!restart_run_filter_.empty() && id != restart_run_filter_) {
          passed_over.push_back(fmt::format(
              "{} ({})", path.filename().string(),
              id.empty() ? "written before run ids: no run of this folder" : "of run " + id));
          restart_.reset();
          continue;
        }
        restore(*restart_);
        restart_run_id_ = id;
        restart_checkpoint_ = path;
        note(fmt::format(
            "restarting from {} at t = {} s, step {}{}", path.string(), solver_.time(),
            solver_.step_count(),
            restart_run_filter_.empty()
                ? std::string()
                : fmt::format(", the last usable checkpoint of run {}", restart_run_filter_)));
        if (!passed_over.empty())
          note(
              fmt::format("passed over the checkpoints of other runs: {}", name_some(passed_over)));
        refuse_past_t_end(path);
        return;
      } catch (const CheckpointError& e) {
        restart_.reset();
        if (named_file || e.kind() == CheckpointError::Kind::incompatible) throw;
        note(fmt::format("warning: {}; trying the checkpoint before it", e.what()));
      }
    }
    if (!passed_over.empty())
      throw CheckpointError(
          CheckpointError::Kind::unreadable,
          fmt::format("no checkpoint of run {} in '{}' (the run of its manifest): passed over {}",
                      restart_run_filter_, opt_.restart_from.string(), name_some(passed_over)));
    throw CheckpointError(CheckpointError::Kind::damaged,
                          fmt::format("no usable checkpoint in '{}'", opt_.restart_from.string()));
  }

  /// A restart whose checkpoint is already past the case's t_end would report the checkpoint's
  /// state as the end of a run asked to stop earlier: refused, with the ways out.
  void refuse_past_t_end(const std::filesystem::path& path) const {
    const double t_end = c_.simulation.t_end;
    if (!(solver_.time() > t_end * (1.0 + 1e-12))) return;
    throw CheckpointError(
        CheckpointError::Kind::incompatible,
        fmt::format("the checkpoint {} is at t = {} s (step {}), past simulation.t_end = {} s: a "
                    "restart continues forward only. To end at t = {} s, continue from an earlier "
                    "checkpoint with --restart FILE, or run afresh (--overwrite, or another "
                    "folder); to go on, give a t_end after {} s",
                    path.string(), solver_.time(), solver_.step_count(), t_end, t_end,
                    solver_.time()));
  }

  void restore(const CheckpointReader& r) {
    using Kind = CheckpointError::Kind;
    const std::string version = r.text("program.version");
    if (version != kVersion)
      r.fail(Kind::incompatible,
             fmt::format("written by houle {}, this is houle {}", version, kVersion));
    const std::string difference = describe_case_difference(r.text("case.text"), case_text_);
    if (!difference.empty()) {
      r.fail(Kind::incompatible,
             fmt::format("written for another case: {} (only simulation.t_end, output.dir and "
                         "the checkpoint keys may change on a restart)",
                         difference));
    }
    if (r.text("program.git_revision") != kGitRevision)
      note(fmt::format("note: the checkpoint was written by revision {}, this is {}: the "
                       "continuation may differ in the last bits from the original run",
                       r.text("program.git_revision"), kGitRevision));
    // Read everything before changing anything, so that a bad record leaves the run untouched.
    const std::uint64_t next[] = {r.u64_scalar("run.next_snapshot"), r.u64_scalar("run.next_probe"),
                                  r.u64_scalar("run.next_gauge"),
                                  r.u64_scalar("run.next_diagnostics")};
    const double wall = r.f64_scalar("run.wall_seconds");
    // A checkpoint written before the energy budget of diagnostics.csv has neither E(0) nor the
    // integrals: its continuation could not account for the energy.
    r.require("run.energy", "without the energy budget of diagnostics.csv");
    const std::vector<double> energy = r.f64("run.energy");
    if (energy.size() != 3)
      r.fail(Kind::damaged, fmt::format("record 'run.energy' has {} values, expected 3 (E(0), "
                                        "wall work, damping removed)",
                                        energy.size()));
    restart_pvd_times_ = r.f64("pvd.times");
    restart_pvd_files_ = r.text("pvd.files");
    restore_solver<D>(r, solver_);
    field_.next = next[0];
    probe_.schedule().next = next[1];
    gauge_.schedule().next = next[2];
    diag_.schedule().next = next[3];
    force_.schedule().next = r.u64_scalar("run.next_force");
    if (c_.output.forces) restart_impulse_ = r.f64("run.wall_impulse");
    energy0_ = energy[0];
    restart_energy_ = {energy[1], energy[2]};
    wall_before_ = wall;
    if (checkpoint_.interval > 0)
      checkpoint_.next = next_index(checkpoint_.interval, solver_.time());
  }

  std::vector<PvdSeries::Entry> restart_pvd() const {
    std::vector<PvdSeries::Entry> entries;
    std::size_t at = 0;
    for (double t : restart_pvd_times_) {
      const std::size_t end = restart_pvd_files_.find('\n', at);
      if (end == std::string::npos)
        restart_->fail(CheckpointError::Kind::damaged, "fewer snapshot files than times");
      entries.push_back({t, restart_pvd_files_.substr(at, end - at)});
      at = end + 1;
    }
    return entries;
  }

  /// Snapshots numbered from the restart's next one on belong to the abandoned continuation;
  /// the restarted run writes its own.
  /// The snapshots an interrupted run wrote after its checkpoint, in either layout (one .vtu, or a
  /// .pvtu and its pieces: the run may have had another number of processes than this restart).
  void remove_later_snapshots() const {
    namespace fs = std::filesystem;
    std::error_code ec;
    for (std::uint64_t k = field_.next;; ++k) {
      bool found = fs::remove(opt_.out_dir / snapshot_name(k), ec);
      found = fs::remove(opt_.out_dir / pvtu_name(k), ec) || found;
      for (int r = 0; fs::remove(opt_.out_dir / piece_name(k, r), ec); ++r)
        found = true;
      fs::remove(opt_.out_dir / walls_name(k), ec);
      if (!found) break;
    }
  }

  static std::string snapshot_name(std::uint64_t k) {
    return fmt::format("particles_{:06d}.vtu", k);
  }
  // parallel: snapshot k as a .pvtu and the piece of process r
  static std::string pvtu_name(std::uint64_t k) { return fmt::format("particles_{:06d}.pvtu", k); }
  static std::string piece_name(std::uint64_t k, int r) {
    return fmt::format("particles_{:06d}_{:04d}.vtu", k, r);
  }

  void write_run_json(const RunSummary& s) {
    nlohmann::ordered_json j;
    j["case"] = opt_.case_path;
    j["dimension"] = D;
    j["particles"] = {{"fluid", s.fluid_particles}, {"max_ghosts", s.max_ghosts}};
    j["steps"] = s.steps;
    j["rhs_evaluations"] = s.rhs_evaluations;
    j["simulated_time"] = s.simulated_time;
    j["wall_time"] = s.wall_seconds;
    j["pair_interactions"] = s.pair_interactions;
    j["particle_steps_per_second"] =
        s.wall_seconds > 0 ? static_cast<double>(s.fluid_particles * s.steps) / s.wall_seconds
                           : 0.0;
    j["pair_interactions_per_second"] =
        s.wall_seconds > 0 ? static_cast<double>(s.pair_interactions) / s.wall_seconds : 0.0;
    nlohmann::ordered_json per_wall;
    for (std::size_t k = 0; k < solver_.walls().size(); ++k)
      per_wall[solver_.walls()[k].name] = crossings_per_wall_[k];
    j["wall_crossings"] = {
        {"total", s.wall_crossings}, {"max_penetration", max_penetration_}, {"per_wall", per_wall}};
    if (s.energy.available) { // docs/running.md, "Energy budget"
      const RunSummary::Energy& e = s.energy;
      j["energy"] = {{"initial", energy0_},
                     {"change", e.energy_change},
                     {"wall_work", e.wall_work},
                     {"damping_removed", e.damping_removed},
                     {"scheme_change", e.scheme_change},
                     {"shift_moved", {{"inside", e.shift_inside}, {"band", e.shift_band}}},
                     {"scheme_change_max", e.scheme_change_max},
                     {"scheme_change_max_time", e.scheme_change_max_time},
                     {"scheme_change_min", e.scheme_change_min},
                     {"energy_scale", e.energy_scale},
                     {"allowance", e.allowance},
                     {"creates_energy", e.creates_energy}};
    }
    if (s.health_known) { // docs/running.md, "Health verdict"
      nlohmann::ordered_json figures;
      for (const RunHealth::Figure& f : s.health.figures) {
        nlohmann::ordered_json o;
        o["value"] = f.known ? nlohmann::ordered_json(f.value) : nlohmann::ordered_json();
        o[f.upper ? "max" : "min"] = f.limit;
        o["ok"] = f.ok();
        o["meaning"] = f.meaning;
        figures[f.name] = o;
      }
      j["health"] = {{"verdict", s.health.ok() ? "healthy" : "suspect"}, {"figures", figures}};
    }
    j["status"] = !s.failure.empty() ? "failed" : s.interrupted ? "interrupted" : "done";
    if (!s.failure.empty()) { // docs/running.md, "Blow-ups"
      j["failure"] = s.failure;
      j["failure_files"] = {{"failing_state", "blow-up-failing.vtu"},
                            {"last_good_state", "blow-up-last-good.vtu"},
                            {"last_good_checkpoint",
                             opt_.checkpoints ? nlohmann::ordered_json(last_checkpoint_.string())
                                              : nlohmann::ordered_json()}};
    }
    j["checkpoint"] = last_checkpoint_.string();
    j["threads"] = s.threads;
    j["processes"] = parallel::Communicator::world().size();
    j["cpu_time"] = cpu_seconds_; // of the run loop, every thread of every process
    if (j["processes"] > 1) {
      // parallel: what the processes sent in all (houle_tools.bench.mpi_scaling,
      // docs/performance.md)
      const parallel::Traffic& t = traffic_.total;
      j["communication"] = {{"halo_exchanges", t.halo_exchanges},
                            {"halo_particles", t.halo_particles},
                            {"halo_bytes", t.halo_bytes},
                            {"migrations", t.migrations},
                            {"migrated_particles", t.migrated_particles},
                            {"migration_bytes", t.migration_bytes},
                            {"exchange_seconds_mean", traffic_.mean_exchange_seconds},
                            {"exchange_seconds_max", traffic_.max_exchange_seconds}};
      // The slabs and the load balance (src/parallel/rebalance.hpp): the same on every process.
      if (const auto* dom = solver_.domain()) {
        const parallel::BalanceStats& b = dom->balance();
        const std::vector<double>& bounds = dom->bounds();
        j["decomposition"] = {
            {"axis", dom->axis()},
            {"inner_bounds", std::vector<double>(bounds.begin() + 1, bounds.end() - 1)},
            {"particles_per_process", particles_per_process_},
            {"rebalance_interval", dom->rebalance_options().interval},
            {"rebalance_threshold", dom->rebalance_options().threshold},
            {"checks", b.checks},
            {"rebalances", b.rebalances},
            {"last_imbalance", b.last_imbalance},
            {"max_imbalance", b.max_imbalance},
            {"mean_imbalance", b.mean_imbalance()},
            // The last rebalance a later check measured (null before any).
            {"rebalance_effect", b.effect_measured
                                     ? nlohmann::ordered_json{{"imbalance_before", b.before},
                                                              {"expected", b.expected},
                                                              {"measured", b.measured}}
                                     : nlohmann::ordered_json()}};
      }
    }
    j["version"] = kVersion;
    j["git_revision"] = kGitRevision;
    j["run_id"] = manifest_.run_id;
    own_file("run.json");
    write_file_atomic(opt_.out_dir / "run.json", j.dump(2) + "\n");
  }

  const CaseConfig& c_;
  const RunOptions& opt_;
  Solver<D> solver_;
  Schedule field_;
  SeriesSampler probe_, gauge_, diag_; ///< probes.csv, gauges.csv, diagnostics.csv
  Schedule checkpoint_;
  SeriesSampler force_; ///< forces.csv
  std::optional<PvdSeries> pvd_;
  std::optional<CsvSeries> probes_csv_, gauges_csv_, diag_csv_, forces_csv_;
  std::optional<WallForceMeter<D>> force_meter_;
  std::optional<EnergyBudgetMeter> energy_meter_;
  std::uint64_t moving_walls_ = 0;               ///< bit w: wall w moves
  std::vector<Vec<D>> energy_force_;             ///< the moving walls' forces at a stage
  double energy0_ = 0.0;                         ///< E(0), global
  std::array<double, 2> restart_energy_{{0, 0}}; ///< wall work, damping removed of the restart
  std::vector<Vec<D>> force_now_;
  std::vector<double> restart_impulse_; ///< the wall impulse of the restart checkpoint
  std::vector<CsvSeries*> series_;      ///< every open series, for flushes and checkpoints
  std::string case_text_;               ///< restart_case_text of the case
  // The output folder (io/run_manifest.hpp): the manifest found there, the one this run writes
  // (the root's), the run whose checkpoints a restart may use (empty: any), and the restart's.
  std::optional<RunManifest> folder_manifest_;
  RunManifest manifest_;
  std::string restart_run_filter_, restart_run_id_;
  std::filesystem::path restart_checkpoint_;
  std::optional<CheckpointReader> restart_; ///< during construction only
  std::vector<double> restart_pvd_times_;
  std::string restart_pvd_files_;
  std::chrono::steady_clock::time_point start_, last_checkpoint_wall_;
  double wall_before_ = 0.0; ///< wall-clock seconds before the restart
  std::filesystem::path last_checkpoint_;
  std::vector<double> pressure_;
  double z_lo_ = 0.0, z_hi_ = 0.0;
  Vec<D> box_lo_, box_hi_; ///< the domain box (sim/case_setup.hpp domain_box)
  // parallel (src/parallel/global_series.hpp)
  bool root_ = parallel::Communicator::world().is_root();
  std::vector<Vec<D>> probe_points_; ///< the sample points of every probe, probe after probe
  struct Probe {
    std::size_t first = 0;       ///< its first point in probe_points_
    std::vector<double> weights; ///< of its points (1 for a point probe)
    std::optional<MovingAverage> filter;
  };
  std::vector<Probe> probes_;
  std::vector<std::vector<double>> gauge_positions_;
  NeighborView<D> gauge_view_;
  double cpu_seconds_ = 0.0;
  parallel::GlobalTraffic traffic_;
  std::vector<std::uint64_t> particles_per_process_;
  std::vector<std::uint64_t> crossings_per_wall_;
  double max_penetration_ = 0.0;
  double last_snapshot_time_ = -1.0;
  std::uint64_t particles_start_ = 0; ///< fluid particles at the start (or the restart), global
  RunHealthMonitor health_;           ///< follows diagnostics.csv (the root's)
  std::vector<std::size_t> health_columns_; ///< the columns follow_health reads
};

} // namespace

RunSummary run_case(const CaseConfig& config, const RunOptions& options) {
  if (config.simulation.dimension == 2) return CaseRun<2>(config, options).run();
  return CaseRun<3>(config, options).run();
}

} // namespace houle
