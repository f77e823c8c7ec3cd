#pragma once
// Aircraft-frame (A) geometry of the left wing panel and of pylons, derived from their
// descriptions: local chord, leading edge, chord plane, pylon outline. SI units.
//
// Thread safety: free functions of immutable inputs.

#include "engine/geometry/aircraft_description.hpp"

namespace storesep::geometry {

/// Spanwise quantities of the left panel at lateral distance y from the plane of symmetry,
/// interpolated linearly between stations (straight leading and trailing edges per segment).
struct WingSection {
  double leading_edge_xi_m;
  double chord_m;
  double chord_plane_zeta_m;  ///< ζ of the chord plane at the leading edge
  double twist_rad;
};

/// Precondition: 0 <= y_m <= tip y; stations strictly increasing in y.
WingSection WingSectionAt(const WingDescription& wing, double y_m);

/// Semispan: y of the last station.
double WingSemispan(const WingDescription& wing);

/// Outline of one pylon in its vertical plane (left one for a wing mount).
struct PylonOutline {
  double eta_m;                  ///< lateral position of the pylon plane
  double root_leading_edge_xi_m;
  double root_zeta_m;            ///< ζ of the pylon root (wing chord plane, or fuselage bottom)
  double tip_zeta_m;             ///< ζ of the tip, below the root
  double root_chord_m;
  double tip_chord_m;
  double leading_edge_sweep_rad;
  /// Leading-edge ξ and chord at depth ζ (root_zeta <= ζ <= tip_zeta).
  double LeadingEdgeXiAt(double zeta_m) const;
  double ChordAt(double zeta_m) const;
};

/// Precondition: a wing-mounted pylon needs the wing; a fuselage-mounted one needs the fuselage
/// radius at its station, given as fuselage_radius_at_pylon_m.
PylonOutline MakePylonOutline(const PylonDescription& pylon, const WingDescription* wing,
                              double fuselage_radius_at_pylon_m);

}  // namespace storesep::geometry
