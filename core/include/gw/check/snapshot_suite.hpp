#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace gw::check {

// One picture of a screenshot suite (gwdebug check SUITE.json): a scene with its view options
// rendered headless and compared with a golden PNG.
struct SnapshotCase {
  std::string name;
  std::string about;                 // what the picture shows and why it is checked
  std::string scene;                 // resolved against the suite's folder
  std::vector<std::string> options;  // gwdebug's view options, as on its command line
  std::string golden;                // resolved against the suite's folder
  double threshold = 0.002;          // largest fraction of differing pixels
  int channel_tolerance = 24;        // a pixel differs when a channel differs by more
  // Another case whose golden this picture must not match (the options visibly matter); "" none.
  std::string differs_from;
  std::vector<std::string> tags;  // free labels: select cases with --tag
};

struct SnapshotSuite {
  std::string name;  // "suite", else the file's name
  std::string path;
  std::vector<SnapshotCase> cases;
  const SnapshotCase* find(const std::string& name) const;
};

// Reads a suite:
//   {"suite": NAME, "defaults": {"options": [...], "threshold": T, "channel_tolerance": C},
//    "cases": [{"name", "about", "scene", "options", "golden", "threshold", "channel_tolerance",
//               "differs_from", "tags"}, ...]}
// "${VAR}" in scene, options and golden is replaced by `vars` (and SUITE_DIR, the suite's
// folder). Throws LoadError naming the file and the field: an unknown key or variable, a wrong
// type, a threshold outside [0, 1], a tolerance outside 0..255, two cases of one name, a
// differs_from naming no case.
SnapshotSuite load_snapshot_suite(const std::string& path,
                                  const std::map<std::string, std::string>& vars);
// The same from the suite's text, named `path` in messages and paths resolved against its folder.
SnapshotSuite parse_snapshot_suite(std::string_view text, const std::string& path,
                                   const std::map<std::string, std::string>& vars);

}  // namespace gw::check
