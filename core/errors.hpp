#pragma once
#include <stdexcept>
#include <string>

namespace tonerdem {

/// Bad input from the user (config, command-line values, files): the CLI reports the one-line
/// message and exits with status 2. Nothing is written when it is thrown during set-up.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace tonerdem
