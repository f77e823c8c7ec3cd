#pragma once
// Body source fits shared between the AirframeFlows of a study (no vectors: the fits are in each
// body's own incompressible axis, body_source_fit.hpp). A fit depends on the body's profile, the
// Mach number and the fit parameters only (report 6.2), not on the angle of attack or the released
// store, so one fit serves every flow of its Mach number.
//
// Thread safety: Fit() may be called concurrently; the fits it returns are immutable. Two threads
// asking for the same fit at once may both compute it (the first stored is kept): FitBodySources is a
// pure function of the key, so either is bit for bit the fit a fresh call would return.

#include <cstddef>
#include <deque>
#include <memory>
#include <mutex>

#include "engine/flow/body_source_fit.hpp"
#include "engine/geometry/body_profile.hpp"

namespace storesep::flow {

class BodySourceFitCache {
 public:
  /// FitBodySources(profile, mach, params), computed on the first request of its key (the profile's
  /// spec, the Mach number and the parameters, compared by value) and shared afterwards. An
  /// exception of the fit propagates and stores nothing.
  std::shared_ptr<const BodySourceFit> Fit(const geometry::BodyProfile& profile, double mach, const SourceFitParams& params);

  /// Fits computed by this cache (including any computed twice by a race) and requests served
  /// from it.
  std::size_t Computed() const;
  std::size_t Hits() const;
  std::size_t Size() const;

  /// Most fits kept: beyond it the oldest is forgotten (a continuous Mach design, one Mach number
  /// per flow, would otherwise keep every flow's fits; a few hundred kB each at most). A study of
  /// grid Mach numbers needs shapes x Mach numbers entries, far fewer.
  static constexpr std::size_t kMaxEntries = 64;

 private:
  struct Entry {
    geometry::BodyProfileSpec spec;
    double mach;
    SourceFitParams params;
    std::shared_ptr<const BodySourceFit> fit;
  };
  std::shared_ptr<const BodySourceFit> Find(const geometry::BodyProfileSpec& spec, double mach,
                                            const SourceFitParams& params) const;  // under mutex_

  mutable std::mutex mutex_;
  std::deque<Entry> entries_;  // oldest first
  std::size_t computed_ = 0;
  std::size_t hits_ = 0;
};

}  // namespace storesep::flow
