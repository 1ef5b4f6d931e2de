#include "render/render_series.hpp"

#include "boundary/wall.hpp"
#include "io/atomic_file.hpp"
#include "io/case_file.hpp"
#include "io/pvd_reader.hpp"
#include "io/pvtu_reader.hpp"
#include "io/run_manifest.hpp"
#include "render/wall_lines.hpp"
#include "sim/case_setup.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <limits>

namespace houle::render {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// The array a field is computed from.
const char* source_array(const std::string& field) {
  if (field == "pressure") return "pressure";
  if (field == "velocity") return "velocity";
  if (field == "density") return "density";
  throw RenderError(
      fmt::format("unknown field '{}': expected pressure, velocity or density", field));
}

std::vector<double> field_values(const VtuSnapshot& s, const std::string& field,
                                 const fs::path& file) {
  const VtuArray* a = s.find(source_array(field));
  if (a == nullptr) {
    throw RenderError(fmt::format(
        "{} has no '{}' array (it has: {}); add \"{}\" to output.fields of the case", file.string(),
        source_array(field), fmt::join(s.available, ", "), source_array(field)));
  }
  std::vector<double> v(s.n);
  if (field == "velocity") {
    if (a->components != 3)
      throw RenderError(fmt::format("{}: velocity is not a vector", file.string()));
    for (std::size_t i = 0; i < s.n; ++i)
      v[i] = std::hypot(a->values[3 * i], a->values[3 * i + 1], a->values[3 * i + 2]);
  } else {
    if (a->components != 1) {
      throw RenderError(fmt::format("{}: {} is not a scalar", file.string(), a->name));
    }
    v = a->values;
  }
  return v;
}

/// The walls of the run, as lines at time t; empty when the run has no used parameters.
struct RunWalls {
  int dimension = 2;
  std::vector<Wall<2>> walls2;
  std::vector<Wall<3>> walls3;
  std::vector<WallLine> at(double t) const {
    return dimension == 2 ? wall_lines<2>(walls2, t) : wall_lines<3>(walls3, t);
  }
  std::vector<Segment> solids(double t) const {
    return dimension == 2 ? solid_outlines<2>(walls2, t) : solid_outlines<3>(walls3, t);
  }
};

struct Frame {
  std::size_t index; ///< in the .pvd
  double time;
  fs::path vtu;
};

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (const char c : s)
    out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::optional<fs::path> find_on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return std::nullopt;
  std::string_view rest(path);
  while (!rest.empty()) {
    const std::size_t colon = rest.find(':');
    const fs::path candidate = fs::path(std::string(rest.substr(0, colon))) / program;
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec)) return candidate;
    if (colon == std::string_view::npos) break;
    rest.remove_prefix(colon + 1);
  }
  return std::nullopt;
}

/// <field>.mp4 from the frames through ffmpeg's concat demuxer (the frame numbers need not be
/// consecutive), written to a temporary name and renamed, like every output.
fs::path make_animation(const RenderOptions& o, const fs::path& out_dir,
                        const std::vector<fs::path>& frames) {
  const auto ffmpeg = find_on_path("ffmpeg");
  if (!ffmpeg) throw RenderError("--animation needs ffmpeg on PATH (Debian package ffmpeg)");
  std::string list = "ffconcat version 1.0\n";
  for (const fs::path& f : frames) {
    list += fmt::format("file {}\nduration {}\n", shell_quote(f.filename().string()),
                        1.0 / o.frames_per_second);
  }
  if (!frames.empty())
    list += fmt::format("file {}\n", shell_quote(frames.back().filename().string()));
  const fs::path list_path = out_dir / (o.field + ".ffconcat");
  write_file_atomic(list_path, list);
  const fs::path target = out_dir / (o.field + ".mp4");
  const fs::path temp = out_dir / (o.field + ".partial.mp4");
  const std::string cmd = fmt::format(
      "{} -hide_banner -loglevel error -y -f concat -safe 0 -i {} -c:v libx264 -pix_fmt yuv420p "
      "-r {} {}",
      shell_quote(ffmpeg->string()), shell_quote(list_path.string()), o.frames_per_second,
      shell_quote(temp.string()));
  const int rc = std::system(cmd.c_str());
  std::error_code ec;
  fs::remove(list_path, ec);
  if (rc != 0) {
    fs::remove(temp, ec);
    throw IoError(fmt::format("ffmpeg failed (status {}) making {}", rc, target.string()));
  }
  fs::rename(temp, target, ec);
  if (ec) throw IoError(fmt::format("cannot rename {}: {}", temp.string(), ec.message()));
  return target;
}

} // namespace

std::string field_label(const std::string& field) {
  if (field == "pressure") return "pressure (Pa)";
  if (field == "velocity") return "velocity magnitude (m/s)";
  if (field == "density") return "density (kg/m\u00b3)";
  throw RenderError(
      fmt::format("unknown field '{}': expected pressure, velocity or density", field));
}

RenderSummary render_series(const RenderOptions& o) {
  const std::string label = field_label(o.field);
  const std::vector<std::string> arrays{source_array(o.field)};
  if (o.every < 1) throw RenderError(fmt::format("--every {} is not a positive integer", o.every));
  if (o.range && !(o.range->first < o.range->second)) {
    throw RenderError(fmt::format("--range {} {}: the minimum must be below the maximum",
                                  o.range->first, o.range->second));
  }
  const fs::path pvd = o.run_dir / "particles.pvd";
  if (!fs::exists(pvd)) {
    throw RenderError(fmt::format("{} not found: is {} the output folder of a run?", pvd.string(),
                                  o.run_dir.string()));
  }

  // The run's case (walls, dx, dimension) from its used parameters.
  RunWalls walls;
  double dx = o.dx.value_or(0.0);
  const fs::path used = o.run_dir / "used-parameters.toml";
  if (fs::exists(used)) {
    CaseConfig config;
    try {
      config = load_case(used);
    } catch (const CaseError& e) {
      throw RenderError(e.what());
    }
    walls.dimension = config.simulation.dimension;
    if (walls.dimension == 2)
      walls.walls2 = make_walls<2>(config);
    else
      walls.walls3 = make_walls<3>(config);
    if (!o.dx) dx = config.simulation.dx;
  } else if (!o.dx) {
    throw RenderError(fmt::format("{} not found: give the particle size with --dx", used.string()));
  }
  if (!(dx > 0)) throw RenderError(fmt::format("--dx {} is not positive", dx));

  // The frames asked for.
  std::vector<Frame> frames;
  const std::vector<PvdSeries::Entry> entries = read_pvd(pvd);
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const double t = entries[k].time;
    if ((o.t_min && t < *o.t_min) || (o.t_max && t > *o.t_max)) continue;
    frames.push_back({k, t, o.run_dir / entries[k].file});
  }
  {
    std::vector<Frame> kept;
    for (std::size_t k = 0; k < frames.size(); k += static_cast<std::size_t>(o.every))
      kept.push_back(frames[k]);
    frames = std::move(kept);
  }
  if (frames.empty()) {
    throw RenderError(fmt::format("no snapshot of {} to render (it lists {}; check --from/--to)",
                                  pvd.string(), entries.size()));
  }

  RenderSummary sum;
  // First pass, when needed: the range of the field and the extent of the particles over every
  // frame, so that all frames share one colour scale and one view.
  const bool need_range = !o.range && !o.range_per_frame;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  View box{lo, -lo, lo, -lo};
  const int vertical = walls.dimension == 2 ? 1 : 2;
  if (need_range || !o.view) {
    const auto t0 = Clock::now();
    for (const Frame& f : frames) {
      const VtuSnapshot s = read_snapshot(f.vtu, arrays);
      const std::vector<double> v = field_values(s, o.field, f.vtu);
      for (std::size_t i = 0; i < s.n; ++i) {
        if (!std::isnan(v[i])) {
          lo = std::min(lo, v[i]);
          hi = std::max(hi, v[i]);
        }
        const double x = s.points[3 * i], z = s.points[3 * i + static_cast<std::size_t>(vertical)];
        if (std::isfinite(x) && std::isfinite(z)) {
          box.x_min = std::min(box.x_min, x);
          box.x_max = std::max(box.x_max, x);
          box.z_min = std::min(box.z_min, z);
          box.z_max = std::max(box.z_max, z);
        }
      }
      for (const auto& [x, z] : tank_corners(walls.at(f.time))) {
        box.x_min = std::min(box.x_min, x);
        box.x_max = std::max(box.x_max, x);
        box.z_min = std::min(box.z_min, z);
        box.z_max = std::max(box.z_max, z);
      }
    }
    sum.scan_seconds = seconds_since(t0);
  }
  View view;
  if (o.view) {
    view = *o.view;
  } else {
    if (!(box.x_min <= box.x_max)) throw RenderError("the snapshots hold no particle to frame");
    // A margin of two particles or 2 % of the extent, whichever is larger, so that the walls
    // on the edges show.
    const double m =
        std::max(2.0 * dx, 0.02 * std::max(box.x_max - box.x_min, box.z_max - box.z_min));
    view = {box.x_min - m, box.x_max + m, box.z_min - m, box.z_max + m};
  }
  if (!(view.x_min < view.x_max && view.z_min < view.z_max)) {
    throw RenderError(fmt::format("empty view x [{}, {}], z [{}, {}]", view.x_min, view.x_max,
                                  view.z_min, view.z_max));
  }
  if (o.range) {
    lo = o.range->first;
    hi = o.range->second;
  }

  const fs::path out_dir = o.out_dir.empty() ? o.run_dir / "frames" : o.out_dir;
  // The frames folder is the run's when it lies in the run's folder (its manifest lists it
  // first): `houle run --overwrite` removes it with the run's other outputs.
  claim_in_run_folder(o.run_dir, out_dir, true);
  ensure_directory(out_dir);
  FrameSpec spec;
  spec.view = view;
  spec.width = o.width;
  spec.particle_size = dx;
  spec.squares = o.squares;
  spec.label = label;
  const Layout layout(view, o.width); // throws for a bad width
  sum.view = view;
  sum.width = layout.width;
  sum.height = layout.height;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const Frame& f = frames[k];
    auto t0 = Clock::now();
    const VtuSnapshot s = read_snapshot(f.vtu, arrays);
    const std::vector<double> v = field_values(s, o.field, f.vtu);
    sum.read_seconds += seconds_since(t0);
    sum.max_particles = std::max(sum.max_particles, s.n);
    if (!o.range && o.range_per_frame) {
      lo = std::numeric_limits<double>::infinity();
      hi = -lo;
      for (const double x : v)
        if (!std::isnan(x)) lo = std::min(lo, x), hi = std::max(hi, x);
    }
    if (!(lo <= hi)) lo = hi = 0.0; // no particle, or all NaN
    spec.range_min = lo;
    spec.range_max = hi;
    const double time = std::isnan(s.time) ? f.time : s.time;
    // Milliseconds in general, significant digits for the first instants of a run.
    const std::string t_text = time == 0.0 || std::abs(time) >= 0.01 ? fmt::format("{:.3f}", time)
                                                                     : fmt::format("{:.3g}", time);
    spec.title = fmt::format("t = {} s    {} particles", t_text, s.n);
    spec.walls = clip_walls(walls.at(time), view);
    for (const Segment& s : walls.solids(time))
      spec.walls.push_back(s);

    t0 = Clock::now();
    const Image img = draw_frame(spec, {s.n, s.points.data(), v.data(), vertical});
    sum.draw_seconds += seconds_since(t0);
    t0 = Clock::now();
    const std::string png = encode_png(img);
    sum.encode_seconds += seconds_since(t0);
    t0 = Clock::now();
    const fs::path file = out_dir / fmt::format("{}_{:06d}.png", o.field, f.index);
    write_file_atomic(file, png);
    sum.write_seconds += seconds_since(t0);
    sum.frames.push_back(file);
    if (o.on_frame) o.on_frame(k + 1, frames.size());
  }
  sum.range_min = lo;
  sum.range_max = hi;
  if (o.animation) sum.animation = make_animation(o, out_dir, sum.frames);
  return sum;
}

} // namespace houle::render
