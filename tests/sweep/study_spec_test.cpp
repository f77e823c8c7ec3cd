// The study spec reader: exact error messages (file, JSON pointer, rule) and range expansion.

#include <sys/stat.h>

#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "engine/config/json_file.hpp"
#include "engine/trajectory/history_channels.hpp"
#include "sweep/parameters.hpp"
#include "sweep/study_spec.hpp"
#include "tests/sweep/sweep_test_support.hpp"

namespace storesep::sweep {
namespace {

using nlohmann::json;
using testing::ScratchFolder;
using testing::WriteSpec;

std::vector<std::string> ErrorsOf(const json& spec) {
  // One folder per test: ctest runs the tests of this file as parallel processes.
  const auto folder = ScratchFolder(std::string("spec_errors_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  return LoadStudySpec(WriteSpec(folder, spec), "studies/x.json").errors;
}

TEST(StudySpec, ReportsEachStructuralErrorWithPointerAndRule) {
  const json spec = {
      {"sweep", {{"design", "grid"}, {"axes", {{{"parameter", "mahc"}, {"values", {0.4}}},
                                               {{"parameter", "alpha_deg"}, {"from", 0}, {"to", 4}},
                                               {{"pointer", "flight/mach"}, {"values", {1, "a"}}}}}}},
      {"monte_carlo", {{"samples", 0}, {"seed", -1},
                       {"dispersions", {{{"parameter", "mass"}, {"normal", {{"mean", 15}, {"stddev", -1}}}},
                                        {{"parameter", "cg_x"}, {"uniform", {{"min", 1}, {"max", 1}}}}}}}},
      {"outputs", {{"chanels", {"dzeta_m"}}}},
  };
  const std::vector<std::string> expected = {
      "studies/x.json: /sweep/axes/0/parameter = \"mahc\": unknown parameter (known: mach, alpha_deg, altitude, "
      "flight_path_deg, sideslip_deg, load_factor, aircraft_pitch_rate_deg_s, aircraft_roll_rate_deg_s, ejection_velocity, "
      "ejection_pitch_rate_deg_s, ejector_force_scale, released_store, cg_x, cg_y, "
      "cg_z, mass, ixx, iyy, izz, fin_roll_deg, lateral_velocity, store_yaw_rate_deg_s, store_roll_rate_deg_s, "
      "ejector_cant_deg, hook_delay_s)",
      "studies/x.json: /sweep/axes/1: a range must give exactly one of \"step\" or \"count\"",
      "studies/x.json: /sweep/axes/2/pointer = \"flight/mach\": must be a JSON pointer starting with \"/\"",
      "studies/x.json: /sweep/axes/2/values/1 = \"a\": must be a finite number",
      "studies/x.json: /monte_carlo/samples = 0: must be >= 1",
      "studies/x.json: /monte_carlo/seed = -1: must be an integer >= 0",
      "studies/x.json: /monte_carlo/dispersions/0/normal/stddev = -1: must be > 0",
      "studies/x.json: /monte_carlo/dispersions/1/uniform/max = 1: must be > \"min\"",
      "studies/x.json: /outputs/chanels: unknown key (did you mean \"channels\"?)",
  };
  EXPECT_EQ(ErrorsOf(spec), expected);
}

TEST(StudySpec, RejectsAnUnknownChannelListingTheKnownOnes) {
  const json spec = {{"outputs", {{"channels", {"dzeta_m", "w_mps"}}}}};
  const std::vector<std::string> errors = ErrorsOf(spec);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].rfind("studies/x.json: /outputs/channels/1 = \"w_mps\": is not a history channel (one of dxi_m, "
                            "deta_m, dzeta_m,", 0), 0u) << errors[0];
  // The whole table, to its last channel.
  EXPECT_NE(errors[0].find(std::string(trajectory::HistoryChannelDefinitions().back().name) + ")"), std::string::npos)
      << errors[0];
  EXPECT_NE(errors[0].find("nearest_component, "), std::string::npos) << errors[0];
}

TEST(StudySpec, RejectsUnknownKeysAndDesignMismatches) {
  const json spec = {{"sweeep", json::object()},
                     {"sweep", {{"design", "latin_hypercube"}, {"points", 8},
                                {"axes", {{{"parameter", "mach"}, {"values", {0.4, 0.5}}},
                                          {{"parameter", "released_store"}, {"from", 0}, {"to", 1}}}}}}};
  const std::vector<std::string> expected = {
      "studies/x.json: /sweep/axes/0/values = [0.4,0.5]: applies only to the grid and zip designs (this design takes "
      "\"from\" and \"to\")",
      "studies/x.json: /sweep/axes/0: missing required key \"from\"",
      "studies/x.json: /sweep/axes/0: missing required key \"to\"",
      "studies/x.json: /sweep/axes/1: released_store cannot be sampled by a latin_hypercube or sobol design",
      // No suggestion: "sweep" is present, so "sweeep" is not its misspelling.
      "studies/x.json: /sweeep: unknown key",
  };
  EXPECT_EQ(ErrorsOf(spec), expected);
}

TEST(StudySpec, ZipNeedsEqualLengthsAndCorrelationsNeedNormals) {
  const json spec = {
      {"sweep", {{"design", "zip"}, {"axes", {{{"parameter", "mach"}, {"values", {0.4, 0.5}}},
                                              {{"parameter", "alpha_deg"}, {"values", {1, 2, 3}}}}}}},
      {"monte_carlo", {{"samples", 2}, {"seed", 1},
                       {"dispersions", {{{"parameter", "mass"}, {"normal", {{"mean", 15}, {"stddev", 1}}}},
                                        {{"parameter", "cg_x"}, {"uniform", {{"min", -1}, {"max", 1}}}}}},
                       {"correlations", {{{"between", {"mass", "cg_x"}}, {"coefficient", 0.5}},
                                         {{"between", {"mass", "ixx"}}, {"coefficient", 1.5}}}}}}};
  const std::vector<std::string> expected = {
      "studies/x.json: /sweep/axes/1: a zip design needs as many values on every axis (3 here, 2 on the first)",
      "studies/x.json: /monte_carlo/correlations/0/between/1 = \"cg_x\": correlations apply only to \"normal\" dispersions",
      "studies/x.json: /monte_carlo/correlations/1/coefficient = 1.5: must be < 1",
      "studies/x.json: /monte_carlo/correlations/1/between/1 = \"ixx\": is not a dispersion of this study",
  };
  EXPECT_EQ(ErrorsOf(spec), expected);
}

TEST(StudySpec, SobolIndicesSamplingNeedsWholeRowsAndIndependentDispersions) {
  const json dispersions = {{{"parameter", "mass"}, {"normal", {{"mean", 15}, {"stddev", 1}}}},
                            {{"parameter", "cg_x"}, {"normal", {{"mean", 1}, {"stddev", 0.1}}}},
                            {{"parameter", "ixx"}, {"uniform", {{"min", 1}, {"max", 2}}}}};
  // 3 dispersions: rows of 5 samples (A, B, AB_1, AB_2, AB_3).
  const json good = {{"monte_carlo", {{"samples", 20}, {"seed", 1}, {"sampling", "sobol_indices"}, {"dispersions", dispersions}}}};
  EXPECT_EQ(ErrorsOf(good), std::vector<std::string>{});
  const json bad = {{"monte_carlo", {{"samples", 21}, {"seed", 1}, {"sampling", "sobol_indices"}, {"dispersions", dispersions},
                                     {"correlations", {{{"between", {"mass", "cg_x"}}, {"coefficient", 0.5}}}}}}};
  const std::vector<std::string> expected = {
      "studies/x.json: /monte_carlo/correlations = [{\"between\":[\"mass\",\"cg_x\"],\"coefficient\":0.5}]: must be absent with "
      "sampling \"sobol_indices\" (its inputs must be independent)",
      "studies/x.json: /monte_carlo/samples = 21: must be a multiple of k + 2 = 5 with sampling \"sobol_indices\" (3 dispersions: "
      "rows of A, B and one AB_i each)",
  };
  EXPECT_EQ(ErrorsOf(bad), expected);
  const json none = {{"monte_carlo", {{"samples", 4}, {"seed", 1}, {"sampling", "sobol_indices"}}}};
  EXPECT_EQ(ErrorsOf(none), std::vector<std::string>{"studies/x.json: /monte_carlo/sampling = \"sobol_indices\": \"sobol_indices\" needs at least one dispersion"});
  const json typo = {{"monte_carlo", {{"samples", 4}, {"seed", 1}, {"sampling", "saltelli"}}}};
  EXPECT_EQ(ErrorsOf(typo).size(), 1u);
}

TEST(StudySpec, BaseConfigErrorsNameTheBaseFile) {
  const auto folder = ScratchFolder("spec_base");
  std::ofstream(folder / "spec.json") << R"({"base": {"config": "missing.json"}})";
  const auto load = LoadStudySpec(folder / "spec.json", "studies/spec.json");
  // The base file's error, then which spec and key named it.
  ASSERT_EQ(load.errors.size(), 2u);
  EXPECT_EQ(load.errors[0], "studies/missing.json: cannot open file: no such file");
  EXPECT_EQ(load.errors[1], "studies/spec.json: /base/config: the base configuration studies/missing.json could not be "
                            "read (see above)");

  const json bad_override = {{"base", {{"overrides", {{"/flihgt/mach", 0.5}}}}}};
  const auto errors = LoadStudySpec(WriteSpec(folder, bad_override), "studies/spec.json").errors;
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], "studies/spec.json: /base/overrides/~1flihgt~1mach: no such object in " +
                           (std::filesystem::path("studies") / std::filesystem::relative(testing::kSource / "configs/single_sc_finned.json", folder))
                               .lexically_normal()
                               .string());
}

// Issue 14 fuzzing: 1500 copies of one axis printed one line per earlier copy (a million lines,
// validate ran past its timeout); each repeat is now one line naming the first.
TEST(StudySpec, ARepeatedAxisIsReportedOnceAgainstTheFirst) {
  json axes = json::array();
  for (int i = 0; i < 4; ++i) axes.push_back({{"parameter", "mach"}, {"values", {0.4}}});
  EXPECT_EQ(ErrorsOf({{"sweep", {{"design", "grid"}, {"axes", axes}}}}),
            (std::vector<std::string>{"studies/x.json: /sweep/axes/1: sweeps \"mach\" again (already /sweep/axes/0)",
                                      "studies/x.json: /sweep/axes/2: sweeps \"mach\" again (already /sweep/axes/0)",
                                      "studies/x.json: /sweep/axes/3: sweeps \"mach\" again (already /sweep/axes/0)"}));
}

// Issue 14 fuzzing: a 1 MB base.config was echoed whole in "NAME: cannot open file", without the spec's
// name or pointer.
TEST(StudySpec, AnOverlongBaseConfigNameIsRefusedAtItsPointer) {
  // Parsed directly: ErrorsOf's WriteSpec points base.config at a bundled configuration.
  config::Diagnostics diagnostics;
  ParseStudySpec({{"base", {{"config", std::string(5000, 'a') + ".json"}}}}, ".", "studies/x.json", diagnostics);
  const std::vector<std::string> errors = diagnostics.Format("studies/x.json");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].rfind("studies/x.json: /base/config = \"aaaa", 0), 0u) << errors[0];
  EXPECT_NE(errors[0].find(": is 5005 characters long, more than the limit of 4096 for a file name"), std::string::npos)
      << errors[0];
  EXPECT_LT(errors[0].size(), 300u);
}

TEST(StudySpec, InvalidPointersAreRefusedWhenTheSpecIsRead) {
  // "~" must be followed by "0" or "1" (RFC 6901 section 3); "/~" used to throw from json_pointer
  // when the overrides were applied (an internal error, exit 1).
  const std::string rule =
      "is not a valid JSON pointer: \"~\" must be followed by \"0\" or \"1\" (RFC 6901; write \"~0\" for \"~\" and "
      "\"~1\" for \"/\" in a key)";
  EXPECT_EQ(ErrorsOf({{"base", {{"overrides", {{"/~", 1}}}}}}),
            (std::vector<std::string>{"studies/x.json: /base/overrides/~1~0: " + rule}));
  EXPECT_EQ(ErrorsOf({{"sweep", {{"axes", {{{"pointer", "/flight/mach~2"}, {"values", {0.5}}}}}}}}),
            (std::vector<std::string>{"studies/x.json: /sweep/axes/0/pointer = \"/flight/mach~2\": " + rule}));
  EXPECT_EQ(ErrorsOf({{"monte_carlo", {{"seed", 1}, {"dispersions", {{{"pointer", "/flight/~"}, {"normal", {{"mean", 0.5}, {"stddev", 0.01}}}}}}}}}),
            (std::vector<std::string>{"studies/x.json: /monte_carlo/dispersions/0/pointer = \"/flight/~\": " + rule}));
  // Escapes that RFC 6901 allows still work.
  EXPECT_TRUE(ErrorsOf({{"base", {{"overrides", {{"/flight/mach", 0.5}}}}}}).empty());
}

// Issue 14: mean 15.53, stddev 0.01, bounds 20..21 is 447 standard deviations out; its
// probability, about exp(-447²/2), is far below every double. It used to pass the reader and
// overflow in Boost's Φ⁻¹(1) at draw time (exit 1); 30 standard deviations out is sampled.
TEST(StudySpec, RefusesATruncatedNormalWhoseProbabilityUnderflows) {
  const auto spec_with = [](double min, double max) {
    return json{{"monte_carlo", {{"seed", 1}, {"dispersions", {{{"parameter", "mass"},
                {"truncated_normal", {{"mean", 15.53}, {"stddev", 0.01}, {"min", min}, {"max", max}}}}}}}}};
  };
  EXPECT_EQ(ErrorsOf(spec_with(20, 21)),
            (std::vector<std::string>{"studies/x.json: /monte_carlo/dispersions/0/truncated_normal: [min, max] = [20, 21] "
                                      "starts 447 standard deviations from the mean: its probability mass underflows double "
                                      "(below 2.225e-308), so no draw can be mapped into it"}));
  EXPECT_EQ(ErrorsOf(spec_with(11.06, 11.07)).size(), 1u);  // the same below the mean
  EXPECT_TRUE(ErrorsOf(spec_with(15.83, 15.84)).empty());
}

TEST(StudySpec, BaseConfigMustBeANamedRegularFileBelowTheSizeLimit) {
  const auto folder = ScratchFolder("spec_base_regular");
  const auto errors_with_base = [&](const std::string& config) {
    std::ofstream(folder / "spec.json") << json{{"base", {{"config", config}}}}.dump();
    auto errors = LoadStudySpec(folder / "spec.json", "studies/spec.json").errors;
    // After the base file's own error comes the line naming the spec's key (BaseConfigErrorsNameTheBaseFile).
    if (errors.size() == 2 && errors[1].starts_with("studies/spec.json: /base/config: the base configuration ")) {
      errors.pop_back();
    }
    return errors;
  };
  EXPECT_EQ(errors_with_base(""),
            (std::vector<std::string>{
                "studies/spec.json: /base/config = \"\": must name the base configuration file (the name is empty)"}));
  // /dev/zero never ends and a FIFO blocks until a writer comes: both used to be read for ever.
  EXPECT_EQ(errors_with_base("/dev/zero"),
            (std::vector<std::string>{"/dev/zero: cannot read: not a regular file (a device, FIFO or socket)"}));
  const auto fifo = folder / "pipe.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(errors_with_base("pipe.json"),
            (std::vector<std::string>{"studies/pipe.json: cannot read: not a regular file (a device, FIFO or socket)"}));
  EXPECT_EQ(errors_with_base("."), (std::vector<std::string>{"studies/: cannot read: not a regular file (a directory)"}));
  // A sparse file just over the limit is refused from its size, without reading it.
  const auto huge = folder / "huge.json";
  std::ofstream(huge) << "{}";
  std::filesystem::resize_file(huge, config::kMaxJsonFileBytes + 1);
  EXPECT_EQ(errors_with_base("huge.json"),
            (std::vector<std::string>{"studies/huge.json: file is 67108865 bytes, above the limit of 67108864 bytes for a "
                                      "JSON input"}));
}

TEST(StudySpec, CriteriaFollowTheConfigurationRulesAndReplaceTheBaseCriteria) {
  EXPECT_EQ(ErrorsOf({{"criteria", {{"max_abs_pitch_deg", 200}, {"vertical_displacement", {{"below", 2}}}, {"min_mis_distance", 1}}}}),
            (std::vector<std::string>{
                "studies/x.json: /criteria/vertical_displacement: missing required key \"by_time_s\"",
                "studies/x.json: /criteria/max_abs_pitch_deg = 200: must be <= 180",
                "studies/x.json: /criteria/min_mis_distance: unknown key (did you mean \"min_miss_distance\"?)"}));
  // single_sc_finned.json carries its own criteria; the study's replace them as a whole.
  const auto folder = ScratchFolder("spec_criteria");
  const auto load = LoadStudySpec(WriteSpec(folder, {{"criteria", {{"min_miss_distance", 0.0833}}}}), "x.json");
  ASSERT_TRUE(load.spec) << load.errors.front();
  EXPECT_EQ(load.spec->base_document["clearance"]["criteria"], (json{{"min_miss_distance", 0.0833}}));
  EXPECT_EQ(load.spec->base_document["clearance"]["fin_thickness"], 0.02);  // the rest of /clearance stays
}

TEST(StudySpec, RangesExpandInclusivelyByStepAndByCount) {
  const auto folder = ScratchFolder("spec_ranges");
  const StudySpec spec = testing::SpecOrDie(
      folder, {{"sweep", {{"axes", {{{"parameter", "mach"}, {"from", 0.4}, {"to", 0.8}, {"step", 0.1}},
                                    {{"parameter", "alpha_deg"}, {"from", -2}, {"to", 4}, {"count", 4}}}}}}});
  ASSERT_EQ(spec.sweep.axes.size(), 2u);
  const auto& mach = spec.sweep.axes[0].values;
  ASSERT_EQ(mach.size(), 5u);
  EXPECT_DOUBLE_EQ(mach[4].get<double>(), 0.8);
  const auto& alpha = spec.sweep.axes[1].values;
  ASSERT_EQ(alpha.size(), 4u);
  EXPECT_DOUBLE_EQ(alpha[1].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(alpha[3].get<double>(), 4.0);
}

TEST(Parameters, StoreShortcutsFollowTheReleasedStoreType) {
  json document = {{"release", {{"store", "S2"}}},
                   {"stores", {{{"name", "S1"}, {"type", "A"}}, {{"name", "S2"}, {"type", "B/x"}}}},
                   {"store_types", {{"A", {{"mass", 1}}}, {"B/x", {{"mass", 2}}}}}};
  ApplyParameter(document, {"cg_x", "cg_x", ""}, 0.25);
  EXPECT_EQ(document["store_types"]["B/x"]["cg_offset"]["x"], 0.25);
  EXPECT_FALSE(document["store_types"]["A"].contains("cg_offset"));
  EXPECT_THROW(ApplyParameter(document, {"x", "", "/flihgt/mach"}, 0.5), std::invalid_argument);
  document["release"]["store"] = "S9";
  EXPECT_THROW(ApplyParameter(document, {"mass", "mass", ""}, 3.0), std::invalid_argument);
}

TEST(Parameters, ReleaseAndEjectorShortcutsOfIssue16) {
  json document = json::parse(R"({"release": {"store": "S1", "ejectors": [
      {"x_aft_of_nose": 3.0, "stroke": 0.3, "force": 100.0},
      {"x_aft_of_nose": 5.0, "stroke": 0.3, "cant_deg": 2.0,
       "force_time_table": {"time_s": [0.0, 0.01], "force": [200.0, 0.0]}}]}})");
  ApplyParameter(document, {"ejector_cant_deg", "ejector_cant_deg", ""}, -5.0);
  EXPECT_EQ(document["release"]["ejectors"][0]["cant_deg"], -5.0);  // every foot, added where absent
  EXPECT_EQ(document["release"]["ejectors"][1]["cant_deg"], -5.0);
  ApplyParameter(document, {"ejector_force_scale", "ejector_force_scale", ""}, 2.0);
  EXPECT_EQ(document["release"]["ejectors"][0]["force"], 200.0);
  EXPECT_EQ(document["release"]["ejectors"][1]["force_time_table"]["force"][0], 400.0);  // time tables too
  const std::vector<std::pair<std::string, std::string>> pointers = {{"lateral_velocity", "/release/lateral_velocity"},
                                                                     {"store_yaw_rate_deg_s", "/release/yaw_rate_deg_s"},
                                                                     {"store_roll_rate_deg_s", "/release/roll_rate_deg_s"},
                                                                     {"hook_delay_s", "/release/hook_delay_s"}};
  for (const auto& [shortcut, pointer] : pointers) {
    ASSERT_TRUE(IsShortcut(shortcut)) << shortcut;
    ApplyParameter(document, {shortcut, shortcut, ""}, 0.5);
    EXPECT_EQ(document[json::json_pointer(pointer)], 0.5) << shortcut;
  }
  EXPECT_EQ(ParameterUnit({"lateral_velocity", "lateral_velocity", ""}, "US"), "ft/s");
  EXPECT_EQ(ParameterUnit({"lateral_velocity", "lateral_velocity", ""}, "SI"), "m/s");
  EXPECT_EQ(ParameterUnit({"store_yaw_rate_deg_s", "store_yaw_rate_deg_s", ""}, "SI"), "deg/s");
  EXPECT_EQ(ParameterUnit({"store_roll_rate_deg_s", "store_roll_rate_deg_s", ""}, "US"), "deg/s");
  EXPECT_EQ(ParameterUnit({"ejector_cant_deg", "ejector_cant_deg", ""}, "US"), "deg");
  EXPECT_EQ(ParameterUnit({"hook_delay_s", "hook_delay_s", ""}, "SI"), "s");
  json no_ejectors = json::parse(R"({"release": {"store": "S1"}})");
  EXPECT_THROW(ApplyParameter(no_ejectors, {"ejector_cant_deg", "ejector_cant_deg", ""}, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace storesep::sweep
