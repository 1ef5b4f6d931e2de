// The pair loops of every scheme of the registry (physics/evaluate_rates.hpp) in 3D.
#include "physics/evaluate_rates.hpp"

namespace houle {

template std::uint64_t
evaluate_fluid_rates<3, TruncatedGaussian<3>>(NeighborView<3>&, const TruncatedGaussian<3>&,
                                              const Vec<3>&, const FluidRatesOptions&,
                                              std::vector<Vec<3>>&, std::vector<double>&);

} // namespace houle
