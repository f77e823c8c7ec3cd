#pragma once
// Realized Monte Carlo dispersions of one run: each dispersion maps its own counter stream
// (master seed, run id, dispersion name; random_streams.hpp) through its inverse CDF. Correlated
// normal dispersions share a Gaussian copula: z = L ε with L the Cholesky factor of their
// correlation matrix, ε their own standard normal draws, so a run's draws do not depend on any
// other run, and adding an uncorrelated dispersion changes no other draw.
//
// Thread safety: stateless free function.

#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "sweep/study_spec.hpp"

namespace storesep::sweep {

/// One value per dispersion of `monte_carlo`, in spec order.
std::vector<nlohmann::json> DrawDispersions(const MonteCarloSpec& monte_carlo, std::uint64_t run_id);

}  // namespace storesep::sweep
