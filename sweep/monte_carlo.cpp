#include "sweep/monte_carlo.hpp"

#include "sweep/random_streams.hpp"

namespace storesep::sweep {

std::vector<nlohmann::json> DrawDispersions(const MonteCarloSpec& mc, std::uint64_t run_id) {
  std::vector<nlohmann::json> values;
  values.reserve(mc.dispersions.size());
  for (const auto& d : mc.dispersions) values.push_back(d.dispersion.Quantile(UniformDraw(mc.seed, run_id, d.target.name)));
  if (mc.correlated.empty()) return values;
  const auto n = static_cast<Eigen::Index>(mc.correlated.size());
  Eigen::VectorXd epsilon(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& d = mc.dispersions[mc.correlated[static_cast<std::size_t>(i)]];
    epsilon(i) = StandardNormalQuantile(UniformDraw(mc.seed, run_id, d.target.name));
  }
  const Eigen::VectorXd z = mc.cholesky.triangularView<Eigen::Lower>() * epsilon;
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::size_t k = mc.correlated[static_cast<std::size_t>(i)];
    const Dispersion& d = mc.dispersions[k].dispersion;
    values[k] = d.mean + d.stddev * z(i);
  }
  return values;
}

}  // namespace storesep::sweep
