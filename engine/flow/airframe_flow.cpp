#include "engine/flow/airframe_flow.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "engine/common/input_error.hpp"
#include "engine/flow/beskin_upwash.hpp"
#include "engine/flow/body_source_count.hpp"

namespace storesep::flow {

SourceFitParams FitParamsFor(const geometry::BodyShape& shape, SourceFitParams params) {
  params.first_source_fraction = shape.sources.first_source_s_over_length;
  params.spacing_fraction = shape.sources.spacing_over_local_radius;
  return params;
}

const char* FlowComponentName(FlowComponent component) {
  switch (component) {
    case FlowComponent::kFuselage: return "fuselage";
    case FlowComponent::kRacks: return "racks";
    case FlowComponent::kStores: return "stores";
    case FlowComponent::kBeskin: return "beskin";
    case FlowComponent::kWingVortices: return "wing";
    case FlowComponent::kWingThickness: return "wing_thickness";
    case FlowComponent::kPylonThickness: return "pylon_thickness";
  }
  return "";
}

std::optional<FlowComponent> FlowComponentFromName(const std::string& name) {
  for (FlowComponent component : kAllFlowComponents) {
    if (name == FlowComponentName(component)) return component;
  }
  return std::nullopt;
}

const char* FieldEvaluationName(FieldEvaluation evaluation) {
  switch (evaluation) {
    case FieldEvaluation::kDirect: return "direct";
    case FieldEvaluation::kTabulated: return "tabulated";
    case FieldEvaluation::kAuto: return "auto";
  }
  return "";
}

std::optional<FieldEvaluation> FieldEvaluationFromName(const std::string& name) {
  for (FieldEvaluation evaluation : {FieldEvaluation::kDirect, FieldEvaluation::kTabulated, FieldEvaluation::kAuto}) {
    if (name == FieldEvaluationName(evaluation)) return evaluation;
  }
  return std::nullopt;
}

LatticeOnset LatticeOnsetOf(const AirframeFlowOptions& options) {
  LatticeOnset onset;
  onset.alpha_rad = options.alpha_rad;
  onset.sideslip_rad = options.sideslip_rad;
  if (options.w_aircraft_A_radps != Vec3::Zero()) {
    if (!(options.speed_mps > 0.0) || !std::isfinite(options.speed_mps)) {
      throw std::invalid_argument("AirframeFlow: an aircraft rotation needs a positive finite speed_mps");
    }
    onset.w_over_v_A_pm = options.w_aircraft_A_radps / options.speed_mps;
    onset.p_rotation_center_A_m = options.p_rotation_center_A_m;
  }
  return onset;
}

bool NeedsAntisymmetricLattice(const AirframeFlowOptions& options) {
  return options.sideslip_rad != 0.0 || options.w_aircraft_A_radps.x() != 0.0 || options.w_aircraft_A_radps.z() != 0.0;
}

AirframeFlow AirframeFlow::Build(const geometry::AirframeDescription& airframe, const AirframeFlowOptions& options) {
  return Build(airframe, options, nullptr);
}

AirframeFlow AirframeFlow::Build(const geometry::AirframeDescription& airframe, const AirframeFlowOptions& options,
                                 std::shared_ptr<const WingPylonSolution> wing_pylon, BodySourceFitCache* fits) {
  if (wing_pylon && wing_pylon->Stretch().Mach() != options.mach) {
    throw std::invalid_argument("AirframeFlow: the wing-pylon solution was solved for another Mach number");
  }
  const LatticeOnset onset = LatticeOnsetOf(options);
  AirframeFlow flow(options);
  const MachStretch& stretch = flow.stretch_;

  // Source fits depend on shape and Mach only (report 6.2): one per distinct shape, from the
  // study's cache when there is one.
  std::map<std::string, std::pair<std::shared_ptr<const geometry::BodyProfile>, std::shared_ptr<const BodySourceFit>>> fitted;
  const auto fit_of = [&](const std::string& shape_name) -> const auto& {
    auto it = fitted.find(shape_name);
    if (it != fitted.end()) return it->second;
    const auto shape = airframe.shapes.find(shape_name);
    if (shape == airframe.shapes.end()) throw std::invalid_argument("AirframeFlow: no shape named \"" + shape_name + "\"");
    auto profile = std::make_shared<const geometry::BodyProfile>(shape->second.profile);
    std::shared_ptr<const BodySourceFit> fit = [&] {
      try {
        const SourceFitParams params = FitParamsFor(shape->second, options.source_fit);
        if (fits) return fits->Fit(*profile, options.mach, params);
        return std::make_shared<const BodySourceFit>(FitBodySources(*profile, options.mach, params));
      } catch (const InputError& error) {
        if (!error.pointer().empty()) throw;
        throw InputError("/shapes/" + JsonPointerToken(shape_name), error.what());
      }
    }();
    return fitted.emplace(shape_name, std::make_pair(std::move(profile), std::move(fit))).first->second;
  };
  // A body at incidence keeps the fit of its own axis stretched by 1/beta; the stretched axis
  // direction carries the incidence reduced by beta (report section 3).
  const auto place = [&](const std::string& label, const std::string& shape_name, const geometry::BodyPlacement& at,
                         std::vector<PointSourceSet>& into) {
    const auto& [profile, fit] = fit_of(shape_name);
    into.push_back(fit->Placed(stretch.ToIncompressible(at.p_A_nose_A), stretch.StretchDirection(at.AftAxis_A())));
    flow.fits_.push_back({label, shape_name, fit->Report()});
  };

  if (airframe.fuselage) {
    place("fuselage", airframe.fuselage->shape, geometry::BodyPlacement{}, flow.fuselage_);
    if (options.store_under_fuselage) flow.beskin_fuselage_ = fit_of(airframe.fuselage->shape).first;
  }
  for (const auto& rack : airframe.racks) place("rack " + rack.name, rack.shape, rack.placement, flow.racks_);
  // The released store stays in the wing-pylon boundary condition (wing_pylon_solution.hpp).
  std::vector<PointSourceSet> released;
  for (const auto& store : airframe.stores) {
    const auto type = airframe.store_types.find(store.type);
    if (type == airframe.store_types.end()) throw std::invalid_argument("AirframeFlow: no store type \"" + store.type + "\"");
    if (store.name == options.released_store) {
      const auto& [profile, fit] = fit_of(type->second.shape);
      released.push_back(fit->Placed(stretch.ToIncompressible(store.placement.p_A_nose_A),
                                    stretch.StretchDirection(store.placement.AftAxis_A())));
      continue;
    }
    place("store " + store.name, type->second.shape, store.placement, flow.stores_);
  }

  const geometry::BodyProfile* fuselage = airframe.fuselage ? fit_of(airframe.fuselage->shape).first.get() : nullptr;
  if (airframe.wing && !options.store_under_fuselage) {
    if (!wing_pylon) {
      std::vector<const PointSourceSet*> bodies;
      for (const auto* set : {&flow.fuselage_, &flow.racks_, &flow.stores_, &released}) {
        for (const PointSourceSet& body : *set) bodies.push_back(&body);
      }
      // The antisymmetric part (a second matrix as large as the first, assembled and factored)
      // only when this flow's onset has sideslip, roll or yaw rate.
      const bool antisymmetric = NeedsAntisymmetricLattice(options);
      wing_pylon = std::make_shared<const WingPylonSolution>(WingPylonSolution::Solve(
          AssembleWingPylonProblem(*airframe.wing, airframe.pylons, fuselage, bodies, options.mach, options.wing_pylon,
                                   antisymmetric),
          antisymmetric));
    }
    flow.wing_pylon_ = WingPylonField(std::move(wing_pylon), onset, options.thickness_field);
  } else {
    // Report 5.1: the wing and what hangs from it are ignored; a fuselage pylon's volume is not.
    auto strips = std::make_shared<ThicknessStrips>(
        LayOutThicknessStrips(nullptr, airframe.pylons, fuselage, stretch, options.wing_pylon.thickness));
    if (!strips->pylon.empty()) flow.wing_pylon_ = WingPylonField(std::move(strips), options.thickness_field);
  }
  if (options.field_evaluation == FieldEvaluation::kTabulated) return WithFieldTable(std::move(flow), airframe, options.field_table);
  flow.options_.field_evaluation = FieldEvaluation::kDirect;  // kAuto unresolved builds a direct flow
  return flow;
}

AirframeFlow AirframeFlow::WithFieldTable(AirframeFlow flow, const geometry::AirframeDescription& airframe,
                                          const FieldTableOptions& table) {
  flow.table_.reset();
  flow.pylon_free_table_.reset();
  flow.split_ = WingPylonSplit();
  Vec3Batch p_I;
  const AirframeFlow& direct = flow;
  flow.table_ = std::make_shared<const FieldTable>(FieldTable::Build(
      FieldTableLayoutFor(airframe, flow.options_.released_store, table),
      [&](const Vec3Batch& p_A, Vec3Batch& u_A) { direct.DirectInto(p_A, u_A, p_I); }));
  if (table.pylon_free_table) {
    flow.split_ = WingPylonSplit(flow.wing_pylon_);
    if (flow.split_.PylonHorseshoes() > 0 || flow.wing_pylon_.HasPylonThickness()) {
      flow.pylon_free_table_ = std::make_shared<const FieldTable>(FieldTable::Build(
          PylonFreeLayoutFor(airframe, flow.options_.released_store, table),
          [&](const Vec3Batch& p_A, Vec3Batch& u_A) { direct.WithoutPylonsInto(p_A, u_A, p_I); }));
    }
  }
  flow.options_.field_evaluation = FieldEvaluation::kTabulated;
  flow.options_.field_table = table;
  return flow;
}

const std::vector<PointSourceSet>& AirframeFlow::Sources(FlowComponent component) const {
  static const std::vector<PointSourceSet> kNone;
  switch (component) {
    case FlowComponent::kFuselage: return fuselage_;
    case FlowComponent::kRacks: return racks_;
    case FlowComponent::kStores: return stores_;
    case FlowComponent::kBeskin:
    case FlowComponent::kWingVortices:
    case FlowComponent::kWingThickness:
    case FlowComponent::kPylonThickness: return kNone;
  }
  return kNone;
}

bool AirframeFlow::Includes(FlowComponent component) const {
  if (component == FlowComponent::kBeskin) return beskin_fuselage_ != nullptr;
  if (component == FlowComponent::kWingVortices) return wing_pylon_.HasVortices();
  if (component == FlowComponent::kWingThickness) return wing_pylon_.HasWingThickness();
  if (component == FlowComponent::kPylonThickness) return wing_pylon_.HasPylonThickness();
  return !Sources(component).empty();
}

void AirframeFlow::AddIncompressible(FlowComponent component, const Vec3Batch& p_I, Vec3Batch& u_I) const {
  if (component == FlowComponent::kBeskin) {
    if (beskin_fuselage_) AddBeskinUpwash(*beskin_fuselage_, stretch_, options_.alpha_rad, options_.sideslip_rad, p_I, u_I);
    return;
  }
  if (component == FlowComponent::kWingVortices) return wing_pylon_.AddVortexVelocity(p_I, u_I);
  if (component == FlowComponent::kWingThickness) return wing_pylon_.AddWingThicknessVelocity(p_I, u_I);
  if (component == FlowComponent::kPylonThickness) return wing_pylon_.AddPylonThicknessVelocity(p_I, u_I);
  for (const PointSourceSet& body : Sources(component)) body.AddInducedVelocity(p_I, u_I);
}

namespace {

// u_A = the compressible perturbation of what `add_incompressible(p_I, u_I)` sums in I: every part
// is summed in I before the single back-transform (report 5.1, eq 36).
template <typename AddIncompressible>
void SumInIncompressibleFrame(const MachStretch& stretch, const Vec3Batch& p_A, Vec3Batch& u_A, Vec3Batch& p_I,
                              const AddIncompressible& add_incompressible) {
  stretch.ToIncompressible(p_A, p_I);
  u_A.x.setZero();
  u_A.y.setZero();
  u_A.z.setZero();
  add_incompressible(p_I, u_A);
  stretch.PerturbationToCompressibleInPlace(u_A);
}

// The workspace batch for `count` points, padded to a multiple of 8 so that a batch of that size
// is reused from evaluation to evaluation, not reallocated.
AirframeFlow::Workspace::DirectBatch& PaddedDirectBatch(std::vector<AirframeFlow::Workspace::DirectBatch>& batches,
                                                        Eigen::Index count) {
  const Eigen::Index padded = (count + 7) / 8 * 8;
  const auto slot = static_cast<std::size_t>(padded / 8);
  if (batches.size() <= slot) batches.resize(slot + 1);
  AirframeFlow::Workspace::DirectBatch& batch = batches[slot];
  if (batch.p_A.size() != padded) {
    batch.p_A = Vec3Batch(padded);
    batch.u_A = Vec3Batch(padded);
  }
  return batch;
}

}  // namespace

void AirframeFlow::DirectInto(const Vec3Batch& p_A, Vec3Batch& u_A, Vec3Batch& p_I) const {
  SumInIncompressibleFrame(stretch_, p_A, u_A, p_I, [this](const Vec3Batch& p, Vec3Batch& u) {
    for (FlowComponent component : kAllFlowComponents) AddIncompressible(component, p, u);
  });
}

void AirframeFlow::WithoutPylonsInto(const Vec3Batch& p_A, Vec3Batch& u_A, Vec3Batch& p_I) const {
  SumInIncompressibleFrame(stretch_, p_A, u_A, p_I, [this](const Vec3Batch& p, Vec3Batch& u) {
    for (FlowComponent component : kAllFlowComponents) {
      if (component == FlowComponent::kPylonThickness) continue;
      if (component == FlowComponent::kWingVortices) {
        split_.AddWingVortexVelocity(p, u);
      } else {
        AddIncompressible(component, p, u);
      }
    }
  });
}

void AirframeFlow::PylonsInto(const Vec3Batch& p_A, Vec3Batch& u_A, Vec3Batch& p_I) const {
  SumInIncompressibleFrame(stretch_, p_A, u_A, p_I, [this](const Vec3Batch& p, Vec3Batch& u) {
    split_.AddPylonVortexVelocity(p, u);
    wing_pylon_.AddPylonThicknessVelocity(p, u);
  });
}

void AirframeFlow::MissedByPylonFreeTable(Workspace::DirectBatch& batch, Eigen::Index missed, Workspace& workspace) const {
  const Eigen::Index padded = batch.p_A.size();
  if (workspace.pylon_free_missed.size() < padded) {
    workspace.pylon_free_missed.resize(padded);
    workspace.pylon_free_direct_weight.resize(padded);
  }
  if (workspace.pylon_free_share.size() != padded) workspace.pylon_free_share.resize(padded);
  if (batch.pylons_u_A.size() != padded) batch.pylons_u_A = Vec3Batch(padded);
  // u = T'(p) + (1 - r') u_pylons(p) + r' u_direct(p): the pylon-free table's part T' (its weight
  // included) and the share r' it leaves, which goes to the whole direct field.
  const Eigen::Index left =
      pylon_free_table_->Interpolate(batch.p_A, batch.u_A, workspace.pylon_free_missed, workspace.pylon_free_direct_weight);
  PylonsInto(batch.p_A, batch.pylons_u_A, batch.p_I);
  workspace.pylon_free_share.setZero();
  Eigen::Index real = 0;  // the padding copies need no direct evaluation
  for (Eigen::Index k = 0; k < left; ++k) {
    const Eigen::Index i = workspace.pylon_free_missed(k);
    if (i >= missed) continue;
    workspace.pylon_free_share(i) = workspace.pylon_free_direct_weight(k);
    workspace.pylon_free_missed(real++) = static_cast<int>(i);
  }
  const Eigen::ArrayXd& share = workspace.pylon_free_share;
  batch.u_A.x += (1.0 - share) * batch.pylons_u_A.x;
  batch.u_A.y += (1.0 - share) * batch.pylons_u_A.y;
  batch.u_A.z += (1.0 - share) * batch.pylons_u_A.z;
  if (real == 0) return;
  Workspace::DirectBatch& full = PaddedDirectBatch(workspace.pylon_free_direct, real);
  for (Eigen::Index k = 0; k < full.p_A.size(); ++k) full.p_A.Set(k, batch.p_A(workspace.pylon_free_missed(k < real ? k : 0)));
  DirectInto(full.p_A, full.u_A, full.p_I);
  for (Eigen::Index k = 0; k < real; ++k) {
    const Eigen::Index i = workspace.pylon_free_missed(k);
    batch.u_A.Set(i, batch.u_A(i) + share(i) * full.u_A(k));
  }
}

void AirframeFlow::DirectVelocity(const Vec3Batch& p_A, Vec3Batch& u_A, Workspace& workspace) const {
  DirectInto(p_A, u_A, workspace.p_I);
}

void AirframeFlow::Velocity(const Vec3Batch& p_A, Vec3Batch& u_A, Workspace& workspace) const {
  if (!table_) return DirectInto(p_A, u_A, workspace.p_I);
  if (workspace.missed.size() < p_A.size()) {
    workspace.missed.resize(p_A.size());
    workspace.direct_weight.resize(p_A.size());
  }
  const Eigen::Index missed = table_->Interpolate(p_A, u_A, workspace.missed, workspace.direct_weight);
  if (missed == 0) return;
  // The points the table leaves out go through the direct sums as one batch (padded with copies
  // of the first).
  Workspace::DirectBatch& batch = PaddedDirectBatch(workspace.direct, missed);
  for (Eigen::Index k = 0; k < batch.p_A.size(); ++k) batch.p_A.Set(k, p_A(workspace.missed(k < missed ? k : 0)));
  if (pylon_free_table_) {
    MissedByPylonFreeTable(batch, missed, workspace);
  } else {
    DirectInto(batch.p_A, batch.u_A, batch.p_I);
  }
  // Where no grid reaches, the table's part is exactly 0 and the share exactly 1: the direct value.
  for (Eigen::Index k = 0; k < missed; ++k) {
    const Eigen::Index i = workspace.missed(k);
    u_A.Set(i, u_A(i) + workspace.direct_weight(k) * batch.u_A(k));
  }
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
