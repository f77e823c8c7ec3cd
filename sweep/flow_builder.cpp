#include "sweep/flow_builder.hpp"

#include "engine/assembly/airframe_flow_options.hpp"

namespace storesep::sweep {

std::shared_ptr<const flow::AirframeFlow> BuildAirframeFlow(const config::Configuration& configuration,
                                                            std::shared_ptr<const flow::WingPylonSolution> shared_wing) {
  return std::make_shared<const flow::AirframeFlow>(flow::AirframeFlow::Build(
      configuration.airframe, assembly::AirframeFlowOptionsFor(configuration), std::move(shared_wing)));
}

FlowBuilder CachedFlowBuilder(std::shared_ptr<flow::BodySourceFitCache> fits) {
  return [fits](const config::Configuration& configuration, std::shared_ptr<const flow::WingPylonSolution> shared_wing) {
    return std::make_shared<const flow::AirframeFlow>(flow::AirframeFlow::Build(
        configuration.airframe, assembly::AirframeFlowOptionsFor(configuration), std::move(shared_wing), fits.get()));
  };
}

WingSolutionCache::Entry& WingSolutionCache::EntryFor(const assembly::FlowKey& key) {
  const std::lock_guard lock(mutex_);
  auto& entry = entries_[key];
  if (!entry) entry = std::make_unique<Entry>();
  return *entry;
}

std::shared_ptr<const flow::AirframeFlow> WingSolutionCache::Build(const assembly::FlowKey& key,
                                                                   const config::Configuration& configuration,
                                                                   const FlowBuilder& build_flow) {
  Entry& entry = EntryFor(key);
  std::shared_ptr<const flow::AirframeFlow> built_here;
  tbb::collaborative_call_once(entry.once, [&] {
    built_here = build_flow(configuration, nullptr);
    entry.solution = built_here->WingPylon().Solution();
    if (entry.solution) ++solutions_built_;
  });
  return built_here ? built_here : build_flow(configuration, entry.solution);
}

std::size_t WingSolutionCache::SolutionsBuilt() const { return solutions_built_; }

}  // namespace storesep::sweep
