#pragma once
// Deterministic parallel reductions: fixed blocks summed in parallel, block sums added in order,
// so the result does not depend on the number of threads.
#include <cstddef>
#include <vector>

#include "kernels/parallel.hpp"

namespace tonerdem::kernels {

/// sum_{i<n} term(i) with a thread-count-independent summation order.
template <class Term>
double deterministic_sum(std::size_t n, Term term) {
  constexpr std::size_t block = 4096;
  const std::size_t n_blocks = (n + block - 1) / block;
  std::vector<double> partial(n_blocks, 0.0);
  parallel_for(n_blocks, [&](std::size_t k) {
    double acc = 0.0;
    const std::size_t end = (k + 1) * block < n ? (k + 1) * block : n;
    for (std::size_t i = k * block; i < end; ++i) acc += term(i);
    partial[k] = acc;
  });
  double total = 0.0;
  for (double p : partial) total += p;
  return total;
}

}  // namespace tonerdem::kernels
