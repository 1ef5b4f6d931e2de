#pragma once
// The right-hand side on a built neighbour view: the density-gradient pass when a term needs it,
// then the momentum/continuity pass. The solver, the wall-force meter, the tests and the
// benchmarks all call this, so there is one path to the rates. Both passes visit each pair once
// (neighbors/symmetric_pair_loop.hpp).
//
// The registry of the schemes: with_fluid_rates() maps the options to the composite of pair
// terms (physics/terms/) at compile time, so the pair loop carries no branch on them. A new term
// is its own file in physics/terms/ plus one line here.
#include <cstdint>
#include <type_traits>
#include <vector>

#include "kernels/truncated_gaussian.hpp"
#include "neighbors/symmetric_pair_loop.hpp"
#include "physics/density_gradient.hpp"
#include "physics/fluid_rates.hpp"
#include "physics/terms/artificial_viscosity.hpp"
#include "physics/terms/delta_sph.hpp"
#include "physics/terms/density_jump.hpp"
#include "physics/terms/pressure_gradient.hpp"
#include "physics/terms/riemann_dissipation.hpp"
#include "physics/terms/riemann_flux.hpp"
#include "physics/terms/rusanov_flux.hpp"
#include "physics/terms/velocity_divergence.hpp"

namespace houle {

namespace detail {

/// The momentum dissipation, after the density diffusion: calls f.operator()<Rates>().
template <int D, class F, class... Chosen>
decltype(auto) with_dissipation(const FluidRatesOptions& o, F& f) {
  using namespace terms;
  if (o.alpha_viscosity > 0.0 && o.riemann_limiter > 0.0)
    return f.template
    operator()<FluidRates<D, Chosen..., ArtificialViscosity<D>, RiemannDissipation<D>>>();
  if (o.alpha_viscosity > 0.0)
    return f.template operator()<FluidRates<D, Chosen..., ArtificialViscosity<D>>>();
  if (o.riemann_limiter > 0.0)
    return f.template operator()<FluidRates<D, Chosen..., RiemannDissipation<D>>>();
  return f.template operator()<FluidRates<D, Chosen...>>();
}

/// The density diffusion with its jump, after the terms every scheme has.
template <int D, class F, class... Chosen>
decltype(auto) with_diffusion(const FluidRatesOptions& o, F& f) {
  using namespace terms;
  const bool linear = o.jump == FluxJump::linear;
  switch (o.active_diffusion()) {
  case Diffusion::rusanov:
    if (linear) return with_dissipation<D, F, Chosen..., RusanovFlux<D, LinearJump>>(o, f);
    return with_dissipation<D, F, Chosen..., RusanovFlux<D, AffineJump>>(o, f);
  case Diffusion::delta:
    if (linear) return with_dissipation<D, F, Chosen..., DeltaSph<D, LinearJump>>(o, f);
    return with_dissipation<D, F, Chosen..., DeltaSph<D, AffineJump>>(o, f);
  case Diffusion::riemann:
    if (linear) return with_dissipation<D, F, Chosen..., RiemannFlux<D, LinearJump>>(o, f);
    return with_dissipation<D, F, Chosen..., RiemannFlux<D, AffineJump>>(o, f);
  case Diffusion::none:
    break;
  }
  return with_dissipation<D, F, Chosen...>(o, f);
}

} // namespace detail

/// Calls f.template operator()<Rates>() with Rates = FluidRates<D, terms...> of the scheme `o`
/// (a generic lambda `[&]<class Rates>() { ... }`) and returns what it returns.
template <int D, class F> decltype(auto) with_fluid_rates(const FluidRatesOptions& o, F&& f) {
  using G = std::remove_reference_t<F>;
  return detail::with_diffusion<D, G, terms::PressureGradient<D>, terms::VelocityDivergence<D>>(o,
                                                                                                f);
}

/// Whether the scheme `o` reads the renormalised density gradient (a pass of its own before the
/// rates; in parallel runs a halo particle's gradient needs its own complete neighbourhood).
template <int D> bool needs_density_gradient(const FluidRatesOptions& o) {
  return with_fluid_rates<D>(o, []<class Rates>() { return Rates::kNeedsGradient; });
}

/// The renormalised density gradient of every view entry, into view.grad_rho.
template <int D, class Kernel>
void evaluate_density_gradient(NeighborView<D>& view, const Kernel& kernel) {
  view.grad_rho.resize(view.size());
  DensityGradient<D> grad(view, view.grad_rho);
  for_each_pair_once<D, Owners::all>(view, kernel, grad, view.pair_sums);
}

/// Writes du/dt and drho/dt of every fluid particle (by fluid index); returns the pair
/// interactions (every neighbour of every fluid particle, counted once for that particle).
template <int D, class Kernel>
std::uint64_t evaluate_fluid_rates(NeighborView<D>& view, const Kernel& kernel,
                                   const Vec<D>& gravity, const FluidRatesOptions& opt,
                                   std::vector<Vec<D>>& dudt, std::vector<double>& drhodt) {
  return with_fluid_rates<D>(opt, [&]<class Rates>() -> std::uint64_t {
    if constexpr (Rates::kNeedsGradient) evaluate_density_gradient<D>(view, kernel);
    Rates rates(view, gravity, opt, dudt, drhodt);
    return for_each_pair_once<D>(view, kernel, rates, view.pair_sums);
  });
}

// Every scheme's pair loop is compiled once, in evaluate_rates_2d.cpp and evaluate_rates_3d.cpp,
// not in every file that calls it (the registry above makes a few dozen loops per dimension).
extern template std::uint64_t
evaluate_fluid_rates<2, TruncatedGaussian<2>>(NeighborView<2>&, const TruncatedGaussian<2>&,
                                              const Vec<2>&, const FluidRatesOptions&,
                                              std::vector<Vec<2>>&, std::vector<double>&);
extern template std::uint64_t
evaluate_fluid_rates<3, TruncatedGaussian<3>>(NeighborView<3>&, const TruncatedGaussian<3>&,
                                              const Vec<3>&, const FluidRatesOptions&,
                                              std::vector<Vec<3>>&, std::vector<double>&);

} // namespace houle
