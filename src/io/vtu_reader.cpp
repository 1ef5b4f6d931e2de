#include "io/vtu_reader.hpp"

#include "io/atomic_file.hpp"
#include "io/xml_tags.hpp"

#include <algorithm>
#include <bit>
#include <cerrno>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <fmt/format.h>
#include <fstream>

namespace houle {

static_assert(std::endian::native == std::endian::little,
              "vtu_reader reads the LittleEndian raw data as is");

namespace {

struct ArrayRef {
  std::string name, type;
  int components = 1;
  std::uint64_t offset = 0;
  std::uint64_t tuples = 0;
};

std::size_t type_size(std::string_view type) {
  if (type == "Float64" || type == "Int64") return 8;
  if (type == "Float32" || type == "Int32" || type == "UInt32") return 4;
  if (type == "UInt8") return 1;
  return 0;
}

template <class T> void decode(const char* src, std::size_t count, double* dst) {
  for (std::size_t i = 0; i < count; ++i) {
    T v;
    std::memcpy(&v, src + i * sizeof(T), sizeof(T));
    dst[i] = static_cast<double>(v);
  }
}

class Reader {
public:
  Reader(std::string_view bytes, const std::string& source) : bytes_(bytes), source_(source) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw IoError(fmt::format("cannot read '{}': {}", source_, what));
  }

  std::uint64_t parse_count(const xml::Tag& tag, std::string_view key) const {
    const auto text = tag.get(key);
    if (!text) fail(fmt::format("<{}> has no {}", tag.name, key));
    std::uint64_t v = 0;
    const auto [ptr, ec] = std::from_chars(text->data(), text->data() + text->size(), v);
    if (ec != std::errc{} || ptr != text->data() + text->size()) {
      fail(fmt::format("<{}> has {}=\"{}\", not a non-negative integer", tag.name, key, *text));
    }
    return v;
  }

  ArrayRef array_ref(const xml::Tag& tag, std::uint64_t tuples) const {
    ArrayRef a;
    a.name = std::string(tag.get("Name").value_or(""));
    a.type = std::string(tag.get("type").value_or(""));
    if (type_size(a.type) == 0) {
      fail(fmt::format("array '{}' has type '{}'; expected Float64, Float32, Int32, UInt32, Int64 "
                       "or UInt8",
                       a.name, a.type));
    }
    if (tag.get("format").value_or("") != "appended") {
      fail(fmt::format("array '{}' is not in the appended format", a.name));
    }
    if (tag.get("NumberOfComponents")) {
      const std::uint64_t c = parse_count(tag, "NumberOfComponents");
      if (c < 1 || c > 9) fail(fmt::format("array '{}' has {} components", a.name, c));
      a.components = static_cast<int>(c);
    }
    a.offset = parse_count(tag, "offset");
    a.tuples = tag.get("NumberOfTuples") ? parse_count(tag, "NumberOfTuples") : tuples;
    return a;
  }

  /// Checks that the block of `a` has a header saying exactly tuples * components values and
  /// lies inside the file; returns its byte count.
  std::uint64_t check_block(const ArrayRef& a) const {
    const std::size_t size = type_size(a.type);
    if (a.offset > data_.size() || data_.size() - a.offset < sizeof(std::uint64_t)) {
      fail(fmt::format("array '{}' starts past the end of the file (truncated?)", a.name));
    }
    std::uint64_t bytes = 0;
    std::memcpy(&bytes, data_.data() + a.offset, sizeof(bytes));
    const std::uint64_t available = data_.size() - a.offset - sizeof(std::uint64_t);
    const std::uint64_t per_tuple = size * static_cast<std::uint64_t>(a.components);
    // a.tuples comes from the file: compare by division so that nothing overflows.
    if (bytes % per_tuple != 0 || bytes / per_tuple != a.tuples) {
      fail(fmt::format("array '{}' holds {} bytes, expected {} tuples of {} bytes", a.name, bytes,
                       a.tuples, per_tuple));
    }
    if (bytes > available) {
      fail(fmt::format("array '{}' runs past the end of the file (truncated?)", a.name));
    }
    return bytes;
  }

  /// Decodes the block of `a` from the appended data into doubles, after check_block.
  std::vector<double> block(const ArrayRef& a) const {
    const std::size_t size = type_size(a.type);
    const std::uint64_t bytes = check_block(a);
    const std::size_t count = static_cast<std::size_t>(bytes / size);
    std::vector<double> out(count);
    const char* src = data_.data() + a.offset + sizeof(std::uint64_t);
    if (a.type == "Float64")
      decode<double>(src, count, out.data());
    else if (a.type == "Float32")
      decode<float>(src, count, out.data());
    else if (a.type == "Int32")
      decode<std::int32_t>(src, count, out.data());
    else if (a.type == "UInt32")
      decode<std::uint32_t>(src, count, out.data());
    else if (a.type == "Int64")
      decode<std::int64_t>(src, count, out.data());
    else
      decode<std::uint8_t>(src, count, out.data());
    return out;
  }

  VtuSnapshot read(const std::vector<std::string>& only) {
    static constexpr std::string_view kAppended = "<AppendedData encoding=\"raw\">";
    const std::size_t appended = bytes_.find(kAppended);
    if (appended == std::string_view::npos) fail("no raw <AppendedData> section");
    const std::size_t underscore = bytes_.find('_', appended + kAppended.size());
    if (underscore == std::string_view::npos) fail("the <AppendedData> section has no '_' mark");
    data_ = bytes_.substr(underscore + 1);

    const std::vector<xml::Tag> tags = xml::parse_file_tags(source_, bytes_.substr(0, appended));
    const auto file = std::find_if(tags.begin(), tags.end(),
                                   [](const xml::Tag& t) { return t.name == "VTKFile"; });
    if (file == tags.end()) fail("no <VTKFile> tag");
    if (file->get("type") != "UnstructuredGrid" || file->get("byte_order") != "LittleEndian" ||
        file->get("header_type") != "UInt64") {
      fail("not a LittleEndian UnstructuredGrid with UInt64 headers (the layout houle writes)");
    }

    VtuSnapshot s;
    std::vector<ArrayRef> point_data;
    std::vector<ArrayRef> cells;
    std::optional<ArrayRef> points, time;
    bool have_piece = false;
    std::string section; // the enclosing FieldData / PointData / Points / Cells
    for (const xml::Tag& t : tags) {
      if (t.name == "Piece" && !t.closing) {
        if (have_piece) fail("more than one <Piece>");
        have_piece = true;
        s.n = static_cast<std::size_t>(parse_count(t, "NumberOfPoints"));
        if (s.n > data_.size()) fail(fmt::format("NumberOfPoints={} exceeds the file size", s.n));
      } else if (t.name == "FieldData" || t.name == "PointData" || t.name == "Points" ||
                 t.name == "Cells") {
        if (t.self_closing) continue;
        section = t.closing ? "" : t.name;
      } else if (t.name == "DataArray") {
        if ((section == "PointData" || section == "Points") && !have_piece) {
          fail("a DataArray comes before <Piece>");
        }
        if (section == "FieldData" && t.get("Name") == "TimeValue") {
          time = array_ref(t, 1);
        } else if (section == "PointData") {
          point_data.push_back(array_ref(t, s.n));
        } else if (section == "Points") {
          if (points) fail("more than one Points array");
          points = array_ref(t, s.n);
        } else if (section == "Cells") {
          cells.push_back(array_ref(t, s.n));
        }
      }
    }
    if (!have_piece) fail("no <Piece>");
    if (!points) fail("no Points array");
    // The cells are not used, but a file cut short in them is still a damaged file.
    if (cells.size() != 3) fail("<Cells> does not hold connectivity, offsets and types");
    for (const ArrayRef& c : cells)
      check_block(c);
    if (points->components != 3) fail("Points do not have 3 components");
    s.points = block(*points);
    if (time) {
      const std::vector<double> v = block(*time);
      if (v.size() != 1) fail("TimeValue does not hold one value");
      s.time = v[0];
    }
    for (const ArrayRef& a : point_data) {
      if (a.name.empty()) fail("a PointData array has no Name");
      s.available.push_back(a.name);
      if (!only.empty() && std::find(only.begin(), only.end(), a.name) == only.end()) continue;
      if (s.find(a.name)) fail(fmt::format("two PointData arrays are called '{}'", a.name));
      s.arrays.push_back({a.name, a.type, a.components, block(a)});
    }
    return s;
  }

private:
  std::string_view bytes_, data_;
  const std::string& source_;
};

} // namespace

const VtuArray* VtuSnapshot::find(std::string_view name) const {
  for (const VtuArray& a : arrays)
    if (a.name == name) return &a;
  return nullptr;
}

VtuSnapshot parse_vtu(std::string_view bytes, const std::string& source_name,
                      const std::vector<std::string>& only) {
  return Reader(bytes, source_name).read(only);
}

std::string read_file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw IoError(fmt::format("cannot read '{}': {}", path.string(), std::strerror(errno)));
  }
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  std::string bytes(size > 0 ? static_cast<std::size_t>(size) : 0, '\0');
  if (size > 0 && !in.read(bytes.data(), size)) {
    throw IoError(fmt::format("cannot read '{}': read failed", path.string()));
  }
  return bytes;
}

VtuSnapshot read_vtu(const std::filesystem::path& path, const std::vector<std::string>& only) {
  return parse_vtu(read_file_bytes(path), path.string(), only);
}

} // namespace houle
