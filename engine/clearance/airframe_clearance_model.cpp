#include "engine/clearance/airframe_clearance_model.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

#include "engine/clearance/body_of_revolution_surface.hpp"
#include "engine/clearance/lifting_surface_mesh.hpp"
#include "engine/geometry/wing_geometry.hpp"

namespace storesep::clearance {
namespace {

const geometry::BodyProfileSpec& ShapeOf(const geometry::AirframeDescription& airframe, const std::string& shape) {
  const auto it = airframe.shapes.find(shape);
  if (it == airframe.shapes.end()) throw std::invalid_argument("clearance: unknown shape \"" + shape + "\"");
  return it->second.profile;
}

/// A thin trapezoidal plate (a fin of a carried store) as a closed box-like mesh in A.
TriangleMesh FinPlateMesh(const StoreSurface& store, const FinPlate& fin, const Mat3& R_AB, const Vec3& p_AO_A) {
  const Vec3 normal_B = Vec3::UnitX().cross(fin.span_direction_B);
  const double half = std::max(fin.half_thickness_m, 1e-6);  // a closed solid needs some thickness
  std::vector<std::vector<Vec3>> loops;
  for (double v : {0.0, 1.0}) {
    std::vector<Vec3> loop;
    for (double u : {0.0, 1.0}) loop.push_back(p_AO_A + R_AB * (store.FinPoint_B(fin, u, v) + half * normal_B));
    for (double u : {1.0, 0.0}) loop.push_back(p_AO_A + R_AB * (store.FinPoint_B(fin, u, v) - half * normal_B));
    loops.push_back(loop);
  }
  return LoftClosedSections(loops);
}

}  // namespace

const char* ComponentKindName(ComponentKind kind) {
  switch (kind) {
    case ComponentKind::kFuselage: return "fuselage";
    case ComponentKind::kWing: return "wing";
    case ComponentKind::kPylon: return "pylon";
    case ComponentKind::kRack: return "rack";
    case ComponentKind::kStore: return "store";
    case ComponentKind::kFin: return "fin";
  }
  return "unknown";
}

AirframeClearanceModel::AirframeClearanceModel(const geometry::AirframeDescription& airframe,
                                               const std::string& released_store, const ClearanceModelOptions& options) {
  const geometry::StoreInstance* released = airframe.FindStore(released_store);
  if (!released) throw std::invalid_argument("clearance: released store \"" + released_store + "\" is not in /stores");
  const auto store_type = [&](const geometry::StoreInstance& store) -> const geometry::StoreType& {
    const auto it = airframe.store_types.find(store.type);
    if (it == airframe.store_types.end()) throw std::invalid_argument("clearance: unknown store type \"" + store.type + "\"");
    return it->second;
  };
  const geometry::StoreType& released_type = store_type(*released);
  store_ = std::make_unique<const StoreSurface>(ShapeOf(airframe, released_type.shape),
                                                released_type.mass.moment_center_aft_of_nose_m, released_type.empennage,
                                                options.fin_thickness_m);
  const auto add = [&](std::string name, ComponentKind kind, std::string owner, std::unique_ptr<const ClearanceSurface> s) {
    components_.push_back({std::move(name), kind, std::move(owner), std::move(s)});
  };

  const geometry::BodyProfileSpec* fuselage_profile = nullptr;
  if (airframe.fuselage) {
    fuselage_profile = &ShapeOf(airframe, airframe.fuselage->shape);
    add("fuselage", ComponentKind::kFuselage, "fuselage",
        std::make_unique<BodyOfRevolutionSurface>(*fuselage_profile, Vec3::Zero(), -Vec3::UnitX()));
  }
  if (airframe.wing) {
    std::vector<double> pylon_y;
    for (const auto& pylon : airframe.pylons) {
      if (pylon.mount == geometry::PylonMount::kWing) pylon_y.push_back(pylon.y_m);
    }
    add("wing", ComponentKind::kWing, "wing",
        std::make_unique<TriangleMeshSurface>(MakeWingMesh(*airframe.wing, pylon_y)));
  }
  for (const auto& pylon : airframe.pylons) {
    double fuselage_radius = 0.0;
    if (pylon.mount == geometry::PylonMount::kFuselage) {
      if (!fuselage_profile) throw std::invalid_argument("clearance: fuselage pylon \"" + pylon.name + "\" without a fuselage");
      fuselage_radius = geometry::BodyProfile(*fuselage_profile).Radius(-pylon.center_xi_m);
    } else if (!airframe.wing) {
      throw std::invalid_argument("clearance: wing pylon \"" + pylon.name + "\" without a wing");
    }
    const geometry::PylonOutline outline =
        geometry::MakePylonOutline(pylon, airframe.wing ? &*airframe.wing : nullptr, fuselage_radius);
    add(pylon.name, ComponentKind::kPylon, pylon.name,
        std::make_unique<TriangleMeshSurface>(MakePylonMesh(outline, pylon.thickness, false)));
    if (pylon.mount == geometry::PylonMount::kWing) {
      add(pylon.name + "_image", ComponentKind::kPylon, pylon.name,
          std::make_unique<TriangleMeshSurface>(MakePylonMesh(outline, pylon.thickness, true)));
    }
  }
  for (const auto& rack : airframe.racks) {
    add(rack.name, ComponentKind::kRack, rack.name,
        std::make_unique<BodyOfRevolutionSurface>(ShapeOf(airframe, rack.shape), rack.placement));
  }
  for (const auto& store : airframe.stores) {
    if (store.name == released_store) continue;
    const geometry::StoreType& type = store_type(store);
    add(store.name, ComponentKind::kStore, store.name,
        std::make_unique<BodyOfRevolutionSurface>(ShapeOf(airframe, type.shape), store.placement));
    if (type.empennage) {
      // The carried store at rest: the same body-frame fin layout, posed at its carriage attitude.
      const StoreSurface carried(ShapeOf(airframe, type.shape), type.mass.moment_center_aft_of_nose_m, type.empennage,
                                 options.fin_thickness_m);
      // Yaw, pitch, roll sequence of report eq 28 (engine/common/frames.md).
      const Mat3 R_AB = (Eigen::AngleAxisd(store.placement.yaw_rad, Vec3::UnitZ()) *
                         Eigen::AngleAxisd(store.placement.incidence_rad, Vec3::UnitY()) *
                         Eigen::AngleAxisd(store.roll_rad, Vec3::UnitX()))
                            .toRotationMatrix();
      const Vec3 p_AO_A = store.placement.AxisPoint_A(type.mass.moment_center_aft_of_nose_m);
      for (std::size_t k = 0; k < carried.Fins().size(); ++k) {
        add(store.name + "_fin" + std::to_string(k + 1), ComponentKind::kFin, store.name,
            std::make_unique<TriangleMeshSurface>(FinPlateMesh(carried, carried.Fins()[k], R_AB, p_AO_A)));
      }
    }
  }

  if (!released->carried_on.empty()) {
    for (std::size_t i = 0; i < components_.size(); ++i) {
      if (components_[i].name == released->carried_on) carrying_.push_back(i);
    }
    if (const geometry::RackDescription* rack = airframe.FindRack(released->carried_on)) {
      const std::size_t pylon = Find(rack->pylon);
      if (pylon < components_.size()) carrying_.push_back(pylon);
    }
  }
}

std::size_t AirframeClearanceModel::Find(const std::string& name) const {
  for (std::size_t i = 0; i < components_.size(); ++i) {
    if (components_[i].name == name) return i;
  }
  return components_.size();
}

}  // namespace storesep::clearance
