#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gw/import/importer.hpp"
#include "gw/scene.hpp"

namespace gw::import {

struct CommonRoadOptions {
  double period = 0.5;  // scene period; a multiple of the file's timeStepSize
  int future_steps = 12;
  // The obstacle whose recorded track is the ego. Unset: the planning problem's initial state,
  // with the track of an obstacle that starts there (within 0.5 m and 0.1 rad) when there is one.
  std::optional<std::int64_t> ego_obstacle;
};

// CommonRoad XML (2020a, and the 2018b <obstacle role="dynamic"> form) -> a scene: lanelets give
// lane centre-lines and their left/right bounds (road boundaries where no lanelet is adjacent,
// lane dividers otherwise, shared bounds once); dynamic obstacles give the agents. Throws
// LoadError(file, field, ...) on malformed input.
Scene import_commonroad(const std::string& path, const CommonRoadOptions& options,
                        ImportReport& report);
// The same for a file's text; `path` names it in errors.
Scene import_commonroad_xml(std::string_view xml, const std::string& path,
                            const CommonRoadOptions& options, ImportReport& report);

// CommonRoad .xml files for `gwdebug import` (--ego picks the obstacle).
class CommonRoadImporter : public SceneImporter {
 public:
  std::string name() const override { return "CommonRoad"; }
  std::string extension() const override { return ".xml"; }
  bool takes_ego_choice() const override { return true; }
  Scene import_file(const std::string& path, const ImportOptions& o,
                    ImportReport& report) const override;
};

}  // namespace gw::import
