// The tabulated AirframeFlow (engine/flow/field_table.hpp) against direct evaluation: the
// interpolation error at points over the region the table covers, and whole trajectories of every
// bundled configuration, whose miss distance must agree within 1 mm and attitudes within 0.05 deg
// (issue 17).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "tests/trajectory/simulated_run.hpp"

namespace storesep::trajectory::testing {
namespace {

struct ModeRun {
  TrajectoryResult result;
  double seconds = 0.0;
};

ModeRun Timed(const flow::AirframeFlow& airframe, const StoreCase& store_case) {
  TrajectoryWorkspace workspace;
  const auto start = std::chrono::steady_clock::now();
  ModeRun run{SimulateTrajectory(airframe, store_case, workspace), 0.0};
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

double MaxDifference(const TrajectoryResult& a, const TrajectoryResult& b, const std::string& channel) {
  const auto& x = Channel(a, channel);
  const auto& y = Channel(b, channel);
  EXPECT_EQ(x.size(), y.size()) << channel;
  double worst = 0.0;
  for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i) worst = std::max(worst, std::abs(x[i] - y[i]));
  return worst;
}

flow::AirframeFlowOptions Tabulated(const config::Configuration& config) {
  flow::AirframeFlowOptions options = assembly::AirframeFlowOptionsFor(config);
  options.field_evaluation = flow::FieldEvaluation::kTabulated;
  options.field_table.reach_time_s = config.trajectory.end_time_s;
  return options;
}

TEST(TabulatedField, InterpolationErrorOverTheTableIsBounded) {
  const config::Configuration config = Parse(Bundled("single_sc_finned.json"));
  const flow::AirframeFlow direct = flow::AirframeFlow::Build(config.airframe, assembly::AirframeFlowOptionsFor(config));
  const flow::AirframeFlowOptions options = Tabulated(config);
  const auto start = std::chrono::steady_clock::now();
  const flow::AirframeFlow tabulated = flow::AirframeFlow::Build(config.airframe, options);
  const double build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_NE(tabulated.Table(), nullptr);
  const flow::FieldTableStats& stats = tabulated.Table()->Stats();
  std::cout << "table: " << stats.nodes << " nodes, " << stats.cells << " cells, " << stats.rejected_cells
            << " rejected, max accepted centre error " << stats.max_accepted_centre_error << ", build " << build_s << " s\n";
  // Points scattered over each grid's box (golden-ratio sequences: off the nodes and centres).
  for (const flow::FieldGridLayout& grid : tabulated.Table()->Layout().grids) {
    const int n = 4000;
    Vec3Batch p(n);
    for (int i = 0; i < n; ++i) {
      const Vec3 f(std::fmod(0.5 + i * 0.6180339887, 1.0), std::fmod(0.25 + i * 0.7548776662, 1.0),
                   std::fmod(0.125 + i * 0.5698402910, 1.0));
      p.Set(i, grid.box.lo_A_m + (grid.box.hi_A_m - grid.box.lo_A_m).cwiseProduct(f));
    }
    Vec3Batch u_table(n), u_direct(n);
    flow::AirframeFlow::Workspace workspace;
    tabulated.Velocity(p, u_table, workspace);
    direct.Velocity(p, u_direct, workspace);
    Eigen::ArrayXi missed(n);
    Eigen::ArrayXd direct_weight(n);
    const Eigen::Index missed_count = tabulated.Table()->Interpolate(p, u_direct, missed, direct_weight);
    double worst = 0.0, rms = 0.0;
    direct.Velocity(p, u_direct, workspace);
    for (int i = 0; i < n; ++i) {
      const double e = (u_table(i) - u_direct(i)).cwiseAbs().maxCoeff();
      worst = std::max(worst, e);
      rms += e * e;
    }
    rms = std::sqrt(rms / n);
    double direct_share = 0.0;
    for (Eigen::Index k = 0; k < missed_count; ++k) direct_share += direct_weight(k);
    std::cout << "grid h = " << grid.spacing_m << " m: " << missed_count << " of " << n
              << " points evaluated (in part) directly, direct share " << direct_share << "; error per unit V: max " << worst << ", rms " << rms << "\n";
    // Accepted cells met the tolerance at their centres; between centres the error may be a few times that.
    EXPECT_LT(worst, 5.0 * options.field_table.tolerance);
    // The share left to direct evaluation; the points that need a direct evaluation at all
    // include those of the blend bands around refused cells (a few cells each).
    EXPECT_LT(direct_share, n / 4);
    EXPECT_LT(missed_count, n / 3);
  }
}

// Below the pylon the whole-field table refuses the cells next to the pylon's lower trailing legs
// and strip edges; the points there take the pylon-free table plus the pylons' part evaluated
// directly, and most of them need no whole direct field. Against direct evaluation the result
// errs as little as the first table's accepted cells do.
TEST(TabulatedField, PointsRefusedBelowThePylonTakeThePylonFreeTable) {
  const config::Configuration config = Parse(Bundled("single_sc_finned.json"));
  const flow::AirframeFlow direct = flow::AirframeFlow::Build(config.airframe, assembly::AirframeFlowOptionsFor(config));
  const flow::AirframeFlowOptions options = Tabulated(config);
  const flow::AirframeFlow tabulated = flow::AirframeFlow::Build(config.airframe, options);
  ASSERT_NE(tabulated.PylonFreeTable(), nullptr);
  const flow::FieldTable& table = *tabulated.Table();
  const flow::FieldTable& pylon_free = *tabulated.PylonFreeTable();
  // The pylon-free box from 1.5 radii above the store's axis (about the pylon's tip) down: its
  // upper part holds the pylon and reaches to 0.1 m under the wing, whose sheets it refuses in turn.
  // The box reaches 2 r below the axis and the fine spacing is r / 4 (field_table_region.hpp).
  flow::FieldBox box = pylon_free.Layout().grids.front().box;
  const double radius_m = pylon_free.Layout().grids.front().spacing_m / options.field_table.fine_spacing_over_radius;
  box.lo_A_m.z() = box.hi_A_m.z() - 3.5 * radius_m;
  const int n = 4000;
  Vec3Batch p(n);
  for (int i = 0; i < n; ++i) {
    const Vec3 f(std::fmod(0.5 + i * 0.6180339887, 1.0), std::fmod(0.25 + i * 0.7548776662, 1.0),
                 std::fmod(0.125 + i * 0.5698402910, 1.0));
    p.Set(i, box.lo_A_m + (box.hi_A_m - box.lo_A_m).cwiseProduct(f));
  }
  Vec3Batch scratch(n);
  Eigen::ArrayXi missed(n), pylon_free_missed(n);
  Eigen::ArrayXd weight(n), pylon_free_weight(n);
  const Eigen::Index count = table.Interpolate(p, scratch, missed, weight);
  Vec3Batch q(count), q_scratch(count);
  for (Eigen::Index k = 0; k < count; ++k) q.Set(k, p(missed(k)));
  const Eigen::Index left = pylon_free.Interpolate(q, q_scratch, pylon_free_missed, pylon_free_weight);
  double share = 0.0, left_share = 0.0;
  for (Eigen::Index k = 0; k < count; ++k) share += weight(k);
  for (Eigen::Index k = 0; k < left; ++k) left_share += weight(pylon_free_missed(k)) * pylon_free_weight(k);
  Vec3Batch u_table(n), u_direct(n);
  flow::AirframeFlow::Workspace workspace;
  tabulated.Velocity(p, u_table, workspace);
  direct.Velocity(p, u_direct, workspace);
  double worst = 0.0;
  for (int i = 0; i < n; ++i) worst = std::max(worst, (u_table(i) - u_direct(i)).cwiseAbs().maxCoeff());
  std::cout << "below the pylon: " << count << " of " << n << " points (direct share " << share
            << ") refused by the first table, " << left << " of them (share " << left_share
            << ") by the pylon-free one; max error per unit V " << worst << "\n";
  EXPECT_GT(share, 0.02 * n);  // the first table alone leaves a few per cent of this box to direct evaluation
  // Measured 0.19: what the pylon-free table refuses in turn lies within 0.15 m below the
  // pylon's tip (z < 0.43 m); the finned trajectory sends 0.014 points per load evaluation to the
  // whole direct field, against 1.7 that the first table refuses.
  EXPECT_LT(left_share, 0.3 * share);
  EXPECT_LT(worst, 5.0 * options.field_table.tolerance);
}

// Every bundled configuration, direct and tabulated: same status, miss distance within 1 mm,
// attitudes within 0.05 deg at every output sample.
TEST(TabulatedField, TrajectoriesOfEveryBundledConfigurationAgreeWithDirect) {
  int compared = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kConfigs)) {
    if (entry.path().extension() != ".json") continue;
    const std::string name = entry.path().filename().string();
    SCOPED_TRACE(name);
    const config::Configuration config = Parse(Bundled(name));
    if (!config.release) continue;
    const StoreCase store_case = assembly::MakeStoreCase(config);
    const flow::AirframeFlow direct = flow::AirframeFlow::Build(config.airframe, assembly::AirframeFlowOptionsFor(config));
    const auto start = std::chrono::steady_clock::now();
    const flow::AirframeFlow tabulated = flow::AirframeFlow::Build(config.airframe, Tabulated(config));
    const double build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const ModeRun a = Timed(direct, store_case);
    const ModeRun b = Timed(tabulated, store_case);
    ASSERT_EQ(a.result.status, b.result.status) << b.result.message;
    // A store alone has no airframe to miss: both infinite.
    const double miss = a.result.clearance.min_distance_m == b.result.clearance.min_distance_m
                            ? 0.0
                            : std::abs(a.result.clearance.min_distance_m - b.result.clearance.min_distance_m);
    const double dtheta = MaxDifference(a.result, b.result, "dtheta_deg");
    const double dpsi = MaxDifference(a.result, b.result, "dpsi_deg");
    const double dphi = MaxDifference(a.result, b.result, "dphi_deg");
    std::cout << name << ": table " << build_s << " s (" << tabulated.Table()->Stats().nodes << " nodes, "
              << tabulated.Table()->Stats().rejected_cells << " cells rejected), trajectory direct " << a.seconds
              << " s, tabulated " << b.seconds << " s; |d miss| " << miss << " m, |d theta| " << dtheta
              << " deg, |d psi| " << dpsi << " deg, |d phi| " << dphi << " deg\n";
    EXPECT_LT(miss, 1e-3);
    EXPECT_LT(dtheta, 0.05);
    EXPECT_LT(dpsi, 0.05);
    EXPECT_LT(dphi, 0.05);
    ++compared;
  }
  EXPECT_GE(compared, 8);
}

}  // namespace
}  // namespace storesep::trajectory::testing
