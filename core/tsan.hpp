#pragma once
// ThreadSanitizer annotations for oneTBB loops (the tsan preset; docs/robustness.md, "Sanitizers").
//
// Debian's libtbb is not built with -fsanitize=thread, so TSAN does not see the synchronisation
// inside it: that what the caller of tbb::parallel_for wrote happens before each iteration, and
// each iteration before parallel_for returns. Without these annotations it reports the caller's
// reads of the results as races with the workers that wrote them. LoopEdges states exactly those
// two edges and no others (two iterations stay unordered); outside a -fsanitize=thread build it
// compiles to nothing. OpenMP needs none: the tsan preset runs LLVM's libomp with its Archer tool,
// which tells TSAN the OpenMP semantics.

#if defined(__SANITIZE_THREAD__)
#define TONERDEM_TSAN 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define TONERDEM_TSAN 1
#endif
#endif

#ifdef TONERDEM_TSAN
#include <sanitizer/tsan_interface.h>
#endif

namespace tonerdem::tsan {

/// Everything this thread did so far happens before a later acquire(sync) in any thread.
inline void release([[maybe_unused]] void* sync) {
#ifdef TONERDEM_TSAN
  __tsan_release(sync);
#endif
}

/// Everything before any earlier release(sync) happens before what this thread does next.
inline void acquire([[maybe_unused]] void* sync) {
#ifdef TONERDEM_TSAN
  __tsan_acquire(sync);
#endif
}

/// The happens-before edges of one parallel loop: construct it just before the loop (the
/// caller's writes so far happen before every iteration), open an Iteration at the top of the
/// loop body, and call joined() after the loop returns (every iteration happens before it).
class LoopEdges {
 public:
  LoopEdges() { release(&begin_); }
  LoopEdges(const LoopEdges&) = delete;
  LoopEdges& operator=(const LoopEdges&) = delete;

  void joined() { acquire(&end_); }

  class Iteration {
   public:
    explicit Iteration(LoopEdges& loop) : loop_(loop) { acquire(&loop_.begin_); }
    ~Iteration() { release(&loop_.end_); }
    Iteration(const Iteration&) = delete;
    Iteration& operator=(const Iteration&) = delete;

   private:
    LoopEdges& loop_;
  };

 private:
  char begin_ = 0;  // only the addresses matter: one for each direction
  char end_ = 0;
};

}  // namespace tonerdem::tsan
