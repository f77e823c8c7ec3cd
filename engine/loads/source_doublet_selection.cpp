#include "engine/loads/source_doublet_selection.hpp"

#include <utility>

namespace storesep::loads {

SelectedBodyLoads::SelectedBodyLoads(geometry::BodyLoadsMethod method, const geometry::BodyProfile& body,
                                     BodyStations stations, const SourceDoubletParams& params)
    : method_(method), stations_(std::move(stations)) {
  if (method_ == geometry::BodyLoadsMethod::kSourceDoublet) source_doublet_.emplace(body, stations_, params);
}

SourceDoubletWorkspace SelectedBodyLoads::MakeWorkspace() const {
  return source_doublet_ ? source_doublet_->MakeWorkspace() : SourceDoubletWorkspace{};
}

BodyLoadBreakdown SelectedBodyLoads::Compute(const AxialVelocities& velocities, const Eigen::ArrayXd& u_star,
                                             const ReferenceGeometry& reference, double crossflow_drag_coefficient,
                                             SourceDoubletWorkspace& workspace) const {
  if (source_doublet_) {
    return source_doublet_->ComputeLoads(velocities, u_star, reference, crossflow_drag_coefficient, workspace);
  }
  return ComputeBodyLoads(stations_, velocities, reference, crossflow_drag_coefficient);
}

}  // namespace storesep::loads
