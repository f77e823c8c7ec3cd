#pragma once
// Horseshoe vortices of the wing-pylon lattice (report 4.2.2, eq 8-14). Positions and velocities
// are in the incompressible aircraft frame I (frames.md: x forward, y right, z down; metres), the
// frame of the report's influence functions: F_u is positive forward, F_v right, F_w down.
//
// Thread safety: plain data and pure functions; concurrent calls are safe.

#include <span>

#include <Eigen/Core>

#include "engine/common/vector_types.hpp"

namespace storesep::flow {

/// Default vortex-core radius as a fraction of the smaller of an element's chord and bound-leg
/// span. With the Vatistas n = 2 core used here the velocity of a leg at distance h is the
/// singular value times 1/sqrt(1 + (r_c/h)^4): at the element's own control point (h >= half the
/// smaller dimension, i.e. h >= 10 r_c) that is a change below 5e-5, while a store point that
/// touches a pylon's lower trailing leg sees a finite velocity of at most 1/(2 pi r_c sqrt 2) per
/// unit circulation instead of an infinite one.
inline constexpr double kDefaultCoreFraction = 0.05;

/// One horseshoe vortex: a straight bound leg from p_start to p_end and two semi-infinite
/// trailing legs that run from those points to x = -infinity parallel to the x axis (downstream;
/// the lattice puts each element's x axis in the element plane, report 4.2.2). Positive
/// circulation arrives along the trailing leg at p_start, runs along the bound leg to p_end and
/// leaves along the other trailing leg (report eq 10-12). A bound leg pointing to +y (left to
/// right) with positive circulation therefore carries upward (-z) lift.
struct Horseshoe {
  Vec3 p_start_I{Vec3::Zero()};  ///< start of the bound leg (m)
  Vec3 p_end_I{Vec3::Zero()};    ///< end of the bound leg (m)
  /// Vatistas n = 2 core radius r_c (m); 0 gives the singular Biot-Savart law.
  double core_radius_m{0.0};
};

/// Whether the right-panel mirror image (report eq 13, 14) of every horseshoe is added, with the
/// same circulation (symmetric loading) or the opposite one (antisymmetric loading: sideslip, roll
/// and yaw rates; the image's circulation sense is that of RightPanelImage in both cases).
enum class Symmetry { kNone, kWithRightPanelImage, kWithAntisymmetricRightPanelImage };

/// Report eq 9: bound-leg sweep psi in the element (chordal) plane from the sweep psi_p seen in
/// the planform (z = const) plane, tan psi = tan psi_p cos phi. Angles in radians.
double ChordalSweepFromPlanformSweep(double planform_sweep_rad, double dihedral_rad);

/// The horseshoe of report eq 10-12: bound-leg midpoint p_center, half-span s measured in the
/// element plane, sweep psi in that plane (> 0 puts p_start aft) and dihedral phi (the element
/// plane contains the x axis and (0, cos phi, sin phi); > 0 is tip-up on the left panel). Then
/// p_start = p_center - s (tan psi, cos phi, sin phi) and p_end = p_center + s (tan psi, cos phi,
/// sin phi). The left pylon has phi = -pi/2 (report eq 14): p_start is its lower end.
Horseshoe MakeReportHorseshoe(const Vec3& p_center_I, double half_span_m, double sweep_rad, double dihedral_rad,
                              double core_radius_m = 0.0);

/// Mirror image in the plane of symmetry y = 0 (report eq 13, 14) with the circulation sense
/// that gives symmetric lift: the mirrored bound leg is traversed from the image of p_end to the
/// image of p_start. Equal to MakeReportHorseshoe(mirrored centre, s, -psi, -phi).
Horseshoe RightPanelImage(const Horseshoe& horseshoe);

/// The report's influence functions F = (F_u, F_v, F_w) exactly as printed in eq 10-12
/// (dimensionless x 1/m: velocity = Gamma / (4 pi) F, eq 8), for a field point p_rel = (x, y, z)
/// relative to the bound-leg midpoint in frame I, half-span s (m), sweep psi and dihedral phi (rad).
/// Singular on the legs and 0/0 on the bound leg's line; a reference, not the production kernel.
Vec3 CalcReportInfluenceFunctions(const Vec3& p_rel_I, double half_span_m, double sweep_rad, double dihedral_rad);

/// Velocity per unit circulation (1/m; multiply by Gamma in m^2/s to get m/s) induced at
/// p_field by one horseshoe: Biot-Savart law of the finite bound leg and the two semi-infinite
/// trailing legs, each multiplied by the Vatistas n = 2 core factor h^2 / sqrt(h^4 + r_c^4),
/// h the distance from the leg's line. Equals F / (4 pi) of report eq 8-12 when r_c = 0.
/// Finite everywhere when r_c > 0; each leg's own contribution then vanishes on its line. With
/// r_c = 0 the result is finite at the vertices and on the legs' lines only through 0/0 guards,
/// and on the bound leg's extension it is accurate only to roundoff relative to 1/|p - p_end|.
Vec3 CalcHorseshoeVelocityPerUnitCirculation(const Horseshoe& horseshoe, const Vec3& p_field_I);

/// Normal wash n . v (1/m per unit circulation) at one control point: one entry of the lattice
/// influence matrix (report eq 6-7; the report's normal for dihedral phi is (0, -sin phi, cos phi)).
double CalcNormalWashPerUnitCirculation(const Horseshoe& horseshoe, const Vec3& p_control_I,
                                        const Vec3& n_control_I, Symmetry symmetry);

/// Structure-of-arrays horseshoes for the batched kernels (same meaning as Horseshoe).
struct HorseshoeSet {
  Eigen::ArrayXd start_x, start_y, start_z;
  Eigen::ArrayXd end_x, end_y, end_z;
  Eigen::ArrayXd core_radius_m;

  HorseshoeSet() = default;
  explicit HorseshoeSet(std::span<const Horseshoe> horseshoes);
  Eigen::Index size() const { return start_x.size(); }
  Horseshoe operator()(Eigen::Index j) const;
};

/// Adds to v_field (m/s, frame I) the velocity induced at every field point by every horseshoe j
/// with circulation circulation_m2_s(j) (m^2/s), and by its right-panel image if asked
/// (report eq 8, 13, 14). Sizes: circulation = horseshoes.size(), v_field = p_field.size()
/// (std::invalid_argument otherwise). Allocation-free; vectorised over field points with Eigen packets.
void AddHorseshoeVelocity(const HorseshoeSet& horseshoes, const Eigen::Ref<const Eigen::ArrayXd>& circulation_m2_s,
                          const Vec3Batch& p_field_I, Symmetry symmetry, Vec3Batch& v_field_I);

/// The same with a circulation of its own for each image: horseshoe j carries
/// circulation_m2_s(j) and its right-panel image (RightPanelImage, the symmetric-lift sense)
/// image_circulation_m2_s(j). An unsymmetric loading of the mirrored lattice in one pass.
void AddHorseshoeVelocity(const HorseshoeSet& horseshoes, const Eigen::Ref<const Eigen::ArrayXd>& circulation_m2_s,
                          const Eigen::Ref<const Eigen::ArrayXd>& image_circulation_m2_s, const Vec3Batch& p_field_I,
                          Vec3Batch& v_field_I);

/// Lattice influence matrix A(i, j) = n_i . v_j(p_i) (1/m): normal wash at control point i
/// per unit circulation of horseshoe j plus, with kWithRightPanelImage, of its image
/// (report eq 6-7 left-hand sides times 1/(4 pi V)); with kWithAntisymmetricRightPanelImage minus
/// that of its image (the matrix of the antisymmetric part of the mirrored lattice). n_control holds unit normals in frame I, one
/// per control point (std::invalid_argument otherwise).
Eigen::MatrixXd CalcNormalWashMatrix(const HorseshoeSet& horseshoes, const Vec3Batch& p_control_I,
                                     const Vec3Batch& n_control_I, Symmetry symmetry);

/// The symmetric and antisymmetric lattice matrices of CalcNormalWashMatrix in one pass over the
/// pairs: symmetric(i, j) = s(i, j) + m(i, j) and, when antisymmetric is not null,
/// antisymmetric(i, j) = s(i, j) - m(i, j), with s the normal wash of horseshoe j alone at control
/// point i and m that of its right-panel image. Each horseshoe is evaluated once at p_i and once at
/// the mirrored point (p_i with -eta), where the image's velocity is the mirror of the horseshoe's
/// own (ChunkVelocity in the .cpp), so the antisymmetric matrix costs no extra kernel evaluation.
/// The outputs are resized to (control points) x (horseshoes); sizes as CalcNormalWashMatrix.
void CalcMirroredNormalWashMatrices(const HorseshoeSet& horseshoes, const Vec3Batch& p_control_I,
                                    const Vec3Batch& n_control_I, Eigen::MatrixXd& symmetric,
                                    Eigen::MatrixXd* antisymmetric);

}  // namespace storesep::flow
