#include "io/case_solids.hpp"

#include <cstddef>
#include <vector>

namespace houle {

namespace {
template <int D> Vec<D> to_vec(const std::vector<double>& v) {
  Vec<D> out = Vec<D>::zero();
  for (int k = 0; k < D && static_cast<std::size_t>(k) < v.size(); ++k)
    out[k] = v[static_cast<std::size_t>(k)];
  return out;
}
} // namespace

template <int D> Solid<D> make_solid(const SolidSpec& s) {
  if (s.type == "box") return box_solid<D>(to_vec<D>(s.min), to_vec<D>(s.max));
  if constexpr (D == 2) {
    if (s.type == "polygon") {
      std::vector<Vec<2>> v;
      for (const auto& p : s.vertices)
        v.push_back(to_vec<2>(p));
      return polygon_solid(v);
    }
  } else {
    if (s.type == "stl") return stl_solid(s.file, s.scale, to_vec<3>(s.offset));
  }
  throw SolidError("a solid of type '" + s.type + "' cannot be built in " + std::to_string(D) +
                   "D");
}

template Solid<2> make_solid<2>(const SolidSpec&);
template Solid<3> make_solid<3>(const SolidSpec&);

} // namespace houle
