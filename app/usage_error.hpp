#pragma once

#include <stdexcept>
#include <string>

namespace gw::app {

// A bad command-line value found after parsing (a frame past the scene's end, say): main prints
// it on one line and exits with 2, as for CLI11's own parse errors.
class UsageError : public std::runtime_error {
 public:
  explicit UsageError(const std::string& message) : std::runtime_error(message) {}
  UsageError(const std::string& option, const std::string& message)
      : std::runtime_error(option + ": " + message) {}
};

}  // namespace gw::app
