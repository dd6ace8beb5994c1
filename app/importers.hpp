#pragma once

#include <memory>
#include <string>
#include <vector>

#include "gw/import/importer.hpp"

namespace gw::app {

// Every recording format `gwdebug import` reads.
const std::vector<std::unique_ptr<import::Importer>>& importers();
// The importer for this file name's extension, or nullptr.
const import::Importer* importer_for(const std::string& path);
// ".pkl (ScenarioNet), .xml (CommonRoad)", for messages.
std::string importer_list();

}  // namespace gw::app
