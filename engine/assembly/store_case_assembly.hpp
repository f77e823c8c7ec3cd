#pragma once
// A configuration's released store made ready to fly: the trajectory::StoreCase (aircraft frame A,
// store body frame B, SI units) and the clearance model it is checked against.

#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include "engine/clearance/airframe_clearance_model.hpp"
#include "engine/config/configuration.hpp"
#include "engine/trajectory/store_case.hpp"

namespace storesep::assembly {

/// Builds the case of the configuration's released store. Throws std::invalid_argument with a
/// sentence naming the problem if the configuration has no release or the store cannot fly
/// (e.g. a mass property the dynamics rejects).
/// The clearance model is built from the configuration's airframe; pass one already built for this
/// configuration (e.g. shared by the runs of a sweep) to reuse it.
trajectory::StoreCase MakeStoreCase(const config::Configuration& config,
                                    std::shared_ptr<const clearance::AirframeClearanceModel> clearance_model = nullptr);

/// The clearance model of a configuration's released store; null when there is nothing to clear (a
/// store alone: no fuselage, wing, pylon, rack or other store), so that its trajectory gets no
/// verdict rather than a "safe" against nothing. Throws std::invalid_argument if the
/// configuration has no release.
std::shared_ptr<const clearance::AirframeClearanceModel> MakeClearanceModel(const config::Configuration& config);

/// The clearance model of the last configuration it was asked for, reused while the next one has
/// the same airframe geometry (the airframe without the store types' mass, CG, inertia and
/// aerodynamic coefficients), released store and model options: the model depends on nothing
/// else (AirframeClearanceModel's constructor; extend the key if it comes to read more), so a
/// sweep that does not disperse the geometry builds it once per worker instead of once per run
/// (about 8 % of a sweep's CPU, issue 17). Reuse changes no result: the model is a pure function of
/// that key, compared by value. Not thread-safe: one per worker thread, like the trajectory
/// workspace; the models it hands out are immutable and may be shared.
class ClearanceModelMemo {
 public:
  /// MakeClearanceModel(config), or the model it returned for an equal key last time.
  std::shared_ptr<const clearance::AirframeClearanceModel> For(const config::Configuration& config);
  /// How many models this memo has built (a test's and a benchmark's count).
  std::size_t Built() const { return built_; }

 private:
  struct Key {
    geometry::AirframeDescription airframe;  ///< its clearance geometry only
    std::string released_store;
    clearance::ClearanceModelOptions options;
  };
  std::optional<Key> key_;
  std::shared_ptr<const clearance::AirframeClearanceModel> model_;
  std::size_t built_ = 0;
};

/// MakeStoreCase with the clearance model from `memo` (a store alone keeps a null model).
trajectory::StoreCase MakeStoreCase(const config::Configuration& config, ClearanceModelMemo& memo);

}  // namespace storesep::assembly
