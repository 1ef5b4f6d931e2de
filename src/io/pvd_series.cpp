#include "io/pvd_series.hpp"

#include "io/atomic_file.hpp"
#include "io/vtu_writer.hpp"

#include <charconv>
#include <fmt/format.h>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string_view>

namespace houle {

namespace {

/// The value of attribute `name` in the tag text `tag`, still escaped; empty if absent.
std::string_view attribute(std::string_view tag, std::string_view name) {
  const std::string key = fmt::format(" {}=\"", name);
  const std::size_t at = tag.find(key);
  if (at == std::string_view::npos) return {};
  const std::size_t begin = at + key.size();
  const std::size_t end = tag.find('"', begin);
  if (end == std::string_view::npos) return {};
  return tag.substr(begin, end - begin);
}

/// Reverses xml_escape_attribute (the only escapes this class writes).
std::string xml_unescape(std::string_view text) {
  static constexpr std::pair<std::string_view, char> kEntities[] = {
      {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    bool replaced = false;
    if (text[i] == '&') {
      for (const auto& [entity, c] : kEntities) {
        if (text.substr(i, entity.size()) == entity) {
          out += c;
          i += entity.size();
          replaced = true;
          break;
        }
      }
    }
    if (!replaced) out += text[i++];
  }
  return out;
}

} // namespace

PvdSeries::PvdSeries(std::filesystem::path pvd_path) : path_(std::move(pvd_path)) {
  write();
}

PvdSeries::PvdSeries(std::filesystem::path pvd_path, std::vector<Entry> entries)
    : path_(std::move(pvd_path)), entries_(std::move(entries)) {
  write();
}

PvdSeries PvdSeries::resume(std::filesystem::path pvd_path, double restart_time) {
  std::ifstream in(pvd_path, std::ios::binary);
  if (!in) throw IoError(fmt::format("cannot read '{}': cannot open file", pvd_path.string()));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  if (text.find("<VTKFile type=\"Collection\"") == std::string::npos) {
    throw IoError(fmt::format("cannot read '{}': not a .pvd collection", pvd_path.string()));
  }

  std::vector<Entry> kept;
  for (std::size_t at = text.find("<DataSet"); at != std::string::npos;
       at = text.find("<DataSet", at + 1)) {
    const std::size_t end = text.find('>', at);
    if (end == std::string::npos) {
      throw IoError(fmt::format("cannot read '{}': unterminated DataSet", pvd_path.string()));
    }
    const std::string_view tag(text.data() + at, end - at);
    const std::string_view ts = attribute(tag, "timestep");
    const std::string_view file = attribute(tag, "file");
    double time = 0.0;
    const auto [ptr, ec] = std::from_chars(ts.data(), ts.data() + ts.size(), time);
    if (ec != std::errc{} || ptr != ts.data() + ts.size() || file.empty()) {
      throw IoError(fmt::format("cannot read '{}': bad DataSet '{}'", pvd_path.string(), tag));
    }
    if (time <= restart_time) kept.push_back({time, xml_unescape(file)});
  }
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

} // namespace houle
