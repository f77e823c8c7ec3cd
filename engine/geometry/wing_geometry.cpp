#include "engine/geometry/wing_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace storesep::geometry {

double WingSemispan(const WingDescription& wing) { return wing.stations.back().y_m; }

WingSection WingSectionAt(const WingDescription& wing, double y_m) {
  const auto& st = wing.stations;
  double zeta = wing.root_leading_edge_zeta_m;
  std::size_t i = 1;
  for (; i + 1 < st.size() && y_m > st[i].y_m; ++i) {
    const double dihedral = i - 1 < wing.dihedral_rad.size() ? wing.dihedral_rad[i - 1] : 0.0;
    zeta -= (st[i].y_m - st[i - 1].y_m) * std::tan(dihedral);
  }
  const double dihedral = i - 1 < wing.dihedral_rad.size() ? wing.dihedral_rad[i - 1] : 0.0;
  const double dy = std::clamp(y_m, st[i - 1].y_m, st[i].y_m) - st[i - 1].y_m;
  const double w = dy / (st[i].y_m - st[i - 1].y_m);
  const auto lerp = [w](double a, double b) { return a + w * (b - a); };
  const double le_aft = lerp(st[i - 1].leading_edge_aft_m, st[i].leading_edge_aft_m);
  // The planar chord plane is pitched by the wing incidence about the root leading edge.
  return {wing.root_leading_edge_xi_m - le_aft, lerp(st[i - 1].chord_m, st[i].chord_m),
          zeta - dy * std::tan(dihedral) + le_aft * std::tan(wing.incidence_rad),
          lerp(st[i - 1].twist_rad, st[i].twist_rad)};
}

double PylonOutline::LeadingEdgeXiAt(double zeta_m) const {
  return root_leading_edge_xi_m - (zeta_m - root_zeta_m) * std::tan(leading_edge_sweep_rad);
}

double PylonOutline::ChordAt(double zeta_m) const {
  const double depth = tip_zeta_m - root_zeta_m;
  const double w = depth > 0.0 ? std::clamp((zeta_m - root_zeta_m) / depth, 0.0, 1.0) : 0.0;
  return root_chord_m + w * (tip_chord_m - root_chord_m);
}

PylonOutline MakePylonOutline(const PylonDescription& pylon, const WingDescription* wing,
                              double fuselage_radius_at_pylon_m) {
  PylonOutline outline{};
  outline.root_chord_m = pylon.root_chord_m;
  outline.tip_chord_m = pylon.tip_chord_m;
  outline.leading_edge_sweep_rad = pylon.leading_edge_sweep_rad;
  if (pylon.mount == PylonMount::kWing) {
    const WingSection section = WingSectionAt(*wing, pylon.y_m);
    const double center_xi = section.leading_edge_xi_m - pylon.center_x_over_local_chord * section.chord_m;
    outline.eta_m = -pylon.y_m;
    outline.root_leading_edge_xi_m = center_xi + 0.5 * pylon.root_chord_m;
    // Report 4.2.2 (planar approximation): the pylon root lies in the wing chord plane; its tip
    // is set from the wing lower surface at the section's maximum thickness.
    const double x_over_c = (section.leading_edge_xi_m - center_xi) / section.chord_m;
    outline.root_zeta_m = section.chord_plane_zeta_m + x_over_c * section.chord_m * std::tan(wing->incidence_rad);
    const double half_thickness = 0.5 * wing->thickness.MaxThicknessRatio() * section.chord_m;
    outline.tip_zeta_m = outline.root_zeta_m + half_thickness + pylon.height_m;
  } else {
    outline.eta_m = 0.0;
    outline.root_leading_edge_xi_m = pylon.center_xi_m + 0.5 * pylon.root_chord_m;
    outline.root_zeta_m = fuselage_radius_at_pylon_m;
    outline.tip_zeta_m = fuselage_radius_at_pylon_m + pylon.height_m;
  }
  return outline;
}

}  // namespace storesep::geometry
