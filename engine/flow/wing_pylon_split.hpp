#pragma once
// Incompressible aircraft frame I (frames.md; m, velocities per unit V∞). The wing-pylon lattice
// of a WingPylonField split into its wing horseshoes and its pylon horseshoes (each with its
// right-panel images), so that a tabulated AirframeFlow can evaluate the pylons' part directly:
// a pylon's lower trailing legs run just above a store hung from it, where their 1/d field does
// not interpolate to the table's tolerance (field_table.hpp), while the wing's horseshoes are
// smooth there. The two parts sum to WingPylonField::AddVortexVelocity up to roundoff (the order
// of the sums differs).
//
// Thread safety: immutable after construction; the Add* calls are const and allocation-free.

#include <Eigen/Core>

#include "engine/common/vector_types.hpp"
#include "engine/flow/horseshoe_vortex.hpp"
#include "engine/flow/wing_pylon_field.hpp"

namespace storesep::flow {

class WingPylonSplit {
 public:
  WingPylonSplit() = default;
  /// Copies the field's horseshoes and circulations, wing elements and pylon elements apart
  /// (WingPylonLattice: the wing's come first). Empty parts when the field has no vortices.
  explicit WingPylonSplit(const WingPylonField& field);

  /// Adds u' / V of the wing horseshoes and their images.
  void AddWingVortexVelocity(const Vec3Batch& p_I, Vec3Batch& u_I) const;
  /// Adds u' / V of the pylon horseshoes and their images.
  void AddPylonVortexVelocity(const Vec3Batch& p_I, Vec3Batch& u_I) const;

  Eigen::Index WingHorseshoes() const { return wing_.horseshoes.size(); }
  Eigen::Index PylonHorseshoes() const { return pylons_.horseshoes.size(); }

 private:
  struct Part {
    HorseshoeSet horseshoes;
    Eigen::ArrayXd circulation, image_circulation;  // image_circulation empty when symmetric
  };
  void Add(const Part& part, const Vec3Batch& p_I, Vec3Batch& u_I) const;

  Part wing_, pylons_;
  bool symmetric_ = true;
};

}  // namespace storesep::flow
