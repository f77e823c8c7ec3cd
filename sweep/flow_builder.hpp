#pragma once
// How the executor obtains the AirframeFlow of a group of runs. Injected so tests can count
// builds; the default builds the engine's AirframeFlow for the run's flight condition.
//
// Thread safety: the executor calls a FlowBuilder concurrently for different groups; the default
// is reentrant. WingSolutionCache is safe to share between threads.

#include <atomic>
#include <cstdint>
#include <functional>
#include <unordered_map>
#include <memory>
#include <mutex>

#include <tbb/collaborative_call_once.h>

#include "engine/assembly/flow_key.hpp"
#include "engine/config/configuration.hpp"
#include "engine/flow/airframe_flow.hpp"
#include "engine/flow/body_source_fit_cache.hpp"

namespace storesep::sweep {

/// Builds the AirframeFlow of a configuration, reusing `shared_wing` (the wing-pylon solution of
/// the same airframe at the same Mach number) when it is not null.
using FlowBuilder = std::function<std::shared_ptr<const flow::AirframeFlow>(
    const config::Configuration&, std::shared_ptr<const flow::WingPylonSolution> shared_wing)>;

/// flow::AirframeFlow::Build with assembly::AirframeFlowOptionsFor(configuration).
std::shared_ptr<const flow::AirframeFlow> BuildAirframeFlow(const config::Configuration& configuration,
                                                            std::shared_ptr<const flow::WingPylonSolution> shared_wing = nullptr);

/// BuildAirframeFlow with one flow::BodySourceFitCache shared by every flow the returned builder
/// (or a copy of it) builds, so a study fits each shape once per Mach number, not once per flow;
/// the flows are bit for bit those of BuildAirframeFlow. The default of StudyOptions.
FlowBuilder CachedFlowBuilder(std::shared_ptr<flow::BodySourceFitCache> fits = std::make_shared<flow::BodySourceFitCache>());

/// One wing-pylon solution per key (FlowGroup::wing_solution_key: airframe, Mach number and whether
/// the antisymmetric part is needed, compared by value, assembly::WingSolutionKeyOf), so the
/// lattice is factored and solved once per Mach number (twice when some flows yaw or roll and some
/// do not) however many alphas and released stores a study has (the solution superposes any alpha, wing_pylon_solution.hpp). The first group of a
/// key builds its flow from scratch and publishes the solution; groups of the same key that
/// arrive meanwhile wait for it (tbb::collaborative_call_once: a waiting TBB worker helps rather
/// than blocks) instead of solving it again. A build that throws publishes nothing, so the next
/// group of that key tries again and reports its own error. Solutions are small (the lattice,
/// strips and two circulation vectors) and kept for the whole study.
class WingSolutionCache {
 public:
  std::shared_ptr<const flow::AirframeFlow> Build(const assembly::FlowKey& key, const config::Configuration& configuration,
                                                  const FlowBuilder& build_flow);
  /// Wing-pylon lattices solved (flows without a wing, or with it ignored, solve none).
  std::size_t SolutionsBuilt() const;

 private:
  struct Entry {
    tbb::collaborative_once_flag once;
    std::shared_ptr<const flow::WingPylonSolution> solution;  // null also when the airframe has no wing
  };
  Entry& EntryFor(const assembly::FlowKey& key);

  std::mutex mutex_;  // guards the map, not the entries (their once flags do)
  std::unordered_map<assembly::FlowKey, std::unique_ptr<Entry>, assembly::FlowKeyHash> entries_;
  std::atomic<std::size_t> solutions_built_{0};
};

}  // namespace storesep::sweep
