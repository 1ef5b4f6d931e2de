// The pair loops of every scheme of the registry (physics/evaluate_rates.hpp) in 2D.
#include "physics/evaluate_rates.hpp"

namespace houle {

template std::uint64_t
evaluate_fluid_rates<2, TruncatedGaussian<2>>(NeighborView<2>&, const TruncatedGaussian<2>&,
                                              const Vec<2>&, const FluidRatesOptions&,
                                              std::vector<Vec<2>>&, std::vector<double>&);

} // namespace houle
