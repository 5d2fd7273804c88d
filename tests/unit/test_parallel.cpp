// kernels/parallel.hpp: every index visited exactly once, by the thread of schedule(static), on one
// thread and on several, and inline inside a parallel region.
#include "kernels/parallel.hpp"

#include <omp.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <stdexcept>
#include <vector>

using namespace tonerdem;

namespace {

/// Runs f with the given OpenMP thread count, then restores the previous one.
template <class F>
void with_threads(int threads, const F& f) {
  const int previous = omp_get_max_threads();
  omp_set_num_threads(threads);
  f();
  omp_set_num_threads(previous);
}

}  // namespace

TEST_CASE("parallel loops visit every index once, split as schedule(static)", "[kernels]") {
  const int threads = GENERATE(1, 2, 3);
  const std::size_t n = GENERATE(std::size_t{0}, std::size_t{1}, std::size_t{5}, std::size_t{1001});
  CAPTURE(threads, n);
  std::vector<int> visits_for(n, 0), visits_chunks(n, 0), owner_chunks(n, -1), owner_static(n, -1);
  with_threads(threads, [&] {
    kernels::parallel_for(n, [&](std::size_t i) { ++visits_for[i]; });
    kernels::parallel_chunks(n, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) {
        ++visits_chunks[i];
        owner_chunks[i] = omp_get_thread_num();
      }
    });
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) owner_static[i] = omp_get_thread_num();
  });
  for (std::size_t i = 0; i < n; ++i) {
    CHECK(visits_for[i] == 1);
    CHECK(visits_chunks[i] == 1);
  }
  CHECK(owner_chunks == owner_static);  // the same thread meets the same elements in every loop
}

TEST_CASE("parallel_chunks_any covers every index once and reports a share that returned true",
          "[kernels]") {
  const int threads = GENERATE(1, 2, 3);
  CAPTURE(threads);
  with_threads(threads, [&] {
    std::vector<int> visits(1001, 0);
    const auto hit_at = [&](std::size_t hit) {
      return kernels::parallel_chunks_any(visits.size(), [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) ++visits[i];
        return hit >= begin && hit < end;
      });
    };
    for (const std::size_t hit : {std::size_t{0}, std::size_t{500}, std::size_t{1000}})
      CHECK(hit_at(hit));
    CHECK_FALSE(hit_at(visits.size()));
    CHECK(std::all_of(visits.begin(), visits.end(), [](int v) { return v == 4; }));
    CHECK_FALSE(kernels::parallel_chunks_any(0, [](std::size_t, std::size_t) { return false; }));
  });
}

TEST_CASE("inside a parallel region a loop runs inline on the calling thread", "[kernels]") {
  with_threads(2, [&] {
    CHECK_FALSE(kernels::runs_inline());
    std::vector<int> seen(2, 0);
#pragma omp parallel num_threads(2)
    {
      const int me = omp_get_thread_num();
      bool inline_here = kernels::runs_inline();
      int count = 0;
      kernels::parallel_chunks(
          100, [&](std::size_t begin, std::size_t end) { count += static_cast<int>(end - begin); });
      seen[static_cast<std::size_t>(me)] = inline_here && count == 100 ? 1 : 0;
    }
    CHECK(seen == std::vector<int>{1, 1});
  });
  with_threads(1, [] { CHECK(kernels::runs_inline()); });
}

TEST_CASE("concurrently runs both stages once, on two threads when it has them", "[kernels]") {
  const int threads = GENERATE(1, 2, 3);
  CAPTURE(threads);
  int first = 0, second = 0, first_thread = -1, second_thread = -1;
  with_threads(threads, [&] {
    kernels::concurrently(
        [&] {
          ++first;
          first_thread = omp_get_thread_num();
        },
        [&] {
          ++second;
          second_thread = omp_get_thread_num();
        });
  });
  CHECK(first == 1);
  CHECK(second == 1);
  if (threads == 1) {
    CHECK(first_thread == 0);
    CHECK(second_thread == 0);
  } else {
    CHECK(first_thread != second_thread);  // one stage on each of two threads
  }
}

TEST_CASE("concurrently rethrows a stage's exception after both stages ended", "[kernels]") {
  const int threads = GENERATE(1, 2);
  CAPTURE(threads);
  with_threads(threads, [&] {
    bool other_ran = false;
    CHECK_THROWS_WITH(
        kernels::concurrently([] { throw std::runtime_error("first"); }, [&] { other_ran = true; }),
        "first");
    CHECK(other_ran);
    CHECK_THROWS_WITH(kernels::concurrently([] { throw std::runtime_error("first"); },
                                            [] { throw std::runtime_error("second"); }),
                      "first");
  });
}
