#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "gw/scene.hpp"

namespace gw::import {

// What every importer takes from `gwdebug import`.
struct ImportOptions {
  double period = 0.5;  // scene period, seconds
  int future_steps = 12;
  // The recorded track that becomes the ego, for formats that let the user choose (--ego).
  std::optional<std::int64_t> ego_agent;
  bool force = false;  // replace scenes already in the output folder
};

struct ImportReport {
  std::vector<std::string> lines;  // what was imported and what was dropped, for the user
};

// One recording format. `gwdebug import` sends every input file with the importer's extension
// to it; app/importers.cpp lists them (a new format is one file plus one line there).
class Importer {
 public:
  virtual ~Importer() = default;
  virtual std::string name() const = 0;       // "CommonRoad"
  virtual std::string extension() const = 0;  // ".xml"
  virtual bool takes_ego_choice() const { return false; }
  // Converts `files` into scenes in `out_dir`, telling `log` what it imported and dropped;
  // returns the exit code. Throws LoadError for a malformed file.
  virtual int import_all(const std::vector<std::string>& files, const ImportOptions& o,
                         const std::string& out_dir, std::ostream& log) const = 0;
};

// An importer that converts one file at a time in this process.
class SceneImporter : public Importer {
 public:
  int import_all(const std::vector<std::string>& files, const ImportOptions& o,
                 const std::string& out_dir, std::ostream& log) const override;
  virtual Scene import_file(const std::string& path, const ImportOptions& o,
                            ImportReport& report) const = 0;
};

}  // namespace gw::import
