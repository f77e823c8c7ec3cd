#include "engine/trajectory/simulate.hpp"

#include <cmath>
#include <exception>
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

/// Ejector feet: force along body z at each foot while that foot is within its stroke.
class EjectorLoads {
 public:
  explicit EjectorLoads(const StoreCase& c) : case_(c), active_(c.ejectors.size(), true) {
    const Mat3 R0 = c.initial_state.q_AB.toRotationMatrix();
    for (const auto& foot : c.ejectors) start_A_.push_back(c.initial_state.p_AO_A + R0 * foot.p_O_foot_B);
  }

  double Travel(std::size_t k, const dynamics::RigidBodyState& s) const {
    const Vec3 p = s.p_AO_A + s.q_AB.toRotationMatrix() * case_.ejectors[k].p_O_foot_B;
    return (p - start_A_[k]).dot(case_.ejector_direction_A);
  }

  dynamics::BodyLoads At(const dynamics::RigidBodyState& s) const {
    dynamics::BodyLoads loads;
    for (std::size_t k = 0; k < active_.size(); ++k) {
      if (!active_[k]) continue;
      const auto& foot = case_.ejectors[k];
      // Within a segment the active foot keeps pushing with its end-of-stroke force even if a
      // trial stage overshoots; the event search below ends the segment at the stroke.
      const double force = foot.ForceAt(std::min(Travel(k, s), foot.stroke_m * (1.0 - 1e-12)));
      const Vec3 f_B(0.0, 0.0, force);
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
  std::vector<Vec3> start_A_;
};

}  // namespace

TrajectoryResult SimulateTrajectory(const flow::AirframeFlow& airframe, const StoreCase& store_case,
                                    TrajectoryWorkspace& workspace) {
  TrajectoryResult result;
  const StoreAerodynamics aerodynamics(store_case);
  EjectorLoads ejectors(store_case);
  HistoryRecorder recorder(store_case);
  const IntegrationOptions& options = store_case.integration;
  const double end_time = options.end_time_s;
  int evaluations = 0;

  const auto system = [&](const StateArray& x, StateArray& dxdt, double t) {
    ++evaluations;
    const auto loads_fn = [&](double, const dynamics::RigidBodyState& s) {
      const AerodynamicLoads aero = aerodynamics.Evaluate(airframe, s, workspace.aerodynamics);
      return aero.loads_B + ejectors.At(s);
    };
    dynamics::CalcStateDerivative(store_case.mass, store_case.flight.g_A, loads_fn, x, dxdt, t);
  };
  std::optional<clearance::ClearanceTracker> tracker;
  if (store_case.clearance_model) {
    tracker.emplace(*store_case.clearance_model, store_case.clearance, store_case.carriage_state.p_AO_A,
                    store_case.ejector_direction_A);
    if (ejectors.Count() == 0) tracker->SetStrokeEnded(0.0);
  }
  std::optional<clearance::Contact> contact;
  const auto record = [&](double t, const StateArray& x) {
    const dynamics::RigidBodyState s = dynamics::UnpackState(x);
    const clearance::ClearanceSample nearest = tracker ? tracker->Sample(t, PoseOf(s)) : clearance::ClearanceSample{};
    recorder.Record(t, s, aerodynamics.Evaluate(airframe, s, workspace.aerodynamics), nearest);
  };
  const auto finish = [&](TrajectoryStatus status, double t, std::string message) {
    result.status = status;
    result.t_end_s = t;
    result.message = std::move(message);
    result.derivative_evaluations = evaluations;
    result.maxima = recorder.Maxima();
    result.history = recorder.Take();
    if (tracker) {
      result.clearance = SummarizeClearance(*tracker, contact);
      result.clearance.verdict = clearance::EvaluateSeparationCriteria(store_case.clearance.criteria, CriteriaInputsFor(result));
    }
    return result;
  };
  const auto collision_message = [&](const clearance::Contact& c) {
    std::ostringstream message;
    message << "collision with " << store_case.clearance_model->Components()[c.component].name << " at t = " << c.t_s
            << " s";
    return message.str();
  };

  try {
    auto stepper = odeint::make_dense_output(options.absolute_tolerance, options.relative_tolerance,
                                             odeint::runge_kutta_dopri5<StateArray>());
    StateArray x = dynamics::PackState(store_case.initial_state);
    const double initial_step = std::min(1e-3, options.output_interval_s);
    stepper.initialize(x, 0.0, initial_step);
    if (tracker) contact = tracker->Start(0.0, PoseOf(store_case.initial_state));
    if (contact) {
      record(0.0, x);
      return finish(TrajectoryStatus::kCollision, 0.0, collision_message(*contact));
    }
    std::size_t next_output = 0;
    const auto output_time = [&](std::size_t k) { return std::min(k * options.output_interval_s, end_time); };
    const std::size_t output_count = static_cast<std::size_t>(std::floor(end_time / options.output_interval_s + 1e-9)) + 1;
    const double min_step = 1e-12 * std::max(end_time, 1.0);
    bool stroke_pending = ejectors.Count() > 0;

    while (true) {
      const auto [t0, t1] = stepper.do_step(system);
      ++result.accepted_steps;
      double t_segment_end = t1;

      // Ejector events: the first foot to reach its stroke inside this step ends the segment.
      std::size_t ended_foot = ejectors.Count();
      StateArray probe;
      for (std::size_t k = 0; k < ejectors.Count(); ++k) {
        if (!ejectors.Active(k)) continue;
        if (ejectors.Travel(k, dynamics::UnpackState(stepper.current_state())) < ejectors.Stroke(k)) continue;
        double lo = t0, hi = t1;
        for (int iteration = 0; iteration < 60 && hi - lo > 1e-13; ++iteration) {
          const double mid = 0.5 * (lo + hi);
          stepper.calc_state(mid, probe);
          (ejectors.Travel(k, dynamics::UnpackState(probe)) < ejectors.Stroke(k) ? lo : hi) = mid;
        }
        if (hi < t_segment_end) {
          t_segment_end = hi;
          ended_foot = k;
        }
      }

      // Clearance over the segment on the dense output, before the outputs: a contact ends the
      // trajectory and the history with it.
      if (tracker) {
        contact = tracker->Step(t0, std::min(t_segment_end, end_time), [&](double t) {
          StateArray sample;
          stepper.calc_state(t, sample);
          return PoseOf(dynamics::UnpackState(sample));
        });
      }
      const double t_record_end = contact ? contact->t_s : std::min(t_segment_end, end_time);
      while (next_output < output_count && output_time(next_output) <= t_record_end + 1e-12) {
        StateArray out;
        stepper.calc_state(output_time(next_output), out);
        record(output_time(next_output), out);
        ++next_output;
      }

      if (contact) return finish(TrajectoryStatus::kCollision, contact->t_s, collision_message(*contact));

      if (ended_foot < ejectors.Count()) {
        StateArray restart;
        stepper.calc_state(t_segment_end, restart);
        ejectors.Deactivate(ended_foot);
        if (stroke_pending && !ejectors.AnyActive()) {
          const auto s = dynamics::UnpackState(restart);
          result.end_of_stroke = {true, t_segment_end, s.q_AB.toRotationMatrix().col(2).dot(s.v_AO_A), s.w_AB_B.y()};
          stroke_pending = false;
          if (tracker) tracker->SetStrokeEnded(t_segment_end);
        }
        stepper.initialize(restart, t_segment_end, std::max(stepper.current_time_step(), 1e-6));
        continue;
      }

      // |q| drift is harmless: UnpackState projects q onto the unit sphere for every use.
      const StateArray& current = stepper.current_state();
      if (!AllFinite(current)) {
        return finish(TrajectoryStatus::kNonfiniteState, t1, "non-finite state at t = " + std::to_string(t1) + " s");
      }
      if (t1 >= end_time) {
        return finish(TrajectoryStatus::kReachedEndTime, end_time, "reached the end time");
      }
      if (t1 - t0 < min_step) {
        std::ostringstream message;
        message << "step size collapsed to " << (t1 - t0) << " s at t = " << t1 << " s";
        return finish(TrajectoryStatus::kStepTooSmall, t1, message.str());
      }
    }
  } catch (const odeint::step_adjustment_error& error) {
    return finish(TrajectoryStatus::kStepTooSmall, result.t_end_s, std::string("integrator: ") + error.what());
  } catch (const std::exception& error) {
    return finish(TrajectoryStatus::kInternalError, result.t_end_s, error.what());
  }
}

}  // namespace storesep::trajectory
