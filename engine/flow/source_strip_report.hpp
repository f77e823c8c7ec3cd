#pragma once
// The report's narrow-strip closed forms for wing and pylon source strips (report eq 17-20,
// 23-26): each strip collapsed onto its centre line, i.e. a finite line source. Kept as the
// transcription reference and far-field check of the exact sheets in source_strip.hpp. Frame I
// (x forward, y right, z down; metres); results per unit free-stream speed.
//
// Thread safety: pure functions; concurrent calls are safe.

#include "engine/common/vector_types.hpp"
#include "engine/flow/source_strip.hpp"

namespace storesep::flow {

/// Potential and velocity of one strip per unit free-stream speed.
struct ReportStripField {
  double potential_m{0.0};     ///< Delta phi / V (m)
  Vec3 velocity{Vec3::Zero()}; ///< (Delta u, Delta v, Delta w) / V (dimensionless)
};

/// Which wing panel a wing strip lies on: the right panel uses the report's substitutions
/// (Y_a and Y_b interchanged, tan psi -> -tan psi, cos psi -> -cos psi) with Y_a inboard, Y_a, Y_b > 0.
enum class WingPanel { kLeft, kRight };

/// Report eq 18-20 for a wing strip of thickness slope theta (rad) at field point p.
ReportStripField CalcReportWingStrip(const WingStripGeometry& geometry, double thickness_slope_rad, WingPanel panel,
                                     const Vec3& p_field_I);

/// Report eq 24-26 for a pylon strip of thickness slope theta_p (rad) at field point p, with the
/// factor 1/(2 pi) that the transcription lost in eq 24 and in the Delta w line of eq 25.
ReportStripField CalcReportPylonStrip(const PylonStripGeometry& geometry, double thickness_slope_rad,
                                      const Vec3& p_field_I);

}  // namespace storesep::flow
