#include "sim/case_fingerprint.hpp"

#include <fmt/format.h>
#include <sstream>

#include "io/case_file.hpp"
#include "io/crc32.hpp"

namespace houle {

std::string restart_case_text(CaseConfig c) {
  c.source = "the case";
  c.simulation.t_end = 0.0;
  c.output.dir.clear();
  c.output.checkpoint_interval = 0.0;
  c.output.checkpoint_wall_interval = 0.0;
  c.output.checkpoint_keep = 1;
  c.output.compression = "none"; // how the snapshots are stored does not change the physics
  c.parallel = ParallelSpec{};   // how the work is shared does not change the physics
  std::string text = to_toml(c);
  for (const WallSpec& w : c.walls) {
    const MotionSpec& m = w.motion;
    if (m.series_time.empty()) continue;
    std::uint32_t crc = crc32(m.series_time.data(), m.series_time.size() * sizeof(double), 0);
    crc = crc32(m.series_displacement.data(), m.series_displacement.size() * sizeof(double), crc);
    text += fmt::format("# wall {}: time series of {} samples, CRC-32 {:08x}\n", w.name,
                        m.series_time.size(), crc);
  }
  return text;
}

std::string describe_case_difference(const std::string& checkpoint_text,
                                     const std::string& case_text) {
  if (checkpoint_text == case_text) return {};
  std::istringstream a(checkpoint_text), b(case_text);
  std::string la, lb, section;
  while (true) {
    const bool ha = static_cast<bool>(std::getline(a, la));
    const bool hb = static_cast<bool>(std::getline(b, lb));
    if (!ha) la = "(nothing)";
    if (!hb) lb = "(nothing)";
    if (la != lb || (!ha && !hb)) break;
    if (la.starts_with("[")) section = la;
  }
  return fmt::format("in {}: the checkpoint has '{}', this case '{}'",
                     section.empty() ? "the parameters" : section, la, lb);
}

} // namespace houle
