#pragma once
// The study's index loops over TBB's pool, with the ordering TBB guarantees made visible to
// ThreadSanitizer. Debian's libtbb.so is not instrumented (README, "Before a release"), so TSan
// cannot see that a task's body starts after the loop was entered (its spawn and steal happen in
// libtbb) nor that every body has ended when parallel_for returns (the join's wait is in libtbb too).
// Without these two edges every read of loop inputs in a body and every read of body results after
// the loop is reported as a race. The annotations state exactly those edges and nothing else; in a
// build without TSan they compile to nothing.

#include <cstddef>

#include <tbb/parallel_for.h>
#include <tbb/task_group.h>

#if defined(__SANITIZE_THREAD__)
#define STORESEP_TSAN_ANNOTATIONS 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define STORESEP_TSAN_ANNOTATIONS 1
#endif
#endif

#ifdef STORESEP_TSAN_ANNOTATIONS
#include <sanitizer/tsan_interface.h>
#endif

namespace storesep::sweep {

namespace parallel_loop_detail {

// A TSan synchronisation object is an address; the two edges of one loop use the addresses of two
// bytes in that loop's frame, which no code reads or writes.
inline void Release([[maybe_unused]] const char* edge) {
#ifdef STORESEP_TSAN_ANNOTATIONS
  __tsan_release(const_cast<char*>(edge));
#endif
}

inline void Acquire([[maybe_unused]] const char* edge) {
#ifdef STORESEP_TSAN_ANNOTATIONS
  __tsan_acquire(const_cast<char*>(edge));
#endif
}

// Releases the join edge when a body leaves, by return or by exception.
class JoinRelease {
 public:
  explicit JoinRelease(const char* edge) : edge_(edge) {}
  JoinRelease(const JoinRelease&) = delete;
  JoinRelease& operator=(const JoinRelease&) = delete;
  ~JoinRelease() { Release(edge_); }

 private:
  const char* edge_;
};

}  // namespace parallel_loop_detail

/// Calls body(k) for k in [0, count) on the current task arena's threads, like
/// tbb::parallel_for(0, count, body, context), which it is.
template <class Body>
void ParallelForIndex(std::size_t count, const Body& body, tbb::task_group_context& context) {
  const char spawn_edge = 0;
  const char join_edge = 0;
  parallel_loop_detail::Release(&spawn_edge);
  tbb::parallel_for(
      std::size_t{0}, count,
      [&](std::size_t k) {
        parallel_loop_detail::Acquire(&spawn_edge);
        const parallel_loop_detail::JoinRelease release_on_exit(&join_edge);
        body(k);
      },
      context);
  parallel_loop_detail::Acquire(&join_edge);
}

/// As above, in a task group context of its own (bound to the enclosing task's, as
/// tbb::parallel_for's default is: cancelling the enclosing loop cancels this one).
template <class Body>
void ParallelForIndex(std::size_t count, const Body& body) {
  tbb::task_group_context context(tbb::task_group_context::bound);
  ParallelForIndex(count, body, context);
}

}  // namespace storesep::sweep
