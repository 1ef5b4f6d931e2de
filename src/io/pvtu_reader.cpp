#include "io/pvtu_reader.hpp"

#include "io/atomic_file.hpp"
#include "io/xml_document.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fmt/format.h>

namespace houle {

PvtuFile parse_pvtu(std::string_view text, const std::filesystem::path& path) {
  const auto fail = [&](const std::string& what) -> IoError {
    return IoError(fmt::format("cannot read '{}': {}", path.string(), what));
  };
  pugi::xml_document doc;
  parse_xml(doc, text, path);
  const pugi::xml_node file = doc.child("VTKFile");
  if (!file || attribute(file, "type") != "PUnstructuredGrid")
    throw fail("not a .pvtu (no <VTKFile type=\"PUnstructuredGrid\">)");
  const pugi::xml_node grid = file.child("PUnstructuredGrid");
  PvtuFile f;
  for (const pugi::xml_node array : grid.child("PPointData").children("PDataArray")) {
    PvtuArray a;
    a.name = attribute(array, "Name");
    a.type = attribute(array, "type");
    if (a.name.empty()) throw fail("a PDataArray has no Name");
    const pugi::xml_attribute comps = array.attribute("NumberOfComponents");
    const std::string_view c = comps ? comps.as_string() : "1";
    const auto [ptr, ec] = std::from_chars(c.data(), c.data() + c.size(), a.components);
    if (ec != std::errc{} || ptr != c.data() + c.size() || a.components < 1)
      throw fail(fmt::format("array '{}' has NumberOfComponents=\"{}\"", a.name, c));
    for (const PvtuArray& b : f.arrays)
      if (b.name == a.name) throw fail(fmt::format("two arrays are called '{}'", a.name));
    f.arrays.push_back(std::move(a));
  }
  for (const pugi::xml_node piece : grid.children("Piece")) {
    const std::string_view source = attribute(piece, "Source");
    if (source.empty()) throw fail("a <Piece> has no Source");
    f.pieces.push_back(path.parent_path() / std::string(source));
  }
  if (f.pieces.empty()) throw fail("no <Piece>");
  return f;
}

VtuSnapshot read_pvtu(const std::filesystem::path& path, const std::vector<std::string>& only) {
  const PvtuFile f = parse_pvtu(read_file_bytes(path), path);
  VtuSnapshot joined;
  for (const PvtuArray& a : f.arrays) {
    joined.available.push_back(a.name);
    if (only.empty() || std::find(only.begin(), only.end(), a.name) != only.end())
      joined.arrays.push_back({a.name, a.type, a.components, {}});
  }
  for (std::size_t k = 0; k < f.pieces.size(); ++k) {
    const std::filesystem::path& piece = f.pieces[k];
    const auto fail = [&](const std::string& what) -> IoError {
      return IoError(
          fmt::format("cannot read '{}': piece '{}': {}", path.string(), piece.string(), what));
    };
    const VtuSnapshot s = read_vtu(piece, only);
    if (s.available != joined.available)
      throw fail(fmt::format("its arrays ({}) are not those the .pvtu declares ({})",
                             fmt::join(s.available, ", "), fmt::join(joined.available, ", ")));
    // Every piece of a snapshot is written at the same instant; NaN (no TimeValue) everywhere
    // or nowhere.
    if (k == 0)
      joined.time = s.time;
    else if (std::memcmp(&s.time, &joined.time, sizeof(double)) != 0 &&
             !(std::isnan(s.time) && std::isnan(joined.time)))
      throw fail(fmt::format("its time {} is not the first piece's {}", s.time, joined.time));
    for (VtuArray& a : joined.arrays) {
      const VtuArray* b = s.find(a.name);
      if (!b || b->type != a.type || b->components != a.components)
        throw fail(fmt::format("array '{}' is not the {} of {} components the .pvtu declares",
                               a.name, a.type, a.components));
      a.values.insert(a.values.end(), b->values.begin(), b->values.end());
    }
    joined.points.insert(joined.points.end(), s.points.begin(), s.points.end());
    joined.n += s.n;
  }
  return joined;
}

VtuSnapshot read_snapshot(const std::filesystem::path& path, const std::vector<std::string>& only) {
  if (path.extension() == ".pvtu") return read_pvtu(path, only);
  return read_vtu(path, only);
}

} // namespace houle
