#include "engine/flow/body_source_fit_cache.hpp"

namespace storesep::flow {

std::shared_ptr<const BodySourceFit> BodySourceFitCache::Find(const geometry::BodyProfileSpec& spec, double mach,
                                                              const SourceFitParams& params) const {
  for (const Entry& entry : entries_) {
    if (entry.mach == mach && entry.params == params && entry.spec == spec) return entry.fit;
  }
  return nullptr;
}

std::shared_ptr<const BodySourceFit> BodySourceFitCache::Fit(const geometry::BodyProfile& profile, double mach,
                                                             const SourceFitParams& params) {
  {
    const std::lock_guard lock(mutex_);
    if (auto fit = Find(profile.Spec(), mach, params)) {
      ++hits_;
      return fit;
    }
  }
  // Fitted outside the lock (tens of milliseconds), so that other bodies are served meanwhile.
  auto fitted = std::make_shared<const BodySourceFit>(FitBodySources(profile, mach, params));
  const std::lock_guard lock(mutex_);
  ++computed_;
  if (auto fit = Find(profile.Spec(), mach, params)) return fit;
  if (entries_.size() == kMaxEntries) entries_.pop_front();
  entries_.push_back({profile.Spec(), mach, params, fitted});
  return fitted;
}

std::size_t BodySourceFitCache::Computed() const {
  const std::lock_guard lock(mutex_);
  return computed_;
}

std::size_t BodySourceFitCache::Hits() const {
  const std::lock_guard lock(mutex_);
  return hits_;
}

std::size_t BodySourceFitCache::Size() const {
  const std::lock_guard lock(mutex_);
  return entries_.size();
}

}  // namespace storesep::flow
