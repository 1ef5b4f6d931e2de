#include "io/pvd_series.hpp"

#include "io/atomic_file.hpp"
#include "io/pvd_reader.hpp"
#include "io/vtu_writer.hpp"

#include <fmt/format.h>
#include <iterator>

namespace houle {

PvdSeries::PvdSeries(std::filesystem::path pvd_path) : path_(std::move(pvd_path)) {
  write();
}

PvdSeries::PvdSeries(std::filesystem::path pvd_path, std::vector<Entry> entries)
    : path_(std::move(pvd_path)), entries_(std::move(entries)) {
  write();
}

PvdSeries PvdSeries::resume(std::filesystem::path pvd_path, double restart_time) {
  std::vector<Entry> kept = read_pvd(pvd_path);
  std::erase_if(kept, [restart_time](const Entry& e) { return !(e.time <= restart_time); });
  return PvdSeries(std::move(pvd_path), std::move(kept));
}

void PvdSeries::add(double time, const std::string& relative_vtu_name) {
  entries_.push_back({time, relative_vtu_name});
  write();
}

void PvdSeries::write() const {
  // The whole file is regenerated: snapshots are few (hundreds), so this costs nothing next to
  // writing the .vtu itself, and the file on disk is always a complete collection.
  std::string out = "<?xml version=\"1.0\"?>\n"
                    "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                    "  <Collection>\n";
  auto it = std::back_inserter(out);
  for (const Entry& e : entries_) {
    // {} is the shortest text that reads back as the same double.
    fmt::format_to(it, "    <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>\n", e.time,
                   xml_escape_attribute(e.file));
  }
  out += "  </Collection>\n</VTKFile>\n";
  write_file_atomic(path_, out);
}

void write_scene_pvd(const std::filesystem::path& path,
                     const std::vector<PvdSeries::Entry>& particles,
                     const std::vector<std::string>& walls) {
  std::string out = "<?xml version=\"1.0\"?>\n"
                    "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                    "  <Collection>\n";
  auto it = std::back_inserter(out);
  for (std::size_t k = 0; k < particles.size(); ++k) {
    fmt::format_to(it, "    <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>\n",
                   particles[k].time, xml_escape_attribute(particles[k].file));
    if (k < walls.size())
      fmt::format_to(it, "    <DataSet timestep=\"{}\" group=\"\" part=\"1\" file=\"{}\"/>\n",
                     particles[k].time, xml_escape_attribute(walls[k]));
  }
  out += "  </Collection>\n</VTKFile>\n";
  write_file_atomic(path, out);
}

} // namespace houle
