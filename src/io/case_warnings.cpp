// Advice on a valid case that does not stop a run: a lattice that does not fit a wall, a
// sound speed below the advised one.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "io/case_file.hpp"
#include "io/case_format.hpp"
#include "io/case_geometry.hpp"

namespace houle {

using case_detail::format_mm;
using case_detail::format_vector;
using case_detail::Lattice;
using case_detail::lattice_tolerance;
using case_detail::make_lattice;
using case_detail::nearest_to_plane;
using case_detail::velocity_scales;
using case_detail::VelocityScales;

namespace {
/// Beyond these a case is warned of (docs/running.md, "Case warnings"): 1e9 steps are days of a
/// small 2D run; 100 000 snapshots, 1e8 rows of a series.
constexpr double kStepsWarning = 1e9, kSnapshotsWarning = 1e5, kRowsWarning = 1e8;
} // namespace

std::vector<std::string> case_warnings(const CaseConfig& c) {
  std::vector<std::string> out;
  const double dx = c.simulation.dx;
  for (std::size_t i = 0; i < c.fluids.size(); ++i) {
    const auto& f = c.fluids[i];
    const Lattice lattice = make_lattice(f, dx);
    for (const auto& w : c.walls) {
      const double d = nearest_to_plane(lattice, w.point, w.normal).first;
      if (d < -lattice_tolerance * dx || d >= 2.0 * dx ||
          std::abs(d - 0.5 * dx) <= lattice_tolerance * dx) {
        continue;
      }
      // For a box facing an axis-aligned wall the fix is exact: put its face on the wall and
      // keep a whole number of spacings.
      std::string fix = "move or resize the block so that its particles are dx/2 from the wall";
      for (std::size_t a = 0; a < w.normal.size() && f.type == "box"; ++a) {
        if (std::abs(std::abs(w.normal[a]) - 1.0) > 1e-12) {
          continue;
        }
        auto lo = f.min;
        auto hi = f.max;
        if (w.normal[a] > 0.0) {
          lo[a] = w.point[a];
          hi[a] = lo[a] + std::max(1.0, std::round((f.max[a] - lo[a]) / dx)) * dx;
        } else {
          hi[a] = w.point[a];
          lo[a] = hi[a] - std::max(1.0, std::round((hi[a] - f.min[a]) / dx)) * dx;
        }
        fix = fmt::format("resize the block to min = {}, max = {}", format_vector(lo),
                          format_vector(hi));
      }
      out.push_back(fmt::format("{}:{}: [[fluid]] #{}: the initial lattice does not fit wall "
                                "'{}': particles at {} instead of {} from it; {}",
                                c.source, f.line, i, w.name, format_mm(d), format_mm(0.5 * dx),
                                fix));
    }
  }
  if (!c.fluids.empty() && c.simulation.c0) {
    const VelocityScales v = velocity_scales(c);
    const double advised = 10.0 * std::max(v.gravity_wave, v.initial_speed);
    if (*c.simulation.c0 < advised) {
      out.push_back(fmt::format(
          "{}: [simulation] c0 = {:.3g} m/s is below the advised {:.3g} m/s (10 times {}); "
          "density errors grow like (u/c0)^2, so expect pressure noise of order {:.0f} %",
          c.source, *c.simulation.c0, advised,
          v.gravity_wave >= v.initial_speed ? "sqrt(g H)" : "the initial speed",
          100.0 * std::pow(advised / 10.0 / *c.simulation.c0, 2)));
    }
  }
  // Durations and output counts beyond what a run can do (docs/running.md, "Case warnings"): the
  // time step is at most cfl eps / c0 (the acoustic bound, integrate/time_step.hpp), so t_end
  // needs at least t_end c0 / (cfl eps) steps; every output interval writes a file or a row.
  if (!c.fluids.empty()) {
    const VelocityScales v = velocity_scales(c);
    const double c0 =
        c.simulation.c0 ? *c.simulation.c0
                        : c.simulation.c0_factor * std::max(v.gravity_wave, v.initial_speed / 10.0);
    const double eps = c.simulation.eps_over_dx * dx;
    const double t_end = c.simulation.t_end;
    const double steps = c0 > 0.0 ? t_end * c0 / (c.simulation.cfl * eps) : 0.0;
    if (steps > kStepsWarning)
      out.push_back(fmt::format(
          "{}: [simulation] t_end = {:.4g} s needs at least {:.3g} time steps (dt <= cfl eps / "
          "c0 = {:.3g} s): far beyond what a run does in days (is t_end in seconds?)",
          c.source, t_end, steps, c.simulation.cfl * eps / c0));
    const double interval = c.output.interval > 0.0 ? c.output.interval : t_end / 20.0;
    const double snapshots = std::floor(t_end / interval + 1e-9) + 1.0;
    if (snapshots > kSnapshotsWarning)
      out.push_back(fmt::format("{}: [output] interval = {:.4g} s writes {:.0f} particle snapshots "
                                "over t_end = {:.4g} s, one file each: raise output.interval",
                                c.source, interval, snapshots, t_end));
    const double probe = c.output.probe_interval > 0.0 ? c.output.probe_interval : interval / 10.0;
    const double rows = std::floor(t_end / probe + 1e-9) + 1.0;
    if (!c.probes.empty() && rows > kRowsWarning)
      out.push_back(fmt::format("{}: [output] probe_interval = {:.4g} s writes {:.3g} rows of "
                                "probes.csv, kept in memory and rewritten at every snapshot: "
                                "raise output.probe_interval",
                                c.source, probe, rows));
  }
  // A probe filter whose window holds fewer than 2 samples averages nothing (probe_filter.hpp).
  for (std::size_t i = 0; i < c.probes.size(); ++i) {
    const auto& pr = c.probes[i];
    const double interval = c.output.probe_interval;
    if (!(pr.filter_ms > 0.0) || !(interval > 0.0)) {
      continue;
    }
    const double window = 1e-3 * pr.filter_ms;
    const auto samples = static_cast<long>(std::floor(window / interval + 1e-9));
    if (samples < 2) {
      out.push_back(fmt::format("{}:{}: [[probe]] #{} '{}': filter_ms = {} holds {} sample{} of "
                                "output.probe_interval = {} s: the filtered column is the raw "
                                "one; use filter_ms >= {} or probe_interval <= {} s",
                                c.source, pr.line, i, pr.name, pr.filter_ms, samples,
                                samples == 1 ? "" : "s", interval, 2e3 * interval, 0.5 * window));
    }
  }
  return out;
}

} // namespace houle
