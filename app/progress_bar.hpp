#pragma once

#include <chrono>
#include <ostream>
#include <string>

namespace gw::app {

// A one-line progress bar with the time left, redrawn in place at most ten times a second.
class ProgressBar {
 public:
  ProgressBar(std::ostream& out, bool enabled) : out_(out), enabled_(enabled) {}
  void update(double fraction, const std::string& label);
  void finish();

 private:
  std::ostream& out_;
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_{};
};

}  // namespace gw::app
