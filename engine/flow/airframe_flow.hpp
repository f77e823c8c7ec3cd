#pragma once
// Field points and velocities in the aircraft frame A (ξ forward, η right, ζ down; origin at the
// fuselage nose). The AirframeFlow is the perturbation velocity the parent aircraft induces
// anywhere, with the released store removed (report section 2, "primary interference"):
// fuselage, racks and the other carried stores as point sources (report 4.1, 4.3), Beskin
// upwash for stores under the fuselage (eq 39), the wing-pylon vortex lattice (report 4.2.2) and
// the wing and pylon thickness strips (4.2.3), evaluated in the stretched space (eq 1) and mapped
// back to compressible velocities (eq 36). Sideslip and the aircraft's rotation enter the
// wing-pylon loading (wing_pylon_boundary.hpp) and sideslip the Beskin cross flow; the body
// sources and thickness strips are those of the axial onset either way (first order in the
// angles and reduced rates). For a store under the fuselage the wing (its lattice,
// its thickness and its pylons) is ignored (report 5.1); fuselage-mounted pylons keep their thickness.
//
// Thread safety: immutable after Build; Velocity() may be called concurrently from many threads,
// each with its own Workspace.

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/common/vector_types.hpp"
#include "engine/flow/body_source_fit.hpp"
#include "engine/flow/body_source_fit_cache.hpp"
#include "engine/flow/field_table.hpp"
#include "engine/flow/field_table_region.hpp"
#include "engine/flow/point_sources.hpp"
#include "engine/flow/prandtl_glauert.hpp"
#include "engine/flow/wing_pylon_field.hpp"
#include "engine/flow/wing_pylon_solution.hpp"
#include "engine/flow/wing_pylon_split.hpp"
#include "engine/geometry/airframe_description.hpp"
#include "engine/geometry/body_profile.hpp"

namespace storesep::flow {

/// The parts of the airframe field, evaluable one at a time for diagnostics.
/// kWingVortices is the whole wing-pylon lattice (wing and pylon horseshoes, both sides).
enum class FlowComponent { kFuselage, kRacks, kStores, kBeskin, kWingVortices, kWingThickness, kPylonThickness };
inline constexpr std::array kAllFlowComponents = {FlowComponent::kFuselage,      FlowComponent::kRacks,
                                                  FlowComponent::kStores,        FlowComponent::kBeskin,
                                                  FlowComponent::kWingVortices,  FlowComponent::kWingThickness,
                                                  FlowComponent::kPylonThickness};
/// "fuselage", "racks", "stores", "beskin", "wing", "wing_thickness", "pylon_thickness": the names
/// `storesep survey flow --components` takes.
const char* FlowComponentName(FlowComponent component);
std::optional<FlowComponent> FlowComponentFromName(const std::string& name);

/// How the trajectory evaluates the field (`/trajectory/field_evaluation`): the direct sums (the
/// reference), a table built with the flow (field_table.hpp), or "auto", which the sweep resolves
/// per flow into one of the two (sweep/field_evaluation_policy.hpp); Build treats kAuto as kDirect.
enum class FieldEvaluation { kDirect, kTabulated, kAuto };
/// "direct", "tabulated", "auto".
const char* FieldEvaluationName(FieldEvaluation evaluation);
std::optional<FieldEvaluation> FieldEvaluationFromName(const std::string& name);

/// What an AirframeFlow is built for (its cache key, with the airframe itself).
struct AirframeFlowOptions {
  double mach = 0.0;
  double alpha_rad = 0.0;     ///< aircraft angle of attack α_f
  /// Aircraft sideslip β (> 0: wind from the right, frames.md). Enters the wing-pylon loading
  /// (its antisymmetric part, wing_pylon_boundary.hpp) and the Beskin cross flow (eq 39).
  double sideslip_rad = 0.0;
  /// Aircraft angular velocity in A (rad/s) about p_rotation_center_A_m (m, in A): the onset
  /// normal wash -w x (r - r_c) in the wing-pylon boundary condition (pitch rate: symmetric, the
  /// lattice's C_L_q; roll and yaw rates: antisymmetric, its C_l_p). Zero: no rotation, and the
  /// centre and speed_mps are then ignored (leave them at zero so that equal flows compare equal).
  Vec3 w_aircraft_A_radps = Vec3::Zero();
  Vec3 p_rotation_center_A_m = Vec3::Zero();
  /// True airspeed V∞ (m/s): the field is per unit V∞ and the rotation enters as w / V∞. Must be
  /// > 0 when w_aircraft_A_radps is nonzero (Build throws std::invalid_argument otherwise).
  double speed_mps = 0.0;
  std::string released_store;  ///< removed from the field; empty: every carried store stays
  /// Report 5.1: for a store under the fuselage the fuselage angle of attack enters as the Beskin
  /// cross flow and the wing is ignored; for stores under the wing neither. Set from
  /// geometry::IsCarriedUnderFuselage of the released store.
  bool store_under_fuselage = false;
  SourceFitParams source_fit;  ///< placement defaults; each shape's own "sources" override them
  WingPylonOptions wing_pylon;  ///< lattice core and thickness-strip resolution
  /// How the wing and pylon strips are evaluated in this field: exact sheets near each strip,
  /// its far-field rule beyond the radius where that errs by at most the stated relative bound
  /// (source_strip_field.hpp). The wing-pylon boundary condition always uses the exact sheets.
  SourceStripFieldOptions thickness_field;
  /// Direct or tabulated, and the table's layout (left at its defaults for a direct field, so that
  /// direct flows compare as before).
  FieldEvaluation field_evaluation = FieldEvaluation::kDirect;
  FieldTableOptions field_table;
  bool operator==(const AirframeFlowOptions&) const = default;
};

/// The lattice onset of these options (w / V∞ from the rotation and the speed). Throws
/// std::invalid_argument when a rotation is given without a positive speed.
LatticeOnset LatticeOnsetOf(const AirframeFlowOptions& options);

/// Whether the flow's wing-pylon loading has an antisymmetric part (sideslip, roll or yaw rate:
/// !LatticeOnsetOf(options).IsSymmetric() without its speed check). Build solves the lattice's
/// antisymmetric part only then; a solution without it serves symmetric onsets only.
bool NeedsAntisymmetricLattice(const AirframeFlowOptions& options);

/// One fitted body and how well its sources reproduce it.
struct BodyFitSummary {
  std::string body;   ///< e.g. "fuselage", "rack TER1", "store S2"
  std::string shape;
  SourceFitReport report;
};

class AirframeFlow {
 public:
  /// Per-thread scratch space; Velocity() resizes it only when a batch grows (or, with a table,
  /// the first time a given number of points, rounded up to 8, misses the table).
  struct Workspace {
    Vec3Batch p_I;
    Eigen::ArrayXi missed;  // indices of the points the table leaves (in part) to direct evaluation
    Eigen::ArrayXd direct_weight;  // their direct evaluation's share
    struct DirectBatch {
      Vec3Batch p_A, u_A, p_I;
      Vec3Batch pylons_u_A;  // the pylons' part there (with a pylon-free table)
    };
    std::vector<DirectBatch> direct;  // by padded size / 8
    // The missed points the pylon-free table leaves (in part) to the whole direct field.
    Eigen::ArrayXi pylon_free_missed;
    Eigen::ArrayXd pylon_free_direct_weight;
    Eigen::ArrayXd pylon_free_share;  // per point of the missed batch: that weight, 0 elsewhere
    std::vector<DirectBatch> pylon_free_direct;  // by padded size / 8
  };

  /// Fits every distinct body shape once at this Mach number and places the sources of the
  /// fuselage, racks and the stores other than the released one.
  /// Throws std::invalid_argument if a referenced shape is missing or a fit is impossible.
  /// The wing-pylon lattice is solved here (its boundary condition sees every carried store,
  /// wing_pylon_solution.hpp) unless the wing is ignored (options.store_under_fuselage).
  static AirframeFlow Build(const geometry::AirframeDescription& airframe, const AirframeFlowOptions& options);
  /// The same, reusing a wing-pylon solution solved for this airframe at options.mach (one per
  /// Mach number serves every alpha and every released store). Null: solve it here (with the
  /// antisymmetric part only if NeedsAntisymmetricLattice(options)).
  /// Throws std::invalid_argument if its Mach number differs from options.mach, or if the options'
  /// onset is asymmetric and the solution has no antisymmetric part.
  /// `fits` (optional, shared by the flows of a study) supplies the body source fits, which depend
  /// on shape and Mach only; the flow is bit for bit the one built without it.
  static AirframeFlow Build(const geometry::AirframeDescription& airframe, const AirframeFlowOptions& options,
                            std::shared_ptr<const WingPylonSolution> wing_pylon, BodySourceFitCache* fits = nullptr);
  /// This flow with a table laid out by FieldTableLayoutFor(airframe, options().released_store,
  /// table) attached (Options().field_evaluation becomes kTabulated). `airframe` is the one the
  /// flow was built from. Build does this itself when options.field_evaluation is kTabulated.
  static AirframeFlow WithFieldTable(AirframeFlow flow, const geometry::AirframeDescription& airframe,
                                     const FieldTableOptions& table);

  /// Compressible perturbation velocity per unit free-stream speed at points p_A (m), in A,
  /// summed over all components present: interpolated where the flow has a table whose valid
  /// cells hold the point, direct elsewhere, blended between the two (C2, field_table.hpp). With a
  /// pylon-free table (FieldTableOptions::pylon_free_table) a point the first table leaves to
  /// direct evaluation takes that table's field without the pylons plus the pylons' horseshoes and
  /// strips evaluated directly, blended in turn into the whole direct field where it too refuses.
  /// Precondition: u_A.size() == p_A.size().
  void Velocity(const Vec3Batch& p_A, Vec3Batch& u_A, Workspace& workspace) const;
  /// The same by the direct sums always (the reference the table is checked against).
  void DirectVelocity(const Vec3Batch& p_A, Vec3Batch& u_A, Workspace& workspace) const;
  /// The table, or null for a direct flow.
  const FieldTable* Table() const { return table_.get(); }
  /// The pylon-free table, or null (no table, the option off, or no pylon in the field).
  const FieldTable* PylonFreeTable() const { return pylon_free_table_.get(); }
  /// The same for one component only.
  void ComponentVelocity(FlowComponent component, const Vec3Batch& p_A, Vec3Batch& u_A, Workspace& workspace) const;
  /// Whether a component contributes at all in this flow.
  bool Includes(FlowComponent component) const;

  const AirframeFlowOptions& Options() const { return options_; }
  const MachStretch& Stretch() const { return stretch_; }
  const std::vector<BodyFitSummary>& BodyFits() const { return fits_; }
  /// Point sources of one component, placed in the stretched frame I.
  const std::vector<PointSourceSet>& Sources(FlowComponent component) const;
  /// The wing-pylon vortices and thickness strips at this alpha (empty when absent or ignored).
  const WingPylonField& WingPylon() const { return wing_pylon_; }

 private:
  AirframeFlow(AirframeFlowOptions options) : options_(std::move(options)), stretch_(options_.mach) {}
  void AddIncompressible(FlowComponent component, const Vec3Batch& p_I, Vec3Batch& u_I) const;
  void DirectInto(const Vec3Batch& p_A, Vec3Batch& u_A, Vec3Batch& p_I) const;
  // The field without, and of, the pylons' horseshoes and thickness strips (split_).
  void WithoutPylonsInto(const Vec3Batch& p_A, Vec3Batch& u_A, Vec3Batch& p_I) const;
  void PylonsInto(const Vec3Batch& p_A, Vec3Batch& u_A, Vec3Batch& p_I) const;
  // Velocity() at the points the first table leaves to direct evaluation, gathered in `batch`.
  void MissedByPylonFreeTable(Workspace::DirectBatch& batch, Eigen::Index missed, Workspace& workspace) const;

  AirframeFlowOptions options_;
  MachStretch stretch_;
  std::vector<PointSourceSet> fuselage_, racks_, stores_;
  std::shared_ptr<const geometry::BodyProfile> beskin_fuselage_;  // set when the Beskin term applies
  std::vector<BodyFitSummary> fits_;
  WingPylonField wing_pylon_;
  std::shared_ptr<const FieldTable> table_;  // null: direct evaluation
  std::shared_ptr<const FieldTable> pylon_free_table_;
  WingPylonSplit split_;  // set with pylon_free_table_
};

}  // namespace storesep::flow
