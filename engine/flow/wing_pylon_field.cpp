#include "engine/flow/wing_pylon_field.hpp"

namespace storesep::flow {

WingPylonField::WingPylonField(std::shared_ptr<const WingPylonSolution> solution, double alpha_rad)
    : solution_(std::move(solution)) {
  circulation_ = solution_->Circulation(alpha_rad).array();
  // Aliasing constructor: the strips live as long as the solution that owns them.
  strips_ = std::shared_ptr<const ThicknessStrips>(solution_, &solution_->Strips());
}

WingPylonField::WingPylonField(std::shared_ptr<const ThicknessStrips> strips) : strips_(std::move(strips)) {}

void WingPylonField::AddVortexVelocity(const Vec3Batch& p_I, Vec3Batch& u_I) const {
  if (!HasVortices()) return;
  AddHorseshoeVelocity(solution_->Horseshoes(), circulation_, p_I, Symmetry::kWithRightPanelImage, u_I);
}

void WingPylonField::AddWingThicknessVelocity(const Vec3Batch& p_I, Vec3Batch& u_I) const {
  if (strips_) AddSourceStripVelocity(strips_->wing, p_I, u_I);
}

void WingPylonField::AddPylonThicknessVelocity(const Vec3Batch& p_I, Vec3Batch& u_I) const {
  if (strips_) AddSourceStripVelocity(strips_->pylon, p_I, u_I);
}

}  // namespace storesep::flow
