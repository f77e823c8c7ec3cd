#include "engine/geometry/aircraft_description.hpp"

#include <algorithm>
#include <cmath>

namespace storesep::geometry {

Vec3 BodyPlacement::AftAxis_A() const {
  // Forward axis after yaw ψ (nose right) then pitch θ = incidence (nose up), the first column of
  // report eq 28; the aft axis is its negative.
  const double c = std::cos(incidence_rad);
  return -Vec3(c * std::cos(yaw_rad), c * std::sin(yaw_rad), -std::sin(incidence_rad));
}

double ThicknessDistribution::ThicknessRatioAt(double x) const {
  if (x < 0.0 || x > 1.0) return 0.0;
  if (naca4_thickness_ratio) {
    // NACA 4-digit thickness envelope (Abbott & von Doenhoff eq 6.2), open trailing edge.
    const double t = *naca4_thickness_ratio;
    return 2.0 * 5.0 * t *
           (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x - 0.1015 * x * x * x * x);
  }
  if (x_over_c.size() < 2) return 0.0;
  const auto it = std::upper_bound(x_over_c.begin(), x_over_c.end(), x);
  const std::size_t i = std::clamp<std::size_t>(static_cast<std::size_t>(it - x_over_c.begin()), 1, x_over_c.size() - 1);
  const double w = (x - x_over_c[i - 1]) / (x_over_c[i] - x_over_c[i - 1]);
  return t_over_c[i - 1] + w * (t_over_c[i] - t_over_c[i - 1]);
}

double ThicknessDistribution::ThicknessSlopeAt(double x) const {
  if (x < 0.0 || x > 1.0) return 0.0;
  if (naca4_thickness_ratio) {
    const double t = *naca4_thickness_ratio;
    const double sqrt_x = std::sqrt(std::max(x, 1e-12));
    return 2.0 * 5.0 * t * (0.2969 * 0.5 / sqrt_x - 0.1260 - 2 * 0.3516 * x + 3 * 0.2843 * x * x - 4 * 0.1015 * x * x * x);
  }
  if (x_over_c.size() < 2) return 0.0;
  const auto it = std::upper_bound(x_over_c.begin(), x_over_c.end(), x);
  const std::size_t i = std::clamp<std::size_t>(static_cast<std::size_t>(it - x_over_c.begin()), 1, x_over_c.size() - 1);
  return (t_over_c[i] - t_over_c[i - 1]) / (x_over_c[i] - x_over_c[i - 1]);
}

double ThicknessDistribution::MaxThicknessRatio() const {
  if (naca4_thickness_ratio) return *naca4_thickness_ratio;
  double max_t = 0.0;
  for (double t : t_over_c) max_t = std::max(max_t, t);
  return max_t;
}

double CamberLine::SlopeAt(double x) const {
  const double m = max_camber;
  const double p = max_camber_position;
  if (m == 0.0 || x < 0.0 || x > 1.0) return 0.0;
  if (x < p) return 2.0 * m / (p * p) * (p - x);
  return 2.0 * m / ((1.0 - p) * (1.0 - p)) * (p - x);
}

}  // namespace storesep::geometry
