#include "sweep/dispersion.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/triangular.hpp>
#include <boost/math/distributions/uniform.hpp>

namespace storesep::sweep {

const char* DispersionKindName(DispersionKind kind) {
  switch (kind) {
    case DispersionKind::kNormal: return "normal";
    case DispersionKind::kTruncatedNormal: return "truncated_normal";
    case DispersionKind::kUniform: return "uniform";
    case DispersionKind::kTriangular: return "triangular";
    case DispersionKind::kDiscrete: return "discrete";
  }
  return "?";
}

double StandardNormalQuantile(double u) { return boost::math::quantile(boost::math::normal_distribution<double>(), u); }
double StandardNormalCdf(double z) { return boost::math::cdf(boost::math::normal_distribution<double>(), z); }

bool Dispersion::IsNumeric() const {
  if (kind != DispersionKind::kDiscrete) return true;
  for (const auto& value : values) {
    if (!value.is_number()) return false;
  }
  return true;
}

nlohmann::json Dispersion::Quantile(double u) const {
  switch (kind) {
    case DispersionKind::kNormal: return mean + stddev * StandardNormalQuantile(u);
    case DispersionKind::kTruncatedNormal: {
      // Inverse CDF of the truncated law: map u into [Φ(a), Φ(b)] and invert Φ there.
      const double lo = StandardNormalCdf((min - mean) / stddev);
      const double hi = StandardNormalCdf((max - mean) / stddev);
      const double x = mean + stddev * StandardNormalQuantile(lo + u * (hi - lo));
      // Rounding in Φ⁻¹ near a bound must not leave the interval the spec promises.
      return std::clamp(x, min, max);
    }
    case DispersionKind::kUniform:
      return boost::math::quantile(boost::math::uniform_distribution<double>(min, max), u);
    case DispersionKind::kTriangular:
      return boost::math::quantile(boost::math::triangular_distribution<double>(min, mode, max), u);
    case DispersionKind::kDiscrete: {
      const double total = std::accumulate(weights.begin(), weights.end(), 0.0);
      double cumulative = 0.0;
      for (std::size_t i = 0; i < values.size(); ++i) {
        cumulative += weights[i];
        if (u * total < cumulative) return values[i];
      }
      return values.back();
    }
  }
  return nullptr;
}

}  // namespace storesep::sweep
