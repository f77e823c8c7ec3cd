#pragma once
// Body loads of one store type by the method its configuration selects (`"body_loads":
// "slender" | "source_doublet"`, geometry::StoreType::body_loads): slender-body theory (report
// 5.2, eq 42-55) or the source-doublet refinement of App. III (SourceDoubletBody). Results are
// in the store loads frame S (x_s aft from the nose, y_s right, z_s up) either way.
//
// Thread safety: immutable after construction; each thread passes its own workspace.

#include <optional>

#include <Eigen/Core>

#include "engine/geometry/body_profile.hpp"
#include "engine/geometry/store_description.hpp"
#include "engine/loads/body_loads.hpp"
#include "engine/loads/body_stations.hpp"
#include "engine/loads/load_coefficients.hpp"
#include "engine/loads/source_doublet_body.hpp"

namespace storesep::loads {

class SelectedBodyLoads {
 public:
  /// Builds the source-doublet model once when `method` asks for it (the costly part).
  SelectedBodyLoads(geometry::BodyLoadsMethod method, const geometry::BodyProfile& body, BodyStations stations,
                    const SourceDoubletParams& params = {});

  geometry::BodyLoadsMethod Method() const { return method_; }
  const BodyStations& Stations() const { return stations_; }
  /// The source-doublet model, or nullptr for slender-body loads.
  const SourceDoubletBody* SourceDoublet() const { return source_doublet_ ? &*source_doublet_ : nullptr; }
  SourceDoubletWorkspace MakeWorkspace() const;

  /// Body loads for velocities per unit V_inf,s at Stations(); u_star (U_s*) may be empty
  /// (source-doublet only; then sqrt(1 - V^2 - W^2)).
  BodyLoadBreakdown Compute(const AxialVelocities& velocities, const Eigen::ArrayXd& u_star,
                            const ReferenceGeometry& reference, double crossflow_drag_coefficient,
                            SourceDoubletWorkspace& workspace) const;

 private:
  geometry::BodyLoadsMethod method_;
  BodyStations stations_;
  std::optional<SourceDoubletBody> source_doublet_;
};

}  // namespace storesep::loads
