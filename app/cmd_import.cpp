#include <CLI/CLI.hpp>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "gw/input_file.hpp"
#include "importers.hpp"
#include "usage_error.hpp"

namespace gw::app {

namespace {

namespace fs = std::filesystem;

struct ImportCommand {
  std::vector<std::string> inputs;
  std::string out;
  import::ImportOptions options;
};

// The files of each format among the inputs (a folder gives the files in it that some importer
// reads), in the registry's order.
std::map<const import::Importer*, std::vector<std::string>> files_by_importer(
    const std::vector<std::string>& inputs) {
  std::map<const import::Importer*, std::vector<std::string>> by;
  for (const std::string& in : inputs) {
    if (fs::is_directory(in)) {
      std::vector<fs::path> found;
      for (const auto& e : fs::directory_iterator(in)) {
        if (e.is_regular_file() && importer_for(e.path().string())) found.push_back(e.path());
      }
      if (found.empty()) throw UsageError(in, "no " + importer_list() + " files here");
      std::sort(found.begin(), found.end());
      for (const auto& p : found) by[importer_for(p.string())].push_back(p.string());
    } else if (!fs::exists(in)) {
      throw UsageError(in, "no such file or folder");
    } else if (const import::Importer* i = importer_for(in)) {
      require_regular_file(in, kMaxBinaryFileBytes);  // before the importer opens it
      by[i].push_back(in);
    } else {
      throw UsageError(in, "unknown file type (expected " + importer_list() + ")");
    }
  }
  return by;
}

int run_import(const ImportCommand& c) {
  const auto by = files_by_importer(c.inputs);
  if (c.options.ego_agent) {
    for (const auto& [importer, files] : by) {
      if (!importer->takes_ego_choice()) {
        std::string takers;
        for (const auto& i : importers()) {
          if (i->takes_ego_choice()) takers += (takers.empty() ? "" : ", ") + i->name();
        }
        throw UsageError("--ego", "applies to " + takers + " files only");
      }
    }
  }
  fs::create_directories(c.out);
  int status = 0;
  for (const auto& importer : importers()) {
    const auto it = by.find(importer.get());
    if (it == by.end()) continue;
    const int s = importer->import_all(it->second, c.options, c.out, std::cout);
    if (s != 0) status = s;
  }
  return status;
}

}  // namespace

Action add_import_command(CLI::App& app) {
  auto c = std::make_shared<ImportCommand>();
  CLI::App* cmd = app.add_subcommand(
      "import", "Convert recordings (ScenarioNet .pkl, CommonRoad .xml) into scenes");
  cmd->add_option("inputs", c->inputs, "Files or folders")->required();
  cmd->add_option("-o,--out", c->out, "Output folder")->required();
  cmd->add_option("--period", c->options.period, "Scene period, seconds")
      ->check(CLI::Range(0.01, 10.0));
  cmd->add_option("--future-steps", c->options.future_steps, "Ground-truth future length")
      ->check(CLI::Range(1, 200));
  cmd->add_flag("--force", c->options.force, "Replace scenes already in the output folder");
  cmd->add_option("--ego", c->options.ego_agent,
                  "CommonRoad: the obstacle id whose recorded track is the ego");
  return [c]() { return run_import(*c); };
}

}  // namespace gw::app
