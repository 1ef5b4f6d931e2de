#pragma once
// The right-hand side on a built neighbour view: the density-gradient pass when the flux needs it
// (the linearly reconstructed jump), then the momentum/continuity pass. The solver, the tests and
// the benchmarks all call this, so there is one path to the rates.
#include <cstdint>
#include <vector>

#include "neighbors/pair_loop.hpp"
#include "physics/density_gradient.hpp"
#include "physics/fluid_rates.hpp"

namespace houle {

template <int D, class Kernel>
void evaluate_fluid_rates(NeighborView<D>& view, const Kernel& kernel, const Vec<D>& gravity,
                          const FluidRatesOptions& opt, std::vector<Vec<D>>& dudt,
                          std::vector<double>& drhodt, std::vector<std::uint32_t>& neighbours) {
  if (opt.eta_flux != 0.0 && opt.jump == FluxJump::linear) {
    view.grad_rho.resize(view.size());
    DensityGradient<D> grad(view, view.grad_rho);
    for_each_fluid_pair<D, Kernel, DensityGradient<D>, Owners::all>(view, kernel, grad);
  }
  FluidRates<D> rates(view, gravity, opt, dudt, drhodt, neighbours);
  for_each_fluid_pair(view, kernel, rates);
}

} // namespace houle
