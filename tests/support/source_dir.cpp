#include "support/source_dir.hpp"

namespace gw::test {

const std::string& source_dir() {
  static const std::string dir = GW_SOURCE_DIR_PATH;
  return dir;
}

const std::string& shared_data_dir() {
  static const std::string dir = GW_SHARED_DATA_PATH;
  return dir;
}

}  // namespace gw::test
