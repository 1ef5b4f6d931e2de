#pragma once
// Reading back the particle snapshots that io/vtu_writer writes (and only that layout): a VTK
// XML UnstructuredGrid with every array in one raw appended block, header_type="UInt64",
// LittleEndian, each block as it is or compressed by zlib in VTK's layout
// (compressor="vtkZLibDataCompressor"). The XML is parsed by pugixml (io/xml_document). Values are
// returned as doubles, which is exact for every type the writer uses (Float64, Float32, Int32,
// UInt32). The cells (one vertex per particle) are not read.
//
// Every size and offset is checked against the file before it is used, so a truncated or
// corrupted file is an IoError naming the file and what is wrong, never a crash.
#include <cstddef>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace houle {

struct VtuArray {
  std::string name;
  std::string type;   ///< VTK type in the file: Float64, Float32, Int32, UInt32, Int64, UInt8
  int components = 1; ///< per particle
  std::vector<double> values; ///< n * components, tuples interleaved
};

struct VtuSnapshot {
  std::size_t n = 0;                                      ///< particles
  double time = std::numeric_limits<double>::quiet_NaN(); ///< FieldData TimeValue, NaN if absent
  std::vector<double> points;   ///< 3 n coordinates, xyz interleaved (2D: z = 0)
  std::vector<VtuArray> arrays; ///< the PointData arrays that were asked for

  /// The array called `name`, or null.
  const VtuArray* find(std::string_view name) const;
  /// Names of every PointData array in the file, read or not.
  std::vector<std::string> available;
};

/// Parses the bytes of a .vtu file; `source_name` names it in messages. `only`: names of the
/// PointData arrays to decode (empty: all). Throws IoError.
VtuSnapshot parse_vtu(std::string_view bytes, const std::string& source_name,
                      const std::vector<std::string>& only = {});

/// Reads and parses a .vtu file. Throws IoError (unreadable file or bad content).
VtuSnapshot read_vtu(const std::filesystem::path& path, const std::vector<std::string>& only = {});

/// The whole file as bytes. Throws IoError naming the path and the reason.
std::string read_file_bytes(const std::filesystem::path& path);

} // namespace houle
