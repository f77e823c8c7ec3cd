#include "engine/flow/wing_pylon_split.hpp"

#include <span>

namespace storesep::flow {

WingPylonSplit::WingPylonSplit(const WingPylonField& field) : symmetric_(field.IsSymmetric()) {
  if (!field.HasVortices()) return;
  const WingPylonLattice& lattice = field.Solution()->Lattice();
  const std::span<const Horseshoe> all(lattice.horseshoes);
  const Eigen::Index wing_count = lattice.WingElementCount();
  const Eigen::Index pylon_count = lattice.size() - wing_count;
  const auto fill = [&](Part& part, Eigen::Index first, Eigen::Index count) {
    part.horseshoes = HorseshoeSet(all.subspan(static_cast<std::size_t>(first), static_cast<std::size_t>(count)));
    part.circulation = field.Circulation().segment(first, count);
    if (!symmetric_) part.image_circulation = field.ImageCirculation().segment(first, count);
  };
  fill(wing_, 0, wing_count);
  fill(pylons_, wing_count, pylon_count);
}

void WingPylonSplit::Add(const Part& part, const Vec3Batch& p_I, Vec3Batch& u_I) const {
  if (part.horseshoes.size() == 0) return;
  if (symmetric_) {
    AddHorseshoeVelocity(part.horseshoes, part.circulation, p_I, Symmetry::kWithRightPanelImage, u_I);
  } else {
    AddHorseshoeVelocity(part.horseshoes, part.circulation, part.image_circulation, p_I, u_I);
  }
}

void WingPylonSplit::AddWingVortexVelocity(const Vec3Batch& p_I, Vec3Batch& u_I) const { Add(wing_, p_I, u_I); }

void WingPylonSplit::AddPylonVortexVelocity(const Vec3Batch& p_I, Vec3Batch& u_I) const { Add(pylons_, p_I, u_I); }

}  // namespace storesep::flow
