// Clearance over a trajectory: the true minimum of an analytic motion past a plane is found to
// 1e-6 m whatever the step; contact is located in time; the stroke exclusion holds.

#include <cmath>
#include <limits>
#include <memory>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "engine/clearance/clearance_tracker.hpp"
#include "engine/clearance/triangle_mesh_surface.hpp"
#include "tests/clearance/clearance_test_shapes.hpp"

namespace storesep::clearance {
namespace {

constexpr double kRadius = 0.3;

AirframeClearanceModel PlaneAndSphere(bool plane_carries_store) {
  std::vector<ClearanceComponent> components;
  components.push_back({"ground", ComponentKind::kWing, "ground",
                        std::make_unique<TriangleMeshSurface>(testing::PlaneSheet(0.0, 100.0))});
  auto store = std::make_unique<StoreSurface>(testing::SphereProfile(kRadius), kRadius, std::nullopt, 0.0);
  return AirframeClearanceModel(std::move(components), std::move(store),
                                plane_carries_store ? std::vector<std::size_t>{0} : std::vector<std::size_t>{});
}

/// Height above the plane H(t) = H0 - W t + A t^2 / 2 (the plane is zeta = 0, up is -zeta), with
/// a forward drift and a tumble that a sphere's distance must not notice.
struct Parabola {
  double H0, W, A;
  StorePose operator()(double t) const {
    StorePose pose;
    pose.p_AO_A = Vec3(2.0 * t, 0.3 * t, -(H0 - W * t + 0.5 * A * t * t));
    pose.v_AO_A = Vec3(2.0, 0.3, W - A * t);
    pose.R_AB = Eigen::AngleAxisd(1.7 * t, Vec3(0.2, 1.0, 0.1).normalized()).toRotationMatrix();
    pose.w_AB_B = 1.7 * Vec3(0.2, 1.0, 0.1).normalized();
    return pose;
  }
};

TEST(ClearanceTracker, FindsTheTrueMinimumBetweenStepsWhateverTheStep) {
  const AirframeClearanceModel model = PlaneAndSphere(false);
  const Parabola motion{2.0, 3.0, 4.0};
  const double t_min = 3.0 / 4.0, d_min = 2.0 - 9.0 / 8.0 - kRadius;
  for (double step : {0.013, 0.1, 0.37, 0.9, 1.7}) {
    ClearanceTracker tracker(model, {}, Vec3::Zero(), Vec3::UnitZ());
    tracker.SetStrokeEnded(0.0);
    ASSERT_FALSE(tracker.Start(0.0, motion(0.0)));
    for (double t = 0.0; t < 2.0 - 1e-12; t += step) {
      ASSERT_FALSE(tracker.Step(t, std::min(t + step, 2.0), motion));
    }
    const ComponentMinimum& m = tracker.Minima()[0];
    EXPECT_NEAR(m.distance_m, d_min, 1e-6) << "step " << step;
    EXPECT_NEAR(m.t_s, t_min, 1e-4) << "step " << step;
    EXPECT_NEAR(m.p_A_on_component.x(), 2.0 * t_min, 1e-3);
    EXPECT_EQ(tracker.OverallMinimum(), 0);
  }
}

TEST(ClearanceTracker, LocatesContactWithTheMargin) {
  const AirframeClearanceModel model = PlaneAndSphere(false);
  ClearanceOptions options;
  options.contact_margin_m = 0.05;
  const Parabola motion{1.0, 2.0, 0.0};  // H = 1 - 2t: distance reaches 0.05 at t = 0.325
  ClearanceTracker tracker(model, options, Vec3::Zero(), Vec3::UnitZ());
  tracker.SetStrokeEnded(0.0);
  ASSERT_FALSE(tracker.Start(0.0, motion(0.0)));
  std::optional<Contact> contact;
  for (double t = 0.0; t < 1.0 && !contact; t += 0.1) contact = tracker.Step(t, t + 0.1, motion);
  ASSERT_TRUE(contact);
  EXPECT_EQ(contact->component, 0u);
  EXPECT_NEAR(contact->t_s, 0.325, 1e-9);
}

TEST(ClearanceTracker, CarryingComponentIsExcludedUntilTheEndOfStroke) {
  const AirframeClearanceModel model = PlaneAndSphere(true);
  const Parabola motion{0.2, -1.0, 0.0};  // starts in contact (H - R < 0) and moves away
  ClearanceTracker tracker(model, {}, Vec3::Zero(), Vec3::UnitZ());
  EXPECT_FALSE(tracker.Start(0.0, motion(0.0)));
  EXPECT_FALSE(tracker.Step(0.0, 0.05, motion));
  EXPECT_FALSE(tracker.Minima()[0].evaluated);
  EXPECT_EQ(tracker.Sample(0.05, motion(0.05)).nearest_component, -1);
  tracker.SetStrokeEnded(0.2);
  EXPECT_FALSE(tracker.Step(0.05, 0.3, motion));
  ASSERT_TRUE(tracker.Minima()[0].evaluated);
  // It counts from the end of the stroke, inside the step: the minimum is there.
  EXPECT_NEAR(tracker.Minima()[0].distance_m, 0.2 + 0.2 - kRadius, 1e-9);
  EXPECT_NEAR(tracker.Minima()[0].t_s, 0.2, 1e-12);
  const ClearanceSample sample = tracker.Sample(0.3, motion(0.3));
  EXPECT_EQ(sample.nearest_component, 0);
  EXPECT_NEAR(sample.miss_distance_m, 0.2 + 0.3 - kRadius, 1e-9);
}

TEST(ClearanceTracker, TravelRuleCountsFromTheGivenTravel) {
  const AirframeClearanceModel model = PlaneAndSphere(true);
  ClearanceOptions options;
  options.stroke_exclusion = {StrokeExclusion::Rule::kTravel, 0.15};
  const Parabola motion{0.2, -1.0, 0.0};  // moves up (away, -zeta) at 1 m/s
  // Travel measured upwards here (the "ejector" pushes away from the plane).
  ClearanceTracker tracker(model, options, motion(0.0).p_AO_A, -Vec3::UnitZ());
  EXPECT_FALSE(tracker.Start(0.0, motion(0.0)));
  EXPECT_FALSE(tracker.Step(0.0, 0.09, motion));
  EXPECT_FALSE(tracker.Minima()[0].evaluated);
  EXPECT_FALSE(tracker.Step(0.09, 0.2, motion));
  ASSERT_TRUE(tracker.Minima()[0].evaluated);
  // From 0.15 m of travel (t = 0.15) on: the distance there, H - R = 0.2 + 0.15 - 0.3.
  EXPECT_NEAR(tracker.Minima()[0].distance_m, 0.05, 1e-9);
  EXPECT_NEAR(tracker.Minima()[0].t_s, 0.15, 1e-12);
}

TEST(ClearanceTracker, TravelRuleKeepsCountingWhenTheStoreComesBack) {
  // Up from the plane (H = 0.2 + 2 t - 5 t^2, peak 0.4 m at t = 0.2) past the 0.15 m of travel
  // (reached at t = 0.1), then back down onto it: contact with the 0.01 m margin where
  // H = R + 0.01, t = (2 + sqrt 1.8) / 10, although the travel there is only 0.11 m.
  const AirframeClearanceModel model = PlaneAndSphere(true);
  ClearanceOptions options;
  options.stroke_exclusion = {StrokeExclusion::Rule::kTravel, 0.15};
  options.contact_margin_m = 0.01;
  const Parabola motion{0.2, -2.0, -10.0};
  ClearanceTracker tracker(model, options, motion(0.0).p_AO_A, -Vec3::UnitZ());
  EXPECT_FALSE(tracker.Start(0.0, motion(0.0)));
  std::optional<Contact> contact;
  for (double t = 0.0; t < 0.5 && !contact; t += 0.05) contact = tracker.Step(t, t + 0.05, motion);
  ASSERT_TRUE(contact);
  EXPECT_NEAR(contact->t_s, (2.0 + std::sqrt(1.8)) / 10.0, 1e-9);
}

TEST(ClearanceTracker, ADipInsideALongStepAfterASkippedOneIsFound) {
  // d(t) = 0.95 - 0.9 cos(2 pi t) - 0.02 t: 0.05 at the start, far away at t = 0.5, and back to
  // its true minimum 0.029994 at t = 1.00056. The component is skipped in the step [0.45, 0.55]
  // (its bound is far above the recorded 0.05), so in the long step [0.55, 1.45] nothing at the
  // step's start says it is closing, and its bounds at both ends are far above 0.05: only the
  // distance the store can travel within the step keeps it from being skipped again.
  const AirframeClearanceModel model = PlaneAndSphere(false);
  const auto height = [](double t) { return kRadius + 0.95 - 0.9 * std::cos(2.0 * M_PI * t) - 0.02 * t; };
  const auto rate = [](double t) { return 0.9 * 2.0 * M_PI * std::sin(2.0 * M_PI * t) - 0.02; };
  const auto motion = [&](double t) {
    StorePose pose;
    pose.p_AO_A = Vec3(0.0, 0.0, -height(t));
    pose.v_AO_A = Vec3(0.0, 0.0, -rate(t));
    return pose;
  };
  ClearanceTracker tracker(model, {}, Vec3::Zero(), Vec3::UnitZ());
  tracker.SetStrokeEnded(0.0);
  ASSERT_FALSE(tracker.Start(0.0, motion(0.0)));
  for (const auto& [t0, t1] : {std::pair{0.0, 0.45}, {0.45, 0.55}, {0.55, 1.45}}) ASSERT_FALSE(tracker.Step(t0, t1, motion));
  const ComponentMinimum& m = tracker.Minima()[0];
  const double t_min = 1.0 + std::asin(0.02 / (0.9 * 2.0 * M_PI)) / (2.0 * M_PI);
  EXPECT_NEAR(m.t_s, t_min, 1e-4);
  EXPECT_NEAR(m.distance_m, height(t_min) - kRadius, 1e-6);
}

// A finned store (store Sc's shape, cruciform fins of 0.38 m semispan, 0.01 m thick, one pointing
// straight up) under a plane that carries it. The axis is D(t) below the plane: its upper fin's
// tip is D - 0.38 - 0.005 from it, its body D - 0.19.
AirframeClearanceModel PlaneAndFinnedStore(bool with_fins) {
  std::vector<ClearanceComponent> components;
  components.push_back({"pylon", ComponentKind::kPylon, "pylon",
                        std::make_unique<TriangleMeshSurface>(testing::PlaneSheet(0.0, 100.0))});
  const geometry::EmpennageDescription fins = testing::CruciformFins();
  auto store = std::make_unique<StoreSurface>(testing::OgiveCylinderProfile(0.19, 0.76, 2.44), 1.22,
                                              with_fins ? std::optional(fins) : std::nullopt, 0.01);
  return AirframeClearanceModel(std::move(components), std::move(store), {0});
}

/// The axis at depth D(t) = D0 - W t + A t^2 / 2 below the plane, no rotation.
struct Depth {
  double D0, W, A;
  StorePose operator()(double t) const {
    StorePose pose;
    pose.p_AO_A = Vec3(0.0, 0.0, D0 - W * t + 0.5 * A * t * t);
    pose.v_AO_A = Vec3(0.0, 0.0, -W + A * t);
    return pose;
  }
};

TEST(ClearanceTracker, AFinStrikeOnTheCarryingPylonCountsDuringTheStroke) {
  // Rising at 1 m/s from D = 0.5: the body reaches the plane at t = 0.31 (excluded: the hooks), the
  // upper fin's tip at t = 0.5 - 0.385 = 0.115, inside the exclusion that lasts until t = 1.
  const Depth motion{0.5, 1.0, 0.0};
  for (const bool with_fins : {true, false}) {
    const AirframeClearanceModel model = PlaneAndFinnedStore(with_fins);
    ClearanceTracker tracker(model, {}, motion(0.0).p_AO_A, Vec3::UnitZ());
    tracker.SetStrokeEnded(1.0);
    ASSERT_FALSE(tracker.Start(0.0, motion(0.0)));
    std::optional<Contact> contact;
    for (double t = 0.0; t < 0.5 - 1e-12 && !contact; t += 0.05) contact = tracker.Step(t, t + 0.05, motion);
    if (!with_fins) {
      EXPECT_FALSE(contact) << "the body alone is excluded during the stroke";
      EXPECT_FALSE(tracker.Minima()[0].evaluated);
      continue;
    }
    ASSERT_TRUE(contact);
    EXPECT_EQ(contact->component, 0u);
    EXPECT_NEAR(contact->t_s, 0.115, 1e-9);
    EXPECT_NEAR(contact->p_A_on_store.z(), 0.0, 1e-6);
    // The strike is the trajectory's minimum distance to the pylon.
    ASSERT_TRUE(tracker.Minima()[0].evaluated);
    EXPECT_NEAR(tracker.Minima()[0].distance_m, 0.0, 1e-6);
    EXPECT_NEAR(tracker.Minima()[0].t_s, 0.115, 1e-9);
  }
}

TEST(ClearanceTracker, AFinDippingIntoTheCarryingPylonInsideOneStepIsFound) {
  // D = 0.5 - 2 t + 5 t^2: 0.5 at both ends of the step [0, 0.4], 0.3 at t = 0.2; the fin's tip
  // reaches the plane where D = 0.385, t = (2 - sqrt 1.7) / 10.
  const AirframeClearanceModel model = PlaneAndFinnedStore(true);
  const Depth motion{0.5, 2.0, 10.0};
  ClearanceTracker tracker(model, {}, motion(0.0).p_AO_A, Vec3::UnitZ());
  tracker.SetStrokeEnded(1.0);
  ASSERT_FALSE(tracker.Start(0.0, motion(0.0)));
  const std::optional<Contact> contact = tracker.Step(0.0, 0.4, motion);
  ASSERT_TRUE(contact);
  EXPECT_NEAR(contact->t_s, (2.0 - std::sqrt(1.7)) / 10.0, 1e-9);
}

TEST(ClearanceTracker, TheCarriageGapOfTheFinsIsNoMissDistance) {
  // Moving away (down) from the plane during the stroke: the fins are watched for a strike, but
  // the pylon's minimum is taken only from the end of the stroke on (t = 0.2: D = 0.7).
  const AirframeClearanceModel model = PlaneAndFinnedStore(true);
  const Depth motion{0.5, -1.0, 0.0};
  ClearanceTracker tracker(model, {}, motion(0.0).p_AO_A, Vec3::UnitZ());
  tracker.SetStrokeEnded(0.2);
  ASSERT_FALSE(tracker.Start(0.0, motion(0.0)));
  for (double t = 0.0; t < 0.4 - 1e-12; t += 0.05) ASSERT_FALSE(tracker.Step(t, t + 0.05, motion));
  ASSERT_TRUE(tracker.Minima()[0].evaluated);
  EXPECT_NEAR(tracker.Minima()[0].t_s, 0.2, 1e-12);
  EXPECT_NEAR(tracker.Minima()[0].distance_m, 0.7 - 0.385, 1e-6);
}

/// A sheet through the origin tilted 45 degrees about the y axis (unit normal (1, 0, -1)/sqrt 2),
/// 100 m across: its box holds the store wherever it goes below, so the box bound tells nothing.
TriangleMesh SlopeSheet() {
  TriangleMesh mesh;
  const double h = 50.0;
  mesh.vertices_A = {{-h, -h, -h}, {h, -h, h}, {h, h, h}, {-h, h, -h}};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  mesh.closed = false;
  return mesh;
}

TEST(ClearanceTracker, ARecedingComponentIsEvaluatedAFewTimesNotEveryStep) {
  // A sphere leaving the slope along its normal at 2 m/s (and drifting along it), 200 steps of
  // 5 ms: the distance grows from 0.2 m to 2.2 m, its minimum is at the start. Each evaluation's
  // distance less the travel since bounds the later distances (the store's points move at most
  // 2.2 m/s), so only a geometric sequence of steps need an evaluation: the bound doubles its lead
  // over the minimum each time. Evaluating at every step (the box bound alone) costs >= 200.
  std::vector<ClearanceComponent> components;
  components.push_back({"slope", ComponentKind::kWing, "slope", std::make_unique<TriangleMeshSurface>(SlopeSheet())});
  const AirframeClearanceModel model(std::move(components),
                                     std::make_unique<StoreSurface>(testing::SphereProfile(kRadius), kRadius,
                                                                    std::nullopt, 0.0),
                                     {});
  const Vec3 normal = Vec3(1.0, 0.0, -1.0).normalized();
  const Vec3 along = Vec3(1.0, 0.0, 1.0).normalized();
  const auto motion = [&](double t) {
    StorePose pose;
    pose.v_AO_A = 2.0 * normal + 0.9 * along;
    pose.p_AO_A = (kRadius + 0.2) * normal + t * pose.v_AO_A;
    return pose;
  };
  ClearanceTracker tracker(model, {}, Vec3::Zero(), Vec3::UnitZ());
  tracker.SetStrokeEnded(0.0);
  ASSERT_FALSE(tracker.Start(0.0, motion(0.0)));
  const double step = 0.005;
  for (int k = 0; k < 200; ++k) {
    ASSERT_FALSE(tracker.Step(k * step, (k + 1) * step, motion));
    // The nearest component at an output time inside the step is still its exact distance.
    const double t = (k + 0.5) * step;
    const ClearanceSample sample = tracker.Sample(t, motion(t));
    EXPECT_EQ(sample.nearest_component, 0);
    EXPECT_NEAR(sample.miss_distance_m, 0.2 + 2.0 * t, 1e-9) << "t " << t;
  }
  const ComponentMinimum& m = tracker.Minima()[0];
  EXPECT_NEAR(m.distance_m, 0.2, 1e-9);
  EXPECT_EQ(m.t_s, 0.0);
  // Start, then the steps where the bound ran out; plus one exact distance per sample.
  EXPECT_LT(tracker.DistanceEvaluations(), 200 + 40);
}

TEST(ClearanceTracker, CarriedBoundsKeepTheMinimaOfATumblingFinnedStoreExact) {
  // The finned store tumbling past a box and the slope: every component's minimum must be the
  // lowest of the distances sampled every 0.1 ms along the motion (an independent reference that
  // evaluates every component at every sample): at least as low, and above it by no more than the
  // samples can miss (6 m/s times half the 0.1 ms spacing at a kink).
  std::vector<ClearanceComponent> components;
  components.push_back({"slope", ComponentKind::kWing, "slope", std::make_unique<TriangleMeshSurface>(SlopeSheet())});
  components.push_back({"box", ComponentKind::kPylon, "box",
                        std::make_unique<TriangleMeshSurface>(testing::BoxMesh(Vec3(-0.4, -0.3, -0.9), Vec3(0.4, 0.3, -0.6)))});
  const geometry::EmpennageDescription fins = testing::CruciformFins();
  const AirframeClearanceModel model(
      std::move(components),
      std::make_unique<StoreSurface>(testing::OgiveCylinderProfile(0.19, 0.76, 2.44), 1.22, std::optional(fins), 0.01),
      {});
  // Passing under the box while falling and tumbling; its moment center comes closest to the
  // slope at t = 0.75 (x - z = -2.6 + 3 t - 2 t^2).
  const Vec3 axis = Vec3(0.2, 1.0, 0.3).normalized();
  const auto motion = [&](double t) {
    StorePose pose;
    pose.p_AO_A = Vec3(-2.6 + 6.0 * t - 4.0 * t * t, 0.1, 3.0 * t - 2.0 * t * t);
    pose.v_AO_A = Vec3(6.0 - 8.0 * t, 0.0, 3.0 - 4.0 * t);
    pose.R_AB = Eigen::AngleAxisd(1.2 * t, axis).toRotationMatrix();
    pose.w_AB_B = 1.2 * axis;
    return pose;
  };
  ClearanceTracker tracker(model, {}, Vec3::Zero(), Vec3::UnitZ());
  tracker.SetStrokeEnded(0.0);
  ASSERT_FALSE(tracker.Start(0.0, motion(0.0)));
  for (int k = 0; k < 100; ++k) ASSERT_FALSE(tracker.Step(k * 0.01, (k + 1) * 0.01, motion));
  for (std::size_t c = 0; c < 2; ++c) {
    double sampled = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= 10000; ++i) {
      sampled = std::min(sampled, model.Store().DistanceTo(*model.Components()[c].surface, motion(1e-4 * i)).signed_distance_m);
    }
    const ComponentMinimum& m = tracker.Minima()[c];
    ASSERT_TRUE(m.evaluated);
    EXPECT_LE(m.distance_m, sampled + 1e-9) << model.Components()[c].name;
    EXPECT_GT(m.distance_m, sampled - 1e-3) << model.Components()[c].name;
  }
}

}  // namespace
}  // namespace storesep::clearance
