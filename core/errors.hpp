#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>

namespace tonerdem {

/// Bad input from the user (config, command-line values, files): the CLI reports the one-line
/// message and exits with status 2. Nothing is written when it is thrown during set-up.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

/// Exit status of the CLI for a NumericalFault (docs/robustness.md, "Numerical faults").
inline constexpr int kNumericalFaultExitStatus = 3;

/// A run that went numerically wrong (core/numerical_health.hpp): a non-finite position, velocity,
/// load or charge, an overlap beyond the configured fraction of a radius, or a jump of the kinetic
/// energy. The message names the body, the step, the time, what was found and the likely cause.
/// The CLI prints it and exits with kNumericalFaultExitStatus; an ensemble records the member as
/// failed and goes on with the others.
class NumericalFault : public std::runtime_error {
 public:
  explicit NumericalFault(const std::string& message, std::uint64_t step = 0, double time = 0.0,
                          std::int64_t body_id = -1)
      : std::runtime_error(message), step_(step), time_(time), body_id_(body_id) {}
  /// The step and simulated time [s] of the check that found the fault.
  [[nodiscard]] std::uint64_t step() const { return step_; }
  [[nodiscard]] double time() const { return time_; }
  /// The stable ID of the body named (-1: none).
  [[nodiscard]] std::int64_t body_id() const { return body_id_; }

 private:
  std::uint64_t step_;
  double time_;
  std::int64_t body_id_;
};

}  // namespace tonerdem
