#include "build_paths.hpp"

namespace gw::app {

const std::string& assets_dir() {
  static const std::string dir = GW_ASSETS_DIR;
  return dir;
}

const std::string& python_dir() {
  static const std::string dir = GW_PYTHON_DIR;
  return dir;
}

const std::string& python_interpreter() {
  static const std::string python = GW_PYTHON;
  return python;
}

}  // namespace gw::app
