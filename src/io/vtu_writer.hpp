#pragma once
// Particle snapshots as VTK XML UnstructuredGrid files (.vtu) for ParaView.
//
// Layout: every array lives in one raw-binary appended block (format="appended",
// encoding="raw", header_type="UInt64", LittleEndian), so the file is compact and values are
// stored bit-exactly. With VtuCompression::zlib each block is compressed in VTK's standard way
// (compressor="vtkZLibDataCompressor": the block cut in pieces of 32 KiB, each deflated by zlib,
// the pieces compressed in parallel), which ParaView and every VTK reader open as they are. Each
// particle is one VTK_VERTEX cell, which makes ParaView render the points without a Glyph filter.
// Points always have 3 components: 1D/2D positions are padded with zeros (in 2D the vertical axis
// is y and stays y).
//
// Types: positions and double fields are written as Float64 (exact; halving the size with
// Float32 is the caller's choice: pass a float array). float, int32 and uint32 fields are
// written as Float32, Int32 and UInt32. The simulation time goes into the FieldData array
// "TimeValue" (Float64), which ParaView reads as the dataset time.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace houle {

/// One per-particle array. `data` holds n * input_components values, tuples interleaved; it is
/// borrowed, not copied, and must stay valid until write_vtu returns.
struct VtuField {
  using Data = std::variant<const double*, const float*, const std::int32_t*, const std::uint32_t*>;

  std::string name;
  int components = 1; ///< components in the file: 1 (scalar) or 3 (vector)
  Data data;
  int input_components = 1; ///< components per tuple in `data`: 1, or 1..3 for a vector

  /// A scalar array: n values.
  static VtuField scalar(std::string name, Data data) {
    return VtuField{std::move(name), 1, data, 1};
  }
  /// A vector array given with `dim` components per particle, padded with zeros to 3.
  static VtuField vector(std::string name, Data data, int dim) {
    return VtuField{std::move(name), 3, data, dim};
  }
};

/// How the appended data is stored (case key output.compression, docs/running.md).
enum class VtuCompression {
  none, ///< raw bytes
  zlib, ///< VTK's vtkZLibDataCompressor blocks
};

/// Writes `n` particles to `path` atomically (the whole file is built in memory first).
/// `positions` holds n * dim doubles, xyz interleaved; dim is 1, 2 or 3. Throws
/// std::invalid_argument for inconsistent arguments (bad dim or components, a null array with
/// n > 0, an empty or duplicate field name) and IoError if the file cannot be written.
void write_vtu(const std::filesystem::path& path, std::size_t n, int dim, const double* positions,
               const std::vector<VtuField>& fields, double time,
               VtuCompression compression = VtuCompression::none);

/// The same file as a string, without touching the disk (write_vtu writes exactly this).
std::string format_vtu(std::size_t n, int dim, const double* positions,
                       const std::vector<VtuField>& fields, double time,
                       VtuCompression compression = VtuCompression::none);

/// The VTK type name of a field's values in the file (Float64, Float32, Int32, UInt32).
const char* vtu_type_name(const VtuField::Data& data);

/// `text` escaped for use inside a double-quoted XML attribute (& < > " ').
std::string xml_escape_attribute(std::string_view text);

} // namespace houle
