#pragma once

#include "gw/import/importer.hpp"

namespace gw::app {

// ScenarioNet pickles (nuScenes, Waymo, ...): numpy code in python/gwimport, run as a child
// process with GW_PYTHON (default: the interpreter the build found); it prints its own summary.
class ScenarioNetImporter : public import::Importer {
 public:
  std::string name() const override { return "ScenarioNet"; }
  std::string extension() const override { return ".pkl"; }
  int import_all(const std::vector<std::string>& files, const import::ImportOptions& o,
                 const std::string& out_dir, std::ostream& log) const override;
};

}  // namespace gw::app
