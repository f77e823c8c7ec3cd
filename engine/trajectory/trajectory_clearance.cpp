#include "engine/trajectory/trajectory_clearance.hpp"

#include "engine/common/units.hpp"

namespace storesep::trajectory {
namespace {

std::array<double, 3> ToArray(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

clearance::StorePose PoseOf(const dynamics::RigidBodyState& state) {
  return {state.p_AO_A, state.q_AB.toRotationMatrix(), state.v_AO_A, state.w_AB_B};
}

ClearanceSummary SummarizeClearance(const clearance::ClearanceTracker& tracker,
                                    const std::optional<clearance::Contact>& contact) {
  ClearanceSummary summary;
  summary.evaluated = true;
  const auto& components = tracker.Model().Components();
  const auto& minima = tracker.Minima();
  for (std::size_t c = 0; c < components.size(); ++c) {
    summary.components.push_back({components[c].name, clearance::ComponentKindName(components[c].kind),
                                  minima[c].evaluated, minima[c].distance_m, minima[c].t_s,
                                  ToArray(minima[c].p_A_on_store), ToArray(minima[c].p_A_on_component)});
  }
  if (const int best = tracker.OverallMinimum(); best >= 0) {
    const auto& m = minima[best];
    summary.min_distance_m = m.distance_m;
    summary.t_min_s = m.t_s;
    summary.nearest_component = components[best].name;
    summary.p_A_on_store_m = ToArray(m.p_A_on_store);
    summary.p_A_on_component_m = ToArray(m.p_A_on_component);
  }
  if (contact) {
    summary.collision = true;
    summary.collision_component = components[contact->component].name;
    summary.collision_t_s = contact->t_s;
  }
  summary.distance_evaluations = tracker.DistanceEvaluations();
  return summary;
}

clearance::CriteriaInputs CriteriaInputsFor(const TrajectoryResult& result) {
  clearance::CriteriaInputs in;
  const ClearanceSummary& c = result.clearance;
  in.collided = c.collision;
  in.collision_component = c.collision_component;
  in.collision_t_s = c.collision_t_s;
  in.min_miss_distance_m = c.min_distance_m;
  in.min_miss_component = c.nearest_component;
  in.min_miss_t_s = c.t_min_s;
  in.t_end_s = result.t_end_s;
  const TimeHistory& h = result.history;
  const Channel* dzeta = h.Find("dzeta_m");
  const Channel* dtheta = h.Find("dtheta_deg");
  const Channel* dpsi = h.Find("dpsi_deg");
  const Channel* dphi = h.Find("dphi_deg");
  const Channel* q = h.Find("q_degps");
  const Channel* miss = h.Find("miss_distance_m");
  if (!dzeta || !dtheta || !dpsi || !dphi || !q || !miss) return in;
  using units::DegreesToRadians;
  for (std::size_t i = 0; i < h.t_s.size(); ++i) {
    in.samples.push_back({h.t_s[i], dzeta->values[i], DegreesToRadians(dtheta->values[i]),
                          DegreesToRadians(dpsi->values[i]), DegreesToRadians(dphi->values[i]),
                          DegreesToRadians(q->values[i]), miss->values[i]});
  }
  return in;
}

}  // namespace storesep::trajectory
