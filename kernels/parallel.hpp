#pragma once
// Static data-parallel loops over [0, n). With one OpenMP thread, or inside a parallel region
// already, a loop runs inline on the calling thread and opens no region: libgomp allocates and
// frees a team for every region of one thread (it keeps only teams of several threads), which cost
// a one-thread line print ~10% in malloc, libgomp and futex calls (docs/PERFORMANCE.md §5).
#include <omp.h>

#include <cstddef>
#include <exception>

#include "kernels/views.hpp"

namespace tonerdem::kernels {

/// Whether a loop runs on the calling thread alone.
inline bool runs_inline() { return omp_in_parallel() || omp_get_max_threads() == 1; }

/// The calling thread's share of [0, n) under schedule(static) (inside a parallel region).
inline IndexRange static_chunk(std::size_t n) {
  const auto threads = static_cast<std::size_t>(omp_get_num_threads());
  const auto t = static_cast<std::size_t>(omp_get_thread_num());
  const std::size_t share = n / threads, extra = n % threads;
  const std::size_t begin = t * share + (t < extra ? t : extra);
  return {begin, begin + share + (t < extra ? 1 : 0)};
}

/// body(i) for every i in [0, n), inline or split statically over the OpenMP threads. Each
/// iteration writes only its own outputs, so the results do not depend on the number of threads.
template <class Body>
void parallel_for(std::size_t n, const Body& body) {
  if (runs_inline()) {
    for (std::size_t i = 0; i < n; ++i) body(i);
    return;
  }
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) body(i);
}

/// body(begin, end) for each thread's share of [0, n) under schedule(static) (the same split as
/// every other static loop, so a thread meets the data it wrote before), or body(0, n) inline. For
/// hot loops: a body that passes its captures by value to a function over the range lets the loop
/// keep them in registers, where captures by reference are reloaded after every store.
template <class Body>
void parallel_chunks(std::size_t n, const Body& body) {
  if (runs_inline()) {
    body(std::size_t{0}, n);
    return;
  }
#pragma omp parallel
  {
    const IndexRange c = static_chunk(n);
    body(c.begin, c.end);
  }
}

/// As parallel_chunks, for a body(begin, end) that returns a bool: whether it returned true for
/// some share. Several per-element stages can so share one region (one fork and join instead of
/// one per stage) when each stage reads only what the earlier ones wrote in the same share.
template <class Body>
bool parallel_chunks_any(std::size_t n, const Body& body) {
  if (runs_inline()) return body(std::size_t{0}, n);
  bool any = false;
#pragma omp parallel reduction(|| : any)
  {
    const IndexRange c = static_chunk(n);
    any = body(c.begin, c.end);
  }
  return any;
}

/// first() and second(), two independent stages that each write only their own outputs: at once
/// on two threads, one each (a team of one runs both), or one after the other inline. An
/// exception of either is rethrown after both ended (the first's if both threw).
template <class First, class Second>
void concurrently(const First& first, const Second& second) {
  std::exception_ptr failed[2];
  const auto run = [](const auto& stage, std::exception_ptr& error) {
    try {
      stage();
    } catch (...) {
      error = std::current_exception();
    }
  };
  if (runs_inline()) {
    run(first, failed[0]);
    run(second, failed[1]);
  } else {
#pragma omp parallel num_threads(2)
    {
      const int thread = omp_get_thread_num();
      if (thread == 0) run(first, failed[0]);
      if (thread == 1 || omp_get_num_threads() == 1) run(second, failed[1]);
    }
  }
  for (const std::exception_ptr& e : failed)
    if (e) std::rethrow_exception(e);
}

}  // namespace tonerdem::kernels
