// The executor and the study runner with the closed-form free-fall stand-in trajectory: one
// AirframeFlow build per cache key, identical files on 1 and 2 threads, failures recorded without
// stopping, a resumed study equal to an uninterrupted one, and a thread count local to the study.

#include <atomic>
#include <cstring>
#include <fstream>

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include "engine/common/units.hpp"
#include "tests/sweep/free_fall_run.hpp"
#include "sweep/field_evaluation_policy.hpp"
#include "sweep/study_runner.hpp"
#include "tests/sweep/sweep_test_support.hpp"

namespace storesep::sweep {
namespace {

using nlohmann::json;
using testing::ReadAllDatasets;
using testing::ReadDoubles;
using testing::ReadStrings;
using testing::ScratchFolder;
using testing::SpecOrDie;

// 2 Mach x 2 alpha x 50 Monte Carlo samples = 200 runs.
json StudyDocument() {
  return {{"name", "executor test"},
          {"base", {{"overrides", {{"/trajectory/end_time_s", 0.2}}}}},
          {"sweep", {{"design", "grid"},
                     {"axes", {{{"parameter", "mach"}, {"values", {0.4, 0.6}}},
                               {{"parameter", "alpha_deg"}, {"values", {0.0, 4.0}}}}}}},
          {"monte_carlo", {{"samples", 50}, {"seed", 42},
                           {"dispersions", {{{"parameter", "ejection_velocity"}, {"normal", {{"mean", 10.0}, {"stddev", 1.0}}}},
                                            {{"parameter", "cg_x"}, {"uniform", {{"min", -0.1}, {"max", 0.1}}}}}}}},
          {"outputs", {{"output_interval_s", 0.01}, {"channels", {"dzeta_m", "dtheta_deg", "vzeta_mps"}}}}};
}

struct CountingBuilder {
  std::shared_ptr<std::atomic<int>> builds = std::make_shared<std::atomic<int>>(0);
  std::shared_ptr<std::atomic<int>> wing_solves = std::make_shared<std::atomic<int>>(0);
  FlowBuilder Builder() const {
    return [counter = builds, solves = wing_solves](const config::Configuration& c,
                                                    std::shared_ptr<const flow::WingPylonSolution> shared_wing) {
      ++*counter;
      if (!shared_wing) ++*solves;
      auto flow = BuildAirframeFlow(c, shared_wing);
      // The shared solution is used as is, never re-solved.
      if (shared_wing && flow->WingPylon().Solution() != shared_wing) throw std::logic_error("shared solution not used");
      return flow;
    };
  }
};

StudyOptions Options(int threads, const FlowBuilder& builder) {
  StudyOptions options;
  options.threads = threads;
  options.make_run = [] { return RunFunction(FreeFallTrajectory); };
  options.build_flow = builder;
  options.info = {.run_function = kFreeFallRunName};
  return options;
}

TEST(Executor, BuildsEachAirframeFlowOnceAndGivesTheSameFileOnOneAndTwoThreads) {
  const auto folder = ScratchFolder("executor_cache");
  const StudyPlan plan = PlanStudy(SpecOrDie(folder, StudyDocument()));
  ASSERT_EQ(plan.runs.size(), 200u);
  ASSERT_EQ(plan.flows.size(), 4u);

  CountingBuilder two_threads;
  const StudyOutcome outcome = RunStudy(plan, folder / "two.h5", Options(2, two_threads.Builder()));
  EXPECT_TRUE(outcome.complete);
  EXPECT_EQ(outcome.executed, 200u);
  EXPECT_EQ(outcome.failed, 0u);
  EXPECT_EQ(*two_threads.builds, 4);
  EXPECT_EQ(outcome.flows_built, 4u);
  // One wing-pylon lattice per Mach number serves both alphas.
  EXPECT_EQ(*two_threads.wing_solves, 2);
  EXPECT_EQ(outcome.wing_solutions_built, 2u);
  EXPECT_FALSE(std::filesystem::exists(LogPathOf(folder / "two.h5")));

  CountingBuilder one_thread;
  RunStudy(plan, folder / "one.h5", Options(1, one_thread.Builder()));
  EXPECT_EQ(*one_thread.builds, 4);
  EXPECT_EQ(*one_thread.wing_solves, 2);
  const auto a = ReadAllDatasets(folder / "one.h5");
  const auto b = ReadAllDatasets(folder / "two.h5");
  ASSERT_GT(a.size(), 30u);
  EXPECT_EQ(a, b);

  // The realized inputs reached the runs: the end-of-history drop is the free-fall formula of
  // each run's own ejection velocity (ft/s in this US configuration).
  const auto velocity_ftps = ReadDoubles(folder / "one.h5", "inputs/ejection_velocity");
  const auto dzeta = ReadDoubles(folder / "one.h5", "history/dzeta_m");
  ASSERT_EQ(plan.time_count, 21u);
  for (std::size_t run = 0; run < 200; run += 37) {
    const double t = 0.2, w0 = velocity_ftps[run] * units::kMetresPerFoot;
    const double expected = 0.625 * units::kMetresPerFoot + w0 * t + 0.5 * units::kStandardGravity_mps2 * t * t;
    EXPECT_NEAR(dzeta[run * 21 + 20], expected, 1e-12) << run;
  }
  const auto status = ReadStrings(folder / "one.h5", "runs/status");
  EXPECT_EQ(std::count(status.begin(), status.end(), "reached_end_time"), 200);
}

// The default builder of a study (CachedFlowBuilder) fits each body shape once per Mach number:
// single_sc_finned.json has two shapes (fuselage, store), so the 4 flows of 2 Mach numbers x 2
// alphas need 4 fits, not 8 (tests/flow_field/body_source_fit_cache_test.cpp: the flows are bit for
// bit those built without the cache).
TEST(Executor, DefaultBuilderFitsEachBodyShapeOncePerMachNumber) {
  const auto folder = ScratchFolder("executor_fits");
  json document = StudyDocument();
  document["monte_carlo"]["samples"] = 2;
  const StudyPlan plan = PlanStudy(SpecOrDie(folder, document));
  ASSERT_EQ(plan.flows.size(), 4u);
  auto fits = std::make_shared<flow::BodySourceFitCache>();
  const StudyOutcome outcome = RunStudy(plan, folder / "one.h5", Options(1, CachedFlowBuilder(fits)));
  EXPECT_EQ(outcome.flows_built, 4u);
  EXPECT_EQ(fits->Computed(), 4u);
  EXPECT_EQ(fits->Hits(), 4u);
  auto shared = std::make_shared<flow::BodySourceFitCache>();
  RunStudy(plan, folder / "two.h5", Options(2, CachedFlowBuilder(shared)));
  EXPECT_EQ(shared->Size(), 4u);  // two threads may race to one fit; one is kept
  EXPECT_EQ(shared->Computed() + shared->Hits(), 8u);
  EXPECT_EQ(ReadAllDatasets(folder / "one.h5"), ReadAllDatasets(folder / "two.h5"));
}

// The thread count is the study's own: its runs see an arena of that concurrency, and the
// process-wide TBB limit (what tbb::global_control would have changed) stays as it was.
TEST(Executor, RunsInItsOwnArenaAndLeavesTheProcessWideLimitAlone) {
  const std::size_t process_limit = tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
  if (process_limit < 2) GTEST_SKIP() << "one hardware thread: a 1-thread study cannot be told apart";
  const auto folder = ScratchFolder("executor_arena");
  json document = StudyDocument();
  document["monte_carlo"]["samples"] = 2;
  const StudyPlan plan = PlanStudy(SpecOrDie(folder, document));
  auto arena_concurrency = std::make_shared<std::atomic<int>>(0);
  auto limit_during_runs = std::make_shared<std::atomic<std::size_t>>(0);
  StudyOptions options = Options(1, CountingBuilder().Builder());
  options.make_run = [arena_concurrency, limit_during_runs] {
    return RunFunction([arena_concurrency, limit_during_runs](const config::Configuration& c, const flow::AirframeFlow& f) {
      *arena_concurrency = tbb::this_task_arena::max_concurrency();
      *limit_during_runs = tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
      return FreeFallTrajectory(c, f);
    });
  };
  const StudyOutcome outcome = RunStudy(plan, folder / "one.h5", options);
  EXPECT_EQ(outcome.executed, plan.runs.size());
  EXPECT_EQ(*arena_concurrency, 1);
  EXPECT_EQ(*limit_during_runs, process_limit);
}

TEST(Executor, RecordsFailuresAndGoesOn) {
  const auto folder = ScratchFolder("executor_failures");
  json document = StudyDocument();
  // Mach 1.2 is outside the configuration's rules: those runs are invalid_input, never run.
  document["sweep"]["axes"][0]["values"] = {0.4, 1.2};
  document["monte_carlo"]["samples"] = 10;
  const StudyPlan plan = PlanStudy(SpecOrDie(folder, document));
  EXPECT_EQ(plan.invalid_runs, 20u);
  StudyOptions options = Options(2, BuildAirframeFlow);
  options.make_run = [] {
    return RunFunction([](const config::Configuration& c, const flow::AirframeFlow& f) {
      const double w = c.release->ejection_velocity_mps / units::kMetresPerFoot;
      if (w > 10.8) throw std::runtime_error("fake solver blew up");
      if (w < 9.2) throw std::invalid_argument("fake: ejection too slow");
      return FreeFallTrajectory(c, f);
    });
  };
  const StudyOutcome outcome = RunStudy(plan, folder / "out.h5", options);
  ASSERT_TRUE(outcome.complete);
  const auto status = ReadStrings(folder / "out.h5", "runs/status");
  const auto message = ReadStrings(folder / "out.h5", "runs/message");
  const auto velocity = ReadDoubles(folder / "out.h5", "inputs/ejection_velocity");
  const auto mach = ReadDoubles(folder / "out.h5", "inputs/mach");
  std::size_t failed = 0;
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    if (mach[i] > 1.0) {
      EXPECT_EQ(status[i], "invalid_input");
      EXPECT_EQ(message[i], "run " + std::to_string(i) + ": /flight/mach = 1.2: must be < 1");
    } else if (velocity[i] > 10.8) {
      EXPECT_EQ(status[i], "internal_error");
      EXPECT_EQ(message[i], "exception: fake solver blew up");
    } else if (velocity[i] < 9.2) {
      EXPECT_EQ(status[i], "invalid_input");
      EXPECT_EQ(message[i], "fake: ejection too slow");
    } else {
      EXPECT_EQ(status[i], "reached_end_time");
      continue;
    }
    ++failed;
  }
  EXPECT_GT(failed, 20u);  // some runs of each kind fail
  EXPECT_LT(failed, plan.runs.size());
  EXPECT_EQ(outcome.failed, failed);
  // Runs that never produced a history have NaN rows and zero valid length.
  const auto valid = ReadAllDatasets(folder / "out.h5").at("runs/time_valid_length");
  std::vector<std::int64_t> length(plan.runs.size());
  std::memcpy(length.data(), valid.data(), valid.size());
  for (std::size_t i = 0; i < plan.runs.size(); ++i) EXPECT_EQ(length[i] == 0, status[i] != "reached_end_time") << i;
}

// Issue 14: a valid document the model cannot build (Mach 0.999999: the Prandtl-Glauert stretch
// makes every body need more than 5000 point sources) is recorded invalid_input with the pointer of
// the input at fault, an InputError, never internal_error.
TEST(Executor, AFlowTheModelCannotBuildIsAnInputErrorWithItsPointer) {
  const auto folder = ScratchFolder("executor_build_input_error");
  json document = StudyDocument();
  document["sweep"]["axes"] = {{{"parameter", "mach"}, {"values", {0.4, 0.999999}}}};
  document["monte_carlo"]["samples"] = 2;
  const StudyPlan plan = PlanStudy(SpecOrDie(folder, document));
  ASSERT_EQ(plan.invalid_runs, 0u);
  const StudyOutcome outcome = RunStudy(plan, folder / "out.h5", Options(1, BuildAirframeFlow));
  ASSERT_TRUE(outcome.complete);
  const auto status = ReadStrings(folder / "out.h5", "runs/status");
  const auto message = ReadStrings(folder / "out.h5", "runs/message");
  const auto mach = ReadDoubles(folder / "out.h5", "inputs/mach");
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    if (mach[i] > 0.9) {
      EXPECT_EQ(status[i], "invalid_input") << i;
      EXPECT_EQ(message[i].rfind("AirframeFlow: /shapes/", 0), 0u) << message[i];
      EXPECT_NE(message[i].find("source fit: more than 5000 sources"), std::string::npos) << message[i];
    } else {
      EXPECT_EQ(status[i], "reached_end_time") << i;
    }
  }
  EXPECT_EQ(outcome.failed, 2u);
}

// The method's own limit in a study: every flow's peak local Mach number is in /flows; under
// /flight/above_critical "refuse" (a study override like any other key) the runs of a
// supercritical flow are recorded invalid_input with the reason, and the others run.
TEST(Executor, RecordsEachFlowsPeakLocalMachAndRefusesSupercriticalRunsOnRequest) {
  const auto folder = ScratchFolder("executor_critical");
  json document = StudyDocument();
  document["base"]["overrides"]["/flight/above_critical"] = "refuse";
  document["sweep"]["axes"][0]["values"] = {0.4, 0.95};
  document["monte_carlo"]["samples"] = 3;
  const StudyPlan plan = PlanStudy(SpecOrDie(folder, document));
  ASSERT_EQ(plan.invalid_runs, 0u);
  ASSERT_EQ(plan.flows.size(), 4u);
  const StudyOutcome outcome = RunStudy(plan, folder / "out.h5", Options(2, BuildAirframeFlow));
  ASSERT_TRUE(outcome.complete);
  EXPECT_EQ(outcome.supercritical_flows.size(), 2u);
  const auto status = ReadStrings(folder / "out.h5", "runs/status");
  const auto message = ReadStrings(folder / "out.h5", "runs/message");
  const auto mach = ReadDoubles(folder / "out.h5", "inputs/mach");
  std::size_t refused = 0;
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    if (mach[i] > 0.9) {
      EXPECT_EQ(status[i], "invalid_input") << i;
      EXPECT_NE(message[i].find("/flight/above_critical = \"refuse\": peak local Mach"), std::string::npos) << message[i];
      EXPECT_NE(message[i].find("run " + std::to_string(i)), std::string::npos) << message[i];
      ++refused;
    } else {
      EXPECT_EQ(status[i], "reached_end_time") << i;
    }
  }
  EXPECT_EQ(refused, 6u);
  EXPECT_EQ(outcome.failed, refused);
  const auto flow_mach = ReadDoubles(folder / "out.h5", "flows/mach");
  const auto peak = ReadDoubles(folder / "out.h5", "flows/peak_local_mach");
  const auto flags = ReadAllDatasets(folder / "out.h5").at("flows/supercritical");
  std::vector<std::int64_t> supercritical(plan.flows.size());
  ASSERT_EQ(flags.size(), supercritical.size() * sizeof(std::int64_t));
  std::memcpy(supercritical.data(), flags.data(), flags.size());
  const auto where = ReadStrings(folder / "out.h5", "flows/peak_local_mach_at");
  for (std::size_t g = 0; g < plan.flows.size(); ++g) {
    EXPECT_EQ(supercritical[g], flow_mach[g] > 0.9 ? 1 : 0) << g;
    EXPECT_EQ(peak[g] > 1.0, flow_mach[g] > 0.9) << g << " " << peak[g];
    EXPECT_GT(peak[g], flow_mach[g]) << g;  // the flow speeds up somewhere on the airframe
    EXPECT_FALSE(where[g].empty()) << g;
  }

  // Under the default "warn" the same flows are flagged and every run runs.
  json warned = document;
  warned["base"]["overrides"].erase("/flight/above_critical");
  const StudyPlan warn_plan = PlanStudy(SpecOrDie(folder, warned));
  const StudyOutcome warn_outcome = RunStudy(warn_plan, folder / "warn.h5", Options(2, BuildAirframeFlow));
  EXPECT_EQ(warn_outcome.failed, 0u);
  EXPECT_EQ(warn_outcome.supercritical_flows.size(), 2u);
  EXPECT_EQ(ReadDoubles(folder / "warn.h5", "flows/peak_local_mach"), peak);
}

// Each flow's sideslip and aircraft rotation (issue 16 inputs of the flow key) are in /flows, so a
// flow group can be identified from the file: per run, its /flows row holds its own inputs.
TEST(Executor, RecordsEachFlowsSideslipAndAircraftRotation) {
  const auto folder = ScratchFolder("executor_flow_key_inputs");
  json document = StudyDocument();
  document["base"]["overrides"]["/flight/rotation_center"] = {{"xi", -12.0}, {"eta", 0.0}, {"zeta", 0.5}};
  document["sweep"]["axes"] = {{{"parameter", "sideslip_deg"}, {"values", {0.0, 3.0}}},
                               {{"parameter", "aircraft_pitch_rate_deg_s"}, {"values", {0.0, 6.0}}}};
  document["monte_carlo"]["samples"] = 2;
  const StudyPlan plan = PlanStudy(SpecOrDie(folder, document));
  ASSERT_EQ(plan.flows.size(), 4u);
  const StudyOutcome outcome = RunStudy(plan, folder / "out.h5", Options(2, BuildAirframeFlow));
  ASSERT_TRUE(outcome.complete);
  const auto file = folder / "out.h5";
  const auto sideslip = ReadDoubles(file, "inputs/sideslip_deg");
  const auto pitch_rate = ReadDoubles(file, "inputs/aircraft_pitch_rate_deg_s");
  const auto index_bytes = ReadAllDatasets(file).at("runs/flow_index");
  std::vector<std::int64_t> flow_index(sideslip.size());
  ASSERT_EQ(index_bytes.size(), flow_index.size() * sizeof(std::int64_t));
  std::memcpy(flow_index.data(), index_bytes.data(), index_bytes.size());
  const auto flow_sideslip = ReadDoubles(file, "flows/sideslip_deg");
  const auto w_xi = ReadDoubles(file, "flows/w_aircraft_xi_degps");
  const auto w_eta = ReadDoubles(file, "flows/w_aircraft_eta_degps");
  const auto w_zeta = ReadDoubles(file, "flows/w_aircraft_zeta_degps");
  const auto center_xi = ReadDoubles(file, "flows/rotation_center_xi_m");
  const auto center_zeta = ReadDoubles(file, "flows/rotation_center_zeta_m");
  const auto speed = ReadDoubles(file, "flows/rotation_speed_mps");
  ASSERT_EQ(flow_sideslip.size(), 4u);
  for (std::size_t i = 0; i < sideslip.size(); ++i) {
    const auto g = static_cast<std::size_t>(flow_index[i]);
    ASSERT_LT(g, flow_sideslip.size());
    EXPECT_NEAR(flow_sideslip[g], sideslip[i], 1e-12) << i;
    EXPECT_NEAR(w_eta[g], pitch_rate[i], 1e-12) << i;  // no roll: w = q_a along eta
    EXPECT_EQ(w_xi[g], 0.0);
    EXPECT_EQ(w_zeta[g], 0.0);
    const bool rotating = pitch_rate[i] != 0.0;
    // The base configuration is in US units; the file is SI. Without rotation the key holds zeros.
    EXPECT_NEAR(center_xi[g], rotating ? -12.0 * 0.3048 : 0.0, 1e-12) << i;
    EXPECT_NEAR(center_zeta[g], rotating ? 0.5 * 0.3048 : 0.0, 1e-12) << i;
    EXPECT_EQ(speed[g] > 100.0, rotating) << i << " " << speed[g];
  }
}

// "auto" decides per flow by its group's size; a refinement round (a few new runs of a flow the study
// tabulated) must continue with the mode that flow's runs recorded, not its own small group's.
TEST(Executor, AFlowARoundContinuesKeepsTheFieldEvaluationItsRunsRecorded) {
  const auto folder = ScratchFolder("executor_recorded_field_evaluation");
  json document = StudyDocument();
  document["field_evaluation"] = "auto";
  document["sweep"]["axes"] = {{{"parameter", "mach"}, {"values", {0.4}}}};
  document["monte_carlo"]["samples"] = 2;
  StudyPlan plan = PlanStudy(SpecOrDie(folder, document));
  ASSERT_EQ(plan.flows.size(), 1u);
  ASSERT_LT(plan.flows[0].runs.size(), kAutoTabulateMinRuns);
  // The builder records the mode it was asked for and builds the direct flow (a table would only
  // cost time here; which mode the executor resolved is what is under test).
  auto seen = std::make_shared<std::vector<config::FieldEvaluationMode>>();
  const FlowBuilder recording = [seen](const config::Configuration& c, std::shared_ptr<const flow::WingPylonSolution> wing) {
    seen->push_back(c.trajectory.field_evaluation);
    config::Configuration direct = c;
    direct.trajectory.field_evaluation = config::FieldEvaluationMode::kDirect;
    return BuildAirframeFlow(direct, wing);
  };
  struct DiscardingSink : RunSink {
    void Accept(const RunOutcome&) override {}
  } sink;
  ExecutorOptions options;
  options.threads = 1;
  const RunFunctionFactory free_fall = [] { return RunFunction(FreeFallTrajectory); };
  ExecuteRuns(plan, {}, free_fall, recording, sink, options);
  plan.recorded_field_evaluation = {{plan.flows[0].cache_key, "tabulated"}};
  ExecuteRuns(plan, {}, free_fall, recording, sink, options);
  ASSERT_EQ(seen->size(), 2u);
  EXPECT_EQ(seen->at(0), config::FieldEvaluationMode::kDirect);     // 2 runs: too few for a table
  EXPECT_EQ(seen->at(1), config::FieldEvaluationMode::kTabulated);  // as the study's runs recorded
}

// A sink that fails (the completion log on a full disk) stops the workers at once: every outcome
// computed after it would be lost. Main ran all 200 runs and only then rethrew.
TEST(Executor, AFailingSinkStopsTheWorkers) {
  const auto folder = ScratchFolder("executor_sink_failure");
  const StudyPlan plan = PlanStudy(SpecOrDie(folder, StudyDocument()));
  ASSERT_EQ(plan.runs.size(), 200u);
  struct FailingSink : RunSink {
    std::size_t accepted = 0;
    void Accept(const RunOutcome&) override {
      if (++accepted == 5) throw std::runtime_error("no space left");
    }
  } sink;
  const auto computed = std::make_shared<std::atomic<int>>(0);
  const RunFunctionFactory make_run = [computed] {
    return RunFunction([computed](const config::Configuration& configuration, const flow::AirframeFlow& flow) {
      ++*computed;
      return FreeFallTrajectory(configuration, flow);
    });
  };
  CountingBuilder builder;
  ExecutorOptions options;
  options.threads = 2;
  options.queue_capacity = 4;
  try {
    ExecuteRuns(plan, {}, make_run, builder.Builder(), sink, options);
    FAIL() << "the sink's failure was not rethrown";
  } catch (const std::runtime_error& error) {
    EXPECT_STREQ(error.what(), "no space left");
  }
  // When the fifth outcome fails, at most the 4 queued, one blocked on the full queue and one
  // computing per thread are past it: 5 + 4 + 2 + 2 runs. The two groups started first built their
  // flows; no other group starts.
  EXPECT_GE(*computed, 5);
  EXPECT_LE(*computed, 13);
  EXPECT_LE(*builder.builds, 2);
  EXPECT_EQ(sink.accepted, 5u);
}

TEST(Executor, ResumedStudyEqualsAnUninterruptedOne) {
  const auto folder = ScratchFolder("executor_resume");
  const StudyPlan plan = PlanStudy(SpecOrDie(folder, StudyDocument()));
  RunStudy(plan, folder / "whole.h5", Options(2, BuildAirframeFlow));

  const auto output = folder / "resumed.h5";
  StudyOptions first = Options(2, BuildAirframeFlow);
  first.max_runs = 73;
  const StudyOutcome interrupted = RunStudy(plan, output, first);
  EXPECT_FALSE(interrupted.complete);
  EXPECT_FALSE(std::filesystem::exists(output));
  EXPECT_EQ(interrupted.executed, 73u);
  // A torn record, as a kill during a write leaves it, is cut off on resume.
  {
    std::ofstream log(LogPathOf(output), std::ios::binary | std::ios::app);
    log << "RUNRECOR\x05\0\0\0\0\0\0\0garbage";
  }
  CountingBuilder builder;
  const StudyOutcome resumed = RunStudy(plan, output, Options(1, builder.Builder()));
  EXPECT_TRUE(resumed.complete);
  EXPECT_EQ(resumed.resumed, 73u);
  EXPECT_EQ(resumed.executed, 127u);
  EXPECT_EQ(ReadAllDatasets(output), ReadAllDatasets(folder / "whole.h5"));

  // A finished output is never overwritten, and a log of another spec is never resumed.
  EXPECT_THROW(RunStudy(plan, output, Options(1, BuildAirframeFlow)), std::runtime_error);
  json other = StudyDocument();
  other["monte_carlo"]["seed"] = 43;
  const StudyPlan other_plan = PlanStudy(SpecOrDie(folder, other));
  StudyOptions partial = Options(1, BuildAirframeFlow);
  partial.max_runs = 1;
  RunStudy(plan, folder / "mixed.h5", partial);
  EXPECT_THROW(RunStudy(other_plan, folder / "mixed.h5", Options(1, BuildAirframeFlow)), std::runtime_error);
}

TEST(Planner, CacheKeyIgnoresMassPropertiesButNotTheFlightCondition) {
  const auto folder = ScratchFolder("planner_keys");
  json document = StudyDocument();
  document["monte_carlo"]["dispersions"].push_back({{"parameter", "mass"}, {"normal", {{"mean", 15.5}, {"stddev", 0.5}}}});
  const StudyPlan plan = PlanStudy(SpecOrDie(folder, document));
  EXPECT_EQ(plan.flows.size(), 4u);
  for (const auto& group : plan.flows) EXPECT_EQ(group.runs.size(), 50u);
  EXPECT_NE(plan.runs[0].cache_key, plan.runs[50].cache_key);
  EXPECT_EQ(plan.runs[0].cache_key, plan.runs[49].cache_key);
}

TEST(Planner, FlowsWhoseKeysShareADigestStillHaveDistinctNames) {
  // The wing's thickness is part of the flow key but not of its digest: two flows, one digest,
  // and yet two printed names (each run carries its flow's).
  const auto folder = ScratchFolder("planner_names");
  const json document = {
      {"name", "digest collision"},
      {"base", {{"overrides", {{"/trajectory/end_time_s", 0.1}}}}},
      {"sweep", {{"design", "grid"}, {"axes", {{{"pointer", "/wing/thickness/naca4_t_over_c"}, {"values", {0.05, 0.06}}}}}}}};
  const StudyPlan plan = PlanStudy(SpecOrDie(folder, document));
  ASSERT_EQ(plan.invalid_runs, 0u) << plan.runs[0].error << plan.runs[1].error;
  ASSERT_EQ(plan.flows.size(), 2u);
  EXPECT_EQ(assembly::DigestOf(plan.flows[0].key), assembly::DigestOf(plan.flows[1].key));
  EXPECT_NE(plan.flows[0].cache_key, plan.flows[1].cache_key);
  for (const auto& run : plan.runs) EXPECT_EQ(run.cache_key, plan.flows[static_cast<std::size_t>(run.flow_index)].cache_key);
}

}  // namespace
}  // namespace storesep::sweep
