#pragma once
// The walls of a case as lines in the picture plane. A wall is an infinite plane and the tank is
// the convex region in front of all walls (boundary/wall.hpp), so each wall is drawn as the part
// of its line that lies in front of every other wall, clipped to the view: a tank's outline.
// In 3D the picture is the projection on x-z: the walls whose normal has no y component are
// lines there; the others (side walls parallel to the picture, oblique walls) are not drawn. The
// solids (boundary/solid.hpp) are drawn as their outlines.
#include <utility>
#include <vector>

#include "boundary/wall.hpp"
#include "render/frame.hpp"

namespace houle::render {

/// A wall in the picture plane: a point and the unit normal into the fluid, (x, z) components.
struct WallLine {
  double x, z, nx, nz;
};

/// The walls at time t (moving walls where their motion puts them), as lines of the picture.
template <int D> std::vector<WallLine> wall_lines(const std::vector<Wall<D>>& walls, double t);

/// The outlines of the solids at time t: a 2D solid's polygon; a 3D solid's bounding box
/// projected on x-z.
template <int D> std::vector<Segment> solid_outlines(const std::vector<Wall<D>>& walls, double t);

/// The part of each line in front of every other line and inside `view`.
std::vector<Segment> clip_walls(const std::vector<WallLine>& lines, const View& view);

/// The corners of the tank: intersections of two lines that are in front of every other line.
std::vector<std::pair<double, double>> tank_corners(const std::vector<WallLine>& lines);

} // namespace houle::render
