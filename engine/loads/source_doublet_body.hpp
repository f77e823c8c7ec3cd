#pragma once
// Refined ("D.S.") body loads of report App. III in the store loads frame S (x_s aft from the
// nose, y_s right, z_s up): point sources and doublets on the store axis satisfying exact
// (non-linearised) tangency at surface control points in the nonuniform flow sampled along the
// axis, surface pressure from the full Bernoulli equation (III-28), force distributions from
// its integral around each section (III-30..III-32). Used up to the separation station x_s,0;
// behind it the viscous crossflow of report eq 51-55 applies as in the slender-body path, and
// buoyancy (eq 42-45, "determined independently and added", App. III-1) is added unchanged.
//
// Derivation (checked against exact potential flows in tests/loads/source_doublet_test.cpp):
// * Onset flow (III-1) with theta measured from y_s to z_s: radial V cos + W sin, tangential
//   W cos - V sin (the printed "+ V sin theta" in III-1 and III-29 has the wrong sign; it never
//   enters the forces). Tangency (III-8) is linear in the perturbation, so the split into an
//   axial (sources, U), a sidewash (horizontal doublets, V) and an upwash (vertical doublets, W)
//   problem (III-9..III-11) is exact; each is imposed on the unit normal
//   n = (-R', 1) / sqrt(1 + R'^2), so blunt ends (R' -> infinity) are allowed.
// * Vertical doublet: phi = mu r sin(theta) / (4 pi d^3). III-24 as printed is damaged (cos for
//   sin in phi, d^5 for d^3 in the first u_r term, mu for mu_W); III-26 and III-27 are right.
// * With U_x = U + u_xs + D_x sin + E_x cos, U_r = u_rs + (W + D_r) sin + (V + E_r) cos and the
//   tangential component a pure first harmonic, only cross terms of the zeroth and first
//   harmonics survive in (III-30):
//     dC_N/dx = 2 pi R / S_R [ (U + u_xs) D_x + u_rs (W + D_r) ],
//     dC_Y/dx = 2 pi R / S_R [ (U + u_xs) E_x + u_rs (V + E_r) ],
//   which is III-31 (its "u_r" in the last term is u_rs) and III-32 (consistent as printed).
//   Slender limit: D_r -> -W, D_x -> 2 R' W, u_rs -> U R', giving eq 46's 4 pi R R' W / S_R.
// * Pressure acts along the surface normal, which meets the axis at x + R R'; the moments use
//   that lever arm (the report gives only the force distributions). This O(R'^2) shift is what
//   makes the moment of a closed body the exact Munk moment 2 (k2 - k1) Vol U W.
//
// Modelling choices:
// * Sources and doublets share stations (as III-32 assumes): the first at
//   first_singularity_fraction * l, then spaced spacing_fraction * local radius (geometrically
//   growing along a pointed nose), to (1 - first_singularity_fraction) l for a closed tail.
// * Least squares over control_points_per_interval control points per singularity interval
//   (the report's collocation, III-17/III-23/III-27, is the case of equal counts); the
//   columns are equilibrated and the pseudo-inverse is formed once by SVD. Blunt end caps (half
//   angle over 45 deg at the end singularity) get control points ahead of it; a pointed tip
//   does not (its cap cannot be matched and the misfit would spread along the nose).
// * Closed body: sum of sources = 0 (III-18) as an exact constraint. III-19 (a stagnation
//   point at x = 0) is not imposed: with a pointed nose the first source sits off the tip and
//   the constraint forces oscillating strengths (as found for flow::FitAxisymmetricSources).
// * Open base: the report's D.S. runs "continued the blunt base smoothly to a point"; here,
//   consistently with the source fit of report 4.1 and with slender-body theory (no upstream
//   influence of the base), the body continues as a cylinder of the base radius over
//   base_extension_radii base radii with singularities and control points, the sources' sum
//   fixed to pi r_base^2 U_base (a half body), and the doublet row closed by a semi-infinite
//   uniform line doublet (its strength a further unknown, 2 pi r_base^2 W for an exact
//   cylinder). Loads are integrated over the real body only. No Kutta condition (as the report).
// * Velocities given at the BodyStations are carried to the control points by each Gauss
//   panel's 4-point Lagrange interpolant; on the open-base continuation they are held at their
//   base values. U defaults to sqrt(1 - V^2 - W^2) (exact in uniform flow, per unit V_inf,s).
// * Incompressible: the loads use the physical (unstretched) body, as the slender path does.
//
// Thread safety: SourceDoubletBody is immutable after construction (share it across threads);
// each thread owns its SourceDoubletWorkspace. Compute* do not allocate.

#include <Eigen/Core>

#include "engine/flow/body_source_fit.hpp"
#include "engine/geometry/body_profile.hpp"
#include "engine/loads/body_loads.hpp"
#include "engine/loads/body_stations.hpp"
#include "engine/loads/load_coefficients.hpp"

namespace storesep::loads {

struct SourceDoubletParams {
  /// First singularity this fraction of the body length aft of the nose. Blunt noses: about
  /// half the nose radius of curvature (a spheroid's b^2 / (2 a) over its length 2 a).
  double first_singularity_fraction = 0.002;
  /// Spacing to the next singularity as a fraction of the local radius. The surface ripple of
  /// discrete singularities decays like exp(-2 pi / fraction) while the conditioning worsens.
  double spacing_fraction = 0.5;
  int control_points_per_interval = 3;
  /// Length of the open-base continuation cylinder, in base radii.
  double base_extension_radii = 8.0;
};

/// Scratch for one evaluation; create with SourceDoubletBody::MakeWorkspace().
struct SourceDoubletWorkspace {
  Eigen::VectorXd u_star;                          ///< U at the stations
  Eigen::VectorXd source, doublet_w, doublet_v;    ///< strengths (m^2, m^3; tail m^2)
  Eigen::VectorXd u_xs, u_rs, d_x, d_r, e_x, e_r;  ///< surface velocities at the slender nodes
};

/// A body's source-doublet model for one set of BodyStations: singularity layout, influence
/// matrices and their pseudo-inverses. Immutable.
class SourceDoubletBody {
 public:
  /// From the physical store profile. Throws std::invalid_argument for invalid parameters or
  /// stations that do not belong to the body.
  SourceDoubletBody(const geometry::BodyProfile& body, const BodyStations& stations,
                    const SourceDoubletParams& params = {});
  /// From any axisymmetric shape (e.g. an analytic spheroid); stations' radius and slope must be
  /// the shape's.
  SourceDoubletBody(const flow::AxisymmetricShape& shape, const BodyStations& stations,
                    const SourceDoubletParams& params = {});

  SourceDoubletWorkspace MakeWorkspace() const;

  /// Same inputs and split as ComputeBodyLoads (report 5.2), with the slender_body part replaced
  /// by the App. III pressure integral up to x_s,0. velocities per unit V_inf,s at the stations;
  /// U = sqrt(1 - V^2 - W^2). Precondition: velocities sized like the stations.
  BodyLoadBreakdown ComputeLoads(const AxialVelocities& velocities, const ReferenceGeometry& reference,
                                 double crossflow_drag_coefficient, SourceDoubletWorkspace& workspace) const;
  /// As above with the axial velocity U_s* given at the stations (StoreVelocities::axis_u_star).
  BodyLoadBreakdown ComputeLoads(const AxialVelocities& velocities, const Eigen::ArrayXd& u_star,
                                 const ReferenceGeometry& reference, double crossflow_drag_coefficient,
                                 SourceDoubletWorkspace& workspace) const;

  /// dC_N/dx_s and dC_Y/dx_s (1/m) at the quadrature nodes: buoyancy (eq 42-43) plus App. III
  /// (III-32) before x_s,0, viscous crossflow (eq 51-52) after it. `out` is resized only if its
  /// size differs from the node count. u_star may be empty (then sqrt(1 - V^2 - W^2)).
  void ComputeDistribution(const AxialVelocities& velocities, const Eigen::ArrayXd& u_star,
                           const ReferenceGeometry& reference, double crossflow_drag_coefficient,
                           SourceDoubletWorkspace& workspace, LoadDistribution& out) const;

  /// Diagnostics.
  const Eigen::VectorXd& SingularityStations() const { return stations_xi_m_; }
  /// Start of the semi-infinite wake doublet (open base), NaN for a closed body.
  double WakeDoubletStart() const { return wake_start_m_; }
  Eigen::Index ControlPointCount() const { return control_x_m_.size(); }
  double SourceConditionNumber() const { return source_condition_; }
  double DoubletConditionNumber() const { return doublet_condition_; }
  /// RMS normal velocity at the control points for unit uniform upwash (tangency residual).
  double DoubletResidual() const { return doublet_residual_; }
  /// Doublet strengths (vertical, m^3, tail m^2) for the given upwash at the stations.
  Eigen::VectorXd DoubletStrengths(const Eigen::VectorXd& w_star) const { return doublet_gain_ * w_star; }
  Eigen::VectorXd SourceStrengths(const Eigen::VectorXd& u_star) const { return source_gain_ * u_star; }

 private:
  void Build(const flow::AxisymmetricShape& shape, const SourceDoubletParams& params);
  void SolveSingularities(const AxialVelocities& velocities, const Eigen::ArrayXd* u_star,
                          SourceDoubletWorkspace& workspace) const;

  BodyStations stations_;
  Eigen::VectorXd stations_xi_m_;
  Eigen::VectorXd control_x_m_;
  double wake_start_m_;
  // Strengths from station samples: sources = source_gain_ * U, doublets = doublet_gain_ * W.
  Eigen::MatrixXd source_gain_, doublet_gain_;
  // Surface velocities at the slender nodes per unit strength (doublets: sin theta coefficients).
  Eigen::MatrixXd source_ux_, source_ur_, doublet_ux_, doublet_ur_;
  // d/dx at each node from its panel's Lagrange interpolant: 4 weights per node.
  Eigen::MatrixXd derivative_weights_;
  double source_condition_ = 0.0, doublet_condition_ = 0.0, doublet_residual_ = 0.0;
};

}  // namespace storesep::loads
