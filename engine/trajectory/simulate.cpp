#include "engine/trajectory/simulate.hpp"

#include <cmath>
#include <exception>
#include <limits>
#include <optional>
#include <sstream>
#include <vector>

#include <boost/numeric/odeint.hpp>

#include "engine/dynamics/state_derivative.hpp"
#include "engine/trajectory/history_recorder.hpp"
#include "engine/trajectory/trajectory_clearance.hpp"

namespace storesep::trajectory {
namespace {

namespace odeint = boost::numeric::odeint;
using dynamics::StateArray;

bool AllFinite(const StateArray& x) {
  for (double v : x) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

/// Ejector feet: each foot's force along its direction (turning with the store, or fixed in the
/// rack) from its start until that foot has travelled its stroke. The force law of a segment
/// between restarts is smooth: a foot's start and the breakpoints of a time table are scheduled
/// restarts (NextScheduledTime), so no integrator step straddles them.
class EjectorLoads {
 public:
  explicit EjectorLoads(const StoreCase& c)
      : case_(c), active_(c.ejectors.size(), true), started_(c.ejectors.size(), true),
        interval_(c.ejectors.size(), EjectorFootModel::kNotStarted) {
    const Mat3 R0 = c.initial_state.q_AB.toRotationMatrix();
    for (const auto& foot : c.ejectors) {
      start_A_.push_back(c.initial_state.p_AO_A + R0 * foot.p_O_foot_B);
      // The force direction at release: the stroke's direction and, for a rack foot, the force's.
      direction_A_.push_back(R0 * foot.direction_B);
    }
    BeginSegment(0.0);
  }

  double Travel(std::size_t k, const dynamics::RigidBodyState& s) const {
    const Vec3 p = s.p_AO_A + s.q_AB.toRotationMatrix() * case_.ejectors[k].p_O_foot_B;
    return (p - start_A_[k]).dot(direction_A_[k]);
  }

  /// Which feet have started and which interval of each time table holds from `t_s` on.
  void BeginSegment(double t_s) {
    for (std::size_t k = 0; k < active_.size(); ++k) {
      const auto& foot = case_.ejectors[k];
      started_[k] = foot.delay_s <= t_s;
      if (foot.TimeTabled()) interval_[k] = foot.TimeInterval(t_s);
    }
  }

  /// The first foot start or time-table breakpoint of an active foot after `t_s`; infinity if none.
  double NextScheduledTime(double t_s) const {
    double next = std::numeric_limits<double>::infinity();
    const auto offer = [&](double t) {
      if (t > t_s && t < next) next = t;
    };
    for (std::size_t k = 0; k < active_.size(); ++k) {
      if (!active_[k]) continue;
      const auto& foot = case_.ejectors[k];
      if (foot.delay_s > 0.0) offer(foot.delay_s);
      for (double time_s : foot.table_time_s) offer(foot.delay_s + time_s);
    }
    return next;
  }

  dynamics::BodyLoads At(double t_s, const dynamics::RigidBodyState& s) const {
    dynamics::BodyLoads loads;
    for (std::size_t k = 0; k < active_.size(); ++k) {
      if (!active_[k] || !started_[k]) continue;
      const auto& foot = case_.ejectors[k];
      // Within a segment the active foot keeps pushing with its end-of-stroke force even if a
      // trial stage overshoots; the event search below ends the segment at the stroke.
      const double force = foot.TimeTabled() ? foot.ForceAtTime(interval_[k], t_s)
                                             : foot.ForceAt(std::min(Travel(k, s), foot.stroke_m * (1.0 - 1e-12)));
      const Vec3 f_B = foot.fixed_in_rack ? Vec3(s.q_AB.toRotationMatrix().transpose() * (force * direction_A_[k]))
                                          : Vec3(force * foot.direction_B);
      loads.f_B += f_B;
      loads.m_O_B += foot.p_O_foot_B.cross(f_B);
    }
    return loads;
  }

  bool AnyActive() const {
    for (bool a : active_) {
      if (a) return true;
    }
    return false;
  }
  bool Active(std::size_t k) const { return active_[k]; }
  void Deactivate(std::size_t k) { active_[k] = false; }
  std::size_t Count() const { return active_.size(); }
  double Stroke(std::size_t k) const { return case_.ejectors[k].stroke_m; }

 private:
  const StoreCase& case_;
  std::vector<bool> active_;
  std::vector<bool> started_;
  std::vector<std::size_t> interval_;
  std::vector<Vec3> start_A_;
  std::vector<Vec3> direction_A_;
};

using DenseStepper = odeint::result_of::make_dense_output<odeint::runge_kutta_dopri5<StateArray>>::type;

/// A foot reaching its stroke inside an accepted step.
struct StrokeEvent {
  std::size_t foot;
  double t_s;
};

/// One trajectory from release to its end. Each accepted step of the integrator is cut short at
/// the first ejector foot to reach its stroke (the ejector loads are discontinuous there), checked
/// for clearance on the dense output, then resampled onto the output grid; the integration
/// restarts after a stroke event and stops at a contact, the end time or a failure. A foot's start
/// or a point of its force-time table also cuts a step short and restarts it. With a hook delay
/// the integration starts at the hook release; before it the store is held at rest (HangOnHooks).
///
/// Run() is called once; the object lives for one SimulateTrajectory call.
class TrajectoryIntegration {
 public:
  TrajectoryIntegration(const flow::AirframeFlow& airframe, const StoreCase& store_case, TrajectoryWorkspace& workspace)
      : airframe_(airframe),
        case_(store_case),
        options_(store_case.integration),
        workspace_(workspace),
        aerodynamics_(store_case),
        ejectors_(store_case),
        recorder_(store_case),
        tracker_(MakeTracker(store_case, ejectors_.Count())),
        stepper_(odeint::make_dense_output(options_.absolute_tolerance, options_.relative_tolerance,
                                           odeint::runge_kutta_dopri5<StateArray>())),
        output_count_(static_cast<std::size_t>(std::floor(options_.end_time_s / options_.output_interval_s + 1e-9)) + 1),
        stroke_pending_(ejectors_.Count() > 0) {
    result_.end_of_stroke.feet.resize(ejectors_.Count());
    recorder_.Reserve(output_count_);
  }

  TrajectoryResult Run() {
    try {
      const StateArray x = dynamics::PackState(case_.initial_state);
      const bool hooked = case_.hook_delay_s > 0.0;
      if (tracker_) contact_ = tracker_->Start(0.0, PoseOf(case_.initial_state));
      if (contact_) {
        Record(0.0, hooked ? dynamics::PackState(HookedState()) : x);
        return Finish(TrajectoryStatus::kCollision, 0.0, CollisionMessage(*contact_));
      }
      double t_free_s = 0.0;
      if (hooked) {
        if (std::optional<TrajectoryResult> finished = HangOnHooks()) return std::move(*finished);
        t_free_s = case_.hook_delay_s;
        ejectors_.BeginSegment(t_free_s);
      }
      stepper_.initialize(x, t_free_s, std::min(1e-3, options_.output_interval_s));
      while (true) {
        const auto [t0, t1] = stepper_.do_step(
            [this](const StateArray& state, StateArray& dxdt, double t) { CalcDerivative(state, dxdt, t); });
        ++result_.accepted_steps;
        std::optional<StrokeEvent> stroke_event = LocateStrokeEvent(t0, t1);
        // A foot start or time-table breakpoint inside the step ends the segment there; a stroke
        // "reached" after it was reached with the wrong force law and is searched again.
        const double t_scheduled = ejectors_.NextScheduledTime(t0);
        const bool scheduled = t_scheduled <= t1 && t_scheduled < options_.end_time_s &&
                               !(stroke_event && stroke_event->t_s <= t_scheduled);
        if (scheduled) stroke_event.reset();
        const double t_segment_end = stroke_event ? stroke_event->t_s : scheduled ? t_scheduled : t1;

        // Clearance over the segment on the dense output, before the outputs: a contact ends the
        // trajectory and the history with it.
        if (tracker_) {
          contact_ = tracker_->Step(t0, std::min(t_segment_end, options_.end_time_s),
                                    [this](double t) { return DenseOutputPose(t); });
        }
        RecordOutputsThrough(contact_ ? contact_->t_s : std::min(t_segment_end, options_.end_time_s));
        if (contact_) return Finish(TrajectoryStatus::kCollision, contact_->t_s, CollisionMessage(*contact_));

        if (stroke_event) {
          RestartAtStrokeEnd(*stroke_event);
          continue;
        }
        if (scheduled) {
          RestartAt(t_scheduled);
          continue;
        }
        if (std::optional<TrajectoryResult> finished = FinishIfDone(t0, t1)) return std::move(*finished);
      }
    } catch (const odeint::step_adjustment_error& error) {
      return Finish(TrajectoryStatus::kStepTooSmall, result_.t_end_s, std::string("integrator: ") + error.what());
    } catch (const std::exception& error) {
      return Finish(TrajectoryStatus::kInternalError, result_.t_end_s, error.what());
    }
  }

 private:
  /// The clearance tracker of the case, if it has a clearance model; without ejectors the
  /// carrying components count from the start.
  static std::optional<clearance::ClearanceTracker> MakeTracker(const StoreCase& c, std::size_t ejector_count) {
    std::optional<clearance::ClearanceTracker> tracker;
    if (c.clearance_model) {
      tracker.emplace(*c.clearance_model, c.clearance, c.carriage_state.p_AO_A, c.ejector_direction_A);
      if (ejector_count == 0) tracker->SetStrokeEnded(0.0);
    }
    return tracker;
  }

  /// The store on its hooks: the release pose with no motion relative to the aircraft.
  dynamics::RigidBodyState HookedState() const {
    dynamics::RigidBodyState hooked = case_.initial_state;
    hooked.v_AO_A = Vec3::Zero();
    hooked.w_AB_B = Vec3::Zero();
    return hooked;
  }

  /// The captive phase [0, hook_delay_s): outputs at the hooked state and one clearance step over
  /// it (the pose does not change). The feet's force is reacted by the hooks, so it does nothing to
  /// the store; their time tables run on (the scheduled breakpoints are by time from release), their
  /// stroke cannot advance. The result if the end time comes first.
  std::optional<TrajectoryResult> HangOnHooks() {
    const dynamics::RigidBodyState hooked = HookedState();
    const StateArray x_hooked = dynamics::PackState(hooked);
    const double t_end_s = std::min(case_.hook_delay_s, options_.end_time_s);
    if (tracker_ && t_end_s > 0.0) {
      const clearance::StorePose pose = PoseOf(hooked);
      contact_ = tracker_->Step(0.0, t_end_s, [&pose](double) { return pose; });
    }
    const bool to_end = case_.hook_delay_s >= options_.end_time_s;
    while (next_output_ < output_count_ &&
           (to_end || contact_ ? OutputTime(next_output_) <= t_end_s + 1e-12 : OutputTime(next_output_) < case_.hook_delay_s)) {
      Record(OutputTime(next_output_), x_hooked);
      ++next_output_;
    }
    if (contact_) return Finish(TrajectoryStatus::kCollision, contact_->t_s, CollisionMessage(*contact_));
    if (to_end) return Finish(TrajectoryStatus::kReachedEndTime, options_.end_time_s, "reached the end time on the hooks");
    return std::nullopt;
  }

  /// A restart at a scheduled change of the ejector force law (a foot starting, a time-table
  /// breakpoint).
  void RestartAt(double t_s) {
    StateArray restart;
    stepper_.calc_state(t_s, restart);
    ejectors_.BeginSegment(t_s);
    stepper_.initialize(restart, t_s, std::max(stepper_.current_time_step(), 1e-6));
  }

  /// The equations of motion with the aerodynamic and ejector loads (report App. II).
  void CalcDerivative(const StateArray& x, StateArray& dxdt, double t) {
    ++evaluations_;
    const auto loads_fn = [&](double t_s, const dynamics::RigidBodyState& s) {
      const AerodynamicLoads aero = aerodynamics_.Evaluate(airframe_, s, workspace_.aerodynamics, t_s);
      return aero.loads_B + ejectors_.At(t_s, s);
    };
    // Relative to the aircraft frame A; unaccelerated flight is the report's inertial A exactly.
    dynamics::CalcStateDerivativeInAircraftFrame(case_.mass, case_.flight.g_A, case_.flight.motion, loads_fn, x, dxdt, t);
  }

  /// The store pose at `t_s` inside the last accepted step.
  clearance::StorePose DenseOutputPose(double t_s) const {
    StateArray sample;
    stepper_.calc_state(t_s, sample);
    return PoseOf(dynamics::UnpackState(sample));
  }

  /// The first active foot whose travel at the end of the step [t0, t1] reaches its stroke, with
  /// the time it does, located by bisection on the dense output.
  std::optional<StrokeEvent> LocateStrokeEvent(double t0, double t1) const {
    std::optional<StrokeEvent> first;
    StateArray probe;
    for (std::size_t k = 0; k < ejectors_.Count(); ++k) {
      if (!ejectors_.Active(k)) continue;
      if (ejectors_.Travel(k, dynamics::UnpackState(stepper_.current_state())) < ejectors_.Stroke(k)) continue;
      double lo = t0, hi = t1;
      for (int iteration = 0; iteration < 60 && hi - lo > 1e-13; ++iteration) {
        const double mid = 0.5 * (lo + hi);
        stepper_.calc_state(mid, probe);
        (ejectors_.Travel(k, dynamics::UnpackState(probe)) < ejectors_.Stroke(k) ? lo : hi) = mid;
      }
      if (hi < (first ? first->t_s : t1)) first = StrokeEvent{k, hi};
    }
    return first;
  }

  double OutputTime(std::size_t k) const { return std::min(k * options_.output_interval_s, options_.end_time_s); }

  /// Records the output times of the last step up to `t_record_end_s` from its dense output.
  void RecordOutputsThrough(double t_record_end_s) {
    while (next_output_ < output_count_ && OutputTime(next_output_) <= t_record_end_s + 1e-12) {
      StateArray out;
      stepper_.calc_state(OutputTime(next_output_), out);
      Record(OutputTime(next_output_), out);
      ++next_output_;
    }
  }

  void Record(double t, const StateArray& x) {
    const dynamics::RigidBodyState s = dynamics::UnpackState(x);
    const clearance::ClearanceSample nearest = tracker_ ? tracker_->Sample(t, PoseOf(s)) : clearance::ClearanceSample{};
    // The state comes from the dense output; a load evaluation only for the loads channels.
    if (!recorder_.RecordsLoads()) return recorder_.Record(t, s, nullptr, nearest);
    const AerodynamicLoads loads = aerodynamics_.Evaluate(airframe_, s, workspace_.aerodynamics, t);
    recorder_.Record(t, s, &loads, nearest);
  }

  /// The foot of `event` stops pushing; when it was the last, the end of the stroke is recorded and
  /// the carrying components start to count. The integration restarts at the event, since the
  /// loads jump there.
  void RestartAtStrokeEnd(const StrokeEvent& event) {
    StateArray restart;
    stepper_.calc_state(event.t_s, restart);
    ejectors_.Deactivate(event.foot);
    ejectors_.BeginSegment(event.t_s);
    const auto s = dynamics::UnpackState(restart);
    const double w_body_mps = s.q_AB.toRotationMatrix().col(2).dot(s.v_AO_A);
    result_.end_of_stroke.feet[event.foot] = {.reached = true,
                                              .t_s = event.t_s,
                                              .w_vertical_mps = case_.ejector_direction_A.dot(s.v_AO_A),
                                              .w_body_mps = w_body_mps,
                                              .q_radps = s.w_AB_B.y()};
    if (stroke_pending_ && !ejectors_.AnyActive()) {
      result_.end_of_stroke.reached = true;
      result_.end_of_stroke.t_s = event.t_s;
      result_.end_of_stroke.w_mps = w_body_mps;
      result_.end_of_stroke.q_radps = s.w_AB_B.y();
      stroke_pending_ = false;
      if (tracker_) tracker_->SetStrokeEnded(event.t_s);
    }
    stepper_.initialize(restart, event.t_s, std::max(stepper_.current_time_step(), 1e-6));
  }

  /// After a step without events: the result if the state went non-finite, the end time is reached
  /// or the step size collapsed; nothing if the integration goes on.
  std::optional<TrajectoryResult> FinishIfDone(double t0, double t1) {
    // |q| drift is harmless: UnpackState projects q onto the unit sphere for every use.
    if (!AllFinite(stepper_.current_state())) {
      return Finish(TrajectoryStatus::kNonfiniteState, t1, "non-finite state at t = " + std::to_string(t1) + " s");
    }
    if (t1 >= options_.end_time_s) {
      return Finish(TrajectoryStatus::kReachedEndTime, options_.end_time_s, "reached the end time");
    }
    const double min_step = 1e-12 * std::max(options_.end_time_s, 1.0);
    if (t1 - t0 < min_step) {
      std::ostringstream message;
      message << "step size collapsed to " << (t1 - t0) << " s at t = " << t1 << " s";
      return Finish(TrajectoryStatus::kStepTooSmall, t1, message.str());
    }
    return std::nullopt;
  }

  std::string CollisionMessage(const clearance::Contact& contact) const {
    std::ostringstream message;
    message << "collision with " << case_.clearance_model->Components()[contact.component].name << " at t = "
            << contact.t_s << " s";
    return message.str();
  }

  /// The result with its status, the history recorded so far and, with a clearance model, the
  /// clearance summary and the verdict of the case's criteria.
  TrajectoryResult Finish(TrajectoryStatus status, double t, std::string message) {
    result_.status = status;
    result_.t_end_s = t;
    result_.message = std::move(message);
    result_.derivative_evaluations = evaluations_;
    result_.maxima = recorder_.Maxima();
    result_.history = recorder_.Take();
    if (tracker_) {
      result_.clearance = SummarizeClearance(*tracker_, contact_);
      result_.clearance.verdict = clearance::EvaluateSeparationCriteria(case_.clearance.criteria, CriteriaInputsFor(result_));
    }
    return std::move(result_);
  }

  const flow::AirframeFlow& airframe_;
  const StoreCase& case_;
  const IntegrationOptions& options_;
  TrajectoryWorkspace& workspace_;
  const StoreAerodynamics aerodynamics_;
  EjectorLoads ejectors_;
  HistoryRecorder recorder_;
  std::optional<clearance::ClearanceTracker> tracker_;
  std::optional<clearance::Contact> contact_;
  DenseStepper stepper_;
  TrajectoryResult result_;
  int evaluations_ = 0;
  std::size_t next_output_ = 0;
  const std::size_t output_count_;
  bool stroke_pending_;
};

}  // namespace

TrajectoryResult SimulateTrajectory(const flow::AirframeFlow& airframe, const StoreCase& store_case,
                                    TrajectoryWorkspace& workspace) {
  TrajectoryResult result = TrajectoryIntegration(airframe, store_case, workspace).Run();
  result.field_evaluation = airframe.Table() ? "tabulated" : "direct";
  return result;
}

}  // namespace storesep::trajectory
