#include "engine/flow/airframe_flow.hpp"

#include <map>
#include <stdexcept>

#include "engine/flow/beskin_upwash.hpp"

namespace storesep::flow {
namespace {

/// The fit options of one shape: the engine defaults overridden by the shape's "sources".
SourceFitParams FitParamsFor(const geometry::BodyShape& shape, SourceFitParams params) {
  params.first_source_fraction = shape.sources.first_source_s_over_length;
  params.spacing_fraction = shape.sources.spacing_over_local_radius;
  return params;
}

}  // namespace

const char* FlowComponentName(FlowComponent component) {
  switch (component) {
    case FlowComponent::kFuselage: return "fuselage";
    case FlowComponent::kRacks: return "racks";
    case FlowComponent::kStores: return "stores";
    case FlowComponent::kBeskin: return "beskin";
  }
  return "";
}

std::optional<FlowComponent> FlowComponentFromName(const std::string& name) {
  for (FlowComponent component : kAllFlowComponents) {
    if (name == FlowComponentName(component)) return component;
  }
  return std::nullopt;
}

AirframeFlow AirframeFlow::Build(const geometry::AirframeDescription& airframe, const AirframeFlowOptions& options) {
  AirframeFlow flow(options);
  const MachStretch& stretch = flow.stretch_;

  // Source fits depend on shape and Mach only (report 6.2): one per distinct shape.
  std::map<std::string, std::pair<std::shared_ptr<const geometry::BodyProfile>, BodySourceFit>> fitted;
  const auto fit_of = [&](const std::string& shape_name) -> const auto& {
    auto it = fitted.find(shape_name);
    if (it != fitted.end()) return it->second;
    const auto shape = airframe.shapes.find(shape_name);
    if (shape == airframe.shapes.end()) throw std::invalid_argument("AirframeFlow: no shape named \"" + shape_name + "\"");
    auto profile = std::make_shared<const geometry::BodyProfile>(shape->second.profile);
    BodySourceFit fit = FitBodySources(*profile, options.mach, FitParamsFor(shape->second, options.source_fit));
    return fitted.emplace(shape_name, std::make_pair(std::move(profile), std::move(fit))).first->second;
  };
  // A body at incidence keeps the fit of its own axis stretched by 1/beta; the stretched axis
  // direction carries the incidence reduced by beta (report section 3).
  const auto place = [&](const std::string& label, const std::string& shape_name, const geometry::BodyPlacement& at,
                         std::vector<PointSourceSet>& into) {
    const auto& [profile, fit] = fit_of(shape_name);
    into.push_back(fit.Placed(stretch.ToIncompressible(at.p_A_nose_A), stretch.StretchDirection(at.AftAxis_A())));
    flow.fits_.push_back({label, shape_name, fit.Report()});
  };

  if (airframe.fuselage) {
    place("fuselage", airframe.fuselage->shape, geometry::BodyPlacement{}, flow.fuselage_);
    if (options.store_under_fuselage) flow.beskin_fuselage_ = fit_of(airframe.fuselage->shape).first;
  }
  for (const auto& rack : airframe.racks) place("rack " + rack.name, rack.shape, rack.placement, flow.racks_);
  for (const auto& store : airframe.stores) {
    if (store.name == options.released_store) continue;
    const auto type = airframe.store_types.find(store.type);
    if (type == airframe.store_types.end()) throw std::invalid_argument("AirframeFlow: no store type \"" + store.type + "\"");
    place("store " + store.name, type->second.shape, store.placement, flow.stores_);
  }
  return flow;
}

const std::vector<PointSourceSet>& AirframeFlow::Sources(FlowComponent component) const {
  static const std::vector<PointSourceSet> kNone;
  switch (component) {
    case FlowComponent::kFuselage: return fuselage_;
    case FlowComponent::kRacks: return racks_;
    case FlowComponent::kStores: return stores_;
    case FlowComponent::kBeskin: return kNone;
  }
  return kNone;
}

bool AirframeFlow::Includes(FlowComponent component) const {
  if (component == FlowComponent::kBeskin) return beskin_fuselage_ != nullptr;
  return !Sources(component).empty();
}

void AirframeFlow::AddIncompressible(FlowComponent component, const Vec3Batch& p_I, Vec3Batch& u_I) const {
  if (component == FlowComponent::kBeskin) {
    if (beskin_fuselage_) AddBeskinUpwash(*beskin_fuselage_, stretch_, options_.alpha_rad, p_I, u_I);
    return;
  }
  for (const PointSourceSet& body : Sources(component)) body.AddInducedVelocity(p_I, u_I);
}

void AirframeFlow::Velocity(const Vec3Batch& p_A, Vec3Batch& u_A, Workspace& workspace) const {
  stretch_.ToIncompressible(p_A, workspace.p_I);
  u_A.x.setZero();
  u_A.y.setZero();
  u_A.z.setZero();
  // Every component is summed in I before the single back-transform (report 5.1, eq 36).
  for (FlowComponent component : kAllFlowComponents) AddIncompressible(component, workspace.p_I, u_A);
  stretch_.PerturbationToCompressibleInPlace(u_A);
}

void AirframeFlow::ComponentVelocity(FlowComponent component, const Vec3Batch& p_A, Vec3Batch& u_A,
                                     Workspace& workspace) const {
  stretch_.ToIncompressible(p_A, workspace.p_I);
  u_A.x.setZero();
  u_A.y.setZero();
  u_A.z.setZero();
  AddIncompressible(component, workspace.p_I, u_A);
  stretch_.PerturbationToCompressibleInPlace(u_A);
}

}  // namespace storesep::flow
