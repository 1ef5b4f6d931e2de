#pragma once
// Fluid particle storage, structure of arrays. Every per-particle field is listed once in
// visit_fields(), which drives reordering and checkpoints (and, later, halo exchange), so a new
// field is one line and cannot be forgotten by a permutation.
#include <cstdint>
#include <vector>

#include "core/vec.hpp"

namespace houle {

/// Reorders one per-particle array so that new[k] = old[order[k]] (the permutation of
/// ParticleSet::permute, for arrays kept beside the particles).
template <class T> void permute_values(std::vector<T>& v, const std::vector<std::uint32_t>& order) {
  const std::vector<T> old = v;
  const std::size_t n = order.size();
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k)
    v[k] = old[order[k]];
}

template <int D> struct ParticleSet {
  std::vector<Vec<D>> pos;       ///< position (m), double precision
  std::vector<Vec<D>> vel;       ///< velocity (m/s)
  std::vector<double> rho;       ///< density (kg/m^3)
  std::vector<double> mass;      ///< mass (kg; per metre in 2D)
  std::vector<std::uint32_t> id; ///< stable identifier, the creation index

  std::size_t size() const { return pos.size(); }

  /// Calls f(vector&) for every per-particle field.
  template <class F> void for_each_field(F&& f) {
    for_each_named_field([&f](const char*, auto& v) { f(v); });
  }

  /// Calls f(name, vector&) for every per-particle field: the one list of the fields.
  template <class F> void for_each_named_field(F&& f) { visit_fields(*this, f); }
  template <class F> void for_each_named_field(F&& f) const { visit_fields(*this, f); }

  void resize(std::size_t n) {
    for_each_field([n](auto& v) { v.resize(n); });
  }

  /// Reorders all fields so that new[k] = old[order[k]].
  void permute(const std::vector<std::uint32_t>& order) {
    for_each_field([&order](auto& v) { permute_values(v, order); });
  }

  void push_back(const Vec<D>& x, const Vec<D>& u, double density, double m) {
    id.push_back(static_cast<std::uint32_t>(pos.size()));
    pos.push_back(x);
    vel.push_back(u);
    rho.push_back(density);
    mass.push_back(m);
  }

private:
  template <class Self, class F> static void visit_fields(Self& s, F& f) {
    f("pos", s.pos);
    f("vel", s.vel);
    f("rho", s.rho);
    f("mass", s.mass);
    f("id", s.id);
  }
};

} // namespace houle
