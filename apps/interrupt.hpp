#pragma once
// SIGINT and SIGTERM during a long job: the first asks the job to stop (an ensemble starts no
// further member and saves the running ones; a print writes its checkpoint after the current
// step), a second ends the process at once with status 128 + signal (what was saved is safe: each
// file is complete). A job that stopped throws Interrupted; main prints its message and exits with
// its status.
#include <signal.h>

#include <stdexcept>
#include <string>

namespace tonerdem::cli {

/// The handlers, installed while an object lives (one at a time).
class SignalStop {
 public:
  /// `on_first` and `on_second` are written to stderr when the signals arrive (static strings).
  SignalStop(const char* on_first, const char* on_second);
  ~SignalStop();
  SignalStop(const SignalStop&) = delete;
  SignalStop& operator=(const SignalStop&) = delete;
  /// The first signal received, 0 while none came.
  [[nodiscard]] int signal() const;

 private:
  struct sigaction previous_int_ {
  }, previous_term_{};
};

class Interrupted : public std::runtime_error {
 public:
  Interrupted(const std::string& message, int exit_status)
      : std::runtime_error(message), exit_status_(exit_status) {}
  [[nodiscard]] int exit_status() const { return exit_status_; }

 private:
  int exit_status_;
};

}  // namespace tonerdem::cli
