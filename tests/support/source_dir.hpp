#pragma once

#include <string>

namespace gw::test {

// The source tree and the recorded samples, as the build found them. They live in one small
// file of their own (source_dir.cpp) rather than in every test's compile flags, so that a clone in
// another folder recompiles that file only and ccache serves the rest.
const std::string& source_dir();
const std::string& shared_data_dir();

}  // namespace gw::test

#define GW_SOURCE_DIR (::gw::test::source_dir())
