#include "engine/config/config_reader.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/config/config_document.hpp"
#include "engine/config/json_file.hpp"

namespace storesep::config {
namespace {

using ::testing::ElementsAre;
using nlohmann::json;

const std::filesystem::path kConfigs = std::filesystem::path(STORESEP_SOURCE_DIR) / "configs";

json ReadBundled(const std::string& name) {
  std::vector<std::string> errors;
  auto document = ReadJsonFile(kConfigs / name, name, errors);
  EXPECT_TRUE(errors.empty()) << errors.front();
  return *document;
}

/// Errors of a document as `storesep validate` would print them for a file named x.json.
std::vector<std::string> ErrorsOf(const json& document) {
  Diagnostics diagnostics;
  ParseConfiguration(document, diagnostics);
  return diagnostics.Format("x.json");
}

std::vector<std::string> ErrorsOfText(const std::string& text) {
  std::vector<std::string> errors;
  if (auto document = ParseJsonText(text, "x.json", errors)) return ErrorsOf(*document);
  return errors;
}

/// The bundled single-store config with one change applied at a JSON pointer.
json SingleStoreWith(const std::string& pointer, const json& value) {
  json document = ReadBundled("single_sc_unfinned.json");
  document[json::json_pointer(pointer)] = value;
  return document;
}

TEST(ConfigReader, EveryBundledConfigIsValid) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kConfigs)) {
    if (entry.path().extension() != ".json") continue;
    const LoadResult result = LoadConfiguration(entry.path());
    EXPECT_TRUE(result.configuration.has_value()) << entry.path() << ": " << (result.errors.empty() ? "" : result.errors.front());
    ++count;
  }
  EXPECT_GE(count, 7);
}

TEST(ConfigReader, UsUnitsAreConvertedOnceToSI) {
  const LoadResult result = LoadConfiguration(kConfigs / "single_sc_unfinned.json");
  ASSERT_TRUE(result.configuration);
  const Configuration& config = *result.configuration;
  EXPECT_EQ(config.units, units::UnitSystem::kUS);
  EXPECT_NEAR(config.flight.altitude_m, 1524.0, 1e-9);
  EXPECT_NEAR(config.flight.alpha_rad, 4.0 * std::numbers::pi / 180.0, 1e-15);
  const geometry::StoreType& sc = config.airframe.store_types.at("Sc");
  EXPECT_NEAR(sc.mass.mass_kg, 15.53 * 14.593902937206364, 1e-9);
  EXPECT_NEAR(sc.mass.inertia_O_B(1, 1), 80.0 * 14.593902937206364 * 0.3048 * 0.3048, 1e-9);
  EXPECT_NEAR(sc.mass.moment_center_aft_of_nose_m, 4.0 * 0.3048, 1e-12);
  EXPECT_NEAR(config.airframe.wing->stations.back().y_m, 17.5 * 0.3048, 1e-12);
  EXPECT_NEAR(config.release->ejection_velocity_mps, 3.048, 1e-12);
  EXPECT_NEAR(config.airframe.shapes.at("Sc").profile.segments[0].radius_end_m, 0.625 * 0.3048, 1e-12);
}

TEST(ConfigReader, PolynomialCoefficientsCarryTheirLengthPowers) {
  json document = ReadBundled("store_alone.json");
  // r = 0.5 t - 0.05 t^2 (ft) over 5 ft ends at 1.25 ft with zero slope; then a 3 ft cylinder.
  document["shapes"]["Sc"]["segments"] = json::parse(R"([
      {"shape": "polynomial", "length": 5.0, "coefficients": [0.0, 0.5, -0.05]},
      {"shape": "conical", "length": 3.0, "radius_start": 1.25, "radius_end": 1.25}])");
  Diagnostics diagnostics;
  const Configuration config = ParseConfiguration(document, diagnostics);
  ASSERT_TRUE(diagnostics.Empty()) << diagnostics.Format("x.json").front();
  const geometry::BodyProfile profile(config.airframe.shapes.at("Sc").profile);
  EXPECT_NEAR(profile.Radius(2.0 * 0.3048), (0.5 * 2.0 - 0.05 * 4.0) * 0.3048, 1e-14);
  EXPECT_NEAR(profile.Slope(2.0 * 0.3048), 0.5 - 0.1 * 2.0, 1e-14);
}

TEST(ConfigErrors, UnknownKeyIsNamedWithASuggestion) {
  json document = ReadBundled("single_sc_unfinned.json");
  document["flight"].erase("mach");
  document["flight"]["mahc"] = 0.4;
  EXPECT_THAT(ErrorsOf(document), ElementsAre("x.json: /flight: missing required key \"mach\"",
                                              "x.json: /flight/mahc: unknown key (did you mean \"mach\"?)"));
  EXPECT_THAT(ErrorsOf(SingleStoreWith("/wing/colour", "grey")), ElementsAre("x.json: /wing/colour: unknown key"));
}

TEST(ConfigErrors, WrongType) {
  EXPECT_THAT(ErrorsOf(SingleStoreWith("/flight/mach", "0.4")),
              ElementsAre("x.json: /flight/mach = \"0.4\": must be a number"));
  EXPECT_THAT(ErrorsOf(SingleStoreWith("/trajectory/damping", 1)),
              ElementsAre("x.json: /trajectory/damping = 1: must be true or false"));
}

TEST(ConfigErrors, NegativeMass) {
  EXPECT_THAT(ErrorsOf(SingleStoreWith("/store_types/Sc/mass", -3)),
              ElementsAre("x.json: /store_types/Sc/mass = -3: must be > 0"));
}

TEST(ConfigErrors, InertiaNotPositiveDefinite) {
  EXPECT_THAT(ErrorsOf(SingleStoreWith("/store_types/Sc/inertia/ixy", 50.0)),
              ElementsAre("x.json: /store_types/Sc/inertia: inertia tensor must be positive definite "
                          "(principal moments -17.61, 80, 105.6)"));
  // Positive definite but not a rigid body: Ixx > Iyy + Izz.
  EXPECT_THAT(ErrorsOf(SingleStoreWith("/store_types/Sc/inertia/ixx", 170.0)),
              ElementsAre("x.json: /store_types/Sc/inertia: principal moments (80, 80, 170) violate the triangle "
                          "inequality of a rigid body"));
}

// Issue 14: the inertia is given about the moment centre (geometry::MassProperties); a CG offset
// c moves the inertia about the centre of mass to J_C = J_O - m (|c|^2 1 - c c^T) (parallel-axis
// theorem), which dynamics::MassProperties refuses when it is not a rigid body's: such files used
// to validate and then fail `run` with an internal error. Sc: m = 15.53 slug, J_O = diag(8, 80,
// 80) slug ft^2; expected principal moments from numpy.linalg.eigvalsh of J_C.
TEST(ConfigErrors, InertiaAboutTheCentreOfMassMustBeARigidBodys) {
  json cg_aft = SingleStoreWith("/store_types/Sc/cg_offset/x", -2.4);  // J_C = diag(8, -9.453, -9.453)
  EXPECT_THAT(ErrorsOf(cg_aft),
              ElementsAre("x.json: /store_types/Sc/inertia: about the centre of mass (/store_types/Sc/cg_offset from the "
                          "moment centre, /store_types/Sc/mass; parallel-axis theorem J_C = J_O - m (|c|^2 1 - c c^T)) the "
                          "principal moments are -9.453, -9.453, 8: the tensor about the centre of mass must be positive "
                          "definite (move the CG closer to the moment centre or give larger moments)"));
  // 0.6 ft to the side: J_C = diag(2.409, 80, 74.41), positive but 2.409 + 74.41 < 80.
  EXPECT_THAT(ErrorsOf(SingleStoreWith("/store_types/Sc/cg_offset/y", 0.6)),
              ElementsAre("x.json: /store_types/Sc/inertia: about the centre of mass (/store_types/Sc/cg_offset from the "
                          "moment centre, /store_types/Sc/mass; parallel-axis theorem J_C = J_O - m (|c|^2 1 - c c^T)) the "
                          "principal moments are 2.409, 74.41, 80: they violate the triangle inequality I1 + I2 >= I3 of a "
                          "rigid body (move the CG closer to the moment centre or give larger moments)"));
  // 0.45 ft: 4.855 + 76.86 >= 80, a possible body.
  EXPECT_THAT(ErrorsOf(SingleStoreWith("/store_types/Sc/cg_offset/y", 0.45)), ElementsAre());
  // The same CG with a larger moment about the pitch and yaw axes is fine.
  cg_aft["/store_types/Sc/inertia/iyy"_json_pointer] = 100.0;
  cg_aft["/store_types/Sc/inertia/izz"_json_pointer] = 100.0;
  EXPECT_THAT(ErrorsOf(cg_aft), ElementsAre());
}

// Issue 14: a second pylon in the plane of the first made the wing-pylon lattice singular
// ("internal error" at run time). P1: y = 5.833 ft, chord 6 ft, NACA t/c 0.08: half-thickness 0.24 ft.
TEST(ConfigErrors, OverlappingPylonsAreRefused) {
  json document = ReadBundled("single_sc_unfinned.json");
  json twin = document["pylons"][0];
  twin["name"] = "P2";
  twin["y"] = 5.933;  // 0.1 ft outboard: the solids intersect
  document["pylons"].push_back(twin);
  EXPECT_THAT(ErrorsOf(document),
              ElementsAre("x.json: /pylons/0: pylon \"P1\" overlaps pylon \"P2\" (/pylons/1): their planes are 0.1 ft "
                          "apart, less than their half-thicknesses (0.48 ft)"));
  document["pylons"][1]["y"] = 7.0;  // clear of P1
  EXPECT_THAT(ErrorsOf(document), ElementsAre());
  // A wing pylon 0.1 ft from the plane of symmetry meets its own right-wing image.
  EXPECT_THAT(ErrorsOf(SingleStoreWith("/pylons/0/y", 0.1)),
              testing::Contains("x.json: /pylons/0: pylon \"P1\" overlaps its own right-wing image (its y is too close to "
                                "the plane of symmetry): their planes are 0.2 ft apart, less than their half-thicknesses "
                                "(0.48 ft)"));
}

TEST(ConfigErrors, MachMustBeSubsonic) {
  EXPECT_THAT(ErrorsOf(SingleStoreWith("/flight/mach", 1.0)), ElementsAre("x.json: /flight/mach = 1.0: must be < 1"));
}

TEST(ConfigReader, ManoeuvreKeysAreOptionalAndConvertedToSI) {
  const LoadResult plain = LoadConfiguration(kConfigs / "single_sc_unfinned.json");
  ASSERT_TRUE(plain.configuration);
  EXPECT_FALSE(plain.configuration->flight.load_factor);
  EXPECT_FALSE(plain.configuration->flight.pitch_rate_radps);
  EXPECT_FALSE(plain.configuration->flight.roll_rate_radps);
  EXPECT_FALSE(plain.configuration->flight.rotation_center_A_m);
  json document = SingleStoreWith("/flight/load_factor", 2.5);
  document["flight"]["pitch_rate_deg_s"] = 0.0;
  document["flight"]["roll_rate_deg_s"] = 45.0;
  document["flight"]["rotation_center"] = {{"xi", -20.0}, {"zeta", 0.5}};
  Diagnostics diagnostics;
  const Configuration config = ParseConfiguration(document, diagnostics);
  EXPECT_TRUE(diagnostics.Empty());
  EXPECT_EQ(config.flight.load_factor, 2.5);
  EXPECT_EQ(config.flight.pitch_rate_radps, 0.0);  // given: kept, 0 included
  EXPECT_NEAR(*config.flight.roll_rate_radps, std::numbers::pi / 4.0, 1e-15);
  ASSERT_TRUE(config.flight.rotation_center_A_m);
  EXPECT_LT((*config.flight.rotation_center_A_m - Vec3(-20.0, 0.0, 0.5) * 0.3048).norm(), 1e-12);
}

TEST(ConfigErrors, ARotatingAircraftNeedsItsRotationCenter) {
  EXPECT_THAT(ErrorsOf(SingleStoreWith("/flight/roll_rate_deg_s", 30.0)),
              ElementsAre("x.json: /flight/rotation_center: required when pitch_rate_deg_s or roll_rate_deg_s is "
                          "non-zero (the aircraft CG, {\"xi\", \"eta\", \"zeta\"} in the aircraft frame)"));
  // A load factor alone implies the steady pull-up rate, so it needs the center too ...
  EXPECT_THAT(ErrorsOf(SingleStoreWith("/flight/load_factor", 3.0)),
              ElementsAre(testing::StartsWith("x.json: /flight/rotation_center: required: load_factor differs")));
  // ... unless the rate is given as 0, or n = cos(gamma) (level: 1) implies none.
  json no_rate = SingleStoreWith("/flight/load_factor", 3.0);
  no_rate["flight"]["pitch_rate_deg_s"] = 0.0;
  EXPECT_THAT(ErrorsOf(no_rate), ElementsAre());
  EXPECT_THAT(ErrorsOf(SingleStoreWith("/flight/load_factor", 1.0)), ElementsAre());
  EXPECT_THAT(ErrorsOf(SingleStoreWith("/flight/load_factor", 21.0)),
              ElementsAre("x.json: /flight/load_factor = 21.0: must be <= 20"));
}

TEST(ConfigReader, SideslipIsReadInDegreesAndDefaultsToZero) {
  Diagnostics diagnostics;
  EXPECT_EQ(ParseConfiguration(ReadBundled("single_sc_unfinned.json"), diagnostics).flight.sideslip_rad, 0.0);
  const Configuration config = ParseConfiguration(SingleStoreWith("/flight/sideslip_deg", -4.0), diagnostics);
  EXPECT_TRUE(diagnostics.Format("x.json").empty());
  EXPECT_DOUBLE_EQ(config.flight.sideslip_rad, -4.0 * std::numbers::pi / 180.0);
}

TEST(ConfigErrors, SideslipIsBounded) {
  EXPECT_THAT(ErrorsOf(SingleStoreWith("/flight/sideslip_deg", 31.0)),
              ElementsAre("x.json: /flight/sideslip_deg = 31.0: must be <= 30"));
}

TEST(ConfigErrors, AReleasedStoreNeedsAnAirspeed) {
  // Mach 0 without a velocity: no dynamic pressure, so no loads to separate the store with.
  EXPECT_THAT(ErrorsOf(SingleStoreWith("/flight/mach", 0)),
              ElementsAre("x.json: /flight/mach = 0: must be > 0 for a released store (its loads need an airspeed; "
                          "or give /flight/velocity)"));
  json with_velocity = SingleStoreWith("/flight/mach", 0);
  with_velocity["flight"]["velocity"] = 250.0;
  EXPECT_THAT(ErrorsOf(with_velocity), ElementsAre());
  // Without a release the flow surveys at Mach 0 stay valid (they report ratios to V).
  json no_release = SingleStoreWith("/flight/mach", 0);
  no_release.erase("release");
  EXPECT_THAT(ErrorsOf(no_release), ElementsAre());
}

TEST(ConfigErrors, StoreOverlappingPylon) {
  // Raised 0.293 ft: its top (zeta 1.6 - 0.625 ft) is then above the pylon tip at zeta 1.268 ft.
  // The overlap is the smaller way out: sideways by the NACA 0008 pylon's half thickness, 0.04 x 6 ft.
  EXPECT_THAT(ErrorsOf(SingleStoreWith("/stores/0/nose/zeta", 1.6)),
              ElementsAre("x.json: /stores/0: overlaps pylon \"P1\" (/pylons/0) at carriage by 0.24 ft"));
}

TEST(ConfigErrors, StoresOverlappingEachOther) {
  json document = ReadBundled("ter_sc.json");
  // S2 moved inboard to 0.633 ft from the rack axis plane: centre distances 0.750 ft to the rack
  // (radii sum 1.075 ft) and 0.999 ft to S1 (1.25 ft); S1's depth is sampled on its surface.
  document["stores"][1]["nose"]["eta"] = -5.2;
  EXPECT_THAT(ErrorsOf(document),
              ElementsAre("x.json: /stores/0: overlaps store \"S2\" (/stores/1) at carriage by 0.243 ft",
                          "x.json: /stores/1: overlaps rack \"TER1\" (/racks/0) at carriage by 0.3249 ft"));
}

TEST(ConfigErrors, MissingReleasedStore) {
  EXPECT_THAT(ErrorsOf(SingleStoreWith("/release/store", "S9")),
              ElementsAre("x.json: /release/store = \"S9\": no store of that name in /stores"));
}

TEST(ConfigErrors, BadUnitSystem) {
  EXPECT_THAT(ErrorsOf(SingleStoreWith("/units", "metric")),
              ElementsAre("x.json: /units = \"metric\": must be one of \"SI\", \"US\""));
}

TEST(ConfigErrors, MalformedJsonNamesLineAndColumn) {
  EXPECT_THAT(ErrorsOfText("{\n  \"units\": \"SI\",\n  \"flight\": {\"mach\": 0.4,}\n}\n"),
              ElementsAre("x.json:3:26: malformed JSON: syntax error while parsing object key - unexpected '}'; "
                          "expected string literal (text around it: \"...ight\": {\"mach\": 0.4,}?}?\")"));
}

TEST(ConfigErrors, DuplicateKeyIsRejectedWithItsPointer) {
  // nlohmann's DOM parser keeps the last of two equal keys, so this file used to validate as Mach 0.9.
  EXPECT_THAT(ErrorsOfText("{\"flight\": {\"mach\": 0.4, \"mach\": 0.9}}"),
              ElementsAre("x.json: /flight/mach: duplicate key \"mach\" (each key may be given once in an object)"));
  // Inside arrays the pointer carries the element index; "~" and "/" in keys are escaped (RFC 6901).
  EXPECT_THAT(ErrorsOfText("{\"a\": [{}, {\"b/~\": 1, \"b/~\": 2}]}"),
              ElementsAre("x.json: /a/1/b~1~0: duplicate key \"b/~\" (each key may be given once in an object)"));
  // Equal keys in different objects are not duplicates.
  std::vector<std::string> errors;
  EXPECT_TRUE(ParseJsonText("{\"a\": {\"k\": 1}, \"b\": {\"k\": 1}, \"k\": [{\"k\": 1}, {\"k\": 2}]}", "x.json", errors)
                  .has_value());
  EXPECT_TRUE(errors.empty());
}

TEST(ConfigErrors, NestingIsBoundedAtSixtyFourLevels) {
  const auto nested = [](std::size_t depth) { return std::string(depth, '[') + std::string(depth, ']'); };
  std::vector<std::string> errors;
  EXPECT_TRUE(ParseJsonText(nested(kMaxJsonNestingDepth), "x.json", errors).has_value());
  EXPECT_TRUE(errors.empty());
  // 65 levels: the 65th array (element 0 of the 64th) is refused, naming its pointer.
  std::string pointer;
  for (std::size_t i = 0; i < kMaxJsonNestingDepth; ++i) pointer += "/0";
  EXPECT_THAT(ErrorsOfText(nested(kMaxJsonNestingDepth + 1)),
              ElementsAre("x.json: " + pointer + ": nested deeper than 64 levels of objects and arrays"));
  // The issue's crash: tens of thousands of levels overflowed the stack when the value was printed.
  const auto deep = ErrorsOfText("{\"flight\": " + nested(50'000) + "}");
  ASSERT_EQ(deep.size(), 1u);
  EXPECT_NE(deep.front().find("nested deeper than 64 levels"), std::string::npos) << deep.front();
  EXPECT_LE(deep.front().size(), 400u);
}

TEST(ConfigErrors, LargeValuesArePrintedTruncated) {
  // A 1,000,000-element array in the wrong place is quoted by its head only (60 characters).
  std::string big = "[";
  for (int i = 0; i < 1'000'000; ++i) big += i ? ",1" : "1";
  big += "]";
  const auto errors = ErrorsOf(SingleStoreWith("/units", json::parse(big)));
  ASSERT_EQ(errors.size(), 1u);
  std::string full = "[";
  for (int i = 0; i < 100; ++i) full += "1,";
  const std::string head = full.substr(0, 57) + "...";
  EXPECT_EQ(errors.front(), "x.json: /units = " + head + ": must be a string");
  // A long string is cut too, and a cut inside a UTF-8 character does not throw.
  const auto text = ErrorsOf(SingleStoreWith("/flight/mach", std::string(30, 'a') + std::string(40, '\xC3')));
  ASSERT_EQ(text.size(), 1u);
  EXPECT_NE(text.front().find("\"aaaaaaaaaaaaaaaaaaaaaaaaaaaaaa"), std::string::npos) << text.front();
  EXPECT_NE(text.front().find("...: must be a number"), std::string::npos) << text.front();
}

TEST(ConfigErrors, NumberOverflowIsAnInputErrorWithLineAndColumn) {
  // 1e309 exceeds the largest double (about 1.797e308, IEEE 754 binary64); nlohmann reports it as
  // out_of_range, which used to escape as an internal error.
  EXPECT_THAT(ErrorsOfText("{\n  \"flight\": {\"mach\": 1e309}\n}\n"),
              ElementsAre("x.json:2:26: malformed JSON: number overflow (text around it: \"...ight\": {\"mach\": 1e309}?}?\")"));
}

TEST(ConfigErrors, EmptyFile) {
  EXPECT_THAT(ErrorsOfText(""), ElementsAre("x.json: empty file (expected a JSON object)"));
  EXPECT_THAT(ErrorsOfText("  \n"), ElementsAre("x.json: empty file (expected a JSON object)"));
  EXPECT_THAT(ErrorsOfText("[1, 2]"), ElementsAre("x.json: (document root) = [1,2]: must be an object"));
}

TEST(ConfigErrors, CenterOfMassOutsideTheBody) {
  EXPECT_THAT(ErrorsOf(SingleStoreWith("/store_types/Sc/cg_offset/z", 0.7)),
              ElementsAre("x.json: /store_types/Sc/cg_offset: the center of mass must lie inside the store body"));
}

TEST(ConfigErrors, ShapeSegmentsMustJoin) {
  EXPECT_THAT(ErrorsOf(SingleStoreWith("/shapes/Sc/segments/1/radius_start", 0.6)),
              ElementsAre("x.json: /shapes/Sc/segments/1: starts at radius 0.6 ft but the previous segment ends at "
                          "0.625 ft"));
}

TEST(ConfigErrors, EveryErrorInTheFileIsReported) {
  json document = ReadBundled("single_sc_unfinned.json");
  document["flight"]["mach"] = 1.5;
  document["store_types"]["Sc"]["mass"] = 0;
  document["stores"][0]["nose"]["xi"] = "aft";
  document["wing"]["lattice"]["chordwise"] = 0;
  EXPECT_THAT(ErrorsOf(document), ElementsAre("x.json: /flight/mach = 1.5: must be < 1",
                                              "x.json: /wing/lattice/chordwise = 0: must be >= 1",
                                              "x.json: /store_types/Sc/mass = 0: must be > 0",
                                              "x.json: /stores/0/nose/xi = \"aft\": must be a number"));
}

TEST(ConfigErrors, SpanwiseSpacingNamesEachSpacingAndDefaultsToTheCodeDefault) {
  for (const auto& [name, spacing] : std::vector<std::pair<std::string, geometry::SpanwiseSpacing>>{
           {"uniform", geometry::SpanwiseSpacing::kUniform},
           {"cosine", geometry::SpanwiseSpacing::kCosine},
           {"full_cosine", geometry::SpanwiseSpacing::kFullCosine}}) {
    json document = ReadBundled("wing_only.json");
    document["wing"]["lattice"]["spanwise_spacing"] = name;
    Diagnostics diagnostics;
    const Configuration config = ParseConfiguration(document, diagnostics);
    ASSERT_TRUE(diagnostics.Empty()) << name;
    EXPECT_EQ(config.airframe.wing->lattice.spacing, spacing) << name;
  }
  json document = ReadBundled("wing_only.json");
  document["wing"].erase("lattice");
  Diagnostics diagnostics;
  const Configuration config = ParseConfiguration(document, diagnostics);
  ASSERT_TRUE(diagnostics.Empty());
  EXPECT_EQ(config.airframe.wing->lattice, geometry::LatticeCounts{});
  document = ReadBundled("wing_only.json");
  document["wing"]["lattice"]["spanwise_spacing"] = "sine";
  EXPECT_THAT(ErrorsOf(document),
              ElementsAre("x.json: /wing/lattice/spanwise_spacing = \"sine\": must be one of \"uniform\", \"cosine\", "
                          "\"full_cosine\""));
}

TEST(ConfigErrors, ReferencesAndNamesAreChecked) {
  json document = ReadBundled("ter_sc.json");
  document["stores"][2]["name"] = "S1";
  document["stores"][0]["type"] = "Mk82";
  document["racks"][0]["pylon"] = "P7";
  EXPECT_THAT(ErrorsOf(document), ElementsAre("x.json: /racks/0/pylon = \"P7\": no pylon of that name in /pylons",
                                              "x.json: /stores/0/type = \"Mk82\": no store type of that name in /store_types",
                                              "x.json: /stores/2/name = \"S1\": duplicate store name"));
}

TEST(ConfigErrors, PylonOutsideTheWingAndWrongMountKeys) {
  json document = ReadBundled("single_sc_unfinned.json");
  document["pylons"][0]["center_xi"] = -30.0;
  EXPECT_THAT(ErrorsOf(document),
              ElementsAre("x.json: /pylons/0/center_xi = -30.0: applies only to \"mount\": \"fuselage\""));
  document = ReadBundled("wing_only.json");
  document["pylons"] = json::parse(R"([{"name": "P", "y": 17.0, "center_x_over_local_chord": 0.5, "root_chord": 6,
      "tip_chord": 6, "height": 1, "thickness": {"naca4_t_over_c": 0.1}}])");
  EXPECT_THAT(ErrorsOf(document), ElementsAre("x.json: /pylons/0/root_chord: the pylon root must lie within the local "
                                              "wing chord (5.12 ft at y = 17 ft)"));
}

}  // namespace
}  // namespace storesep::config

namespace storesep::config {
namespace {

TEST(ClearanceConfig, LengthsAreInTheFileUnitsAndAnglesInDegrees) {
  Diagnostics diagnostics;
  const Configuration config = ParseConfiguration(ReadBundled("single_sc_finned.json"), diagnostics);
  ASSERT_TRUE(diagnostics.Empty());
  const auto& c = config.clearance;
  EXPECT_DOUBLE_EQ(c.fin_thickness_m, 0.02 * 0.3048);
  EXPECT_EQ(c.stroke_exclusion, StrokeExclusionRule::kUntilEndOfStroke);
  ASSERT_TRUE(c.criteria.min_miss_distance_m && c.criteria.min_vertical_displacement_m);
  EXPECT_DOUBLE_EQ(*c.criteria.min_miss_distance_m, 0.0833 * 0.3048);
  EXPECT_DOUBLE_EQ(*c.criteria.min_vertical_displacement_m, 2.0 * 0.3048);
  EXPECT_DOUBLE_EQ(*c.criteria.vertical_displacement_by_s, 0.5);
  EXPECT_NEAR(*c.criteria.max_abs_pitch_rad, 30.0 * units::kRadiansPerDegree, 1e-15);
  EXPECT_NEAR(*c.criteria.max_abs_pitch_rate_radps, 200.0 * units::kRadiansPerDegree, 1e-15);
  // Absent: the defaults.
  const Configuration plain = ParseConfiguration(ReadBundled("single_sc_unfinned.json"), diagnostics);
  EXPECT_EQ(plain.clearance.contact_margin_m, 0.0);
  EXPECT_TRUE(plain.clearance.criteria.no_collision);
  EXPECT_FALSE(plain.clearance.criteria.min_miss_distance_m);
}

TEST(ClearanceConfig, ErrorsNameThePointerAndTheRule) {
  json document = ReadBundled("single_sc_finned.json");
  document["clearance"]["stroke_exclusion"] = json::parse(R"({"rule": "end_of_stroke", "travel": 0.5})");
  document["clearance"]["criteria"].erase("max_abs_pitch_deg");
  document["clearance"]["criteria"].erase("max_abs_yaw_deg");
  EXPECT_THAT(ErrorsOf(document),
              ElementsAre("x.json: /clearance/stroke_exclusion/travel = 0.5: is only used with \"rule\": \"travel\"",
                          "x.json: /clearance/criteria/attitude_window = 10.0: needs \"max_abs_pitch_deg\", \"max_abs_yaw_deg\" or "
                          "\"max_abs_roll_deg\""));
}

// Issue 14: an interval of 1e-9 s validated and the run grew past 4.8 GB. The grid t_k = k dt on
// [0, T] has floor(T / dt) + 1 samples: 1 s by 1 us is 10^6 intervals, 10^6 + 1 samples, one too
// many; by 1.25 us it is 800,001 samples, accepted.
TEST(ConfigReader, RefusesMoreOutputSamplesThanTheLimitNamingPointerLimitAndValue) {
  static_assert(kMaxOutputSamples == 1'000'000);
  json document = SingleStoreWith("/trajectory/end_time_s", 1.0);
  document["trajectory"]["output_interval_s"] = 1e-6;
  EXPECT_THAT(ErrorsOf(document),
              ElementsAre("x.json: /trajectory/output_interval_s = 1e-06: gives 1000001 output samples (end_time_s / "
                          "output_interval_s + 1), more than the limit of 1000000 per run"));
  document["trajectory"]["output_interval_s"] = 1.25e-6;
  EXPECT_TRUE(ErrorsOf(document).empty());
  document["trajectory"]["output_interval_s"] = 1e-9;
  const auto errors = ErrorsOf(document);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], "x.json: /trajectory/output_interval_s = 1e-09: gives 1000000000 output samples (end_time_s / "
                       "output_interval_s + 1), more than the limit of 1000000 per run");
}

TEST(ConfigReader, CountsOutputSamplesAsTheTrajectoryGridDoes) {
  EXPECT_EQ(OutputSampleCount(1.0, 0.01), 101.0);
  EXPECT_EQ(OutputSampleCount(0.3, 0.1), 4.0);  // 0.3 / 0.1 = 2.9999999999999996 in doubles
  EXPECT_EQ(OutputSampleCount(600.0, 1e-300), std::floor(600.0 / 1e-300) + 1.0);
}

TEST(ReleaseConfig, StoreRatesHookDelayAndEjectorGeometryAreReadInFileUnits) {
  json document = ReadBundled("single_sc_unfinned.json");
  document["release"]["lateral_velocity"] = -2.0;  // ft/s
  document["release"]["yaw_rate_deg_s"] = 5.0;
  document["release"]["roll_rate_deg_s"] = -30.0;
  document["release"]["hook_delay_s"] = 0.02;
  document["release"]["ejectors"] = json::parse(R"([
      {"x_aft_of_nose": 3.0, "lateral_offset": 0.25, "cant_deg": 10.0, "direction": "rack", "stroke": 0.3,
       "delay_s": 0.005, "force_time_table": {"time_s": [0.0, 0.01], "force": [1000.0, 0.0]}},
      {"x_aft_of_nose": 5.0, "stroke": 0.3, "force": 2000.0}])");
  Diagnostics diagnostics;
  const Configuration config = ParseConfiguration(document, diagnostics);
  ASSERT_TRUE(diagnostics.Empty()) << diagnostics.Format("x.json").front();
  const ReleaseDescription& release = *config.release;
  EXPECT_NEAR(release.lateral_velocity_mps, -2.0 * 0.3048, 1e-15);
  EXPECT_NEAR(release.yaw_rate_radps, 5.0 * std::numbers::pi / 180.0, 1e-15);
  EXPECT_NEAR(release.roll_rate_radps, -30.0 * std::numbers::pi / 180.0, 1e-15);
  EXPECT_EQ(release.hook_delay_s, 0.02);
  const EjectorFoot& canted = release.ejectors[0];
  EXPECT_NEAR(canted.lateral_offset_m, 0.25 * 0.3048, 1e-15);
  EXPECT_NEAR(canted.cant_rad, 10.0 * std::numbers::pi / 180.0, 1e-15);
  EXPECT_EQ(canted.direction, EjectorDirection::kRack);
  EXPECT_EQ(canted.delay_s, 0.005);
  EXPECT_THAT(canted.time_table_s, ElementsAre(0.0, 0.01));
  EXPECT_NEAR(canted.time_table_force_N[0], 1000.0 * 4.4482216152605, 1e-9);
  // The defaults: today's foot, on the axis along body z, starting at release.
  const EjectorFoot& plain = release.ejectors[1];
  EXPECT_EQ(plain.lateral_offset_m, 0.0);
  EXPECT_EQ(plain.cant_rad, 0.0);
  EXPECT_EQ(plain.direction, EjectorDirection::kBody);
  EXPECT_EQ(plain.delay_s, 0.0);
  EXPECT_TRUE(plain.time_table_s.empty());
}

TEST(ReleaseConfig, EjectorErrorsNameThePointerAndTheRule) {
  const json foot = json::parse(R"({"x_aft_of_nose": 3.0, "stroke": 0.3, "force": 2000.0})");
  const auto with_foot = [&](const json& changes) {
    json f = foot;
    f.merge_patch(changes);
    return SingleStoreWith("/release/ejectors", json::array({f}));
  };
  EXPECT_THAT(ErrorsOf(with_foot({{"direction", "sideways"}})),
              ElementsAre("x.json: /release/ejectors/0/direction = \"sideways\": must be one of \"body\", \"rack\""));
  EXPECT_THAT(ErrorsOf(with_foot({{"cant_deg", 95.0}})), ElementsAre("x.json: /release/ejectors/0/cant_deg = 95.0: must be <= 90"));
  EXPECT_THAT(ErrorsOf(with_foot({{"delay_s", -0.01}})), ElementsAre("x.json: /release/ejectors/0/delay_s = -0.01: must be >= 0"));
  EXPECT_THAT(ErrorsOf(with_foot({{"force_time_table", {{"time_s", {0.0, 0.01}}, {"force", {1.0, 0.0}}}}})),
              ElementsAre("x.json: /release/ejectors/0: must give exactly one of \"force\", \"force_table\" or "
                          "\"force_time_table\""));
  EXPECT_THAT(ErrorsOf(with_foot({{"force", nullptr}, {"force_time_table", {{"time_s", {0.01, 0.005}}, {"force", {1.0, 0.0}}}}})),
              ElementsAre("x.json: /release/ejectors/0/force_time_table/time_s/0: must be 0 (the foot's start)",
                          "x.json: /release/ejectors/0/force_time_table/time_s/1: must be strictly increasing"));
  EXPECT_THAT(ErrorsOf(with_foot({{"force", nullptr}, {"force_time_table", {{"time_s", {0.0, 0.01}}, {"force", {1.0}}}}})),
              ElementsAre("x.json: /release/ejectors/0/force_time_table/force = [1.0]: must have at least 2 items"));
  // Sc's radius is 0.625 ft.
  EXPECT_THAT(ErrorsOf(with_foot({{"lateral_offset", 0.7}})),
              ElementsAre("x.json: /release/ejectors/0/lateral_offset: must lie within the store's maximum radius (0.625 ft)"));
  EXPECT_THAT(ErrorsOf(SingleStoreWith("/release/hook_delay_s", -1.0)),
              ElementsAre("x.json: /release/hook_delay_s = -1.0: must be >= 0"));
  EXPECT_THAT(ErrorsOf(SingleStoreWith("/release/yaw_rate_deg_s", 400.0)),
              ElementsAre("x.json: /release/yaw_rate_deg_s = 400.0: must be <= 360"));
  EXPECT_THAT(ErrorsOf(SingleStoreWith("/release/lateral_velocity", "fast")),
              ElementsAre("x.json: /release/lateral_velocity = \"fast\": must be a number"));
}

TEST(ConfigReader, FieldEvaluationDefaultsToDirect) {
  Diagnostics diagnostics;
  EXPECT_EQ(ParseConfiguration(ReadBundled("single_sc_unfinned.json"), diagnostics).trajectory.field_evaluation,
            FieldEvaluationMode::kDirect);
  EXPECT_EQ(ParseConfiguration(SingleStoreWith("/trajectory/field_evaluation", "tabulated"), diagnostics).trajectory.field_evaluation,
            FieldEvaluationMode::kTabulated);
  EXPECT_EQ(ParseConfiguration(SingleStoreWith("/trajectory/field_evaluation", "auto"), diagnostics).trajectory.field_evaluation,
            FieldEvaluationMode::kAuto);
  EXPECT_TRUE(diagnostics.Format("x.json").empty());
}

TEST(ConfigErrors, FieldEvaluationIsOneOfThree) {
  EXPECT_THAT(ErrorsOf(SingleStoreWith("/trajectory/field_evaluation", "fast")),
              ElementsAre("x.json: /trajectory/field_evaluation = \"fast\": must be one of \"direct\", \"tabulated\", \"auto\""));
}

}  // namespace
}  // namespace storesep::config
