#pragma once

#include <string>

namespace gw::app {

// Where gwdebug finds its data: the installed layout beside the executable
// (PREFIX/bin/gwdebug with PREFIX/share/gwdebug/{assets,python,scenes}), else the source tree it
// was built from (a build folder). The source tree's path is compiled into build_paths.cpp alone
// (its own small library), so that a clone in another folder recompiles that file only and ccache
// serves the rest of the app.
const std::string& data_dir();  // the folder holding assets/, python/ and scenes/
const std::string& assets_dir();
const std::string& python_dir();
const std::string& python_interpreter();  // the interpreter with torch (Debian's /usr/bin/python3)

// "gwdebug 0.2.0 (git 1a2b3c4d)": the version and the commit it was built from.
std::string version_text();

}  // namespace gw::app
