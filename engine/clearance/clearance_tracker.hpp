#pragma once
// Clearance over a trajectory (aircraft frame A, SI units): the minimum distance from the released
// store to each component, evaluated at every integrator step and refined to the true minimum
// inside a step on the integrator's dense output (Brent's method) whenever the distance's rate
// changes sign there; contact (distance reaching the contact margin) located by bisection; the
// components the store hangs on excluded during the ejector stroke, except that a fin strike on
// them ends the trajectory then too (the exclusion is for the hooks and the ejector feet, which
// touch the store legitimately; its fins never do).
//
// Thread safety: one tracker per trajectory; it reads the shared AirframeClearanceModel only.

#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include <boost/container/small_vector.hpp>

#include "engine/clearance/airframe_clearance_model.hpp"
#include "engine/clearance/clearance_options.hpp"
#include "engine/clearance/separation_criteria.hpp"

namespace storesep::clearance {

struct ComponentMinimum {
  bool evaluated = false;  ///< false while always excluded (or never within reach of a new minimum)
  double distance_m = std::numeric_limits<double>::infinity();
  double t_s = 0.0;
  Vec3 p_A_on_store = Vec3::Zero();
  Vec3 p_A_on_component = Vec3::Zero();
};

struct Contact {
  std::size_t component;
  double t_s;
  Vec3 p_A_on_store;
};

/// Nearest component at one time (for the time history).
struct ClearanceSample {
  double miss_distance_m = std::numeric_limits<double>::quiet_NaN();
  int nearest_component = -1;  ///< index into the model's components, -1 if none counts
};

class ClearanceTracker {
 public:
  using PoseAt = std::function<StorePose(double t_s)>;

  /// `p_AO_carriage_A` and `ejector_direction_A` measure travel for StrokeExclusion::kTravel.
  ClearanceTracker(const AirframeClearanceModel& model, const ClearanceOptions& options, const Vec3& p_AO_carriage_A,
                   const Vec3& ejector_direction_A);

  /// For kUntilEndOfStroke: the carrying components count from t_s on. Call with 0 when there are
  /// no ejectors.
  void SetStrokeEnded(double t_s) { stroke_end_s_ = t_s; }

  /// First evaluation, at the start of the trajectory. Returns the contact if already in contact.
  std::optional<Contact> Start(double t_s, const StorePose& pose);
  /// After each accepted integrator step [t0_s, t1_s]; `pose_at` must be valid on it (the dense
  /// output). Returns the earliest contact inside the step, if any.
  std::optional<Contact> Step(double t0_s, double t1_s, const PoseAt& pose_at);
  /// The nearest counting component at t_s (output times). Its exact distance also tightens the
  /// component's carried bound when t_s lies in the last step (fewer evaluations later).
  ClearanceSample Sample(double t_s, const StorePose& pose);

  const std::vector<ComponentMinimum>& Minima() const { return minima_; }
  /// Index of the component with the smallest minimum, or -1 if none was evaluated.
  int OverallMinimum() const;
  const AirframeClearanceModel& Model() const { return model_; }
  /// Evaluations of the store-to-component distance so far (for benchmarks and summaries).
  long DistanceEvaluations() const { return evaluations_; }

 private:
  struct LastEvaluation {
    bool valid = false;
    double t_s = 0.0;
    double distance_m = 0.0;
    double rate_mps = 0.0;
  };
  /// A lower bound on one component's distance, carried from step to step: the distance between
  /// two rigid sets changes no faster than the fastest store point moves relative to the
  /// airframe, so an exact distance less each step's travel bound stays a bound. A component
  /// whose bound stays above its recorded minimum and the margin needs no evaluation.
  struct CarriedBound {
    double t0_s = std::numeric_limits<double>::quiet_NaN();  ///< the last interval scanned
    double t1_s = std::numeric_limits<double>::quiet_NaN();
    /// No store point moves farther than this between two times of the interval (Step's bound).
    double travel_m = std::numeric_limits<double>::infinity();
    double within_m = -std::numeric_limits<double>::infinity();  ///< bounds the distance at some time in it
    double at_end_m = -std::numeric_limits<double>::infinity();  ///< bounds the distance at t1_s
    bool Holds(double t_s) const { return t_s >= t0_s && t_s <= t1_s; }  // false for NaN ends
    /// Bounds the distance throughout [t0_s, t1_s].
    double Throughout() const { return std::max(within_m, at_end_m) - travel_m; }
    /// A bound on the distance at t1_s, or at another time in the interval.
    void AddAtEnd(double bound_m) { at_end_m = std::max(at_end_m, bound_m); }
    void AddWithin(double bound_m) {
      within_m = std::max(within_m, bound_m);
      at_end_m = std::max(at_end_m, bound_m - travel_m);
    }
  };

  bool IsCarrying(std::size_t component) const;
  /// For kTravel: a carrying component counting at t_s means the travel was reached by then.
  void LatchTravel(std::size_t component, double t_s);
  bool Counts(std::size_t component, double t_s, const StorePose& pose) const;
  StoreSurfaceDistance Distance(std::size_t component, const StorePose& pose,
                                StoreParts parts = StoreParts::kBodyAndFins) const;
  void Offer(std::size_t component, double t_s, const StoreSurfaceDistance& d);
  /// First time in [t0_s, t_hit_s] the distance of `parts` reaches the margin; the component
  /// counts from t0_s.
  std::optional<Contact> LocateContact(std::size_t component, double t0_s, double t_hit_s, const PoseAt& pose_at,
                                       StoreParts parts = StoreParts::kBodyAndFins) const;
  struct Found {
    std::size_t component;
    double t_s;
    StoreSurfaceDistance distance;
  };
  using FoundInStep = boost::container::small_vector<Found, 32>;
  /// One component over [t0_s, t1_s] (pose1 at t1_s): skipped when it was not closing at t0_s
  /// and its lower bound less `travel_bound_m` (the farthest any store point moves in the step)
  /// exceeds `skip_above_m`; otherwise its distance of `parts` at the ends (at t0_s only if
  /// `last` is not from there), Brent's method inside when the rate turns from closing to
  /// opening, and the contact if the margin is reached. With `found`, the component counts:
  /// every distance found goes there (candidate minima). Without, it is a carrying component's
  /// fin watch during the stroke exclusion: only a contact matters. `last` is this scan's record
  /// of the component's latest evaluation, updated.
  /// Also skipped, closing or not, when `bound` (the component's CarriedBound at t0_s, or the
  /// box bound at t1_s, less `travel_bound_m`) exceeds `skip_above_m`; `bound` is updated to
  /// [t0_s, t1_s].
  std::optional<Contact> ScanInterval(std::size_t component, double t0_s, double t1_s, const PoseAt& pose_at,
                                      const StorePose& pose1, double travel_bound_m, StoreParts parts,
                                      double skip_above_m, LastEvaluation& last, CarriedBound& bound,
                                      FoundInStep* found);

  const AirframeClearanceModel& model_;
  ClearanceOptions options_;
  Vec3 p_AO_carriage_A_;
  Vec3 ejector_direction_A_;
  double stroke_end_s_ = std::numeric_limits<double>::infinity();
  /// For kTravel: when the store first travelled the excluded distance. The carrying components
  /// count from then on, even if the store comes back towards them.
  double travel_reached_s_ = std::numeric_limits<double>::infinity();
  std::vector<ComponentMinimum> minima_;
  std::vector<LastEvaluation> last_;
  std::vector<LastEvaluation> last_fins_;  ///< the fin watch's, per component
  std::vector<CarriedBound> bounds_;       ///< of the counting distance (body and fins), per component
  std::vector<CarriedBound> bounds_fins_;  ///< the fin watch's, per component
  mutable long evaluations_ = 0;
};

}  // namespace storesep::clearance
