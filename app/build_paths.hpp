#pragma once

#include <string>

namespace gw::app {

// Where the build found the project's assets, its Python packages and the interpreter with torch.
// They are compiled into build_paths.cpp alone (its own small library), so that a clone in another
// folder recompiles that file only and ccache serves the rest of the app.
const std::string& assets_dir();
const std::string& python_dir();
const std::string& python_interpreter();

}  // namespace gw::app
