#include "io/vtu_reader.hpp"

#include "io/atomic_file.hpp"
#include "io/xml_document.hpp"

#include <algorithm>
#include <bit>
#include <cerrno>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <zlib.h>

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

/// The largest ratio of deflate's output to its input (zlib's technical details: 1032:1).
constexpr std::uint64_t kMaxDeflateRatio = 1032;

class Reader {
public:
  Reader(std::string_view bytes, const std::string& source) : bytes_(bytes), source_(source) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw IoError(fmt::format("cannot read '{}': {}", source_, what));
  }

  std::uint64_t parse_count(const pugi::xml_node& node, const char* key) const {
    const pugi::xml_attribute a = node.attribute(key);
    if (!a) fail(fmt::format("<{}> has no {}", node.name(), key));
    const std::string_view text = a.as_string();
    std::uint64_t v = 0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc{} || ptr != text.data() + text.size()) {
      fail(fmt::format("<{}> has {}=\"{}\", not a non-negative integer", node.name(), key, text));
    }
    return v;
  }

  ArrayRef array_ref(const pugi::xml_node& node, std::uint64_t tuples) const {
    ArrayRef a;
    a.name = attribute(node, "Name");
    a.type = attribute(node, "type");
    if (type_size(a.type) == 0) {
      fail(fmt::format("array '{}' has type '{}'; expected Float64, Float32, Int32, UInt32, Int64 "
                       "or UInt8",
                       a.name, a.type));
    }
    if (attribute(node, "format") != "appended") {
      fail(fmt::format("array '{}' is not in the appended format", a.name));
    }
    if (node.attribute("NumberOfComponents")) {
      const std::uint64_t c = parse_count(node, "NumberOfComponents");
      if (c < 1 || c > 9) fail(fmt::format("array '{}' has {} components", a.name, c));
      a.components = static_cast<int>(c);
    }
    a.offset = parse_count(node, "offset");
    a.tuples = node.attribute("NumberOfTuples") ? parse_count(node, "NumberOfTuples") : tuples;
    return a;
  }

  /// The UInt64 header word k of the block at `offset`, checked to lie inside the file.
  std::uint64_t header_word(const ArrayRef& a, std::uint64_t k) const {
    const std::uint64_t w = sizeof(std::uint64_t);
    if (a.offset > data_.size() || (data_.size() - a.offset) / w <= k) {
      fail(fmt::format("array '{}' starts past the end of the file (truncated?)", a.name));
    }
    std::uint64_t v = 0;
    std::memcpy(&v, data_.data() + a.offset + k * w, w);
    return v;
  }

  /// The bytes the array must hold: its tuples times the size of a tuple, or a failure where the
  /// block holds any other count.
  std::uint64_t expect_bytes(const ArrayRef& a, std::uint64_t bytes) const {
    const std::uint64_t per_tuple = type_size(a.type) * static_cast<std::uint64_t>(a.components);
    // a.tuples comes from the file: compare by division so that nothing overflows.
    if (bytes % per_tuple != 0 || bytes / per_tuple != a.tuples) {
      fail(fmt::format("array '{}' holds {} bytes, expected {} tuples of {} bytes", a.name, bytes,
                       a.tuples, per_tuple));
    }
    return bytes;
  }

  /// The block of `a` as raw bytes (decompressed where the file is compressed), after checking
  /// every size in its header against the array and the file.
  std::string_view raw_block(const ArrayRef& a, std::string& scratch) const {
    const std::uint64_t w = sizeof(std::uint64_t);
    if (!compressed_) {
      const std::uint64_t bytes = expect_bytes(a, header_word(a, 0));
      if (bytes > data_.size() - a.offset - w) {
        fail(fmt::format("array '{}' runs past the end of the file (truncated?)", a.name));
      }
      return data_.substr(a.offset + w, bytes);
    }
    // vtkZLibDataCompressor's layout: [blocks][block size][last block's size, 0 if full]
    // [compressed size of each block], then the compressed blocks one after the other.
    const std::uint64_t blocks = header_word(a, 0);
    const std::uint64_t block_size = header_word(a, 1);
    const std::uint64_t last = header_word(a, 2);
    if (blocks > data_.size() / w) fail(fmt::format("array '{}' has {} blocks", a.name, blocks));
    if (blocks > 0 && (block_size == 0 || last > block_size ||
                       block_size > std::numeric_limits<std::uint64_t>::max() / blocks))
      fail(fmt::format("array '{}' has blocks of {} bytes, the last of {}", a.name, block_size,
                       last));
    const std::uint64_t total =
        blocks == 0 ? 0 : (blocks - 1) * block_size + (last != 0 ? last : block_size);
    expect_bytes(a, total);
    // Every compressed piece inside the file before anything is allocated, and no more bytes
    // asked for than zlib can make of them (deflate's largest ratio is 1032:1): a corrupted
    // header is an error, never a huge allocation.
    std::uint64_t at = a.offset + (3 + blocks) * w;
    std::uint64_t compressed = 0;
    for (std::uint64_t b = 0; b < blocks; ++b) {
      const std::uint64_t size = header_word(a, 3 + b);
      if (size > data_.size() - std::min<std::uint64_t>(at + compressed, data_.size())) {
        fail(fmt::format("array '{}' runs past the end of the file (truncated?)", a.name));
      }
      compressed += size;
    }
    if (total / kMaxDeflateRatio > compressed) {
      fail(fmt::format("array '{}' claims {} bytes from {} compressed ones", a.name, total,
                       compressed));
    }
    scratch.assign(static_cast<std::size_t>(total), '\0');
    for (std::uint64_t b = 0; b < blocks; ++b) {
      const std::uint64_t size = header_word(a, 3 + b);
      const std::uint64_t want = b + 1 == blocks && last != 0 ? last : block_size;
      uLongf got = static_cast<uLongf>(want);
      const int rc =
          uncompress(reinterpret_cast<Bytef*>(scratch.data() + b * block_size), &got,
                     reinterpret_cast<const Bytef*>(data_.data() + at), static_cast<uLong>(size));
      if (rc != Z_OK || got != want) {
        fail(fmt::format("array '{}': block {} does not decompress to {} bytes (zlib: {})", a.name,
                         b, want, rc == Z_OK ? "wrong size" : zError(rc)));
      }
      at += size;
    }
    return scratch;
  }

  /// Checks the block of `a` (sizes, bounds, and that it decompresses) without keeping it.
  void check_block(const ArrayRef& a) const {
    std::string scratch;
    raw_block(a, scratch);
  }

  /// Decodes the block of `a` into doubles.
  std::vector<double> block(const ArrayRef& a) const {
    const std::size_t size = type_size(a.type);
    std::string scratch;
    const std::string_view bytes = raw_block(a, scratch);
    const std::size_t count = bytes.size() / size;
    std::vector<double> out(count);
    const char* src = bytes.data();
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

    // The XML before the binary data, closed where the data would have closed it, is a whole
    // document: pugixml parses it.
    std::string header(bytes_.substr(0, appended));
    header += "</VTKFile>";
    pugi::xml_document doc;
    parse_xml(doc, header, source_);
    const pugi::xml_node file = doc.child("VTKFile");
    if (!file) fail("no <VTKFile> tag");
    if (attribute(file, "type") != "UnstructuredGrid" ||
        attribute(file, "byte_order") != "LittleEndian" ||
        attribute(file, "header_type") != "UInt64") {
      fail("not a LittleEndian UnstructuredGrid with UInt64 headers (the layout houle writes)");
    }
    const std::string_view compressor = attribute(file, "compressor");
    if (!compressor.empty() && compressor != "vtkZLibDataCompressor") {
      fail(fmt::format("compressor '{}'; expected none or vtkZLibDataCompressor", compressor));
    }
    compressed_ = !compressor.empty();
    const pugi::xml_node grid = file.child("UnstructuredGrid");

    VtuSnapshot s;
    std::optional<ArrayRef> time;
    for (const pugi::xml_node a : grid.child("FieldData").children("DataArray"))
      if (attribute(a, "Name") == "TimeValue") time = array_ref(a, 1);
    const auto pieces = grid.children("Piece");
    if (pieces.begin() == pieces.end()) fail("no <Piece>");
    if (std::next(pieces.begin()) != pieces.end()) fail("more than one <Piece>");
    const pugi::xml_node piece = *pieces.begin();
    s.n = static_cast<std::size_t>(parse_count(piece, "NumberOfPoints"));
    // Each particle takes at least one byte of every array, raw; compressed, 1/1032 of one.
    if (s.n / (compressed_ ? kMaxDeflateRatio : 1) > data_.size())
      fail(fmt::format("NumberOfPoints={} exceeds what the file can hold", s.n));
    std::vector<ArrayRef> point_data, points, cells;
    for (const pugi::xml_node a : piece.child("PointData").children("DataArray"))
      point_data.push_back(array_ref(a, s.n));
    for (const pugi::xml_node a : piece.child("Points").children("DataArray"))
      points.push_back(array_ref(a, s.n));
    for (const pugi::xml_node a : piece.child("Cells").children("DataArray"))
      cells.push_back(array_ref(a, s.n));
    if (points.empty()) fail("no Points array");
    if (points.size() > 1) fail("more than one Points array");
    // The cells are not used, but a file cut short in them is still a damaged file.
    if (cells.size() != 3) fail("<Cells> does not hold connectivity, offsets and types");
    for (const ArrayRef& c : cells)
      check_block(c);
    if (points[0].components != 3) fail("Points do not have 3 components");
    s.points = block(points[0]);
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
  bool compressed_ = false;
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
