#pragma once
// Wall force: the force each slip wall exerts on the fluid, defined through the momentum equation
// (scheme.md 2 and 3) so that it is exact for the discrete scheme. The ghosts of a wall are the
// wall's only action on the fluid, so the force of wall w is
//   F_w = sum_i m_i a_i^(w),   a_i^(w) = -(1/rho_i) sum_{g of w} (P_i + P_g) grad_i W_ig V_g
//                                        (- the artificial viscosity of the pair, when on),
// the part of the fluid acceleration that comes from the ghosts of w, evaluated with the very pair
// formula of FluidRates. The force on the wall is -F_w. Its time integral, taken with the stage
// weights of the Runge-Kutta scheme (WallForceMeter), equals the change of the fluid momentum
// exactly, less gravity and the other walls (and the rare kicks of the crossing safeguard or a
// damping zone, which act outside the momentum equation).
//
// A ghost mirrored across several walls (a corner) acts for all of them: its contribution F is
// split by projection on the walls' normals, (F . n_w) n_w to each wall w of the corner, and what
// the projections leave (nothing for perpendicular walls) is shared equally, so the wall forces
// always add up to the total ghost force.
#include <bit>
#include <cstdint>
#include <span>
#include <vector>

#include "boundary/ghosts.hpp"
#include "boundary/wall.hpp"
#include "integrate/ssp_runge_kutta.hpp"
#include "kernels/truncated_gaussian.hpp"
#include "neighbors/neighbor_view.hpp"
#include "physics/evaluate_rates.hpp"

namespace houle {

namespace detail {
template <class Rates, int D>
void add_ghost_forces(const NeighborView<D>& v, const GhostSet<D>& g,
                      const TruncatedGaussian<D>& kernel, const Vec<D>& gravity,
                      const FluidRatesOptions& opt, const std::vector<Wall<D>>& walls,
                      std::vector<Vec<D>>& force, std::uint64_t wall_mask);
} // namespace detail

/// Force of every wall on the fluid (N; N/m in 2D) from the view `v` built on the fluid and the
/// ghosts `g`. `walls` gives the normals, in the order the ghosts' wall bits refer to.
/// `wall_mask` (bit w for wall w) restricts the work to the ghosts of those walls: the forces of
/// the walls in the mask are what they are without it, bit for bit; the others' are incomplete
/// (the energy budget needs only the moving walls, probes/energy_budget.hpp).
template <int D>
void wall_forces(const NeighborView<D>& v, const GhostSet<D>& g, const std::vector<Wall<D>>& walls,
                 const TruncatedGaussian<D>& kernel, const Vec<D>& gravity,
                 const FluidRatesOptions& opt, std::vector<Vec<D>>& force,
                 std::uint64_t wall_mask = ~std::uint64_t{0}) {
  force.assign(walls.size(), Vec<D>::zero());
  // The momentum sums do not depend on the density diffusion (it only writes density rates).
  FluidRatesOptions momentum = opt;
  momentum.diffusion = Diffusion::none;
  with_fluid_rates<D>(momentum, [&]<class Rates>() {
    detail::add_ghost_forces<Rates>(v, g, kernel, gravity, opt, walls, force, wall_mask);
  });
}

namespace detail {

template <class Rates, int D>
void add_ghost_forces(const NeighborView<D>& v, const GhostSet<D>& g,
                      const TruncatedGaussian<D>& kernel, const Vec<D>& gravity,
                      const FluidRatesOptions& opt, const std::vector<Wall<D>>& walls,
                      std::vector<Vec<D>>& force, std::uint64_t wall_mask) {
  // The scheme's rates provide the pair formula only; their outputs are never written (no finish
  // call), and only the momentum sums are read.
  std::vector<Vec<D>> unused_dudt;
  std::vector<double> unused_drhodt;
  const Rates rates(v, gravity, opt, unused_dudt, unused_drhodt);
  // The force of each ghost, on every thread (each one's sum in the same order whatever the
  // thread), then added to its walls in view order: the same bits on any thread count.
  static thread_local std::vector<Vec<D>> per_ghost;
  per_ghost.assign(v.size(), Vec<D>::zero());
  std::vector<Vec<D>>& of = per_ghost;
  const auto n = static_cast<std::int64_t>(v.size());
#pragma omp parallel for schedule(dynamic, 256)
  for (std::int64_t kk = 0; kk < n; ++kk) {
    const auto k = static_cast<std::uint32_t>(kk);
    if (!v.is_ghost(k) || (g.walls[v.ghost_index(k)] & wall_mask) == 0) continue;
    Vec<D> f = Vec<D>::zero();
    v.for_each_near(v.position(k), kernel.radius2(),
                    [&](std::uint32_t l, const Vec<D>& x_kl, double r2) {
                      if (v.is_ghost(l)) return;
                      double si[Rates::kSums + Rates::kTallies] = {}, sj[Rates::kSums] = {};
                      // Pair (i = fluid l, j = ghost k): x_ij = x_l - x_k = -x_kl. The momentum
                      // sums of i are rho_i times minus its acceleration (FluidRates).
                      rates.pair(si, sj, l, k, x_kl * -1.0, r2, kernel.gradient_factor(r2));
                      for (int d = 0; d < D; ++d)
                        f[d] -= si[d] * v.vol[l];
                    });
    of[k] = f;
  }
  for (std::uint32_t k = 0; k < v.size(); ++k) {
    if (!v.is_ghost(k)) continue;
    const std::uint64_t bits = g.walls[v.ghost_index(k)];
    if ((bits & wall_mask) == 0) continue;
    const Vec<D> f = of[k];
    const int count = std::popcount(bits);
    if (count == 1) {
      force[static_cast<std::size_t>(std::countr_zero(bits))] += f;
      continue;
    }
    Vec<D> rest = f;
    for (std::size_t w = 0; w < walls.size() && w < 64; ++w) {
      if (!(bits >> w & 1u)) continue;
      const Vec<D> part = walls[w].normal * dot(f, walls[w].normal);
      force[w] += part;
      rest -= part;
    }
    for (std::size_t w = 0; w < walls.size() && w < 64; ++w)
      if (bits >> w & 1u) force[w] += rest * (1.0 / count);
  }
}

} // namespace detail

/// Time integral of the wall forces over the steps of a run, with the Runge-Kutta stage weights:
/// observe() after the rates of every stage, end_step(dt) after the step.
template <int D> class WallForceMeter {
public:
  WallForceMeter(std::size_t walls, std::span<const SspStage> stages)
      : stages_(stages), stage_force_(stages.size(), std::vector<Vec<D>>(walls, Vec<D>::zero())),
        impulse_(walls, Vec<D>::zero()) {}

  void observe(std::size_t stage, const NeighborView<D>& v, const GhostSet<D>& g,
               const std::vector<Wall<D>>& walls, const TruncatedGaussian<D>& kernel,
               const Vec<D>& gravity, const FluidRatesOptions& opt) {
    wall_forces(v, g, walls, kernel, gravity, opt, stage_force_[stage]);
  }

  void end_step(double dt) {
    for (std::size_t s = 0; s < stages_.size(); ++s) {
      const double b = ssp_stage_weight(stages_, s) * dt;
      for (std::size_t w = 0; w < impulse_.size(); ++w)
        impulse_[w] += stage_force_[s][w] * b;
    }
  }

  /// The force of every wall at stage s of the current step, as observed (a run on several
  /// processes sums it over them before end_step, so that the impulse is global).
  std::vector<Vec<D>>& stage_force(std::size_t s) { return stage_force_[s]; }

  /// Impulse of every wall on the fluid since t = 0 (N s; N s/m in 2D).
  const std::vector<Vec<D>>& impulse() const { return impulse_; }
  /// Continues from a checkpointed impulse (src/sim/runner.cpp).
  void set_impulse(std::vector<Vec<D>> impulse) { impulse_ = std::move(impulse); }

private:
  std::span<const SspStage> stages_;
  std::vector<std::vector<Vec<D>>> stage_force_;
  std::vector<Vec<D>> impulse_;
};

} // namespace houle
