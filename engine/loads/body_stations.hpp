#pragma once
// Axial stations along a store body (store loads frame S: x_s aft from the nose) at which the
// velocity field is sampled and the body loads of report 5.2 are integrated.
//
// The stations are the nodes of a composite Gauss-Legendre rule whose panels end at the
// profile's joints and at the separation station x_s,0 (the loads change form there), followed
// by the two end stations x_s,0 and l_s that the integrated-by-parts forms need. Thread safety:
// immutable value.

#include <Eigen/Core>

#include "engine/geometry/body_profile.hpp"

namespace storesep::loads {

/// Report eq 50 (Hopkins): x_s,0 / l_s = 0.378 + 0.527 x_s,1 / l_s, with x_s,1 where the
/// cross-section area falls fastest (most negative dS/dx). A body whose area never decreases
/// (a cylindrical afterbody to an open base) has no such point; the report then takes x_s,0 at
/// the base, which is returned here.
double HopkinsSeparationStation(const geometry::BodyProfile& body);

struct BodyStations {
  static constexpr int kNodesPerPanel = 4;

  /// All sampling stations (m): quadrature nodes, then x_s,0, then l_s.
  Eigen::ArrayXd x_m;
  Eigen::ArrayXd radius_m;  ///< a(x) at each station
  Eigen::ArrayXd slope;     ///< da/dx at each station
  Eigen::ArrayXd weight_m;  ///< quadrature weight of each node (0 at the two end stations)
  /// Nodes [0, slender_node_count) lie before x_s,0 (slender-body region), the rest of the nodes
  /// up to node_count after it (viscous-crossflow region).
  Eigen::Index slender_node_count = 0;
  Eigen::Index node_count = 0;
  Eigen::Index SeparationIndex() const { return node_count; }
  Eigen::Index BaseIndex() const { return node_count + 1; }
  Eigen::Index size() const { return x_m.size(); }
  double separation_m = 0.0;
  double length_m = 0.0;
};

/// Stations with about `requested_nodes` quadrature nodes (at least one 4-node panel per interval
/// between joints and the separation station). Precondition: 0 < separation_m <= body length.
BodyStations MakeBodyStations(const geometry::BodyProfile& body, double separation_m, int requested_nodes);

}  // namespace storesep::loads
