#include "io/vtp_writer.hpp"

#include <fmt/format.h>
#include <iterator>

#include "io/atomic_file.hpp"
#include "io/vtu_writer.hpp"

namespace houle {

std::string format_vtp(const VtpCells& c, double time) {
  const std::size_t n = c.points.size() / 3, cells = c.offsets.size();
  std::string out;
  auto it = std::back_inserter(out);
  fmt::format_to(it,
                 "<?xml version=\"1.0\"?>\n"
                 "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                 "  <PolyData>\n"
                 "    <FieldData>\n"
                 "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
                 "format=\"ascii\">{}</DataArray>\n",
                 time);
  fmt::format_to(it,
                 "    </FieldData>\n"
                 "    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"0\" NumberOfLines=\"{}\" "
                 "NumberOfStrips=\"0\" NumberOfPolys=\"{}\">\n"
                 "      <Points>\n"
                 "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">",
                 n, c.lines ? cells : 0, c.lines ? 0 : cells);
  for (const double x : c.points)
    fmt::format_to(it, "{} ", x);
  out += "</DataArray>\n      </Points>\n";
  fmt::format_to(it,
                 "      <CellData Scalars=\"{0}\">\n"
                 "        <DataArray type=\"Int32\" Name=\"{0}\" format=\"ascii\">",
                 xml_escape_attribute(c.cell_name));
  for (const std::int32_t v : c.cell_values)
    fmt::format_to(it, "{} ", v);
  out += "</DataArray>\n      </CellData>\n";
  const char* kind = c.lines ? "Lines" : "Polys";
  fmt::format_to(it,
                 "      <{}>\n"
                 "        <DataArray type=\"UInt32\" Name=\"connectivity\" format=\"ascii\">",
                 kind);
  for (const std::uint32_t v : c.connectivity)
    fmt::format_to(it, "{} ", v);
  out += "</DataArray>\n        <DataArray type=\"UInt32\" Name=\"offsets\" format=\"ascii\">";
  for (const std::uint32_t v : c.offsets)
    fmt::format_to(it, "{} ", v);
  fmt::format_to(it, "</DataArray>\n      </{}>\n    </Piece>\n  </PolyData>\n</VTKFile>\n", kind);
  return out;
}

void write_vtp(const std::filesystem::path& path, const VtpCells& c, double time) {
  write_file_atomic(path, format_vtp(c, time));
}

} // namespace houle
