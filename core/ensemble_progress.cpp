#include "core/ensemble_progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace tonerdem {

std::string format_duration(double seconds) {
  const long s = std::lround(std::max(seconds, 0.0));
  char buf[40];
  if (s < 60)
    std::snprintf(buf, sizeof buf, "%ld s", s);
  else if (s < 3600)
    std::snprintf(buf, sizeof buf, "%ld min %02ld s", s / 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%ld h %02ld min", s / 3600, s % 3600 / 60);
  return buf;
}

EnsembleProgress::EnsembleProgress(std::size_t total, std::size_t done_before, std::string label,
                                   std::FILE* out)
    : total_(total),
      done_before_(done_before),
      label_(std::move(label)),
      out_(out),
      terminal_(::isatty(::fileno(out)) == 1) {
  std::fprintf(out_, "[%s] %zu/%zu members%s%s", label_.c_str(), done_before_, total_,
               done_before_ > 0 ? " (finished by an earlier run)" : "", terminal_ ? "" : "\n");
  std::fflush(out_);
}

void EnsembleProgress::member_done(double particle_steps) {
  ++done_;
  particle_steps_ += particle_steps;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  const std::size_t finished = done_before_ + done_;
  const double left = static_cast<double>(total_ > finished ? total_ - finished : 0);
  const std::string eta = format_duration(elapsed / static_cast<double>(done_) * left);
  std::fprintf(out_, "%s[%s] %zu/%zu members  ETA %s  %.3g particle-steps/s%s",
               terminal_ ? "\r" : "", label_.c_str(), finished, total_, eta.c_str(),
               elapsed > 0.0 ? particle_steps_ / elapsed : 0.0, terminal_ ? "   " : "\n");
  std::fflush(out_);
}

void EnsembleProgress::finish() {
  if (terminal_) std::fprintf(out_, "\n");
  std::fflush(out_);
}

}  // namespace tonerdem
