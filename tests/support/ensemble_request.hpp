#pragma once
// The request of a fresh ensemble job for the tests: all members of `c`, quiet, a short bootstrap.
#include <string>

#include "core/config.hpp"
#include "core/ensemble_job.hpp"

namespace tonerdem::testing {

inline EnsembleRequest fresh_request(const std::string& out, const Config& c) {
  EnsembleRequest rq;
  rq.output = out;
  rq.config = c;
  rq.last = static_cast<std::size_t>(c.print.members);
  rq.progress = false;
  rq.bootstrap_resamples = 50;
  return rq;
}

}  // namespace tonerdem::testing
