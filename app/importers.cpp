#include "importers.hpp"

#include <filesystem>

#include "gw/import/commonroad_import.hpp"
#include "scenarionet_importer.hpp"

namespace gw::app {

const std::vector<std::unique_ptr<import::Importer>>& importers() {
  static const auto list = [] {
    std::vector<std::unique_ptr<import::Importer>> l;
    l.push_back(std::make_unique<ScenarioNetImporter>());
    l.push_back(std::make_unique<import::CommonRoadImporter>());
    return l;
  }();
  return list;
}

const import::Importer* importer_for(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  for (const auto& i : importers()) {
    if (i->extension() == ext) return i.get();
  }
  return nullptr;
}

std::string importer_list() {
  std::string out;
  for (const auto& i : importers()) {
    out += (out.empty() ? "" : ", ") + i->extension() + " (" + i->name() + ")";
  }
  return out;
}

}  // namespace gw::app
