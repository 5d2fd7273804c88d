// The pattern of run_members (core/ensemble.cpp) on reused TBB workers: the caller writes, each
// iteration reads that and appends its result under a lock, the caller reads the results. Several
// loops run in one process, so the later ones run on the workers of the earlier ones, which no
// ensemble test does. Under the tsan preset this checks that core/tsan.hpp's LoopEdges, the
// uninstrumented TBB headers and cmake/tsan.supp leave such loops free of reports
// (docs/robustness.md, "Sanitizers"); elsewhere it is a plain test of the loop.
#include <catch2/catch.hpp>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <mutex>
#include <numeric>
#include <thread>
#include <vector>

#include "core/tsan.hpp"

TEST_CASE("loops on reused TBB workers hand data in and out through LoopEdges", "[ensemble]") {
  for (int round = 0; round < 6; ++round) {
    std::vector<int> input(12);
    std::iota(input.begin(), input.end(), 100 * round);
    std::vector<int> done;
    std::mutex lock;
    tbb::task_arena arena(2);
    tonerdem::tsan::LoopEdges edges;
    arena.execute([&] {
      tbb::parallel_for(std::size_t{0}, input.size(), [&](std::size_t i) {
        const tonerdem::tsan::LoopEdges::Iteration iteration(edges);
        const int v = 2 * input[i];
        std::this_thread::sleep_for(std::chrono::milliseconds(2));  // spread over both threads
        const std::lock_guard<std::mutex> guard(lock);
        done.push_back(v);
      });
    });
    edges.joined();
    std::sort(done.begin(), done.end());
    REQUIRE(done.size() == input.size());
    for (std::size_t i = 0; i < done.size(); ++i) CHECK(done[i] == 2 * input[i]);
  }
}
