#include "io/pvd_reader.hpp"

#include "io/atomic_file.hpp"
#include "io/vtu_reader.hpp"
#include "io/xml_tags.hpp"

#include <charconv>
#include <fmt/format.h>

namespace houle {

std::vector<PvdSeries::Entry> read_pvd(const std::filesystem::path& path) {
  const std::string text = read_file_bytes(path);
  const auto fail = [&](const std::string& what) -> IoError {
    return IoError(fmt::format("cannot read '{}': {}", path.string(), what));
  };
  const std::vector<xml::Tag> tags = xml::parse_file_tags(path, text);
  bool collection = false;
  std::vector<PvdSeries::Entry> entries;
  for (const xml::Tag& t : tags) {
    if (t.name == "VTKFile" && t.get("type") == "Collection") collection = true;
    if (t.name != "DataSet") continue;
    const auto ts = t.get("timestep");
    const auto file = t.get("file");
    double time = 0.0;
    if (!ts || !file || file->empty()) throw fail("a DataSet lacks timestep or file");
    const auto [ptr, ec] = std::from_chars(ts->data(), ts->data() + ts->size(), time);
    if (ec != std::errc{} || ptr != ts->data() + ts->size()) {
      throw fail(fmt::format("DataSet timestep \"{}\" is not a number", *ts));
    }
    entries.push_back({time, std::string(*file)});
  }
  if (!collection) throw fail("not a .pvd collection");
  return entries;
}

} // namespace houle
