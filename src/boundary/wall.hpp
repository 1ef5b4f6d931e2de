#pragma once
// A planar slip wall: a point, the unit normal into the fluid, and an optional prescribed motion
// along a direction (scheme.md 3). Walls are infinite planes; a tank is the region in front of all
// of its walls, which must be convex.
#include <memory>
#include <string>

#include "boundary/wall_motion.hpp"
#include "core/vec.hpp"

namespace houle {

/// Position and motion of a wall at one instant.
template <int D> struct WallState {
  Vec<D> point;  ///< a point of the plane
  Vec<D> normal; ///< unit normal into the fluid
  Vec<D> velocity;
  Vec<D> acceleration;

  /// Signed distance of x from the plane, positive on the fluid side.
  double distance(const Vec<D>& x) const { return dot(x - point, normal); }
};

template <int D> struct Wall {
  std::string name;
  Vec<D> point0; ///< point at t = 0
  Vec<D> normal; ///< unit normal into the fluid
  Vec<D> direction; ///< unit direction of the motion
  std::shared_ptr<const WallMotion> motion; ///< null for a fixed wall

  WallState<D> at(double t) const {
    if (!motion) return {point0, normal, Vec<D>::zero(), Vec<D>::zero()};
    return {point0 + direction * motion->position(t), normal, direction * motion->velocity(t),
            direction * motion->acceleration(t)};
  }
};

} // namespace houle
