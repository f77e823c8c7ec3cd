#pragma once
// Frames: store body B (x forward, y right, z down, origin at the moment center O) and the inertial
// aircraft frame A (ξ forward, η right, ζ down). Vectors named *_B are expressed in B, *_A in A.
//
// Newton-Euler equations of a rigid body about a reference point O that is not its mass center C,
// with a full inertia tensor (report section 6.1 and App. II, re-derived; see DERIVATION.md).
//
// Thread safety: MassProperties is immutable after construction; every function here is pure.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "engine/common/vector_types.hpp"

namespace storesep::dynamics {

using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

/// How a mass-properties report signs its products of inertia.
enum class ProductOfInertiaSign {
  /// I_xy = +∫ x y dm (report eq II-36; also Stevens & Lewis, JSBSim). The tensor entry is -I_xy.
  kPositiveIntegral,
  /// I_xy = -∫ x y dm, i.e. the tensor's off-diagonal entry itself (some CAD tools).
  kTensorEntry,
};

/// Moments and products of inertia as a mass-properties report lists them, kg m^2, in B axes.
struct InertiaMomentsAndProducts {
  double ixx = 0.0;
  double iyy = 0.0;
  double izz = 0.0;
  double ixy = 0.0;
  double ixz = 0.0;
  double iyz = 0.0;
  ProductOfInertiaSign sign = ProductOfInertiaSign::kPositiveIntegral;
};

/// Inertia tensor J (kg m^2, B axes) with H = J w: diagonal ixx, iyy, izz; off-diagonal -ixy, -ixz,
/// -iyz for kPositiveIntegral (report eq II-37), +ixy, +ixz, +iyz for kTensorEntry.
Mat3 InertiaTensorFrom(const InertiaMomentsAndProducts& report);

/// [v]x such that [v]x u = v x u.
Mat3 CrossMatrix(const Vec3& v);

/// Mass, mass-center offset and inertia of a rigid store.
///
/// Invariants (checked, std::invalid_argument otherwise): mass > 0 and finite; the inertia tensor
/// symmetric; the tensor about the mass center, J_C = J_O + m [c]x [c]x (parallel-axis theorem), has
/// positive principal moments obeying the triangle inequality (a physically realisable body). Then
/// the spatial inertia below is symmetric positive definite and its Cholesky factor is stored.
class MassProperties {
 public:
  /// @param mass_kg    store mass, kg
  /// @param p_OC_B     mass center C from the moment center O, B axes, m (report x̄, ȳ, z̄, eq II-3)
  /// @param I_O_B      inertia tensor about O, B axes, kg m^2 (entries as J above, not report signs)
  static MassProperties AboutMomentCenter(double mass_kg, const Vec3& p_OC_B, const Mat3& I_O_B);

  /// As AboutMomentCenter, with the inertia tensor given about the mass center C (B axes).
  static MassProperties AboutCenterOfMass(double mass_kg, const Vec3& p_OC_B, const Mat3& I_C_B);

  double mass() const { return mass_kg_; }
  const Vec3& p_OC_B() const { return p_OC_B_; }
  /// Inertia tensor about O, B axes, kg m^2.
  const Mat3& I_O_B() const { return I_O_B_; }
  /// Inertia tensor about C, B axes, kg m^2 (derived: J_C = J_O + m [c]x [c]x).
  const Mat3& I_C_B() const { return I_C_B_; }

  /// Spatial inertia about O in B (derived): [[m 1, -m [c]x], [m [c]x, J_O]]. Symmetric because
  /// [c]x is skew; positive definite because (1/2) u' M u is the kinetic energy
  /// (1/2) m |v_O + w x c|^2 + (1/2) w' J_C w of u = (v_O, w), equivalently because the Schur
  /// complement of the m 1 block is J_C.
  const Mat6& spatial_inertia() const { return spatial_inertia_; }
  const Eigen::LLT<Mat6>& spatial_inertia_llt() const { return spatial_inertia_llt_; }

 private:
  MassProperties(double mass_kg, const Vec3& p_OC_B, const Mat3& I_O_B);

  double mass_kg_;
  Vec3 p_OC_B_;
  Mat3 I_O_B_;
  Mat3 I_C_B_;
  Mat6 spatial_inertia_;
  Eigen::LLT<Mat6> spatial_inertia_llt_;
};

/// Resultant of the loads on the store: force and moment about the moment center O, both in B
/// (N, N m). Positive along +x, +y, +z and +p, +q, +r (report eq 65, 71).
struct BodyLoads {
  Vec3 f_B = Vec3::Zero();
  Vec3 m_O_B = Vec3::Zero();
};

inline BodyLoads operator+(const BodyLoads& a, const BodyLoads& b) {
  return {a.f_B + b.f_B, a.m_O_B + b.m_O_B};
}

/// Accelerations of the store relative to the inertial frame A.
struct RigidBodyAccelerations {
  Vec3 a_AO_B;      ///< inertial acceleration of O (d²p_AO/dt² in A), expressed in B, m/s^2
  Vec3 alpha_AB_B;  ///< angular acceleration of B in A, expressed in B (= body-frame ṗ, q̇, ṙ), rad/s^2
};

/// Solves the coupled Newton-Euler equations about O (derived; replaces report eq II-15, II-40):
///   m a_O - m [c]x alpha   = F   - m w x (w x c)
///   m [c]x a_O + J_O alpha = M_O - w x (J_O w)
/// with c = p_OC_B, w = w_AB_B, a_O the inertial acceleration of O expressed in B. The velocity of O
/// does not appear: the report's transport terms w x v_O (eq II-15) belong to the rate of change of
/// body-axis components only and cancel once a_O is the inertial acceleration.
/// @param w_AB_B  angular velocity of B in A, B axes, rad/s (report p, q, r)
/// @param loads   total loads, gravity included (see gravity.hpp), about O in B
RigidBodyAccelerations CalcRigidBodyAccelerations(const MassProperties& mass, const Vec3& w_AB_B,
                                                  const BodyLoads& loads);

/// Kinematic state of the store. q_AB is a unit quaternion with q_AB.toRotationMatrix() = R_AB
/// (rotates B-expressed vectors into A).
struct RigidBodyState {
  Vec3 p_AO_A = Vec3::Zero();  ///< moment center O from the aircraft-frame origin, A axes, m
  Vec3 v_AO_A = Vec3::Zero();  ///< velocity of O in A, A axes, m/s
  Eigen::Quaterniond q_AB = Eigen::Quaterniond::Identity();
  Vec3 w_AB_B = Vec3::Zero();  ///< angular velocity of B in A, B axes, rad/s
};

/// Time derivative of RigidBodyState. q_dot_AB holds (w, x, y, z) quaternion-coefficient rates.
struct RigidBodyStateDerivative {
  Vec3 v_AO_A;
  Vec3 a_AO_A;
  Eigen::Vector4d q_dot_AB;
  Vec3 alpha_AB_B;
};

/// Quaternion kinematics, q̇ = (1/2) q ⊗ (0, w_AB_B) (derived; body-axis rate multiplies on the
/// right). Returned as (w, x, y, z). Preserves |q| exactly in the continuous flow (q̇ ⊥ q).
Eigen::Vector4d CalcQuaternionRate(const Eigen::Quaterniond& q_AB, const Vec3& w_AB_B);

/// Full rigid-body derivative for given total loads about O (gravity included). state.q_AB must be
/// normalised (UnpackState in state_derivative.hpp normalises).
RigidBodyStateDerivative CalcRigidBodyStateDerivative(const MassProperties& mass,
                                                      const RigidBodyState& state,
                                                      const BodyLoads& loads);

}  // namespace storesep::dynamics
