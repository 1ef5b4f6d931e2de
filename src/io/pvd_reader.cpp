#include "io/pvd_reader.hpp"

#include "io/atomic_file.hpp"
#include "io/vtu_reader.hpp"
#include "io/xml_document.hpp"

#include <charconv>
#include <fmt/format.h>

namespace houle {

std::vector<PvdSeries::Entry> read_pvd(const std::filesystem::path& path) {
  const std::string text = read_file_bytes(path);
  const auto fail = [&](const std::string& what) -> IoError {
    return IoError(fmt::format("cannot read '{}': {}", path.string(), what));
  };
  pugi::xml_document doc;
  parse_xml(doc, text, path);
  const pugi::xml_node file = doc.child("VTKFile");
  if (!file || attribute(file, "type") != "Collection" || !file.child("Collection"))
    throw fail("not a .pvd collection");
  for (const pugi::xpath_node n : doc.select_nodes("//DataSet")) {
    if (std::string_view(n.node().parent().name()) != "Collection")
      throw fail("a DataSet outside <Collection>");
  }
  std::vector<PvdSeries::Entry> entries;
  for (const pugi::xml_node set : file.child("Collection").children("DataSet")) {
    const std::string_view ts = attribute(set, "timestep");
    const std::string_view name = attribute(set, "file");
    if (ts.empty() || name.empty()) throw fail("a DataSet lacks timestep or file");
    double time = 0.0;
    const auto [ptr, ec] = std::from_chars(ts.data(), ts.data() + ts.size(), time);
    if (ec != std::errc{} || ptr != ts.data() + ts.size()) {
      throw fail(fmt::format("DataSet timestep \"{}\" is not a number", ts));
    }
    entries.push_back({time, std::string(name)});
  }
  return entries;
}

} // namespace houle
