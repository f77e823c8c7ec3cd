#include "engine/flow/source_strip_report.hpp"

#include <cmath>
#include <numbers>
#include <utility>

namespace storesep::flow {

ReportStripField CalcReportWingStrip(const WingStripGeometry& g, double thickness_slope_rad, WingPanel panel,
                                     const Vec3& p_field_I) {
  const double x = p_field_I.x(), y = p_field_I.y(), z = p_field_I.z();
  const double sin_psi = std::sin(g.sweep_rad);
  double tan_psi = std::tan(g.sweep_rad), cos_psi = std::cos(g.sweep_rad);
  double ya = g.y_inboard_m, yb = g.y_outboard_m;
  if (panel == WingPanel::kRight) {
    tan_psi = -tan_psi;
    cos_psi = -cos_psi;
    std::swap(ya, yb);
  }
  const double xc = g.x_center_m, z1 = g.z_m;
  // Eq 20.
  const double b = std::hypot(xc - x + ya * tan_psi, y - ya, z1 - z);
  const double a = b - ya / cos_psi + (x - xc) * sin_psi + y * cos_psi;
  const double d = std::hypot(xc - x + yb * tan_psi, y - yb, z1 - z);
  const double c = d - yb / cos_psi + (x - xc) * sin_psi + y * cos_psi;
  const double k = thickness_slope_rad * g.chord_m * cos_psi / (2.0 * std::numbers::pi);
  ReportStripField f;
  f.potential_m = k * (std::log(a) - std::log(c));  // eq 18
  // Eq 19.
  f.velocity.x() = k * ((-(xc - x + ya * tan_psi) + b * sin_psi) / (a * b) - (-(xc - x + yb * tan_psi) + d * sin_psi) / (c * d));
  f.velocity.y() = k * ((y - ya + b * cos_psi) / (a * b) - (y - yb + d * cos_psi) / (c * d));
  f.velocity.z() = k * (-(z1 - z) / (a * b) + (z1 - z) / (c * d));
  return f;
}

ReportStripField CalcReportPylonStrip(const PylonStripGeometry& g, double thickness_slope_rad,
                                      const Vec3& p_field_I) {
  const double x = p_field_I.x(), y = p_field_I.y(), z = p_field_I.z();
  const double tan_psi = std::tan(g.sweep_rad), cos_psi = std::cos(g.sweep_rad), sin_psi = std::sin(g.sweep_rad);
  const double xpc = g.x_center_m, yp = g.y_m, za = g.z_root_m, zb = g.z_tip_m;
  // Eq 26.
  const double f_root = std::hypot(xpc - x - za * tan_psi, yp - y, za - z);
  const double e = f_root + za / cos_psi - (xpc - x) * sin_psi - z * cos_psi;
  const double h_tip = std::hypot(xpc - x - zb * tan_psi, yp - y, zb - z);
  const double gg = h_tip + zb / cos_psi - (xpc - x) * sin_psi - z * cos_psi;
  // 1/(2 pi), not the printed 1/2: eq 23 and the Delta u, Delta v lines of eq 25 carry it.
  const double k = thickness_slope_rad * g.chord_m * cos_psi / (2.0 * std::numbers::pi);
  ReportStripField f;
  f.potential_m = k * (std::log(e) - std::log(gg));  // eq 24
  // Eq 25.
  f.velocity.x() = k * ((-xpc + x + za * tan_psi + f_root * sin_psi) / (e * f_root) -
                        (-xpc + x + zb * tan_psi + h_tip * sin_psi) / (gg * h_tip));
  f.velocity.y() = k * ((-yp + y) / (e * f_root) - (-yp + y) / (gg * h_tip));
  f.velocity.z() = k * ((-za + z - f_root * cos_psi) / (e * f_root) - (-zb + z - h_tip * cos_psi) / (gg * h_tip));
  return f;
}

}  // namespace storesep::flow
