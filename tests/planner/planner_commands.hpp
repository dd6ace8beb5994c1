#pragma once

#include <cstdlib>
#include <string>

#include "support/source_dir.hpp"

namespace gw::test {

// The interpreter the build found (GW_PYTHON in the test's environment).
inline std::string python() {
  const char* p = std::getenv("GW_PYTHON");
  return p ? p : "/usr/bin/python3";
}

inline std::string fake_planner(const std::string& mode, const std::string& extra = "") {
  return "PYTHONPATH=" + source_dir() + "/python " + python() + " " + source_dir() +
         "/tests/planner/fake_planner.py --mode " + mode + (extra.empty() ? "" : " " + extra);
}

inline std::string reference_planner(const std::string& weights) {
  return "PYTHONPATH=" + source_dir() + "/python " + python() + " -m graphworld.serve --weights " +
         weights;
}

}  // namespace gw::test
