#pragma once
// The solids of a case (the [[solid]] tables, docs/case-file.md): built once from their keys by
// the reader, to check them where the case file can be named, and by the set-up of a run.
#include "boundary/solid.hpp"
#include "io/case_config.hpp"

namespace houle {

/// The solid of a [[solid]] table at t = 0, its whole surface wetted. Throws SolidError when its
/// geometry cannot be a solid (a polygon that is not simple, an open or unreadable mesh).
template <int D> Solid<D> make_solid(const SolidSpec& s);

} // namespace houle
