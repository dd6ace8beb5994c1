#include "build_paths.hpp"

#include <filesystem>

#include "version.hpp"  // generated at build time (cmake/write_version.cmake)

namespace gw::app {

namespace {

namespace fs = std::filesystem;

// PREFIX/share/gwdebug when this executable is PREFIX/bin/gwdebug and that folder has the assets.
std::string installed_data_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return "";
  const fs::path data = exe.parent_path().parent_path() / "share" / "gwdebug";
  return fs::is_directory(data / "assets", ec) ? data.string() : "";
}

}  // namespace

const std::string& data_dir() {
  static const std::string dir = [] {
    const std::string installed = installed_data_dir();
    return installed.empty() ? std::string(GW_SOURCE_DIR) : installed;
  }();
  return dir;
}

const std::string& assets_dir() {
  static const std::string dir = data_dir() + "/assets";
  return dir;
}

const std::string& python_dir() {
  static const std::string dir = data_dir() + "/python";
  return dir;
}

const std::string& python_interpreter() {
  static const std::string python = GW_PYTHON;
  return python;
}

std::string version_text() {
  return std::string("gwdebug ") + kGwVersion + " (git " + kGwCommit + ")";
}

}  // namespace gw::app
