#pragma once
// The SPH solver for one domain: the fluid particles, the walls, and one time step of the scheme
// (ghosts -> neighbour view -> pair loop -> Runge-Kutta update -> wall safeguard). Everything
// physical is delegated to the small components it composes; this file is only the sequence.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fmt/format.h>
#include <functional>
#include <limits>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "boundary/ghosts.hpp"
#include "boundary/wall.hpp"
#include "boundary/wall_particle_values.hpp"
#include "boundary/wall_particles.hpp"
#include "core/particles.hpp"
#include "integrate/kick_drift_kick.hpp"
#include "integrate/ssp_runge_kutta.hpp"
#include "integrate/time_step.hpp"
#include "kernels/truncated_gaussian.hpp"
#include "neighbors/neighbor_view.hpp"
#include "neighbors/pair_loop.hpp"
#include "parallel/slab_domain.hpp"
#include "parallel/vector_sum.hpp"
#include "physics/evaluate_rates.hpp"
#include "physics/particle_shift.hpp"
#include "physics/tait_eos.hpp"
#include "probes/energy_budget.hpp"

namespace houle {

/// A numerical blow-up: NaN/Inf or a particle leaving the domain. The message says when, where
/// and which quantity.
class BlowUp : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

struct SolverOptions {
  double dx = 0.0;
  double eps = 0.0;
  double rho0 = 1000.0;
  double c0 = 0.0;
  std::string integrator = "rk3";
  TimeStepLimits limits;
  double dt_max = std::numeric_limits<double>::infinity();
  double eta_flux = 1.0;
  FluxJump flux_jump = FluxJump::hydrostatic;
  bool ghost_hydrostatic = true;
  WallModel wall_model = WallModel::mirror;        ///< how walls act on the fluid (boundary/)
  WallVelocity wall_velocity = WallVelocity::wall; ///< the velocity of wall particles
  double alpha_viscosity = 0.0;
  Diffusion diffusion = Diffusion::rusanov; ///< the density-diffusion term (scheme.md 2, 10)
  double delta = 0.1;                       ///< delta-SPH coefficient
  double riemann_limiter = 0.0;             ///< Riemann dissipation's limiter slope; 0 = off
  double shifting = 0.0; ///< particle shift coefficient beta (physics/particle_shift.hpp); 0 = off
  double shifting_clumping = 0.0;                     ///< the shift's anti-clumping weight
  ShiftSurface shifting_surface = ShiftSurface::none; ///< the surface band's shift
  /// Nearer a wall of wall particles than this (in dx), the shift may move a particle away from
  /// it (Solver::step): half the lattice's gap of dx/2 by default, so a row that the
  /// pressure holds near dx/2 (still water, waves along a wall) is never lifted (measured: the
  /// standing wave's loss is unchanged at 0.25 and grows from 0.12 % to 3.5 % per period at 0.5).
  double shifting_wall_gap = 0.25;

  /// The pair terms' options of this scheme (physics/evaluate_rates.hpp lists the schemes).
  FluidRatesOptions fluid_rates() const {
    return {eta_flux,  flux_jump, rho0 / (c0 * c0), alpha_viscosity, eps,
            diffusion, delta,     riemann_limiter,  shifting,        shifting_clumping};
  }
};

template <int D> class Solver {
public:
  Solver(ParticleSet<D> particles, std::vector<Wall<D>> walls, const Vec<D>& gravity,
         const SolverOptions& opt, const Vec<D>& domain_min, const Vec<D>& domain_max)
      : p_(std::move(particles)), walls_(std::move(walls)), g_(gravity), opt_(opt),
        kernel_(opt.eps), eos_(opt.rho0, opt.c0), scheme_(opt.fluid_rates()),
        kdk_(opt.integrator == "kdk"),
        stages_(kdk_ ? std::span<const SspStage>(kKickDriftKickEnds) : ssp_stages(opt.integrator)),
        domain_min_(domain_min), domain_max_(domain_max) {
    dudt_.resize(p_.size());
    drhodt_.resize(p_.size());
    for (const Wall<D>& w : walls_)
      if (!w.is_plane() && opt_.wall_model != WallModel::particles)
        throw std::invalid_argument("solid '" + w.name +
                                    "': solids act through wall particles (wall_model particles)");
    if (opt_.wall_model == WallModel::particles)
      wall_particles_ =
          lay_wall_particles(walls_, opt_.dx, kernel_.radius(), domain_min_, domain_max_);
    crossing_stats_.per_wall.assign(walls_.size(), 0);
    safeguard_impulse_.assign(walls_.size(), Vec<D>::zero());
  }

  // --- state -------------------------------------------------------------------------------
  const ParticleSet<D>& particles() const { return p_; }
  ParticleSet<D>& particles() { return p_; }
  const std::vector<Wall<D>>& walls() const { return walls_; }
  const TruncatedGaussian<D>& kernel() const { return kernel_; }
  const TaitEos& eos() const { return eos_; }
  const Vec<D>& gravity() const { return g_; }
  const SolverOptions& options() const { return opt_; }
  double time() const { return t_; }
  std::uint64_t step_count() const { return step_; }
  double last_dt() const { return dt_; }
  std::uint64_t pair_interactions() const { return pairs_; }
  std::uint64_t rhs_evaluations() const { return rhs_evals_; }
  std::uint64_t wall_crossings() const { return crossings_; }
  /// Crossings counted per wall, in the order of walls().
  const std::vector<std::uint64_t>& wall_crossings_per_wall() const {
    return crossing_stats_.per_wall;
  }
  /// Momentum given to the fluid by the safeguard's reflections since t = 0, per wall (N s; N s/m
  /// in 2D): the part of a wall's action outside the momentum equation (src/probes/wall_force.hpp).
  /// On several processes, that of all of them (the same on every process).
  const std::vector<Vec<D>>& safeguard_impulse() const { return safeguard_impulse_; }
  /// Work of the safeguard's reflections on the fluid since t = 0, sum of J_w . u_w over its kicks
  /// (J; J/m in 2D; probes/energy_budget.hpp): nonzero only at moving walls. On several processes,
  /// that of all of them.
  double safeguard_work() const { return safeguard_work_; }
  /// The potential and elastic energy the particle shift moved since t = 0, on all processes (J;
  /// J/m in 2D): sum over the shifts of m (-g . dr) + m (e(rho + drho) - e(rho)), e the elastic
  /// energy per mass; [0] inside, [1] the band on and within R of the free surface. The shift
  /// changes no velocity, so this is the energy it put in (or took out) at the moment it moved
  /// the particles; what the pressure does with it afterwards is the scheme's.
  const std::array<double, 2>& shift_energy() const { return shift_energy_; }
  /// Deepest penetration behind a wall caught by the safeguard (m).
  double max_wall_penetration() const { return crossing_stats_.max_depth; }
  std::size_t max_ghosts() const { return max_ghosts_; }
  const std::vector<Vec<D>>& acceleration() const { return dudt_; }
  const std::vector<double>& density_rate() const { return drhodt_; }
  void set_time(double t) { t_ = t; }

  /// Everything of the solver that evolves besides the particles: what a checkpoint saves. The
  /// rest (rates, ghosts, neighbour view) is recomputed from the particles at each step.
  struct History {
    double time = 0.0, dt = 0.0;
    std::uint64_t steps = 0, pair_interactions = 0, rhs_evaluations = 0, wall_crossings = 0;
    std::size_t max_ghosts = 0;
    CrossingStats crossing_stats;
    std::vector<Vec<D>> safeguard_impulse; ///< momentum given by each wall's safeguard since t = 0
    double safeguard_work = 0.0;           ///< work of the safeguard's kicks since t = 0
    std::array<double, 2> shift_energy{};  ///< energy the shift moved since t = 0 (shift_energy())
  };
  History history() const {
    History h;
    history_into(h);
    return h;
  }
  /// The same, assigned into h in place: no allocation once h's vectors have their size (the
  /// start of every step).
  void history_into(History& h) const {
    h.time = t_;
    h.dt = dt_;
    h.steps = step_;
    h.pair_interactions = pairs_;
    h.rhs_evaluations = rhs_evals_;
    h.wall_crossings = crossings_;
    h.max_ghosts = max_ghosts_;
    h.crossing_stats = crossing_stats_;
    h.safeguard_impulse = safeguard_impulse_;
    h.safeguard_work = safeguard_work_;
    h.shift_energy = shift_energy_;
  }
  /// Restores a checkpointed state. The particles keep their stored order: the cell order of the
  /// sums, hence every bit of the continuation, depends on it. On several processes (a domain
  /// set) the number of particles of this one is that of its slab at the checkpoint.
  void restore(ParticleSet<D> particles, const History& h) {
    if ((!domain_ && particles.size() != p_.size()) ||
        h.crossing_stats.per_wall.size() != walls_.size())
      throw std::invalid_argument("Solver::restore: particle or wall count differs");
    p_ = std::move(particles);
    restore_history(h);
    // kdk: the rates of this state are not known until restore_carried() gives them (a
    // checkpoint of a Runge-Kutta run has none: the first step computes them).
    rates_carried_ = view_current_ = false;
  }

  /// After a BlowUp of step(): 1 for every particle that failed the check of the state (a value
  /// that is not finite, a density that is not positive, a position out of the domain), 0 for
  /// the others; in the order of particles().
  std::vector<double> blow_up_marks() const {
    std::vector<double> m(p_.size(), 0.0);
    for (std::size_t i = 0; i < p_.size(); ++i)
      m[i] = bad_particle(i) ? 1.0 : 0.0;
    return m;
  }

  /// After a BlowUp of step(): the state back at the start of the failed step, U^n, its time,
  /// step and counters (the particles in the same order: the blow-up marks still apply), so that
  /// it can be written and checkpointed as the last good state.
  void return_to_step_start() {
    p_.pos = pos0_;
    p_.vel = vel0_;
    p_.rho = rho0_;
    restore_history(step_start_);
    if (kdk_) { // the rates the step started from; their view, of the state itself
      dudt_ = dudt0_;
      drhodt_ = drhodt0_;
      forcing_power_ = forcing_power0_;
      rates_time_ = t_;
      keep_evaluation_state();
      view_current_ = false;
    }
  }
  // --- parallel (src/parallel/): the subdomain of this process, null with one process --------
  void set_domain(std::shared_ptr<parallel::SlabDomain<D>> d) {
    if (kdk_ && d)
      throw std::invalid_argument("simulation.integrator = \"kdk\" runs on one process so far "
                                  "(its carried rates do not migrate between processes): use "
                                  "\"rk3\" or \"rk2\" with mpirun");
    domain_ = std::move(d);
  }
  const parallel::SlabDomain<D>* domain() const { return domain_.get(); }
  parallel::SlabDomain<D>* domain() { return domain_.get(); }

  /// Wall positions at time t.
  std::vector<WallState<D>> wall_states(double t) const {
    std::vector<WallState<D>> s;
    s.reserve(walls_.size());
    for (const auto& w : walls_)
      s.push_back(w.at(t));
    return s;
  }

  /// Ghosts and neighbour view of the current particles at time t (used by probes and gauges).
  const NeighborView<D>& build_view(double t) {
    view_current_ = false; // kdk: no longer the view of the carried evaluation state
    if (opt_.wall_model == WallModel::particles) return build_view_with_wall_particles(t);
    GhostOptions go{kernel_.radius(), opt_.ghost_hydrostatic, opt_.rho0 / (opt_.c0 * opt_.c0)};
    build_ghosts(p_, wall_states(t), g_, go, ghosts_);
    max_ghosts_ = std::max(max_ghosts_, ghosts_.size());
    if (domain_) { // parallel: the other processes' particles near this slab, and their ghosts
      domain_->exchange_halo(p_);
      domain_->append_halo(wall_states(t), g_, go, ghosts_);
    }
    view_.build(p_, ghosts_, eos_, kernel_.radius());
    return view_;
  }
  /// The neighbour view a step from the current state starts with, the one the series sample
  /// at the step's start: for the Runge-Kutta schemes the view of the state itself (build_view);
  /// for the kick-drift-kick that of the carried evaluation state, whose rates the step starts
  /// from (the same view before and after a checkpoint).
  const NeighborView<D>& start_view() {
    if (!kdk_ || !rates_carried_) return build_view(t_);
    if (!view_current_) rebuild_evaluation_view();
    return view_;
  }
  /// The fixed wall particles laid at the start (wall_model = particles; empty otherwise).
  const WallParticles<D>& wall_particles() const { return wall_particles_; }
  const NeighborView<D>& view() const { return view_; }
  /// The ghosts of the last view built (their order is the view's input order after the fluid).
  const GhostSet<D>& ghosts() const { return ghosts_; }
  std::span<const SspStage> stages() const { return stages_; }
  const FluidRatesOptions& fluid_rates_options() const { return scheme_; }

  /// Evaluates the right-hand side (dudt, drhodt) of the current particles at time t.
  void compute_rates(double t) {
    build_view(t);
    // Migration (parallel runs) changes the number of owned particles between steps.
    dudt_.resize(p_.size());
    drhodt_.resize(p_.size());
    pairs_ += evaluate_fluid_rates(view_, kernel_, g_, fluid_rates_options(), dudt_, drhodt_);
    ++rhs_evals_;
    rates_time_ = t;
    if (acceleration_hook_) {
      dudt_free_ = dudt_;
      acceleration_hook_(t, p_, dudt_);
      forcing_power_ = houle::forcing_power(p_, dudt_free_, dudt_);
    }
  }

  /// The time of the last right-hand-side evaluation (a stage's t^n + c_s dt).
  double rates_time() const { return rates_time_; }
  /// The power the acceleration hook added to this process's fluid at the last evaluation,
  /// sum_i m_i u_i . (a'_i - a_i) (W; W/m in 2D; probes/energy_budget.hpp): <= 0 for damping
  /// zones, 0 without a hook.
  double forcing_power() const { return forcing_power_; }

  /// A hook that may modify the accelerations after each evaluation (damping zones).
  using AccelerationHook = std::function<void(double, const ParticleSet<D>&, std::vector<Vec<D>>&)>;
  void set_acceleration_hook(AccelerationHook h) { acceleration_hook_ = std::move(h); }

  /// Called after the rates of every Runge-Kutta stage s of a step, with the view they were
  /// computed on (the wall force meter integrates the ghost forces with the stage weights).
  using StageObserver = std::function<void(std::size_t, const NeighborView<D>&)>;
  void set_stage_observer(StageObserver f) { stage_observer_ = std::move(f); }

  /// Called at the start of each step with its time t, the step dt it is about to take and the
  /// view of its initial state: the moment to sample probes at time t without an extra neighbour
  /// search (and to know whether an instant of a series lies inside the step).
  using ViewHook = std::function<void(double, double, const NeighborView<D>&)>;

  /// Advances one time step, never beyond t_stop. Returns the dt used.
  double step(double t_stop, const ViewHook& on_initial_view = {}) {
    if (kdk_) return step_kick_drift_kick(t_stop, on_initial_view);
    history_into(step_start_); // for return_to_step_start
    const std::uint64_t pairs_before = pairs_;
    compute_rates(t_);
    if (stage_observer_) stage_observer_(0, view_);
    double max_u2 = 0.0;
    const double dt = choose_dt(t_stop, max_u2);
    if (on_initial_view) on_initial_view(t_, dt, view_);
    // The start state U^n, kept by the first stage's update as it reads it (one pass less).
    pos0_.resize(p_.size());
    vel0_.resize(p_.size());
    rho0_.resize(p_.size());
    for (std::size_t s = 0; s < stages_.size(); ++s) {
      const SspStage& st = stages_[s];
      if (s > 0) {
        compute_rates(t_ + st.time_offset * dt);
        if (stage_observer_) stage_observer_(s, view_);
      }
      const double a = st.alpha, b = 1.0 - st.alpha;
      const bool first_stage = s == 0;
      // Particle shifting, from the last stage's view, added to the step's final update.
      const bool shift = opt_.shifting > 0.0 && s + 1 == stages_.size();
      if (shift) compute_shift(std::sqrt(max_u2), dt);
#pragma omp parallel for schedule(static)
      for (std::size_t i = 0; i < p_.size(); ++i) {
        if (first_stage) {
          pos0_[i] = p_.pos[i];
          vel0_[i] = p_.vel[i];
          rho0_[i] = p_.rho[i];
        }
        const Vec<D> x = p_.pos[i] + p_.vel[i] * dt;
        const Vec<D> u = p_.vel[i] + dudt_[i] * dt;
        const double r = p_.rho[i] + drhodt_[i] * dt;
        p_.pos[i] = pos0_[i] * a + x * b;
        p_.vel[i] = vel0_[i] * a + u * b;
        p_.rho[i] = rho0_[i] * a + r * b;
        if (shift) {
          p_.pos[i] += shift_[i];
          p_.rho[i] += shift_drho_[i];
        }
      }
      if (shift) add_shift_energy();
      // Wall positions at the end of this stage: t + dt for the first two RK3 stages' updates
      // (the third lands at t + dt as well).
      // A kick after stage s reaches U^(n+1) with the weight prod_{k > s} (1 - alpha_k).
      safeguard(wall_states(t_ + stage_end_offset(s) * dt),
                ssp_stage_weight(stages_, s) / (1.0 - st.alpha));
    }
    t_ += dt;
    dt_ = dt;
    ++step_;
    check_state();
    if (domain_) { // parallel: particles that crossed a slab boundary; the load balance
      domain_->migrate(p_);
      domain_->rebalance(p_, step_, pairs_ - pairs_before);
    }
    if (step_ % kReorderInterval == 0) reorder();
    return dt;
  }

  /// What the kick-drift-kick integrator carries from a step to the next besides the particles
  /// (integrate/kick_drift_kick.hpp), in the particles' order: the rates of the step's end, and
  /// the state they were evaluated at (x^{n+1}, u*, rho*), whose neighbour view the next
  /// step's start observes (the wall force meter, the probes). A checkpoint stores it, so that
  /// a continuation is the uninterrupted run to the bit. Empty for the Runge-Kutta schemes.
  struct Carried {
    /// The rates (read by restore_carried into acceleration() and density_rate(), which hold
    /// them while the run goes on: empty here after that).
    std::vector<Vec<D>> acceleration;
    std::vector<double> density_rate;
    std::vector<Vec<D>> position, velocity;
    std::vector<double> density;
    double forcing_power = 0.0; ///< forcing_power() of the rates
  };
  /// Whether there are carried rates to checkpoint: kick-drift-kick, and a step has computed
  /// them (a checkpoint before the first step has none; the continuation computes them).
  bool carries_rates() const {
    return kdk_ && rates_carried_;
  }
  const Carried& carried() const {
    return carried_;
  }
  /// After restore(): the carried state of the checkpoint (its sizes those of the particles).
  void restore_carried(Carried c) {
    if (c.acceleration.size() != p_.size() || c.density_rate.size() != p_.size() ||
        c.position.size() != p_.size() || c.velocity.size() != p_.size() ||
        c.density.size() != p_.size())
      throw std::invalid_argument("Solver::restore_carried: not one value per particle");
    dudt_ = std::move(c.acceleration);
    drhodt_ = std::move(c.density_rate);
    carried_ = std::move(c);
    carried_.acceleration.clear();
    carried_.density_rate.clear();
    forcing_power_ = carried_.forcing_power;
    rates_time_ = t_; // the rates are those of the step's end, now
    rates_carried_ = true;
    view_current_ = false;
  }

private:
  /// One kick-drift-kick step (integrate/kick_drift_kick.hpp): one right-hand side, at the end.
  double step_kick_drift_kick(double t_stop, const ViewHook& on_initial_view) {
    history_into(step_start_); // for return_to_step_start
    if (!rates_carried_) {     // the first step: the rates of the initial state
      compute_rates(t_);
      rates_carried_ = view_current_ = true;
      keep_evaluation_state();
    } else if (!view_current_) {
      rebuild_evaluation_view();
    }
    if (stage_observer_) stage_observer_(0, view_);
    double max_u2 = 0.0;
    const double dt = choose_dt(t_stop, max_u2);
    if (on_initial_view) on_initial_view(t_, dt, view_);
    const double h = 0.5 * dt;
    const std::size_t n = p_.size();
    // U^n and its rates, for a blow-up (return_to_step_start).
    pos0_ = p_.pos;
    vel0_ = p_.vel;
    rho0_ = p_.rho;
    dudt0_ = dudt_;
    forcing_power0_ = forcing_power_;
    drhodt0_ = drhodt_;
    rho_half_.resize(n);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      p_.vel[i] += dudt_[i] * h;
      p_.pos[i] += p_.vel[i] * dt;
      rho_half_[i] = p_.rho[i] + drhodt_[i] * h;
    }
    // The safeguard after the drift, with the walls at t + dt, on u^{n+1/2}: its kicks reach
    // U^(n+1) whole.
    const std::vector<WallState<D>> walls_then = wall_states(t_ + dt);
    safeguard(walls_then, 1.0);
    // The state the rates are evaluated at: velocity and density predicted at t + dt with the
    // rates of t^n (second-order accurate: the continuity equation and the dissipative terms
    // depend on the velocity).
    vel_half_ = p_.vel;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      p_.vel[i] += dudt_[i] * h;
      p_.rho[i] = rho_half_[i] + drhodt_[i] * h;
    }
    compute_rates(t_ + dt);
    view_current_ = true;
    if (stage_observer_) stage_observer_(1, view_);
    keep_evaluation_state();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      p_.vel[i] = vel_half_[i] + dudt_[i] * h;
      p_.rho[i] = rho_half_[i] + drhodt_[i] * h;
    }
    if (opt_.shifting > 0.0) {
      compute_shift(std::sqrt(max_u2), dt);
#pragma omp parallel for schedule(static)
      for (std::size_t i = 0; i < n; ++i) {
        p_.pos[i] += shift_[i];
        p_.rho[i] += shift_drho_[i];
      }
      add_shift_energy();
      // The safeguard again after the shift, as RK's after its last (shifted) update: a
      // particle shifted behind a wall is put back at once, not at the next drift.
      safeguard(walls_then, 1.0);
    }
    t_ += dt;
    dt_ = dt;
    ++step_;
    check_state();
    if (step_ % kReorderInterval == 0) reorder();
    return dt;
  }

  /// The wall safeguard on the particles now, the walls as `walls` (boundary/ghosts.hpp): its
  /// kicks' momentum and work added to the walls' with the weight `carried` with which they
  /// reach U^(n+1).
  void safeguard(const std::vector<WallState<D>>& walls, double carried) {
    stage_kick_.assign(walls_.size(), Vec<D>::zero());
    crossings_ += reflect_crossings(p_, walls, &crossing_stats_, &stage_kick_);
    // parallel: the safeguard's momentum of all processes, so that safeguard_impulse_ is
    // global, the same on every process (a checkpoint stores it as it is).
    if (domain_) parallel::sum_over_processes(domain_->comm(), stage_kick_);
    for (std::size_t w = 0; w < walls_.size(); ++w)
      safeguard_impulse_[w] += stage_kick_[w] * carried;
    // The kicks' work, J . u_w, the exact kinetic energy of a reflection off a wall moving at
    // u_w (0 at a fixed wall), carried to U^(n+1) with the same weight (first order in the kick).
    safeguard_work_ += wall_power(stage_kick_, walls) * carried;
  }

  /// The state the last rates were evaluated at, kept for the next step's start and for a
  /// checkpoint (Carried).
  void keep_evaluation_state() {
    carried_.position = p_.pos;
    carried_.velocity = p_.vel;
    carried_.density = p_.rho;
    carried_.forcing_power = forcing_power_;
  }

  /// The neighbour view of the carried evaluation state (after a reordering or a restart): the
  /// one the last right-hand side was computed on.
  void rebuild_evaluation_view() {
    std::swap(p_.pos, carried_.position);
    std::swap(p_.vel, carried_.velocity);
    std::swap(p_.rho, carried_.density);
    build_view(t_);
    std::swap(p_.pos, carried_.position);
    std::swap(p_.vel, carried_.velocity);
    std::swap(p_.rho, carried_.density);
    view_current_ = true;
  }

public:
  /// Reorders the particles by cell for memory locality (a counting sort, stable).
  void reorder() {
    CellGrid<D> g;
    g.build(p_.pos.data(), p_.size(), kernel_.radius());
    p_.permute(g.order());
    if (kdk_) { // the carried rates and evaluation state follow their particles
      for (auto* v : {&dudt_, &carried_.position, &carried_.velocity})
        permute_values(*v, g.order());
      for (auto* v : {&drhodt_, &carried_.density})
        permute_values(*v, g.order());
      view_current_ = false; // the view's particles are in the old order
    }
  }

private:
  static constexpr std::uint64_t kReorderInterval = 10;

  /// build_view with fixed wall particles (boundary/wall_particles.hpp): those within the support
  /// of the box around the fluid (the owned particles and the halo) at their positions at time t
  /// are the first ghosts, then the halo particles; their values come from the fluid once the
  /// view is built (boundary/wall_particle_values.hpp).
  const NeighborView<D>& build_view_with_wall_particles(double t) {
    const std::vector<WallState<D>> walls = wall_states(t);
    if (domain_) domain_->exchange_halo(p_);
    Vec<D> lo, hi;
    for (int k = 0; k < D; ++k) {
      lo[k] = INFINITY;
      hi[k] = -INFINITY;
    }
    const auto widen = [&](const std::vector<Vec<D>>& pos) {
      for (const Vec<D>& x : pos)
        for (int k = 0; k < D; ++k) {
          lo[k] = std::min(lo[k], x[k]);
          hi[k] = std::max(hi[k], x[k]);
        }
    };
    widen(p_.pos);
    if (domain_) widen(domain_->halo().pos);
    const double reach = kernel_.radius();
    std::vector<Vec<D>> shift(walls_.size());
    for (std::size_t w = 0; w < walls_.size(); ++w)
      shift[w] = walls[w].point - walls_[w].point0;
    ghosts_.clear();
    active_.clear();
    for (std::size_t j = 0; j < wall_particles_.size(); ++j) {
      const std::uint32_t w = wall_particles_.wall[j];
      const Vec<D> x = wall_particles_.offset[j] + shift[w];
      bool near = true;
      for (int k = 0; k < D && near; ++k)
        near = x[k] > lo[k] - reach && x[k] < hi[k] + reach;
      if (!near) continue;
      active_.push_back(static_cast<std::uint32_t>(j));
      ghosts_.pos.push_back(x);
      ghosts_.vel.push_back(walls[w].velocity);
      ghosts_.rho.push_back(opt_.rho0);
      ghosts_.mass.push_back(opt_.rho0 * wall_particles_.volume);
      ghosts_.source.push_back(kNoMirrorSource);
      ghosts_.walls.push_back(w < 64 ? std::uint64_t{1} << w : 0);
    }
    const std::size_t count = ghosts_.size();
    max_ghosts_ = std::max(max_ghosts_, count);
    if (domain_) // parallel: the halo particles, which mirror nothing (no walls given)
      domain_->append_halo({}, g_, GhostOptions{reach, false, 0.0}, ghosts_);
    view_.build(p_, ghosts_, eos_, reach);
    fill_wall_particles(view_, ghosts_, count, wall_particles_, active_, walls, kernel_, g_,
                        opt_.wall_velocity);
    return view_;
  }

  /// The step from t_: the adaptive step of the rates now (scheme.md 4), never beyond t_stop
  /// and without a tiny last one; max_u2 gets the largest squared speed.
  double choose_dt(double t_stop, double& max_u2) const {
    double u2 = 0.0, max_a2 = 0.0; // exact in any order: the same on any thread count
#pragma omp parallel for schedule(static) reduction(max : u2, max_a2)
    for (std::size_t i = 0; i < p_.size(); ++i) {
      u2 = std::max(u2, norm2(p_.vel[i]));
      max_a2 = std::max(max_a2, norm2(dudt_[i]));
    }
    max_u2 = u2;
    if (domain_) { // parallel: one time step for all processes, from the global maxima
      double m[2] = {max_u2, max_a2};
      domain_->comm().max(m);
      max_u2 = m[0];
      max_a2 = m[1];
    }
    double dt =
        adaptive_time_step(opt_.limits, opt_.eps, opt_.c0, std::sqrt(max_u2), std::sqrt(max_a2));
    dt = std::min(dt, opt_.dt_max);
    // Land exactly on t_stop rather than overshoot it; avoid a tiny last step.
    if (t_ + dt >= t_stop) {
      dt = t_stop - t_;
    } else if (t_ + 1.5 * dt > t_stop) {
      dt = 0.5 * (t_stop - t_);
    }
    return dt;
  }

  /// The particle shift of this step (shift_, shift_drho_) from the view of its last
  /// right-hand side, at the largest speed max_speed over a step dt.
  void compute_shift(double max_speed, double dt) {
    if (opt_.wall_model == WallModel::particles) {
      // Fixed wall particles: a particle within the support of a wall moves along it only.
      // The wall layer does not move with the fluid as a mirror image does, so the shift would
      // lift the first row from where the pressure holds it, against gravity, at every step:
      // energy the shift creates (docs/scheme.md 3.1). A particle nearer a wall than
      // shifting_wall_gap dx, inside or in the surface band, also takes the part of its full
      // shift that leads away from the wall, up to that distance: the pressure of the wall
      // particles weakens as a particle comes closer than the lattice's dx/2 (the kernel's
      // gradient falls off towards r = 0), so nothing else keeps the gap
      // (docs/validation/wall-particles.md, "What draws the water onto the walls").
      const std::vector<WallState<D>> now = wall_states(rates_time_);
      const double reach = kernel_.radius(), gap = opt_.shifting_wall_gap * opt_.dx;
      shifter_.compute(view_, kernel_, opt_.dx, opt_.shifting, opt_.shifting_clumping,
                       opt_.shifting_surface, max_speed, dt, shift_, shift_drho_,
                       [&](std::size_t i, Vec<D>& dr, const Vec<D>& full) {
                         // The walls within reach: their distance and normal (a case has
                         // at most 64 walls and solids, io/case_file.cpp).
                         std::array<std::pair<double, Vec<D>>, 64> near;
                         std::size_t count = 0;
                         for (const WallState<D>& w : now) {
                           if (!w.solid) {
                             const double d = w.distance(p_.pos[i]);
                             if (d < reach && count < near.size()) near[count++] = {d, w.normal};
                             continue;
                           }
                           const Vec<D> y = p_.pos[i] - w.displacement;
                           if (!w.solid->near_box(y, reach)) continue;
                           const SurfacePoint<D> sp = w.solid->nearest(y);
                           if (sp.distance < reach && count < near.size())
                             near[count++] = {sp.distance, sp.normal};
                         }
                         // Along every wall first, then off those nearer than the gap: a
                         // later wall's projection would take back an earlier one's push
                         // where two walls meet at a slant (a floor and a slope). The push
                         // tops the part along n up to what the full shift gives, at most
                         // the way to the gap, so two walls nearly parallel do not add up.
                         for (std::size_t k = 0; k < count; ++k)
                           dr -= near[k].second * dot(dr, near[k].second);
                         for (std::size_t k = 0; k < count; ++k) {
                           const auto& [d, n] = near[k];
                           if (d >= gap) continue;
                           const double want = std::clamp(dot(full, n), 0.0, gap - d);
                           const double have = dot(dr, n);
                           if (have < want) dr += n * (want - have);
                         }
                       });
    } else {
      shifter_.compute(view_, kernel_, opt_.dx, opt_.shifting, opt_.shifting_clumping,
                       opt_.shifting_surface, max_speed, dt, shift_, shift_drho_);
    }
  }

  /// Time (in units of dt after t^n) of the state produced by stage s: every Shu-Osher stage of
  /// RK2/RK3 produces a state at t + dt except the second of RK3 (t + dt/2).
  double stage_end_offset(std::size_t s) const {
    if (stages_.size() == 3 && s == 1) return 0.5;
    return 1.0;
  }

  void check_state() const {
    // The first bad particle, found on every thread (a minimum index: the same particle as a
    // serial scan), then described by the scan below from there.
    std::size_t first = p_.size();
#pragma omp parallel for schedule(static) reduction(min : first)
    for (std::size_t i = 0; i < p_.size(); ++i)
      if (bad_particle(i)) first = std::min(first, i);
    for (std::size_t i = first; i < p_.size(); ++i) {
      const char* what = nullptr;
      for (int k = 0; k < D && !what; ++k) {
        if (!std::isfinite(p_.pos[i][k]))
          what = "position is not finite";
        else if (!std::isfinite(p_.vel[i][k]))
          what = "velocity is not finite";
      }
      if (!what && !std::isfinite(p_.rho[i])) what = "density is not finite";
      if (!what && !(p_.rho[i] > 0.0)) what = "density is not positive";
      if (!what)
        for (int k = 0; k < D && !what; ++k)
          if (p_.pos[i][k] < domain_min_[k] || p_.pos[i][k] > domain_max_[k])
            what = "particle left the domain";
      if (what) throw BlowUp(describe(i, what));
    }
  }

  /// A value that is not finite, a density that is not positive, a position out of the domain.
  bool bad_particle(std::size_t i) const {
    bool ok = std::isfinite(p_.rho[i]) && p_.rho[i] > 0.0;
    for (int k = 0; k < D; ++k)
      ok = ok && std::isfinite(p_.pos[i][k]) && std::isfinite(p_.vel[i][k]) &&
           p_.pos[i][k] >= domain_min_[k] && p_.pos[i][k] <= domain_max_[k];
    return !ok;
  }

  void restore_history(const History& h) {
    t_ = h.time;
    dt_ = h.dt;
    step_ = h.steps;
    pairs_ = h.pair_interactions;
    rhs_evals_ = h.rhs_evaluations;
    crossings_ = h.wall_crossings;
    max_ghosts_ = h.max_ghosts;
    crossing_stats_ = h.crossing_stats;
    if (h.safeguard_impulse.size() == walls_.size()) safeguard_impulse_ = h.safeguard_impulse;
    safeguard_work_ = h.safeguard_work;
    shift_energy_ = h.shift_energy;
  }

  std::string describe(std::size_t i, const char* what) const {
    std::string pos, vel;
    for (int k = 0; k < D; ++k) {
      pos += fmt::format(" {:.6g}", p_.pos[i][k]);
      vel += fmt::format(" {:.6g}", p_.vel[i][k]);
    }
    return fmt::format("numerical blow-up at t = {:.6g} s, step {}: particle {}: {} (position{}, "
                       "velocity{}, density {:.6g})",
                       t_, step_, p_.id[i], what, pos, vel, p_.rho[i]);
  }

  ParticleSet<D> p_;
  std::vector<Wall<D>> walls_;
  Vec<D> g_;
  SolverOptions opt_;
  TruncatedGaussian<D> kernel_;
  TaitEos eos_;
  FluidRatesOptions scheme_; ///< built once from opt_
  bool kdk_ = false;         ///< the kick-drift-kick integrator (else Runge-Kutta)
  std::span<const SspStage> stages_;
  Vec<D> domain_min_, domain_max_;

  GhostSet<D> ghosts_;
  WallParticles<D> wall_particles_;
  std::vector<std::uint32_t> active_; ///< the wall particles among the ghosts, in ghost order
  NeighborView<D> view_;
  std::vector<Vec<D>> dudt_, dudt_free_, pos0_, vel0_, dudt0_, vel_half_;
  std::vector<double> drhodt_, rho0_, drhodt0_, rho_half_;
  bool rates_carried_ = false; ///< kdk: dudt_, drhodt_ hold the rates the next step starts from
  bool view_current_ = false;  ///< kdk: view_ is that of the carried evaluation state
  Carried carried_;
  ParticleShift<D> shifter_;
  std::vector<Vec<D>> shift_;
  std::vector<double> shift_drho_;
  CrossingStats crossing_stats_;
  std::vector<Vec<D>> safeguard_impulse_, stage_kick_;
  double safeguard_work_ = 0.0, forcing_power_ = 0.0, rates_time_ = 0.0, forcing_power0_ = 0.0;
  std::array<double, 2> shift_energy_{};
  History step_start_; ///< the history at the start of the current step

  /// Adds the energy of the step's shifts (shift_energy()), after they were applied: a serial
  /// sum over this process's particles in their order, then (parallel) over the processes, so
  /// that the total is the same on every process and on any number of threads, as the
  /// safeguard's impulse is.
  void add_shift_energy() {
    const std::vector<ShiftZone>& zone = shifter_.zone();
    std::array<double, 2> step{};
    for (std::size_t i = 0; i < shift_.size(); ++i) {
      // Unshifted particles add nothing, exactly (the difference of the elastic energies could
      // leave a round-off residue where the compiler fuses the products).
      if (zone[i] == ShiftZone::splash || (norm2(shift_[i]) == 0.0 && shift_drho_[i] == 0.0))
        continue;
      const double m = p_.mass[i];
      const double e =
          -m * dot(g_, shift_[i]) + m * (eos_.elastic_energy_per_mass(p_.rho[i]) -
                                         eos_.elastic_energy_per_mass(p_.rho[i] - shift_drho_[i]));
      step[zone[i] == ShiftZone::inside ? 0 : 1] += e;
    }
    if (domain_) domain_->comm().sum(std::span<double>(step));
    shift_energy_[0] += step[0];
    shift_energy_[1] += step[1];
  }

  AccelerationHook acceleration_hook_;
  StageObserver stage_observer_;

  double t_ = 0.0, dt_ = 0.0;
  std::uint64_t step_ = 0, pairs_ = 0, rhs_evals_ = 0, crossings_ = 0;
  std::size_t max_ghosts_ = 0;
  std::shared_ptr<parallel::SlabDomain<D>> domain_;
};

} // namespace houle
