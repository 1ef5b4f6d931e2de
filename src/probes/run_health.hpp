#pragma once
// The health verdict of a run (docs/running.md, "Health verdict"): a few figures of the whole run,
// each against a documented limit, that tell whether its results can be trusted or must be read
// with care. A run can end "done" and still be garbage (a sound speed too small for the flow, no
// density diffusion, a time step too long): these are the figures that show it.
//
// - largest density error max |rho/rho0 - 1| over the diagnostics rows. Weakly compressible SPH
//   is built on |rho/rho0 - 1| of about 1 % (c0 >= 10 u_max: Monaghan 1994; the still water's own
//   compression is g H / c0^2, 1 % at c0 = 10 sqrt(g H)). Above kDensityError the pressure
//   follows the artificial sound speed rather than the flow.
// - the energy check of probes/energy_budget.hpp: the scheme never created energy.
// - wall crossings per particle-step: how often the safeguard had to put a particle back inside
//   a wall in one step (every crossing is a particle the walls did not hold). Above
//   kCrossingsPerParticleStep the water near the walls is the safeguard's, not the scheme's.
// - particle count change: fluid particles at the end against the start (none leave: a particle
//   out of the domain is a blow-up; a difference is a fault of the decomposition).
// - the smallest time step against the first: the mean step (time / steps) over windows of at
//   least 20 steps between diagnostics rows, so that the shortened steps landing on output
//   instants do not count, against the first window's. Below kStepRatio the accelerations grew more
//   than 25 times (dt ~ sqrt(eps / a)) or the speeds approached c0: a run on its way to a blow-up.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "probes/energy_budget.hpp"

namespace houle {

struct RunHealth {
  static constexpr double kDensityError = 0.05;
  static constexpr double kCrossingsPerParticleStep = 1e-3;
  static constexpr double kStepRatio = 0.2;

  /// One figure of the verdict, against its limit.
  struct Figure {
    std::string name;    ///< key in run.json's "health"
    double value = 0.0;  ///< the run's figure
    double limit = 0.0;  ///< where it stops being healthy
    bool upper = true;   ///< healthy when value <= limit (false: value >= limit)
    bool known = true;   ///< false when the run has no data for it (no diagnostics rows)
    std::string meaning; ///< one line for the console: what the figure says of the run
    bool ok() const { return !known || (upper ? value <= limit : value >= limit); }
    static Figure at_most(std::string name, double limit) {
      Figure f;
      f.name = std::move(name);
      f.limit = limit;
      return f;
    }
  };
  std::vector<Figure> figures;
  bool ok() const {
    return std::all_of(figures.begin(), figures.end(), [](const Figure& f) { return f.ok(); });
  }
};

/// Follows a run's diagnostics series row by row and gives the verdict at the end of the run (the
/// first process's, which writes the series; the others are told the outcome).
class RunHealthMonitor {
public:
  /// One row of diagnostics.csv (its columns of the same names; J, or J/m in 2D).
  struct Row {
    double time = 0.0, step = 0.0, max_density_error = 0.0;
    EnergyCheck::Row energy{};
  };
  /// What the rows do not hold: counts of the whole run so far.
  struct Totals {
    std::uint64_t wall_crossings = 0;
    std::uint64_t particle_steps = 0; ///< fluid particles x steps
    std::uint64_t particles_start = 0, particles_end = 0;
  };

  void add(const Row& r, std::size_t particles) {
    ++rows_;
    density_error_ = std::max(density_error_, r.max_density_error);
    energy_.add(r.energy, particles);
    // The mean step over windows of at least kWindowSteps steps between rows (rows closer than
    // that are joined): a step shortened to land on an output instant moves a window's mean by
    // less than 1/kWindowSteps. The first window is the reference.
    if (rows_ == 1) {
      window_time_ = r.time;
      window_step_ = r.step;
    } else if (r.step - window_step_ >= kWindowSteps) {
      const double dt = (r.time - window_time_) / (r.step - window_step_);
      if (first_dt_ == 0.0) first_dt_ = smallest_dt_ = dt;
      smallest_dt_ = std::min(smallest_dt_, dt);
      window_time_ = r.time;
      window_step_ = r.step;
    }
  }

  RunHealth verdict(const Totals& t) const;
  const EnergyCheck& energy() const { return energy_; }

private:
  static constexpr double kWindowSteps = 20.0;
  std::size_t rows_ = 0;
  double density_error_ = 0.0;
  EnergyCheck energy_;
  double window_time_ = 0.0, window_step_ = 0.0, first_dt_ = 0.0, smallest_dt_ = 0.0;
};

inline RunHealth RunHealthMonitor::verdict(const Totals& t) const {
  RunHealth h;
  // One figure: its value against its limit, and what it says of the run in each case.
  struct Says {
    const char* unknown;
    const char* ok;
    const char* past;
  };
  const auto add = [&h](const char* name, bool known, double value, double limit, bool upper,
                        const Says& says) {
    RunHealth::Figure f = RunHealth::Figure::at_most(name, limit);
    f.upper = upper;
    f.known = known;
    f.value = known ? value : 0.0;
    f.meaning = !f.known ? says.unknown : f.ok() ? says.ok : says.past;
    h.figures.push_back(std::move(f));
  };
  add("max_density_error", rows_ > 0, density_error_, RunHealth::kDensityError, true,
      {"no diagnostics rows: the density was not followed",
       "the water stayed as nearly incompressible as weakly compressible SPH assumes",
       "the water was compressed beyond weakly compressible SPH's range: the pressures follow "
       "the sound speed c0, not the flow (raise c0, or shorten the step)"});
  add("energy_created", rows_ > 0, energy_.scheme_change_max, energy_.allowance(), true,
      {"no diagnostics rows: the energy was not checked",
       "the scheme created no energy (its largest gain is within the allowance)",
       "the scheme CREATED energy: the flow gained energy no wall or forcing gave it"});
  add("wall_crossings_per_particle_step", t.particle_steps > 0,
      static_cast<double>(t.wall_crossings) /
          static_cast<double>(std::max<std::uint64_t>(t.particle_steps, 1)),
      RunHealth::kCrossingsPerParticleStep, true,
      {"no step was made",
       "the walls held the water (the safeguard seldom had to put a particle back)",
       "the walls did not hold the water: particles crossed them often and were put back by "
       "the safeguard, so the flow near the walls is not the scheme's"});
  add("particle_count_change", true,
      std::abs(static_cast<double>(t.particles_end) - static_cast<double>(t.particles_start)), 0.0,
      true,
      {"", "every fluid particle is still there, and no other",
       "fluid particles went missing or appeared (a fault of the domain decomposition)"});
  add("smallest_step_ratio", first_dt_ > 0.0, smallest_dt_ / std::max(first_dt_, 1e-300),
      RunHealth::kStepRatio, false,
      {"fewer than 20 steps between the diagnostics rows: the time step was not followed",
       "the time step did not collapse",
       "the time step collapsed: the accelerations or speeds grew far beyond their start, as "
       "before a blow-up"});
  return h;
}

} // namespace houle
