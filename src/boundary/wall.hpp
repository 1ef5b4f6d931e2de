#pragma once
// A wall: a planar slip wall (a point, the unit normal into the fluid; scheme.md 3), or a solid
// of any shape (solid.hpp), with an optional prescribed motion along a direction. The planes are
// infinite; a tank is the region in front of all of them, which must be convex, and the solids
// stand in it. A solid is seen by the fluid through wall particles only (wall_particles.hpp).
#include <memory>
#include <string>

#include "boundary/solid.hpp"
#include "boundary/wall_motion.hpp"
#include "core/vec.hpp"

namespace houle {

/// Position and motion of a wall at one instant.
template <int D> struct WallState {
  Vec<D> point;  ///< a point of the plane
  Vec<D> normal; ///< unit normal into the fluid
  Vec<D> velocity;
  Vec<D> acceleration;
  const Solid<D>* solid = nullptr;      ///< the wall's solid at t = 0; null for a plane
  Vec<D> displacement = Vec<D>::zero(); ///< since t = 0: a solid is at solid + displacement

  /// Signed distance of x from the plane, positive on the fluid side (a plane only).
  double distance(const Vec<D>& x) const { return dot(x - point, normal); }
};

template <int D> struct Wall {
  std::string name;
  Vec<D> point0;                            ///< point at t = 0
  Vec<D> normal;                            ///< unit normal into the fluid
  Vec<D> direction;                         ///< unit direction of the motion
  std::shared_ptr<const WallMotion> motion; ///< null for a fixed wall
  /// A solid of any shape at t = 0 (its surface, wetted where it does not stand on a fixed
  /// plane), or null for a plane; point0 is then a point of the solid and normal unused.
  std::shared_ptr<const Solid<D>> solid = nullptr;

  bool is_plane() const { return solid == nullptr; }

  WallState<D> at(double t) const {
    if (!motion)
      return {point0, normal, Vec<D>::zero(), Vec<D>::zero(), solid.get(), Vec<D>::zero()};
    const Vec<D> s = direction * motion->position(t);
    return {
        point0 + s,  normal, direction * motion->velocity(t), direction * motion->acceleration(t),
        solid.get(), s};
  }
};

} // namespace houle
