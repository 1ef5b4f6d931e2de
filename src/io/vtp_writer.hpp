#pragma once
// VTK XML PolyData (.vtp) of a few lines or polygons with one integer per cell: the walls of a
// run (boundary/wall_mesh.hpp) next to its particle snapshots. ASCII: a tank is a few dozen
// cells (an STL solid a few thousand), nothing worth compressing.
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace houle {

struct VtpCells {
  std::span<const double> points;              ///< x y z of each point
  std::span<const std::uint32_t> connectivity; ///< the points of each cell
  std::span<const std::uint32_t> offsets;      ///< the end of each cell in connectivity
  std::span<const std::int32_t> cell_values;   ///< one per cell
  std::string cell_name;                       ///< the name of cell_values
  bool lines = true;                           ///< lines (2D) or polygons (3D)
};

/// The file's text.
std::string format_vtp(const VtpCells& c, double time);

/// Writes it atomically (io/atomic_file.hpp). Throws IoError.
void write_vtp(const std::filesystem::path& path, const VtpCells& c, double time);

} // namespace houle
