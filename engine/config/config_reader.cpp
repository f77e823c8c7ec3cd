#include "engine/config/config_reader.hpp"

#include <cmath>

#include "engine/config/clearance_reader.hpp"
#include "engine/config/config_document.hpp"
#include "engine/config/config_checks.hpp"
#include "engine/config/json_file.hpp"
#include "engine/config/json_reader.hpp"
#include "engine/config/plausibility_bounds.hpp"

namespace storesep::config {
namespace {

using geometry::BodyShape;
using geometry::ProfileSegment;
using R = NumberRule;
using D = Dimension;
namespace P = plausible;

// Reading goes on after an error so that all of a file's problems are reported; values that
// failed their rule come back as defaults and the semantic checks skip what depends on them.

FlightCondition ReadFlight(ObjectReader in) {
  FlightCondition flight;
  flight.mach = in.Number("mach", R::HalfOpen(0.0, 1.0));
  flight.altitude_m = in.Number("altitude", R::NonNegative(), D::kLength);
  flight.alpha_rad = in.Number("alpha_deg", R::Closed(-90.0, 90.0), D::kAngleDeg);
  flight.flight_path_rad = in.NumberOr("flight_path_deg", 0.0, R::Closed(-90.0, 90.0), D::kAngleDeg);
  flight.sideslip_rad = in.NumberOr("sideslip_deg", 0.0, R::Closed(-P::kMaxSideslipDeg, P::kMaxSideslipDeg), D::kAngleDeg);
  flight.density_kgpm3 = in.OptionalNumber("density", P::PositiveUpTo(P::kMaxDensity), D::kDensity);
  flight.velocity_mps = in.OptionalNumber("velocity", P::PositiveUpTo(P::kMaxFlightSpeed), D::kVelocity);
  flight.above_critical = in.ChoiceOr("above_critical", AboveCritical::kWarn,
                                      {{"warn", AboveCritical::kWarn}, {"refuse", AboveCritical::kRefuse}});
  flight.load_factor =
      in.OptionalNumber("load_factor", R::Closed(-P::kMaxLoadFactor, P::kMaxLoadFactor));
  const R rate = R::Closed(-P::kMaxAircraftRate_deg_s, P::kMaxAircraftRate_deg_s);
  flight.pitch_rate_radps = in.OptionalNumber("pitch_rate_deg_s", rate, D::kAngleDeg);
  flight.roll_rate_radps = in.OptionalNumber("roll_rate_deg_s", rate, D::kAngleDeg);
  if (std::optional<ObjectReader> center = in.OptionalObject("rotation_center")) {
    flight.rotation_center_A_m = Vec3(center->Number("xi", P::Coordinate(), D::kLength),
                                      center->NumberOr("eta", 0.0, P::Coordinate(), D::kLength),
                                      center->NumberOr("zeta", 0.0, P::Coordinate(), D::kLength));
  }
  // The rates turn A about the rotation center, which has no default: a rate given non-zero, or
  // the pull-up rate that a load factor other than cos γ implies, needs it.
  const bool pitch_given_nonzero = flight.pitch_rate_radps && *flight.pitch_rate_radps != 0.0;
  const bool roll_given_nonzero = flight.roll_rate_radps && *flight.roll_rate_radps != 0.0;
  const bool pitch_implied = !flight.pitch_rate_radps && flight.load_factor &&
                             *flight.load_factor != std::cos(flight.flight_path_rad);
  if (!flight.rotation_center_A_m && (pitch_given_nonzero || roll_given_nonzero || pitch_implied)) {
    in.Fail("rotation_center",
            pitch_implied && !pitch_given_nonzero && !roll_given_nonzero
                ? "required: load_factor differs from cos(flight_path_deg), so the aircraft pitches at the "
                  "steady pull-up rate g (n - cos gamma) / V about it (or give pitch_rate_deg_s: 0)"
                : "required when pitch_rate_deg_s or roll_rate_deg_s is non-zero (the aircraft CG, "
                  "{\"xi\", \"eta\", \"zeta\"} in the aircraft frame)");
  }
  return flight;
}

geometry::SourcePlacement ReadSourcePlacement(std::optional<ObjectReader> in) {
  geometry::SourcePlacement placement;
  if (!in) return placement;
  placement.first_source_s_over_length =
      in->NumberOr("first_source_s_over_length", placement.first_source_s_over_length, R{0.0, {}, 0.5, {}});
  placement.spacing_over_local_radius =
      in->NumberOr("spacing_over_local_radius", placement.spacing_over_local_radius, R{0.0, {}, {}, 10.0});
  return placement;
}

ProfileSegment ReadSegment(ObjectReader in) {
  ProfileSegment seg;
  seg.shape = in.Choice<ProfileSegment::Shape>("shape", {{"polynomial", ProfileSegment::Shape::kPolynomial},
                                                         {"conical", ProfileSegment::Shape::kConical},
                                                         {"parabolic", ProfileSegment::Shape::kParabolic},
                                                         {"tangent_ogive", ProfileSegment::Shape::kTangentOgive}});
  seg.length_m = in.Number("length", P::PositiveLength(), D::kLength);
  if (seg.shape == ProfileSegment::Shape::kPolynomial) {
    const std::vector<double> c = in.NumberList("coefficients", R::Any(), D::kNone, 1);
    // Coefficient i multiplies t^i, so it carries length^(1-i).
    for (std::size_t i = 0; i < c.size(); ++i) {
      seg.coefficients.push_back(c[i] * std::pow(in.ToSI().length, 1.0 - static_cast<double>(i)));
    }
  } else {
    seg.radius_start_m = in.Number("radius_start", P::NonNegativeLength(), D::kLength);
    seg.radius_end_m = in.Number("radius_end", P::NonNegativeLength(), D::kLength);
  }
  return seg;
}

BodyShape ReadShape(const std::string& name, ObjectReader in) {
  BodyShape shape;
  shape.name = name;
  shape.profile.base = in.Choice<geometry::BaseKind>("base", {{"closed", geometry::BaseKind::kClosed},
                                                              {"open", geometry::BaseKind::kOpen}});
  const bool has_segments = in.Has("segments");
  const bool has_table = in.Has("table");
  if (has_segments == has_table) {
    in.FailHere("must give exactly one of \"segments\" or \"table\"");
  }
  if (auto segments = in.OptionalArray("segments", 1, 100)) {
    for (std::size_t i = 0; i < segments->Size(); ++i) shape.profile.segments.push_back(ReadSegment(segments->ObjectAt(i)));
  }
  if (auto table = in.OptionalObject("table")) {
    shape.profile.table_s_m = table->NumberList("s", P::NonNegativeLength(), D::kLength, 2);
    shape.profile.table_r_m = table->NumberList("r", P::NonNegativeLength(), D::kLength, 2);
  }
  shape.sources = ReadSourcePlacement(in.OptionalObject("sources"));
  return shape;
}

geometry::ThicknessDistribution ReadThickness(ObjectReader in) {
  geometry::ThicknessDistribution thickness;
  const bool has_formula = in.Has("naca4_t_over_c");
  const bool has_table = in.Has("x_over_c") || in.Has("t_over_c");
  if (has_formula == has_table) in.FailHere("must give either \"naca4_t_over_c\" or the table \"x_over_c\" and \"t_over_c\"");
  thickness.naca4_thickness_ratio = in.OptionalNumber("naca4_t_over_c", R{0.0, {}, {}, 0.5});
  if (has_table) {
    thickness.x_over_c = in.NumberList("x_over_c", R::Closed(0.0, 1.0), D::kNone, 2);
    thickness.t_over_c = in.NumberList("t_over_c", R::Closed(0.0, 0.5), D::kNone, 2);
  }
  return thickness;
}

geometry::LatticeCounts ReadLattice(std::optional<ObjectReader> in, geometry::LatticeCounts counts) {
  if (!in) return counts;
  counts.chordwise = in->IntegerOr("chordwise", counts.chordwise, 1, 100);
  counts.spanwise = in->IntegerOr("spanwise", counts.spanwise, 1, 400);
  counts.spacing = in->ChoiceOr("spanwise_spacing", counts.spacing,
                                {{"uniform", geometry::SpanwiseSpacing::kUniform},
                                 {"cosine", geometry::SpanwiseSpacing::kCosine},
                                 {"full_cosine", geometry::SpanwiseSpacing::kFullCosine}});
  return counts;
}

geometry::WingDescription ReadWing(ObjectReader in) {
  geometry::WingDescription wing;
  {
    ObjectReader root = in.Object("root_leading_edge");
    wing.root_leading_edge_xi_m = root.Number("xi", P::Coordinate(), D::kLength);
    wing.root_leading_edge_zeta_m = root.NumberOr("zeta", 0.0, P::Coordinate(), D::kLength);
  }
  wing.incidence_rad = in.NumberOr("incidence_deg", 0.0, R::Closed(-20.0, 20.0), D::kAngleDeg);
  // Report 4.2.1: up to thirty straight leading- and trailing-edge segments.
  ArrayReader stations = in.Array("stations", 2, 31);
  for (std::size_t i = 0; i < stations.Size(); ++i) {
    ObjectReader st = stations.ObjectAt(i);
    geometry::WingStation station;
    station.y_m = st.Number("y", P::NonNegativeLength(), D::kLength);
    station.leading_edge_aft_m = st.Number("leading_edge_aft", P::SignedLength(), D::kLength);
    station.chord_m = st.Number("chord", P::PositiveLength(), D::kLength);
    station.twist_rad = st.NumberOr("twist_deg", 0.0, R::Closed(-20.0, 20.0), D::kAngleDeg);
    if (i == 0 && st.Has("y") && station.y_m != 0.0) st.Fail("y", "the first station must be the root, y = 0");
    if (i > 0 && st.Has("y") && !(station.y_m > wing.stations.back().y_m)) {
      st.Fail("y", "must be greater than the previous station's y");
    }
    wing.stations.push_back(station);
  }
  if (in.Has("dihedral_deg")) {
    wing.dihedral_rad = in.NumberList("dihedral_deg", R::Closed(-60.0, 60.0), D::kAngleDeg);
    if (stations.Size() >= 2 && wing.dihedral_rad.size() != stations.Size() - 1) {
      in.Fail("dihedral_deg", "must have one value per segment (" + std::to_string(stations.Size() - 1) + ")");
    }
  }
  wing.thickness = ReadThickness(in.Object("thickness"));
  if (auto camber = in.OptionalObject("camber")) {
    wing.camber.max_camber = camber->Number("max_camber", R::Closed(0.0, 0.1));
    wing.camber.max_camber_position = camber->Number("max_camber_position", R{0.0, {}, 1.0, {}});
  }
  wing.lattice = ReadLattice(in.OptionalObject("lattice"), wing.lattice);
  return wing;
}

geometry::PylonDescription ReadPylon(ObjectReader in) {
  geometry::PylonDescription pylon;
  pylon.name = in.String("name");
  pylon.mount = in.ChoiceOr("mount", geometry::PylonMount::kWing,
                            {{"wing", geometry::PylonMount::kWing}, {"fuselage", geometry::PylonMount::kFuselage}});
  const bool on_wing = pylon.mount == geometry::PylonMount::kWing;
  const auto wrong_mount = [&](std::string_view key, const char* mount) {
    if (in.Has(key)) in.Fail(key, std::string("applies only to \"mount\": \"") + mount + "\"");
  };
  if (on_wing) {
    pylon.y_m = in.Number("y", P::PositiveLength(), D::kLength);
    pylon.center_x_over_local_chord = in.Number("center_x_over_local_chord", R{0.0, {}, 1.0, {}});
    wrong_mount("center_xi", "fuselage");
    in.Raw("center_xi");
  } else {
    pylon.center_xi_m = in.Number("center_xi", P::Coordinate(), D::kLength);
    wrong_mount("y", "wing");
    wrong_mount("center_x_over_local_chord", "wing");
    in.Raw("y");
    in.Raw("center_x_over_local_chord");
  }
  pylon.root_chord_m = in.Number("root_chord", P::PositiveLength(), D::kLength);
  pylon.tip_chord_m = in.Number("tip_chord", P::PositiveLength(), D::kLength);
  pylon.height_m = in.Number("height", P::PositiveLength(), D::kLength);
  pylon.leading_edge_sweep_rad = in.NumberOr("leading_edge_sweep_deg", 0.0, R{-80.0, {}, 80.0, {}}, D::kAngleDeg);
  pylon.thickness = ReadThickness(in.Object("thickness"));
  pylon.lattice = ReadLattice(in.OptionalObject("lattice"), pylon.lattice);
  return pylon;
}

geometry::BodyPlacement ReadPlacement(ObjectReader& in) {
  geometry::BodyPlacement placement;
  {
    ObjectReader nose = in.Object("nose");
    placement.p_A_nose_A = {nose.Number("xi", P::Coordinate(), D::kLength), nose.NumberOr("eta", 0.0, P::Coordinate(), D::kLength),
                            nose.NumberOr("zeta", 0.0, P::Coordinate(), D::kLength)};
  }
  placement.incidence_rad = in.NumberOr("incidence_deg", 0.0, R::Closed(-45.0, 45.0), D::kAngleDeg);
  placement.yaw_rad = in.NumberOr("yaw_deg", 0.0, R::Closed(-45.0, 45.0), D::kAngleDeg);
  return placement;
}

geometry::RackDescription ReadRack(ObjectReader in) {
  geometry::RackDescription rack;
  rack.name = in.String("name");
  rack.kind = in.Choice<geometry::RackKind>("kind", {{"TER", geometry::RackKind::kTER}, {"MER", geometry::RackKind::kMER}});
  rack.shape = in.String("shape");
  rack.pylon = in.String("pylon");
  rack.placement = ReadPlacement(in);
  return rack;
}

geometry::MassProperties ReadMassProperties(ObjectReader& in) {
  const std::size_t errors_before = in.Errors().Count();
  geometry::MassProperties mass;
  mass.mass_kg = in.Number("mass", P::PositiveUpTo(P::kMaxMass), D::kMass);
  mass.moment_center_aft_of_nose_m = in.Number("moment_center_aft_of_nose", P::NonNegativeLength(), D::kLength);
  if (auto cg = in.OptionalObject("cg_offset")) {
    mass.p_O_cg_B = {cg->NumberOr("x", 0.0, P::SignedLength(), D::kLength), cg->NumberOr("y", 0.0, P::SignedLength(), D::kLength),
                     cg->NumberOr("z", 0.0, P::SignedLength(), D::kLength)};
  }
  ObjectReader inertia = in.Object("inertia");
  const double ixx = inertia.Number("ixx", P::PositiveUpTo(P::kMaxInertia), D::kInertia);
  const double iyy = inertia.Number("iyy", P::PositiveUpTo(P::kMaxInertia), D::kInertia);
  const double izz = inertia.Number("izz", P::PositiveUpTo(P::kMaxInertia), D::kInertia);
  const double ixy = inertia.NumberOr("ixy", 0.0, R::Closed(-P::kMaxInertia, P::kMaxInertia), D::kInertia);
  const double ixz = inertia.NumberOr("ixz", 0.0, R::Closed(-P::kMaxInertia, P::kMaxInertia), D::kInertia);
  const double iyz = inertia.NumberOr("iyz", 0.0, R::Closed(-P::kMaxInertia, P::kMaxInertia), D::kInertia);
  mass.inertia_O_B << ixx, -ixy, -ixz, -ixy, iyy, -iyz, -ixz, -iyz, izz;
  if (errors_before == in.Errors().Count()) CheckInertia(mass.inertia_O_B, inertia);
  return mass;
}

geometry::EmpennageDescription ReadEmpennage(ObjectReader in) {
  geometry::EmpennageDescription fins;
  fins.layout = in.Choice<geometry::EmpennageLayout>(
      "layout", {{"cruciform", geometry::EmpennageLayout::kCruciform}, {"planar", geometry::EmpennageLayout::kPlanar}});
  fins.semispan_m = in.Number("semispan", P::PositiveLength(), D::kLength);
  fins.body_radius_m = in.Number("body_radius", P::PositiveLength(), D::kLength);
  fins.roll_rad = in.NumberOr("roll_deg", 0.0, R::Closed(-180.0, 180.0), D::kAngleDeg);
  fins.station_aft_of_nose_m = in.Number("station_aft_of_nose", P::PositiveLength(), D::kLength);
  // The planform is always needed (the slope's reference area S_H and aspect ratio, report eq
  // I-12); a measured slope of the fins alone may override the Helmbold estimate.
  ObjectReader planform = in.Object("planform");
  fins.planform = geometry::FinPlanform{
      planform.Number("root_chord", P::PositiveLength(), D::kLength), planform.Number("tip_chord", P::NonNegativeLength(), D::kLength),
      planform.NumberOr("leading_edge_sweep_deg", 0.0, R{-80.0, {}, 80.0, {}}, D::kAngleDeg)};
  fins.lift_curve_slope_per_rad = in.OptionalNumber("lift_curve_slope_per_rad", R{0.0, {}, {}, 2.0 * 3.14159265358979});
  return fins;
}

geometry::StoreType ReadStoreType(const std::string& name, ObjectReader in) {
  geometry::StoreType type;
  type.name = name;
  type.shape = in.String("shape");
  type.mass = ReadMassProperties(in);
  type.axial_force_coefficient = in.Number("axial_force_coefficient", R::Closed(-2.0, 5.0));
  type.crossflow_drag_coefficient = in.Number("crossflow_drag_coefficient", R::Closed(0.0, 3.0));
  if (const nlohmann::json* separation = in.Raw("separation")) {
    if (separation->is_string() && separation->get<std::string>() == "hopkins") {
      type.separation.use_hopkins = true;
    } else if (separation->is_number() && separation->get<double>() > 0.0 && separation->get<double>() <= 1.0) {
      type.separation = {false, separation->get<double>()};
    } else {
      in.Fail("separation", "must be \"hopkins\" (report eq 50) or a station x/l in (0, 1]");
    }
  }
  type.body_loads = in.ChoiceOr("body_loads", geometry::BodyLoadsMethod::kSlenderBody,
                                {{"slender", geometry::BodyLoadsMethod::kSlenderBody},
                                 {"source_doublet", geometry::BodyLoadsMethod::kSourceDoublet}});
  if (auto fins = in.OptionalObject("empennage")) type.empennage = ReadEmpennage(std::move(*fins));
  return type;
}

geometry::StoreInstance ReadStore(ObjectReader in) {
  geometry::StoreInstance store;
  store.name = in.String("name");
  store.type = in.String("type");
  store.carried_on = in.StringOr("carried_on", "");
  store.placement = ReadPlacement(in);
  store.roll_rad = in.NumberOr("roll_deg", 0.0, R::Closed(-180.0, 180.0), D::kAngleDeg);
  return store;
}

EjectorFoot ReadEjector(ObjectReader in) {
  EjectorFoot foot;
  foot.x_aft_of_nose_m = in.Number("x_aft_of_nose", P::NonNegativeLength(), D::kLength);
  foot.lateral_offset_m = in.NumberOr("lateral_offset", 0.0, P::SignedLength(), D::kLength);
  foot.cant_rad = in.NumberOr("cant_deg", 0.0, R::Closed(-90.0, 90.0), D::kAngleDeg);
  foot.direction = in.ChoiceOr("direction", EjectorDirection::kBody,
                               {{"body", EjectorDirection::kBody}, {"rack", EjectorDirection::kRack}});
  foot.stroke_m = in.Number("stroke", P::PositiveLength(), D::kLength);
  foot.delay_s = in.NumberOr("delay_s", 0.0, R::Closed(0.0, P::kMaxEjectorDelay));
  foot.force_N = in.OptionalNumber("force", R::Closed(0.0, P::kMaxForce), D::kForce);
  if (auto table = in.OptionalObject("force_table")) {
    foot.table_stroke_m = table->NumberList("stroke", P::NonNegativeLength(), D::kLength, 2);
    foot.table_force_N = table->NumberList("force", R::Closed(0.0, P::kMaxForce), D::kForce, 2);
  }
  if (auto table = in.OptionalObject("force_time_table")) {
    foot.time_table_s = table->NumberList("time_s", R::Closed(0.0, P::kMaxTime), D::kNone, 2);
    foot.time_table_force_N = table->NumberList("force", R::Closed(0.0, P::kMaxForce), D::kForce, 2);
  }
  const int force_laws = int{in.Has("force")} + int{in.Has("force_table")} + int{in.Has("force_time_table")};
  if (force_laws != 1) in.FailHere("must give exactly one of \"force\", \"force_table\" or \"force_time_table\"");
  return foot;
}

ReleaseDescription ReadRelease(ObjectReader in) {
  ReleaseDescription release;
  release.store = in.String("store");
  release.ejection_velocity_mps = in.NumberOr("ejection_velocity", 0.0, R::Closed(0.0, P::kMaxEjectionSpeed), D::kVelocity);
  release.ejection_pitch_rate_radps = in.NumberOr("ejection_pitch_rate_deg_s", 0.0, R::Closed(-360.0, 360.0), D::kAngleDeg);
  release.lateral_velocity_mps =
      in.NumberOr("lateral_velocity", 0.0, R::Closed(-P::kMaxEjectionSpeed, P::kMaxEjectionSpeed), D::kVelocity);
  release.yaw_rate_radps = in.NumberOr("yaw_rate_deg_s", 0.0, R::Closed(-360.0, 360.0), D::kAngleDeg);
  release.roll_rate_radps = in.NumberOr("roll_rate_deg_s", 0.0, R::Closed(-360.0, 360.0), D::kAngleDeg);
  release.initial_drop_m = in.NumberOr("initial_drop", 0.0, P::NonNegativeLength(), D::kLength);
  release.hook_delay_s = in.NumberOr("hook_delay_s", 0.0, R::Closed(0.0, P::kMaxEjectorDelay));
  if (auto ejectors = in.OptionalArray("ejectors", 1, kMaxEjectorFeet)) {
    for (std::size_t i = 0; i < ejectors->Size(); ++i) release.ejectors.push_back(ReadEjector(ejectors->ObjectAt(i)));
  }
  return release;
}

TrajectorySettings ReadTrajectory(std::optional<ObjectReader> in) {
  TrajectorySettings options;
  if (!in) return options;
  options.mode = in->ChoiceOr("mode", options.mode, {{"free_flight", TrajectoryMode::kFreeFlight}, {"captive", TrajectoryMode::kCaptive}});
  options.field_evaluation = in->ChoiceOr("field_evaluation", options.field_evaluation,
                                          {{"direct", FieldEvaluationMode::kDirect},
                                           {"tabulated", FieldEvaluationMode::kTabulated},
                                           {"auto", FieldEvaluationMode::kAuto}});
  options.damping = in->BoolOr("damping", options.damping);
  options.rolling_moment = in->BoolOr("rolling_moment", options.rolling_moment);
  options.end_time_s = in->NumberOr("end_time_s", options.end_time_s, R{0.0, {}, {}, 600.0});
  options.output_interval_s = in->NumberOr("output_interval_s", options.output_interval_s, P::PositiveUpTo(P::kMaxTime));
  options.relative_tolerance = in->NumberOr("relative_tolerance", options.relative_tolerance, R{0.0, {}, 0.1, {}});
  options.absolute_tolerance = in->NumberOr("absolute_tolerance", options.absolute_tolerance, R::Positive());
  options.body_stations = in->IntegerOr("body_stations", options.body_stations, 4, 2000);
  if (in->Has("output_interval_s") && options.output_interval_s > options.end_time_s) {
    in->Fail("output_interval_s", "must be <= end_time_s");
  } else if (const double samples = OutputSampleCount(options.end_time_s, options.output_interval_s);
             !(samples <= static_cast<double>(kMaxOutputSamples))) {
    in->Fail("output_interval_s", "gives " + CountText(samples) + " output samples (end_time_s / output_interval_s + 1), more than the limit of " +
                                      std::to_string(kMaxOutputSamples) + " per run");
  }
  return options;
}

}  // namespace

Configuration ParseConfiguration(const nlohmann::json& document, Diagnostics& diagnostics, CarriageCheckMemo* memo) {
  Configuration config;
  // The unit system decides every later conversion, so it is read first.
  units::UnitSystem system = units::UnitSystem::kSI;
  {
    ObjectReader probe(document, "", units::ToSI::For(system), diagnostics);
    if (!probe.IsObject()) return config;
    system = probe.Choice<units::UnitSystem>("units", {{"SI", units::UnitSystem::kSI}, {"US", units::UnitSystem::kUS}});
    probe.TakeAllKeys();
  }
  config.units = system;
  ObjectReader root(document, "", units::ToSI::For(system), diagnostics);
  root.Raw("units");
  config.name = root.StringOr("name", "");
  config.description = root.StringOr("description", "");
  config.flight = ReadFlight(root.Object("flight"));
  if (auto shapes = root.OptionalObject("shapes")) {
    for (const std::string& name : shapes->TakeAllKeys()) {
      config.airframe.shapes[name] = ReadShape(name, ObjectReader(document["shapes"][name], shapes->PointerTo(name),
                                                         shapes->ToSI(), diagnostics));
    }
  }
  if (auto fuselage = root.OptionalObject("fuselage")) config.airframe.fuselage = geometry::FuselageDescription{fuselage->String("shape")};
  if (auto wing = root.OptionalObject("wing")) config.airframe.wing = ReadWing(std::move(*wing));
  if (auto pylons = root.OptionalArray("pylons")) {
    for (std::size_t i = 0; i < pylons->Size(); ++i) config.airframe.pylons.push_back(ReadPylon(pylons->ObjectAt(i)));
  }
  if (auto racks = root.OptionalArray("racks")) {
    for (std::size_t i = 0; i < racks->Size(); ++i) config.airframe.racks.push_back(ReadRack(racks->ObjectAt(i)));
  }
  if (auto types = root.OptionalObject("store_types")) {
    for (const std::string& name : types->TakeAllKeys()) {
      config.airframe.store_types[name] = ReadStoreType(name, ObjectReader(document["store_types"][name], types->PointerTo(name),
                                                                  types->ToSI(), diagnostics));
    }
  }
  if (auto stores = root.OptionalArray("stores")) {
    for (std::size_t i = 0; i < stores->Size(); ++i) config.airframe.stores.push_back(ReadStore(stores->ObjectAt(i)));
  }
  if (auto release = root.OptionalObject("release")) config.release = ReadRelease(std::move(*release));
  config.trajectory = ReadTrajectory(root.OptionalObject("trajectory"));
  config.clearance = ReadClearanceSettings(root.OptionalObject("clearance"));
  root.Finish();

  // Cross-component rules need the structure to be sound.
  if (diagnostics.Empty()) CheckConfiguration(config, diagnostics, memo);
  return config;
}

LoadResult LoadConfiguration(const std::filesystem::path& path, const std::string& display_name) {
  LoadResult result;
  const auto document = ReadJsonFile(path, display_name, result.errors);
  if (!document) return result;
  Diagnostics diagnostics;
  Configuration config = ParseConfiguration(*document, diagnostics);
  if (diagnostics.Empty()) {
    result.configuration = std::move(config);
  } else {
    result.errors = diagnostics.Format(display_name);
  }
  return result;
}

LoadResult LoadConfiguration(const std::filesystem::path& path) { return LoadConfiguration(path, path.string()); }

}  // namespace storesep::config
