#include "engine/trajectory/history_channels.hpp"

#include "engine/common/units.hpp"

namespace storesep::trajectory {
namespace {

using units::RadiansToDegrees;

constexpr HistoryChannelDefinition kChannels[] = {
    {"dxi_m", "m", "CG displacement from carriage, forward (aircraft frame)",
     [](const OutputSample& s) { return s.dp_cg_A.x(); }},
    {"deta_m", "m", "CG displacement from carriage, right", [](const OutputSample& s) { return s.dp_cg_A.y(); }},
    {"dzeta_m", "m", "CG displacement from carriage, down", [](const OutputSample& s) { return s.dp_cg_A.z(); }},
    {"dpsi_deg", "deg", "yaw change from carriage, nose right (report fig 9)",
     [](const OutputSample& s) { return RadiansToDegrees(s.dpsi_rad); }},
    {"dtheta_deg", "deg", "pitch change from carriage, nose up",
     [](const OutputSample& s) { return RadiansToDegrees(s.dtheta_rad); }},
    {"dphi_deg", "deg", "roll change from carriage, right wing down",
     [](const OutputSample& s) { return RadiansToDegrees(s.dphi_rad); }},
    {"axis_angle_deg", "deg",
     "angle between the store axis and its carriage axis, in [0, 180]: the branch-free measure of how far it turned",
     [](const OutputSample& s) { return RadiansToDegrees(s.axis_angle_rad); }},
    {"vxi_mps", "m/s", "CG velocity relative to the aircraft, forward", [](const OutputSample& s) { return s.v_cg_A.x(); }},
    {"veta_mps", "m/s", "CG velocity relative to the aircraft, right", [](const OutputSample& s) { return s.v_cg_A.y(); }},
    {"vzeta_mps", "m/s", "CG velocity relative to the aircraft, down", [](const OutputSample& s) { return s.v_cg_A.z(); }},
    {"p_degps", "deg/s", "roll rate (body x)", [](const OutputSample& s) { return RadiansToDegrees(s.w_AB_B.x()); }},
    {"q_degps", "deg/s", "pitch rate (body y), nose up", [](const OutputSample& s) { return RadiansToDegrees(s.w_AB_B.y()); }},
    {"r_degps", "deg/s", "yaw rate (body z), nose right", [](const OutputSample& s) { return RadiansToDegrees(s.w_AB_B.z()); }},
    {"alpha_deg", "deg", "store angle of attack of the free stream it sees",
     [](const OutputSample& s) { return RadiansToDegrees(s.loads->alpha_rad); }, true},
    {"beta_deg", "deg", "store sideslip, air from the right positive",
     [](const OutputSample& s) { return RadiansToDegrees(s.loads->beta_rad); }, true},
    {"CN", "1", "normal-force coefficient on S_R, up positive (report eq 68)",
     [](const OutputSample& s) { return s.loads->total.normal; }, true},
    {"CY", "1", "side-force coefficient on S_R", [](const OutputSample& s) { return s.loads->total.side; }, true},
    {"Cm", "1", "pitching-moment coefficient on S_R l_R about the moment center",
     [](const OutputSample& s) { return s.loads->total.pitch; }, true},
    {"Cn", "1", "yawing-moment coefficient", [](const OutputSample& s) { return s.loads->total.yaw; }, true},
    {"Cl", "1", "rolling-moment coefficient", [](const OutputSample& s) { return s.loads->total.roll; }, true},
    {"CN_buoyancy", "1", "normal force: buoyancy (report eq 42-45)",
     [](const OutputSample& s) { return s.loads->body.buoyancy.normal; }, true},
    {"CN_slender_body", "1", "normal force: slender body (eq 46-49)",
     [](const OutputSample& s) { return s.loads->body.slender_body.normal; }, true},
    {"CN_crossflow", "1", "normal force: viscous crossflow (eq 51-55)",
     [](const OutputSample& s) { return s.loads->body.crossflow.normal; }, true},
    {"CN_empennage", "1", "normal force: empennage (report 5.3, App. I)",
     [](const OutputSample& s) { return s.loads->empennage.normal; }, true},
    {"Cm_buoyancy", "1", "pitching moment: buoyancy", [](const OutputSample& s) { return s.loads->body.buoyancy.pitch; }, true},
    {"Cm_slender_body", "1", "pitching moment: slender body",
     [](const OutputSample& s) { return s.loads->body.slender_body.pitch; }, true},
    {"Cm_crossflow", "1", "pitching moment: viscous crossflow",
     [](const OutputSample& s) { return s.loads->body.crossflow.pitch; }, true},
    {"Cm_empennage", "1", "pitching moment: empennage", [](const OutputSample& s) { return s.loads->empennage.pitch; }, true},
    {"q_inf_s_Pa", "Pa", "dynamic pressure the store sees (report eq 69)",
     [](const OutputSample& s) { return s.loads->dynamic_pressure_Pa; }, true},
    {"miss_distance_m", "m", "distance to the nearest counting airframe component (NaN when none counts)",
     [](const OutputSample& s) { return s.clearance.miss_distance_m; }},
    {"nearest_component", "index",
     "index of that component in the clearance summary's component list (-1 when none counts)",
     [](const OutputSample& s) { return static_cast<double>(s.clearance.nearest_component); }},
    // The air-mass frame E (frames.md): for flight-test photogrammetry, beside the A channels above.
    {"dxi_E_m", "m",
     "CG displacement from its carriage position at release in the air-mass frame E (inertial, at rest in the "
     "undisturbed air; origin and axes those of the aircraft frame at release, t = 0), forward: includes the aircraft's "
     "travel V t",
     [](const OutputSample& s) { return s.dp_cg_E.x(); }},
    {"deta_E_m", "m", "CG displacement in E, right", [](const OutputSample& s) { return s.dp_cg_E.y(); }},
    {"dzeta_E_m", "m",
     "CG displacement in E, down along the aircraft's release ζ axis (pitched α + γ from the vertical)",
     [](const OutputSample& s) { return s.dp_cg_E.z(); }},
    {"vxi_E_mps", "m/s", "CG velocity in E (relative to the undisturbed air), forward",
     [](const OutputSample& s) { return s.v_cg_E.x(); }},
    {"veta_E_mps", "m/s", "CG velocity in E, right", [](const OutputSample& s) { return s.v_cg_E.y(); }},
    {"vzeta_E_mps", "m/s", "CG velocity in E, down", [](const OutputSample& s) { return s.v_cg_E.z(); }},
    {"dpsi_E_deg", "deg",
     "yaw change from carriage relative to E (as dpsi_deg at release; differs by the aircraft's rotation later)",
     [](const OutputSample& s) { return RadiansToDegrees(s.dpsi_E_rad); }},
    {"dtheta_E_deg", "deg", "pitch change from carriage relative to E, nose up",
     [](const OutputSample& s) { return RadiansToDegrees(s.dtheta_E_rad); }},
    {"dphi_E_deg", "deg", "roll change from carriage relative to E, right wing down",
     [](const OutputSample& s) { return RadiansToDegrees(s.dphi_E_rad); }},
    {"alpha_total_deg", "deg",
     "total angle of attack: between the store axis and its CG's velocity through the undisturbed air (free stream "
     "only, without the airframe's perturbation flow), in [0, 180]",
     [](const OutputSample& s) { return RadiansToDegrees(s.alpha_total_rad); }},
    {"phi_aero_deg", "deg",
     "aerodynamic roll angle of that velocity in body axes, atan2(v_y, v_z): 0 with the air from below, +90 from the "
     "right; 0 when alpha_total_deg is 0",
     [](const OutputSample& s) { return RadiansToDegrees(s.phi_aero_rad); }},
};

}  // namespace

std::span<const HistoryChannelDefinition> HistoryChannelDefinitions() { return kChannels; }

bool AnyHistoryChannelNeedsLoads(std::span<const std::string> names) {
  for (const std::string& name : names) {
    const HistoryChannelDefinition* channel = FindHistoryChannel(name);
    if (!channel || channel->needs_loads) return true;
  }
  return false;
}

const HistoryChannelDefinition* FindHistoryChannel(std::string_view name) {
  for (const auto& channel : kChannels) {
    if (name == channel.name) return &channel;
  }
  return nullptr;
}

}  // namespace storesep::trajectory
