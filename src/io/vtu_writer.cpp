#include "io/vtu_writer.hpp"

#include "io/atomic_file.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <fmt/format.h>
#include <iterator>
#include <limits>
#include <set>
#include <stdexcept>
#include <type_traits>
#include <zlib.h>

namespace houle {

// The raw appended data is the in-memory representation, and the file says LittleEndian.
static_assert(std::endian::native == std::endian::little,
              "vtu_writer copies memory as is and declares byte_order=\"LittleEndian\"");

namespace {

using Header = std::uint64_t; // header_type="UInt64": each block starts with its byte count

template <class T> constexpr const char* vtk_type_name() {
  if constexpr (std::is_same_v<T, double>)
    return "Float64";
  else if constexpr (std::is_same_v<T, float>)
    return "Float32";
  else if constexpr (std::is_same_v<T, std::int32_t>)
    return "Int32";
  else if constexpr (std::is_same_v<T, std::uint32_t>)
    return "UInt32";
  else if constexpr (std::is_same_v<T, std::int64_t>)
    return "Int64";
  else if constexpr (std::is_same_v<T, std::uint8_t>)
    return "UInt8";
  else
    static_assert(sizeof(T) == 0, "unsupported VTK type");
}

template <class T> using pointee_t = std::remove_cv_t<std::remove_pointer_t<T>>;

std::size_t element_size(const VtuField::Data& data) {
  return std::visit([](auto p) { return sizeof(pointee_t<decltype(p)>); }, data);
}

const char* type_name(const VtuField::Data& data) {
  return std::visit([](auto p) { return vtk_type_name<pointee_t<decltype(p)>>(); }, data);
}

bool is_null(const VtuField::Data& data) {
  return std::visit([](auto p) { return p == nullptr; }, data);
}

void check_arguments(std::size_t n, int dim, const double* positions,
                     const std::vector<VtuField>& fields) {
  if (dim < 1 || dim > 3) {
    throw std::invalid_argument(fmt::format("write_vtu: dimension {} is not 1, 2 or 3", dim));
  }
  if (n > 0 && positions == nullptr) throw std::invalid_argument("write_vtu: null positions");
  std::set<std::string_view> names;
  for (const VtuField& f : fields) {
    if (f.name.empty()) throw std::invalid_argument("write_vtu: a field has an empty name");
    if (!names.insert(f.name).second) {
      throw std::invalid_argument(fmt::format("write_vtu: duplicate field name '{}'", f.name));
    }
    const bool ok = (f.components == 1 && f.input_components == 1) ||
                    (f.components == 3 && f.input_components >= 1 && f.input_components <= 3);
    if (!ok) {
      throw std::invalid_argument(
          fmt::format("write_vtu: field '{}' has components={} input_components={}; expected "
                      "1/1 or 3/1..3",
                      f.name, f.components, f.input_components));
    }
    if (n > 0 && is_null(f.data)) {
      throw std::invalid_argument(fmt::format("write_vtu: field '{}' has no data", f.name));
    }
  }
}

/// Copies n tuples of `in_comps` values into tuples of `out_comps` values at `dst`. The
/// destination is already zero-filled, so the padding components are simply skipped.
template <class T>
char* put_tuples(char* dst, const T* src, std::size_t n, int in_comps, int out_comps) {
  if (in_comps == out_comps) {
    const std::size_t bytes = n * static_cast<std::size_t>(in_comps) * sizeof(T);
    if (bytes > 0) std::memcpy(dst, src, bytes);
    return dst + bytes;
  }
  const std::size_t in_bytes = static_cast<std::size_t>(in_comps) * sizeof(T);
  const std::size_t out_bytes = static_cast<std::size_t>(out_comps) * sizeof(T);
  for (std::size_t i = 0; i < n; ++i) {
    std::memcpy(dst, src + i * static_cast<std::size_t>(in_comps), in_bytes);
    dst += out_bytes;
  }
  return dst;
}

char* put_header(char* dst, std::uint64_t bytes) {
  std::memcpy(dst, &bytes, sizeof(Header));
  return dst + sizeof(Header);
}

/// connectivity = 0..n-1 and offsets = 1..n (one vertex per cell), in the integer type I.
template <class I> char* put_cells(char* dst, std::size_t n) {
  dst = put_header(dst, n * sizeof(I));
  for (std::size_t i = 0; i < n; ++i, dst += sizeof(I)) {
    const I v = static_cast<I>(i);
    std::memcpy(dst, &v, sizeof(I));
  }
  dst = put_header(dst, n * sizeof(I));
  for (std::size_t i = 0; i < n; ++i, dst += sizeof(I)) {
    const I v = static_cast<I>(i + 1);
    std::memcpy(dst, &v, sizeof(I));
  }
  return dst;
}

constexpr std::uint8_t kVtkVertex = 1;

} // namespace

const char* vtu_type_name(const VtuField::Data& data) {
  return type_name(data);
}

std::string xml_escape_attribute(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
    case '&':
      out += "&amp;";
      break;
    case '<':
      out += "&lt;";
      break;
    case '>':
      out += "&gt;";
      break;
    case '"':
      out += "&quot;";
      break;
    case '\'':
      out += "&apos;";
      break;
    default:
      out += c;
    }
  }
  return out;
}

namespace {

/// The XML before the appended data, up to and with its '_' mark. `at`: the offset of every
/// appended block in writing order (TimeValue, the fields, Points, connectivity, offsets, types).
std::string format_header(std::size_t n, const std::vector<VtuField>& fields, const char* cell_int,
                          const std::vector<std::uint64_t>& at, bool zlib, std::size_t reserve) {
  const std::size_t cells = 1 + fields.size(); // the index of the Points block
  std::string out;
  out.reserve(2048 + 128 * fields.size() + reserve);
  auto it = std::back_inserter(out);
  fmt::format_to(it,
                 "<?xml version=\"1.0\"?>\n"
                 "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
                 "byte_order=\"LittleEndian\" header_type=\"UInt64\"{}>\n"
                 "  <UnstructuredGrid>\n"
                 "    <FieldData>\n"
                 "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
                 "format=\"appended\" offset=\"{}\"/>\n"
                 "    </FieldData>\n"
                 "    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n"
                 "      <PointData>\n",
                 zlib ? " compressor=\"vtkZLibDataCompressor\"" : "", at[0], n, n);
  for (std::size_t k = 0; k < fields.size(); ++k) {
    const VtuField& f = fields[k];
    fmt::format_to(it,
                   "        <DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" "
                   "format=\"appended\" offset=\"{}\"/>\n",
                   type_name(f.data), xml_escape_attribute(f.name), f.components, at[1 + k]);
  }
  fmt::format_to(it,
                 "      </PointData>\n"
                 "      <Points>\n"
                 "        <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" "
                 "format=\"appended\" offset=\"{}\"/>\n"
                 "      </Points>\n"
                 "      <Cells>\n"
                 "        <DataArray type=\"{}\" Name=\"connectivity\" format=\"appended\" "
                 "offset=\"{}\"/>\n"
                 "        <DataArray type=\"{}\" Name=\"offsets\" format=\"appended\" "
                 "offset=\"{}\"/>\n"
                 "        <DataArray type=\"UInt8\" Name=\"types\" format=\"appended\" "
                 "offset=\"{}\"/>\n"
                 "      </Cells>\n"
                 "    </Piece>\n"
                 "  </UnstructuredGrid>\n"
                 "  <AppendedData encoding=\"raw\">\n"
                 "   _",
                 at[cells], cell_int, at[cells + 1], cell_int, at[cells + 2], at[cells + 3]);
  return out;
}

constexpr const char* kFooter = "\n  </AppendedData>\n</VTKFile>\n";

/// The raw appended data (each block its UInt64 byte count and its bytes) into the zero-filled
/// `bytes` bytes at `dst`, in writing order (format_header's `at`).
void fill_raw(char* dst, std::size_t bytes, std::size_t n, int dim, const double* positions,
              const std::vector<VtuField>& fields, double time, bool small) {
  char* const end = dst + bytes;
  dst = put_header(dst, sizeof(double));
  std::memcpy(dst, &time, sizeof(double));
  dst += sizeof(double);
  for (const VtuField& f : fields) {
    dst = std::visit(
        [&](auto p) {
          using T = pointee_t<decltype(p)>;
          char* d = put_header(dst, n * static_cast<std::size_t>(f.components) * sizeof(T));
          return put_tuples(d, p, n, f.input_components, f.components);
        },
        f.data);
  }
  dst = put_header(dst, n * 3 * sizeof(double));
  dst = put_tuples(dst, positions, n, dim, 3);
  dst = small ? put_cells<std::int32_t>(dst, n) : put_cells<std::int64_t>(dst, n);
  dst = put_header(dst, n * sizeof(std::uint8_t));
  if (n > 0) std::memset(dst, kVtkVertex, n);
  dst += n;
  if (dst != end) {
    throw std::logic_error("format_vtu: appended data size mismatch"); // a bug in this file
  }
}

/// VTK's compressed block size (vtkDataCompressor's default), bytes of raw data per zlib stream.
constexpr std::size_t kZlibBlock = 32768;
/// zlib's fastest level: on particle data (doubles) the higher levels save a few per cent of the
/// size for several times the time (docs/running.md, "Compressed snapshots").
constexpr int kZlibLevel = Z_BEST_SPEED;

/// The raw blocks at `starts` (each at its UInt64 byte count) in `raw` re-encoded in VTK's zlib
/// layout: per block [pieces][piece size][last piece's size, 0 if full][compressed size of each
/// piece] and the compressed pieces. Returns the encoded data; `starts` become their offsets in
/// it. The pieces of every block are compressed in parallel.
std::string compress_blocks(const std::string& raw, std::vector<std::uint64_t>& starts) {
  struct Piece {
    std::size_t from, size;
    std::string out;
  };
  std::vector<Piece> pieces;
  std::vector<std::size_t> first(starts.size() + 1, 0);
  std::vector<std::uint64_t> sizes(starts.size());
  for (std::size_t b = 0; b < starts.size(); ++b) {
    std::memcpy(&sizes[b], raw.data() + starts[b], sizeof(Header));
    first[b] = pieces.size();
    for (std::uint64_t at = 0; at < sizes[b]; at += kZlibBlock) {
      pieces.push_back(
          {static_cast<std::size_t>(starts[b] + sizeof(Header) + at),
           static_cast<std::size_t>(std::min<std::uint64_t>(kZlibBlock, sizes[b] - at)),
           {}});
    }
  }
  first[starts.size()] = pieces.size();
  // The buffers allocated before the parallel loop, so that nothing in it can throw.
  for (Piece& p : pieces)
    p.out.resize(compressBound(static_cast<uLong>(p.size)));
  bool failed = false;
  const std::ptrdiff_t count = static_cast<std::ptrdiff_t>(pieces.size());
#pragma omp parallel for schedule(dynamic, 8) reduction(|| : failed)
  for (std::ptrdiff_t k = 0; k < count; ++k) {
    Piece& p = pieces[static_cast<std::size_t>(k)];
    uLongf len = static_cast<uLongf>(p.out.size());
    const int rc = compress2(reinterpret_cast<Bytef*>(p.out.data()), &len,
                             reinterpret_cast<const Bytef*>(raw.data() + p.from),
                             static_cast<uLong>(p.size), kZlibLevel);
    failed = failed || rc != Z_OK;
    p.out.resize(len); // shrinks: no allocation
  }
  if (failed) throw std::runtime_error("format_vtu: zlib failed to compress a block");
  std::string out;
  for (std::size_t b = 0; b < starts.size(); ++b) {
    starts[b] = out.size();
    const std::uint64_t count_b = first[b + 1] - first[b];
    const std::uint64_t words[3] = {count_b, kZlibBlock, sizes[b] % kZlibBlock};
    out.append(reinterpret_cast<const char*>(words), sizeof(words));
    for (std::size_t k = first[b]; k < first[b + 1]; ++k) {
      const std::uint64_t c = pieces[k].out.size();
      out.append(reinterpret_cast<const char*>(&c), sizeof(c));
    }
    for (std::size_t k = first[b]; k < first[b + 1]; ++k)
      out += pieces[k].out;
  }
  return out;
}

} // namespace

std::string format_vtu(std::size_t n, int dim, const double* positions,
                       const std::vector<VtuField>& fields, double time,
                       VtuCompression compression) {
  check_arguments(n, dim, positions, fields);

  // Int32 cell arrays are half the size of Int64 ones; they suffice below 2^31 particles.
  const bool small = n <= static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max());
  const char* cell_int = small ? "Int32" : "Int64";
  const std::size_t cell_int_size = small ? sizeof(std::int32_t) : sizeof(std::int64_t);

  // The offset of every raw block in the appended section, in writing order.
  std::uint64_t offset = 0;
  const auto reserve_block = [&offset](std::uint64_t bytes) {
    const std::uint64_t at = offset;
    offset += sizeof(Header) + bytes;
    return at;
  };
  std::vector<std::uint64_t> at{reserve_block(sizeof(double))};
  for (const VtuField& f : fields)
    at.push_back(reserve_block(n * static_cast<std::size_t>(f.components) * element_size(f.data)));
  at.push_back(reserve_block(n * 3 * sizeof(double)));
  at.push_back(reserve_block(n * cell_int_size));
  at.push_back(reserve_block(n * cell_int_size));
  at.push_back(reserve_block(n * sizeof(std::uint8_t)));
  const std::uint64_t data_bytes = offset;

  if (compression == VtuCompression::none) {
    // The raw data written in place into the zero-filled tail of the buffer.
    std::string out = format_header(n, fields, cell_int, at, false, data_bytes);
    const std::size_t data_start = out.size();
    out.resize(data_start + data_bytes);
    fill_raw(out.data() + data_start, data_bytes, n, dim, positions, fields, time, small);
    out += kFooter;
    return out;
  }
  std::string raw(data_bytes, '\0');
  fill_raw(raw.data(), data_bytes, n, dim, positions, fields, time, small);
  const std::string data = compress_blocks(raw, at); // `at` becomes the compressed offsets
  std::string out = format_header(n, fields, cell_int, at, true, data.size());
  out += data;
  out += kFooter;
  return out;
}

void write_vtu(const std::filesystem::path& path, std::size_t n, int dim, const double* positions,
               const std::vector<VtuField>& fields, double time, VtuCompression compression) {
  write_file_atomic(path, format_vtu(n, dim, positions, fields, time, compression));
}

} // namespace houle
