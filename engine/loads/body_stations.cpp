#include "engine/loads/body_stations.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <boost/math/quadrature/gauss.hpp>

namespace storesep::loads {

double HopkinsSeparationStation(const geometry::BodyProfile& body) {
  // dS/dx = 2 pi a da/dx; sample finely, and on both sides of each joint where slopes jump.
  const double length = body.Length();
  constexpr int kSamples = 2000;
  double most_negative = 0.0;
  double x_steepest = length;
  const auto consider = [&](double x) {
    const double rate = body.Radius(x) * body.Slope(x);
    if (rate < most_negative) {
      most_negative = rate;
      x_steepest = x;
    }
  };
  for (int i = 0; i <= kSamples; ++i) consider(length * i / kSamples);
  for (double joint : body.Joints()) consider(joint);
  if (most_negative == 0.0) return length;
  return std::min(length, (0.378 + 0.527 * x_steepest / length) * length);
}

BodyStations MakeBodyStations(const geometry::BodyProfile& body, double separation_m, int requested_nodes) {
  const double length = body.Length();
  if (!(separation_m > 0.0 && separation_m <= length)) {
    throw std::invalid_argument("MakeBodyStations: the separation station must lie in (0, body length]");
  }
  std::vector<double> breaks{0.0};
  for (double joint : body.Joints()) {
    if (joint > 0.0 && joint < length && std::abs(joint - separation_m) > 1e-9 * length) breaks.push_back(joint);
  }
  if (separation_m < length) breaks.push_back(separation_m);
  breaks.push_back(length);
  std::sort(breaks.begin(), breaks.end());

  const int panel_budget = std::max(1, (requested_nodes + BodyStations::kNodesPerPanel - 1) / BodyStations::kNodesPerPanel);
  using Gauss = boost::math::quadrature::gauss<double, BodyStations::kNodesPerPanel>;
  // boost stores the non-negative half of the symmetric rule.
  std::vector<double> unit_nodes, unit_weights;
  for (std::size_t k = 0; k < Gauss::abscissa().size(); ++k) {
    const double x = Gauss::abscissa()[k];
    const double w = Gauss::weights()[k];
    unit_nodes.push_back(x);
    unit_weights.push_back(w);
    if (x != 0.0) {
      unit_nodes.push_back(-x);
      unit_weights.push_back(w);
    }
  }
  std::vector<std::size_t> order(unit_nodes.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return unit_nodes[a] < unit_nodes[b]; });

  std::vector<double> x, w;
  Eigen::Index slender_nodes = 0;
  for (std::size_t interval = 0; interval + 1 < breaks.size(); ++interval) {
    const double a = breaks[interval], b = breaks[interval + 1];
    const int panels = std::max(1, static_cast<int>(std::ceil(panel_budget * (b - a) / length - 1e-9)));
    for (int p = 0; p < panels; ++p) {
      const double lo = a + (b - a) * p / panels, hi = a + (b - a) * (p + 1) / panels;
      for (std::size_t k : order) {
        x.push_back(0.5 * (lo + hi) + 0.5 * (hi - lo) * unit_nodes[k]);
        w.push_back(0.5 * (hi - lo) * unit_weights[k]);
        if (hi <= separation_m * (1.0 + 1e-12)) ++slender_nodes;
      }
    }
  }
  BodyStations stations;
  stations.node_count = static_cast<Eigen::Index>(x.size());
  stations.slender_node_count = slender_nodes;
  x.push_back(separation_m);
  w.push_back(0.0);
  x.push_back(length);
  w.push_back(0.0);
  const Eigen::Index n = static_cast<Eigen::Index>(x.size());
  stations.x_m = Eigen::Map<const Eigen::ArrayXd>(x.data(), n);
  stations.weight_m = Eigen::Map<const Eigen::ArrayXd>(w.data(), n);
  stations.radius_m.resize(n);
  stations.slope.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    // At the end stations use the slope of the segment that ends there.
    const double xi = (i >= stations.node_count) ? std::nextafter(x[i], 0.0) : x[i];
    stations.radius_m(i) = body.Radius(x[i]);
    stations.slope(i) = body.Slope(xi);
  }
  stations.separation_m = separation_m;
  stations.length_m = length;
  return stations;
}

}  // namespace storesep::loads
