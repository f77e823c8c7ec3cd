// The AirframeFlow evaluator on the bundled configurations: which components it holds, symmetry,
// removal of the released store, consistency of the batch and per-component paths, and the
// compressibility mapping of report eq 1, 2 and 36.

#include "engine/flow/airframe_flow.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <random>

#include <gtest/gtest.h>

#include "engine/config/config_reader.hpp"

namespace storesep::flow {
namespace {

const std::filesystem::path kConfigs = std::filesystem::path(STORESEP_SOURCE_DIR) / "configs";

config::Configuration Load(const std::string& name) {
  auto result = config::LoadConfiguration(kConfigs / name);
  EXPECT_TRUE(result.configuration) << name;
  return *result.configuration;
}

AirframeFlowOptions OptionsFor(const config::Configuration& config, double mach) {
  AirframeFlowOptions options;
  options.mach = mach;
  options.alpha_rad = config.flight.alpha_rad;
  options.released_store = config.release ? config.release->store : "";
  options.store_under_fuselage = geometry::IsCarriedUnderFuselage(config.airframe, options.released_store);
  return options;
}

Vec3Batch RandomPoints(int n, const Vec3& center, double spread, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-spread, spread);
  Vec3Batch p(n);
  for (int i = 0; i < n; ++i) p.Set(i, center + Vec3(d(rng), d(rng), d(rng)));
  return p;
}

TEST(AirframeFlow, ReleasedStoreIsRemovedAndBeskinAppliesOnlyUnderTheFuselage) {
  const auto ter = Load("ter_sc.json");
  const AirframeFlow ter_flow = AirframeFlow::Build(ter.airframe, OptionsFor(ter, 0.4));
  EXPECT_EQ(ter_flow.Sources(FlowComponent::kStores).size(), 2u);  // S2 and S3; S1 is released
  EXPECT_EQ(ter_flow.Sources(FlowComponent::kRacks).size(), 1u);
  EXPECT_TRUE(ter_flow.Includes(FlowComponent::kFuselage));
  EXPECT_FALSE(ter_flow.Includes(FlowComponent::kBeskin));  // report 5.1: not for stores under the wing

  const auto mer = Load("mer_fuselage.json");
  EXPECT_TRUE(geometry::IsCarriedUnderFuselage(mer.airframe, "S4"));
  const AirframeFlow mer_flow = AirframeFlow::Build(mer.airframe, OptionsFor(mer, 0.4));
  EXPECT_TRUE(mer_flow.Includes(FlowComponent::kBeskin));
  EXPECT_EQ(mer_flow.Sources(FlowComponent::kStores).size(), 5u);
  for (const auto& fit : mer_flow.BodyFits()) EXPECT_TRUE(fit.report.acceptable) << fit.body << ": " << fit.report.warning;
}

TEST(AirframeFlow, SymmetricConfigurationHasNoSidewashOnThePlaneOfSymmetry) {
  // The MER is symmetric about eta = 0 and its released store S4 sits on the plane of symmetry.
  const auto mer = Load("mer_fuselage.json");
  const AirframeFlow flow = AirframeFlow::Build(mer.airframe, OptionsFor(mer, 0.6));
  Vec3Batch p = RandomPoints(200, Vec3(-10.0, 0.0, 1.5), 8.0, 7);
  p.y.setZero();
  Vec3Batch u(p.size());
  AirframeFlow::Workspace workspace;
  flow.Velocity(p, u, workspace);
  EXPECT_LT(u.y.abs().maxCoeff(), 1e-12);
  EXPECT_GT(u.z.abs().maxCoeff(), 1e-3);  // the field itself is not trivially zero
  // Mirror points see mirrored velocities.
  Vec3Batch p_left = RandomPoints(100, Vec3(-10.0, 2.0, 1.5), 1.5, 11), p_right = p_left;
  p_right.y = -p_left.y;
  Vec3Batch u_left(100), u_right(100);
  flow.Velocity(p_left, u_left, workspace);
  flow.Velocity(p_right, u_right, workspace);
  EXPECT_LT((u_left.x - u_right.x).abs().maxCoeff(), 1e-13);
  EXPECT_LT((u_left.y + u_right.y).abs().maxCoeff(), 1e-13);
  EXPECT_LT((u_left.z - u_right.z).abs().maxCoeff(), 1e-13);
}

TEST(AirframeFlow, TotalIsTheSumOfItsComponents) {
  const auto mer = Load("mer_fuselage.json");
  const AirframeFlow flow = AirframeFlow::Build(mer.airframe, OptionsFor(mer, 0.5));
  const Vec3Batch p = RandomPoints(64, Vec3(-9.5, 0.3, 1.4), 1.0, 3);
  Vec3Batch total(p.size()), part(p.size()), sum(p.size());
  AirframeFlow::Workspace workspace;
  flow.Velocity(p, total, workspace);
  for (FlowComponent component : kAllFlowComponents) {
    flow.ComponentVelocity(component, p, part, workspace);
    sum.x += part.x;
    sum.y += part.y;
    sum.z += part.z;
  }
  EXPECT_LT((total.x - sum.x).abs().maxCoeff(), 1e-15);
  EXPECT_LT((total.z - sum.z).abs().maxCoeff(), 1e-15);
}

TEST(AirframeFlow, CompressibleFieldIsTheStretchedIncompressibleFieldMappedBack) {
  // Report eq 1, 2, 36, checked independently of AirframeFlow's own code path: fit the fuselage
  // at Mach 0.7, place its sources in the stretched frame by hand, evaluate there at the
  // stretched points and map back.
  const auto config = Load("single_sc_unfinned.json");
  const double mach = 0.7, beta = std::sqrt(1.0 - mach * mach);
  const AirframeFlow flow = AirframeFlow::Build(config.airframe, OptionsFor(config, mach));
  const geometry::BodyProfile fuselage(config.airframe.shapes.at("fuselage").profile);
  SourceFitParams params;
  params.first_source_fraction = config.airframe.shapes.at("fuselage").sources.first_source_s_over_length;
  params.spacing_fraction = config.airframe.shapes.at("fuselage").sources.spacing_over_local_radius;
  const BodySourceFit fit = FitBodySources(fuselage, mach, params);
  const PointSourceSet sources = fit.Placed(Vec3::Zero(), -Vec3::UnitX());
  const Vec3Batch p = RandomPoints(50, Vec3(-7.0, 0.0, 0.0), 5.0, 5);
  Vec3Batch u(p.size());
  AirframeFlow::Workspace workspace;
  flow.ComponentVelocity(FlowComponent::kFuselage, p, u, workspace);
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    if (fuselage.Radius(-p.x(i)) > std::hypot(p.y(i), p.z(i)) - 0.05) continue;  // inside the body
    const Vec3 u_incompressible = sources.InducedVelocity(Vec3(p.x(i) / beta, p.y(i), p.z(i)));
    EXPECT_NEAR(u.x(i), u_incompressible.x() / (beta * beta), 1e-14);
    EXPECT_NEAR(u.y(i), u_incompressible.y() / beta, 1e-14);
    EXPECT_NEAR(u.z(i), u_incompressible.z() / beta, 1e-14);
  }
}

TEST(AirframeFlow, ThicknessFarFieldAgreesWithTheExactStripsAlongTheStoreSurvey) {
  // The finned reference store's centreline and a ring at fin radius around it (what the load
  // evaluation samples), at carriage and dropped 0.3, 1 and 3 m: the default far-field rules
  // against the exact sheets everywhere (source_strip_field.hpp).
  const auto config = Load("single_sc_finned.json");
  AirframeFlowOptions options = OptionsFor(config, config.flight.mach);
  const AirframeFlow approximate = AirframeFlow::Build(config.airframe, options);
  options.thickness_field.far_field_relative_tolerance = 0.0;
  const AirframeFlow exact = AirframeFlow::Build(config.airframe, options);
  constexpr double kFt = 0.3048;
  const Vec3 nose(-26.7398 * kFt, -5.833 * kFt, 1.893 * kFt);
  std::vector<Vec3> points;
  for (double drop : {0.0, 0.3, 1.0, 3.0}) {
    for (int i = 0; i < 21; ++i) {
      const Vec3 axis = nose + Vec3(-8.0 * kFt * i / 20.0, 0.0, drop);
      points.push_back(axis);
      const double angle = 2.0 * 3.141592653589793 * i / 7.0;
      points.push_back(axis + 1.25 * kFt * Vec3(0.0, std::cos(angle), std::sin(angle)));
    }
  }
  Vec3Batch p(static_cast<Eigen::Index>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) p.Set(static_cast<Eigen::Index>(i), points[i]);
  Vec3Batch u(p.size()), u_exact(p.size());
  AirframeFlow::Workspace workspace;
  approximate.Velocity(p, u, workspace);
  exact.Velocity(p, u_exact, workspace);
  const double worst = std::max({(u.x - u_exact.x).abs().maxCoeff(), (u.y - u_exact.y).abs().maxCoeff(),
                                 (u.z - u_exact.z).abs().maxCoeff()});
  // Velocities are per unit free-stream speed: 1e-6 of V.
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(worst, 0.0);  // the far-field rules are in use
  std::printf("[ measured ] far-field vs exact thickness strips along the store: max |du| / V = %.1e\n", worst);
}

TEST(AirframeFlow, StoreAloneHasNoAirframeField) {
  const auto config = Load("store_alone.json");
  const AirframeFlow flow = AirframeFlow::Build(config.airframe, OptionsFor(config, 0.4));
  const Vec3Batch p = RandomPoints(10, Vec3::Zero(), 3.0, 1);
  Vec3Batch u(p.size());
  AirframeFlow::Workspace workspace;
  flow.Velocity(p, u, workspace);
  EXPECT_EQ(u.x.abs().maxCoeff() + u.y.abs().maxCoeff() + u.z.abs().maxCoeff(), 0.0);
}

}  // namespace
}  // namespace storesep::flow
