// Tests of the .vtu writer and the .pvd series. The files are read back with a small reader
// written here from the VTK XML format description, independent of the writer's code, its XML
// parsed by pugixml: it checks the elements' places, that the appended blocks follow each other
// exactly as the offsets say, and compares every stored value bit by bit. VTK's own readers judge
// the files of whole runs too (python/tests/test_vtk_reads_output.py).
#include "io/atomic_file.hpp"
#include "io/pvd_series.hpp"
#include "io/vtu_writer.hpp"

#include <gtest/gtest.h>
#include <pugixml.hpp>
#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

#include "temp_dir.hpp"

namespace fs = std::filesystem;
using namespace houle;

namespace {

using test::directory_names;
using test::read_all;

/// A fresh directory per test, removed afterwards.
struct TempDir : test::TempDir {
  TempDir() : test::TempDir("houle_vtu_") {}
};

// ---- XML, by pugixml ----------------------------------------------------------------------

/// The attributes of an element, by name (values unescaped by pugixml).
std::map<std::string, std::string> attributes_of(const pugi::xml_node& node) {
  std::map<std::string, std::string> out;
  for (const pugi::xml_attribute a : node.attributes()) {
    if (!out.emplace(a.name(), a.value()).second)
      throw std::runtime_error(std::string("duplicate attribute ") + a.name());
  }
  return out;
}

void parse(pugi::xml_document& doc, const std::string& text) {
  const pugi::xml_parse_result r = doc.load_buffer(text.data(), text.size());
  if (!r) throw std::runtime_error(std::string("XML: ") + r.description());
}

// ---- the .vtu reader ----------------------------------------------------------------------

struct Array {
  std::string parent; // FieldData, PointData, Points or Cells
  std::string type;
  int components = 1;
  std::string bytes; // the raw block, without its UInt64 header
};

struct Vtu {
  std::map<std::string, std::string> vtkfile; // attributes of <VTKFile>
  std::uint64_t points = 0, cells = 0;
  std::map<std::string, Array> arrays; // by Name
  std::vector<std::string> point_data_order;
};

Vtu read_vtu(const fs::path& path) {
  const std::string text = read_all(path);
  const std::string marker = "<AppendedData encoding=\"raw\">";
  const std::size_t m = text.find(marker);
  if (m == std::string::npos) throw std::runtime_error("no raw AppendedData");
  const std::size_t underscore = text.find('_', m + marker.size());
  if (underscore == std::string::npos ||
      text.substr(m + marker.size(), underscore - m - marker.size()).find_first_not_of(" \n\t") !=
          std::string::npos) {
    throw std::runtime_error("no '_' opening the appended data");
  }
  const std::size_t data = underscore + 1;

  Vtu vtu;
  struct Pending {
    std::string name;
    std::uint64_t offset;
  };
  std::vector<Pending> pending;
  // The markup before the data, closed as the data would close it, is a whole document.
  pugi::xml_document doc;
  parse(doc, text.substr(0, m) + "</VTKFile>");
  const pugi::xml_node file = doc.child("VTKFile");
  if (!file || file.next_sibling()) throw std::runtime_error("not one <VTKFile>");
  vtu.vtkfile = attributes_of(file);
  const pugi::xml_node grid = file.child("UnstructuredGrid");
  const auto only = [](const pugi::xml_node& node, std::vector<std::string> names) {
    for (const pugi::xml_node c : node.children())
      if (std::find(names.begin(), names.end(), c.name()) == names.end())
        throw std::runtime_error(std::string("unexpected <") + c.name() + "> in <" + node.name() +
                                 ">");
  };
  only(file, {"UnstructuredGrid"});
  only(grid, {"FieldData", "Piece"});
  const pugi::xml_node piece = grid.child("Piece");
  only(piece, {"PointData", "Points", "Cells"});
  if (!piece || piece.next_sibling("Piece")) throw std::runtime_error("not one <Piece>");
  vtu.points = std::stoull(piece.attribute("NumberOfPoints").value());
  vtu.cells = std::stoull(piece.attribute("NumberOfCells").value());
  const auto add_arrays = [&](const pugi::xml_node& parent) {
    for (const pugi::xml_node node : parent.children()) {
      if (std::string(node.name()) != "DataArray")
        throw std::runtime_error(std::string("unexpected <") + node.name() + ">");
      const auto attrs = attributes_of(node);
      if (attrs.at("format") != "appended") throw std::runtime_error("not appended");
      Array a;
      a.parent = parent.name();
      a.type = attrs.at("type");
      if (auto it = attrs.find("NumberOfComponents"); it != attrs.end()) {
        a.components = std::stoi(it->second);
      }
      const std::string name = attrs.at("Name");
      if (!vtu.arrays.emplace(name, a).second) throw std::runtime_error("duplicate " + name);
      if (a.parent == "PointData") vtu.point_data_order.push_back(name);
      pending.push_back({name, std::stoull(attrs.at("offset"))});
    }
  };
  add_arrays(grid.child("FieldData"));
  for (const char* section : {"PointData", "Points", "Cells"})
    add_arrays(piece.child(section));

  // The blocks must tile the appended section exactly: sorted by offset, each starts where the
  // previous one ended, and the last one ends where the closing markup begins.
  std::sort(pending.begin(), pending.end(),
            [](const Pending& a, const Pending& b) { return a.offset < b.offset; });
  const bool zlib = vtu.vtkfile.count("compressor") != 0;
  if (zlib && vtu.vtkfile.at("compressor") != "vtkZLibDataCompressor")
    throw std::runtime_error("unknown compressor");
  std::uint64_t expected = 0;
  for (const Pending& p : pending) {
    if (p.offset != expected) throw std::runtime_error("gap or overlap before " + p.name);
    const auto word = [&](std::uint64_t k) {
      if (data + p.offset + 8 * (k + 1) > text.size())
        throw std::runtime_error("block header past end");
      std::uint64_t v = 0;
      std::memcpy(&v, text.data() + data + p.offset + 8 * k, 8);
      return v;
    };
    if (!zlib) {
      const std::uint64_t size = word(0);
      if (data + p.offset + 8 + size > text.size()) throw std::runtime_error("block past end");
      vtu.arrays.at(p.name).bytes = text.substr(data + p.offset + 8, size);
      expected = p.offset + 8 + size;
      continue;
    }
    // VTK's compressed layout (vtkXMLWriter with vtkZLibDataCompressor): [pieces][piece size]
    // [size of the last piece, 0 when it is full][compressed size of each piece], the pieces.
    const std::uint64_t pieces = word(0), piece = word(1), last = word(2);
    if (piece != 32768) throw std::runtime_error("piece size not VTK's 32768");
    if (last >= piece) throw std::runtime_error("last piece size not below the piece size");
    std::uint64_t at = p.offset + 8 * (3 + pieces);
    std::string bytes;
    for (std::uint64_t k = 0; k < pieces; ++k) {
      const std::uint64_t c = word(3 + k);
      if (data + at + c > text.size()) throw std::runtime_error("piece past end");
      const std::uint64_t want = k + 1 == pieces && last != 0 ? last : piece;
      std::string out(want, '\0');
      uLongf got = want;
      if (uncompress(reinterpret_cast<Bytef*>(out.data()), &got,
                     reinterpret_cast<const Bytef*>(text.data() + data + at), c) != Z_OK ||
          got != want)
        throw std::runtime_error("piece " + std::to_string(k) + " of " + p.name + " corrupt");
      bytes += out;
      at += c;
    }
    vtu.arrays.at(p.name).bytes = bytes;
    expected = at;
  }
  // Stricter than XML needs, on purpose: a block one byte short would otherwise swallow the
  // newline and go unnoticed.
  if (text.compare(data + expected, std::string::npos, "\n  </AppendedData>\n</VTKFile>\n") != 0) {
    throw std::runtime_error("the data does not end where the last block says");
  }
  return vtu;
}

template <class T> std::vector<T> values(const Vtu& vtu, const std::string& name) {
  const Array& a = vtu.arrays.at(name);
  if (a.bytes.size() % sizeof(T) != 0) throw std::runtime_error("ragged array " + name);
  std::vector<T> out(a.bytes.size() / sizeof(T));
  if (!out.empty()) std::memcpy(out.data(), a.bytes.data(), a.bytes.size());
  return out;
}

/// Bit-exact equality, so that -0.0, NaN payloads and denormals count.
template <class T> bool same_bits(T a, T b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

/// `got` holds n tuples of 3; `in` holds n tuples of `comps`; the rest must be exactly zero.
template <class T>
void expect_padded(const std::vector<T>& got, const std::vector<T>& in, std::size_t n, int comps,
                   const std::string& what) {
  ASSERT_EQ(got.size(), n * 3) << what;
  for (std::size_t i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) {
      const T want =
          c < comps ? in[i * static_cast<std::size_t>(comps) + static_cast<std::size_t>(c)] : T(0);
      EXPECT_TRUE(same_bits(got[i * 3 + static_cast<std::size_t>(c)], want))
          << what << " particle " << i << " component " << c;
    }
  }
}

template <class T>
void expect_same(const std::vector<T>& got, const std::vector<T>& want, const std::string& what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_TRUE(same_bits(got[i], want[i])) << what << " value " << i;
  }
}

void expect_cells(const Vtu& vtu, std::size_t n) {
  EXPECT_EQ(vtu.points, n);
  EXPECT_EQ(vtu.cells, n);
  ASSERT_EQ(vtu.arrays.at("connectivity").type, "Int32");
  ASSERT_EQ(vtu.arrays.at("offsets").type, "Int32");
  ASSERT_EQ(vtu.arrays.at("types").type, "UInt8");
  const auto conn = values<std::int32_t>(vtu, "connectivity");
  const auto offs = values<std::int32_t>(vtu, "offsets");
  const auto types = values<std::uint8_t>(vtu, "types");
  ASSERT_EQ(conn.size(), n);
  ASSERT_EQ(offs.size(), n);
  ASSERT_EQ(types.size(), n);
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(conn[i], static_cast<std::int32_t>(i));
    EXPECT_EQ(offs[i], static_cast<std::int32_t>(i + 1));
    EXPECT_EQ(types[i], 1) << "VTK_VERTEX";
  }
  for (const char* a : {"connectivity", "offsets", "types"}) {
    EXPECT_EQ(vtu.arrays.at(a).parent, "Cells");
  }
}

void expect_header(const Vtu& vtu) {
  EXPECT_EQ(vtu.vtkfile.at("type"), "UnstructuredGrid");
  EXPECT_EQ(vtu.vtkfile.at("byte_order"), "LittleEndian");
  EXPECT_EQ(vtu.vtkfile.at("header_type"), "UInt64");
}

double time_value(const Vtu& vtu) {
  const Array& t = vtu.arrays.at("TimeValue");
  EXPECT_EQ(t.parent, "FieldData");
  EXPECT_EQ(t.type, "Float64");
  const auto v = values<double>(vtu, "TimeValue");
  EXPECT_EQ(v.size(), 1u);
  return v.empty() ? std::nan("") : v[0];
}

// Test data: awkward values in every type.
const double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<double> doubles(std::size_t count, double seed) {
  const double specials[] = {-0.0,  std::numeric_limits<double>::denorm_min(), 1e300,
                             -kNaN, std::numeric_limits<double>::infinity(),   std::numbers::pi};
  std::vector<double> v(count);
  for (std::size_t i = 0; i < count; ++i) {
    v[i] = i % 3 == 0 ? specials[(i / 3) % 6] : seed + 0.1 * static_cast<double>(i);
  }
  return v;
}
std::vector<float> floats(std::size_t count) {
  std::vector<float> v(count);
  for (std::size_t i = 0; i < count; ++i)
    v[i] = 1.0f / static_cast<float>(i + 3) - 0.25f;
  if (count > 0) v[0] = -0.0f;
  return v;
}
std::vector<std::int32_t> ints(std::size_t count) {
  std::vector<std::int32_t> v(count);
  for (std::size_t i = 0; i < count; ++i)
    v[i] = static_cast<std::int32_t>(i * 7919) - 20000;
  if (count > 1) v[1] = std::numeric_limits<std::int32_t>::min();
  return v;
}
std::vector<std::uint32_t> uints(std::size_t count) {
  std::vector<std::uint32_t> v(count);
  for (std::size_t i = 0; i < count; ++i)
    v[i] = static_cast<std::uint32_t>(i * 104729u);
  if (count > 1) v[1] = std::numeric_limits<std::uint32_t>::max();
  return v;
}

/// Writes n particles in `dim` dimensions with a scalar and a vector field of every type and
/// checks every value read back.
void round_trip(int dim, std::size_t n, const fs::path& file,
                VtuCompression compression = VtuCompression::none) {
  const auto comps = static_cast<std::size_t>(dim);
  const auto pos = doubles(n * comps, 10.0);
  const auto s_d = doubles(n, -3.0);
  const auto s_f = floats(n);
  const auto s_i = ints(n);
  const auto s_u = uints(n);
  const auto v_d = doubles(n * comps, 5.0);
  const auto v_f = floats(n * comps);
  const auto v_i = ints(n * comps);
  const auto v_u = uints(n * comps);
  const std::vector<VtuField> fields = {
      VtuField::scalar("pressure", s_d.data()),
      VtuField::scalar("rho_f", s_f.data()),
      VtuField::scalar("id", s_i.data()),
      VtuField::scalar("flags", s_u.data()),
      VtuField::vector("velocity", v_d.data(), dim),
      VtuField::vector("accel_f", v_f.data(), dim),
      VtuField::vector("cell", v_i.data(), dim),
      VtuField::vector("ucell", v_u.data(), dim),
  };
  const double time = 1.0 / 3.0;
  write_vtu(file, n, dim, pos.data(), fields, time, compression);

  const Vtu vtu = read_vtu(file);
  expect_header(vtu);
  EXPECT_EQ(vtu.vtkfile.count("compressor"), compression == VtuCompression::zlib ? 1u : 0u);
  expect_cells(vtu, n);
  EXPECT_TRUE(same_bits(time_value(vtu), time));

  EXPECT_EQ(vtu.point_data_order,
            (std::vector<std::string>{"pressure", "rho_f", "id", "flags", "velocity", "accel_f",
                                      "cell", "ucell"}));
  const Array& points = vtu.arrays.at("Points");
  EXPECT_EQ(points.parent, "Points");
  EXPECT_EQ(points.type, "Float64");
  EXPECT_EQ(points.components, 3);
  expect_padded(values<double>(vtu, "Points"), pos, n, dim, "Points");

  const std::map<std::string, std::pair<std::string, int>> expected_types = {
      {"pressure", {"Float64", 1}}, {"rho_f", {"Float32", 1}},    {"id", {"Int32", 1}},
      {"flags", {"UInt32", 1}},     {"velocity", {"Float64", 3}}, {"accel_f", {"Float32", 3}},
      {"cell", {"Int32", 3}},       {"ucell", {"UInt32", 3}}};
  for (const auto& [name, tc] : expected_types) {
    EXPECT_EQ(vtu.arrays.at(name).parent, "PointData") << name;
    EXPECT_EQ(vtu.arrays.at(name).type, tc.first) << name;
    EXPECT_EQ(vtu.arrays.at(name).components, tc.second) << name;
  }
  expect_same(values<double>(vtu, "pressure"), s_d, "pressure");
  expect_same(values<float>(vtu, "rho_f"), s_f, "rho_f");
  expect_same(values<std::int32_t>(vtu, "id"), s_i, "id");
  expect_same(values<std::uint32_t>(vtu, "flags"), s_u, "flags");
  expect_padded(values<double>(vtu, "velocity"), v_d, n, dim, "velocity");
  expect_padded(values<float>(vtu, "accel_f"), v_f, n, dim, "accel_f");
  expect_padded(values<std::int32_t>(vtu, "cell"), v_i, n, dim, "cell");
  expect_padded(values<std::uint32_t>(vtu, "ucell"), v_u, n, dim, "ucell");
}

} // namespace

TEST(VtuWriter, RoundTrip3D) {
  TempDir dir;
  round_trip(3, 7, dir.path() / "p3.vtu");
  EXPECT_EQ(directory_names(dir.path()), std::vector<std::string>{"p3.vtu"}) << "no .tmp left";
}

TEST(VtuWriter, RoundTrip2DPadsZAndKeepsY) {
  TempDir dir;
  round_trip(2, 5, dir.path() / "p2.vtu");
  // Spelled out: 2D (x, y) becomes (x, y, 0), y staying the vertical axis.
  const double pos[] = {1.5, -2.25, 3.0, 4.0};
  write_vtu(dir.path() / "two.vtu", 2, 2, pos, {}, 0.0);
  const auto points = values<double>(read_vtu(dir.path() / "two.vtu"), "Points");
  EXPECT_EQ(points, (std::vector<double>{1.5, -2.25, 0.0, 3.0, 4.0, 0.0}));
}

TEST(VtuWriter, RoundTrip1DAndSingleParticle) {
  TempDir dir;
  round_trip(1, 4, dir.path() / "p1.vtu");
  round_trip(3, 1, dir.path() / "one.vtu");
}

// The zlib layout, decoded by the reader above from VTK's description: arrays of one piece, of a
// partial last piece (5000 doubles) and of exactly 4096 doubles (the last piece full, written as
// 0), every value bit for bit, the blocks tiling the appended data.
TEST(VtuWriter, ZlibBlocksAreVtksCompressedPieces) {
  TempDir dir;
  round_trip(3, 7, dir.path() / "z3.vtu", VtuCompression::zlib);
  round_trip(2, 5000, dir.path() / "z2.vtu", VtuCompression::zlib);
  round_trip(1, 4096, dir.path() / "z1.vtu", VtuCompression::zlib);
  const std::string text = read_all(dir.path() / "z1.vtu");
  // pressure (4096 doubles = 32768 bytes) is the first point array: one full piece, last = 0.
  const std::size_t data = text.find('_', text.find("<AppendedData")) + 1;
  const std::size_t at = text.find("Name=\"pressure\"");
  const std::size_t off = text.find("offset=\"", at) + 8;
  const std::uint64_t offset = std::stoull(text.substr(off, text.find('"', off) - off));
  std::uint64_t words[3];
  std::memcpy(words, text.data() + data + offset, sizeof(words));
  EXPECT_EQ(words[0], 1u);
  EXPECT_EQ(words[1], 32768u);
  EXPECT_EQ(words[2], 0u);
}

TEST(VtuWriter, EmptyParticleSetIsValid) {
  TempDir dir;
  const fs::path file = dir.path() / "empty.vtu";
  const std::vector<VtuField> fields = {
      VtuField::scalar("p", static_cast<const double*>(nullptr)),
      VtuField::vector("v", static_cast<const float*>(nullptr), 2)};
  write_vtu(file, 0, 2, nullptr, fields, 2.5);
  const Vtu vtu = read_vtu(file);
  expect_header(vtu);
  expect_cells(vtu, 0);
  EXPECT_EQ(time_value(vtu), 2.5);
  EXPECT_TRUE(vtu.arrays.at("Points").bytes.empty());
  EXPECT_TRUE(vtu.arrays.at("v").bytes.empty());
}

TEST(VtuWriter, FieldNamesAreEscaped) {
  TempDir dir;
  const fs::path file = dir.path() / "names.vtu";
  const double pos[] = {0.0, 0.0};
  const double p[] = {42.0};
  write_vtu(file, 1, 2, pos, {VtuField::scalar("a<b & \"c\"", p)}, 0.0);
  const Vtu vtu = read_vtu(file); // would throw on a raw '<' or '"' inside the attribute
  expect_same(values<double>(vtu, "a<b & \"c\""), std::vector<double>{42.0}, "escaped");
}

TEST(VtuWriter, WriteVtuMatchesFormatVtu) {
  TempDir dir;
  const double pos[] = {1, 2, 3, 4, 5, 6};
  const float f[] = {0.5f, 0.25f};
  const std::vector<VtuField> fields = {VtuField::scalar("f", f)};
  write_vtu(dir.path() / "a.vtu", 2, 3, pos, fields, 9.0);
  EXPECT_EQ(read_all(dir.path() / "a.vtu"), format_vtu(2, 3, pos, fields, 9.0));
}

// Guards the guard: the reader above must notice a wrong offset or a truncated block, else the
// round-trip tests would prove little.
TEST(VtuWriter, TestReaderDetectsCorruption) {
  TempDir dir;
  const double pos[] = {1, 2, 3, 4};
  const float f[] = {1, 2};
  const std::string good = format_vtu(2, 2, pos, {VtuField::scalar("f", f)}, 0.5);
  const fs::path file = dir.path() / "c.vtu";
  write_file_atomic(file, good);
  EXPECT_NO_THROW(read_vtu(file));

  std::string shifted = good;
  const std::size_t at = shifted.find("offset=\"16\"");
  ASSERT_NE(at, std::string::npos);
  shifted.replace(at, 12, "offset=\"17\"");
  write_file_atomic(file, shifted);
  EXPECT_THROW(read_vtu(file), std::runtime_error);

  std::string truncated = good;
  truncated.erase(truncated.find("\n  </AppendedData>") - 1, 1);
  write_file_atomic(file, truncated);
  EXPECT_THROW(read_vtu(file), std::runtime_error);

  std::string unclosed = good;
  unclosed.erase(unclosed.find("</VTKFile>"));
  write_file_atomic(file, unclosed);
  EXPECT_THROW(read_vtu(file), std::runtime_error);
}

TEST(VtuWriter, RejectsInconsistentArguments) {
  static const double pos[] = {0, 0, 0};
  const double d[] = {1};
  const auto bad = [&](std::vector<VtuField> fields, int dim = 3, bool null_positions = false) {
    EXPECT_THROW(format_vtu(1, dim, null_positions ? nullptr : pos, fields, 0.0),
                 std::invalid_argument);
  };
  bad({}, 0);
  bad({}, 4);
  bad({}, 3, true);
  bad({VtuField::scalar("", d)});
  bad({VtuField::scalar("x", d), VtuField::scalar("x", d)});
  bad({VtuField{"x", 2, d, 2}});
  bad({VtuField{"x", 1, d, 3}});
  bad({VtuField{"x", 3, d, 4}});
  bad({VtuField{"x", 3, d, 0}});
  bad({VtuField::scalar("x", static_cast<const std::int32_t*>(nullptr))});
}

TEST(VtuWriter, MissingDirectoryThrowsIoErrorNamingThePath) {
  TempDir dir;
  const fs::path file = dir.path() / "no_such_dir" / "p.vtu";
  const double pos[] = {0, 0};
  try {
    write_vtu(file, 1, 2, pos, {}, 0.0);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
}

TEST(VtuWriter, PathThatIsADirectoryThrowsIoErrorAndLeavesNoTmp) {
  TempDir dir;
  const fs::path target = dir.path() / "occupied";
  fs::create_directory(target);
  const double pos[] = {0, 0};
  try {
    write_vtu(target, 1, 2, pos, {}, 0.0);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_directory(target));
  EXPECT_EQ(directory_names(dir.path()), std::vector<std::string>{"occupied"});
}

// ---- PvdSeries ------------------------------------------------------------------------------

namespace {

std::vector<PvdSeries::Entry> read_pvd(const fs::path& path) {
  pugi::xml_document doc;
  parse(doc, read_all(path));
  const pugi::xml_node file = doc.child("VTKFile");
  if (std::string(file.attribute("type").value()) != "Collection")
    throw std::runtime_error("not a Collection");
  for (const pugi::xpath_node n : doc.select_nodes("//DataSet"))
    if (std::string(n.node().parent().name()) != "Collection")
      throw std::runtime_error("DataSet outside Collection");
  std::vector<PvdSeries::Entry> entries;
  for (const pugi::xml_node node : file.child("Collection").children()) {
    if (std::string(node.name()) != "DataSet") throw std::runtime_error("not a DataSet");
    entries.push_back(
        {std::stod(node.attribute("timestep").value()), node.attribute("file").value()});
  }
  return entries;
}

void expect_entries(const std::vector<PvdSeries::Entry>& got,
                    const std::vector<PvdSeries::Entry>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_TRUE(same_bits(got[i].time, want[i].time)) << i;
    EXPECT_EQ(got[i].file, want[i].file) << i;
  }
}

} // namespace

TEST(PvdSeries, ListsEveryDatasetAfterEachAdd) {
  TempDir dir;
  const fs::path pvd = dir.path() / "particles.pvd";
  PvdSeries series(pvd);
  EXPECT_TRUE(read_pvd(pvd).empty()) << "valid before the first add";

  std::vector<PvdSeries::Entry> want;
  const double pos[] = {0, 0};
  for (int k = 0; k < 4; ++k) {
    const double t = 0.1 * k;
    const std::string name = "particles_" + std::to_string(k) + ".vtu";
    write_vtu(dir.path() / name, 1, 2, pos, {}, t);
    series.add(t, name);
    want.push_back({t, name});
    expect_entries(read_pvd(pvd), want);
  }
  expect_entries(series.entries(), want);
  for (const auto& e : read_pvd(pvd))
    EXPECT_TRUE(fs::exists(dir.path() / e.file)) << e.file;
  // Only the data files and the .pvd: no temporary file left behind.
  EXPECT_EQ(directory_names(dir.path()).size(), 5u);
  for (const auto& n : directory_names(dir.path()))
    EXPECT_FALSE(n.ends_with(".tmp")) << n;
}

TEST(PvdSeries, EscapesFileNamesAndResumesAtRestartTime) {
  TempDir dir;
  const fs::path pvd = dir.path() / "s.pvd";
  {
    PvdSeries series(pvd);
    series.add(0.0, "a&b.vtu");
    series.add(0.5, "sub/\"q\".vtu");
    series.add(1.0 / 3.0 + 0.5, "late.vtu");
  }
  expect_entries(read_pvd(pvd),
                 {{0.0, "a&b.vtu"}, {0.5, "sub/\"q\".vtu"}, {1.0 / 3.0 + 0.5, "late.vtu"}});

  PvdSeries resumed = PvdSeries::resume(pvd, 0.5);
  expect_entries(resumed.entries(), {{0.0, "a&b.vtu"}, {0.5, "sub/\"q\".vtu"}});
  expect_entries(read_pvd(pvd), resumed.entries()); // the dropped entry is gone from disk
  resumed.add(0.75, "next.vtu");
  expect_entries(read_pvd(pvd), {{0.0, "a&b.vtu"}, {0.5, "sub/\"q\".vtu"}, {0.75, "next.vtu"}});
}

TEST(PvdSeries, ErrorsNameThePath) {
  TempDir dir;
  const fs::path missing_dir = dir.path() / "nope" / "s.pvd";
  try {
    PvdSeries series(missing_dir);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(missing_dir.string()), std::string::npos) << e.what();
  }
  const fs::path missing_file = dir.path() / "absent.pvd";
  try {
    PvdSeries::resume(missing_file, 1.0);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(missing_file.string()), std::string::npos) << e.what();
  }
  const fs::path not_pvd = dir.path() / "x.pvd";
  write_file_atomic(not_pvd, "hello\n");
  EXPECT_THROW(PvdSeries::resume(not_pvd, 1.0), IoError);
}
