#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "gw/import/commonroad_import.hpp"
#include "gw/scene_io.hpp"

namespace gw::app {

namespace {

namespace fs = std::filesystem;

struct ImportOptions {
  std::vector<std::string> inputs;
  std::string out;
  double period = 0.5;
  int future_steps = 12;
  std::optional<std::int64_t> ego;
};

enum class Kind { ScenarioNet, CommonRoad, Unknown };

Kind kind_of(const fs::path& p) {
  const std::string ext = p.extension().string();
  if (ext == ".pkl") return Kind::ScenarioNet;
  if (ext == ".xml") return Kind::CommonRoad;
  return Kind::Unknown;
}

// The ScenarioNet importer is numpy code (python/gwimport); it prints its own summary.
int run_python_importer(const std::vector<std::string>& files, const ImportOptions& o) {
  const char* python_env = std::getenv("GW_PYTHON");
  const std::string python = python_env ? python_env : GW_PYTHON;
  std::vector<std::string> args = {python, "-m", "gwimport.scenarionet"};
  args.insert(args.end(), files.begin(), files.end());
  args.insert(args.end(), {"-o", o.out, "--period", std::to_string(o.period), "--future-steps",
                           std::to_string(o.future_steps)});
  std::cout << std::flush;
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("import: cannot start " + python);
  if (pid == 0) {
    const char* old = std::getenv("PYTHONPATH");
    const std::string path = std::string(GW_PYTHON_DIR) + (old ? ":" + std::string(old) : "");
    setenv("PYTHONPATH", path.c_str(), 1);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(python.c_str(), argv.data());
    std::cerr << "error: import: cannot run " << python << " (the ScenarioNet importer needs it)\n";
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

int run_import(const ImportOptions& o) {
  std::vector<std::string> pkl, xml;
  for (const std::string& in : o.inputs) {
    if (fs::is_directory(in)) {
      std::vector<fs::path> found;
      for (const auto& e : fs::directory_iterator(in)) {
        if (e.is_regular_file() && kind_of(e.path()) != Kind::Unknown) found.push_back(e.path());
      }
      if (found.empty())
        throw CLI::ValidationError(in, "no .pkl (ScenarioNet) or .xml (CommonRoad) files here");
      std::sort(found.begin(), found.end());
      for (const auto& p : found) (kind_of(p) == Kind::ScenarioNet ? pkl : xml).push_back(p);
    } else if (!fs::exists(in)) {
      throw CLI::ValidationError(in, "no such file or folder");
    } else if (kind_of(in) == Kind::Unknown) {
      throw CLI::ValidationError(
          in, "unknown file type (expected .pkl for ScenarioNet or .xml for CommonRoad)");
    } else {
      (kind_of(in) == Kind::ScenarioNet ? pkl : xml).push_back(in);
    }
  }
  if (o.ego && !pkl.empty())
    throw CLI::ValidationError("--ego", "applies to CommonRoad files only");
  fs::create_directories(o.out);
  for (const std::string& f : xml) {
    import::CommonRoadOptions co;
    co.period = o.period;
    co.future_steps = o.future_steps;
    co.ego_obstacle = o.ego;
    import::ImportReport report;
    const Scene scene = import::import_commonroad(f, co, report);
    const std::string out = (fs::path(o.out) / (scene.name + ".gwscene.json")).string();
    save_scene(scene, out);
    for (const auto& line : report.lines) std::cout << line << "\n";
    std::cout << "  wrote " << out << "\n";
  }
  if (!pkl.empty()) return run_python_importer(pkl, o);
  return 0;
}

}  // namespace

Action add_import_command(CLI::App& app) {
  auto o = std::make_shared<ImportOptions>();
  CLI::App* cmd = app.add_subcommand(
      "import", "Convert recordings (ScenarioNet .pkl, CommonRoad .xml) into scenes");
  cmd->add_option("inputs", o->inputs, "Files or folders")->required();
  cmd->add_option("-o,--out", o->out, "Output folder")->required();
  cmd->add_option("--period", o->period, "Scene period, seconds")->check(CLI::Range(0.01, 10.0));
  cmd->add_option("--future-steps", o->future_steps, "Ground-truth future length")
      ->check(CLI::Range(1, 200));
  cmd->add_option("--ego", o->ego, "CommonRoad: the obstacle id whose recorded track is the ego");
  return [o]() { return run_import(*o); };
}

}  // namespace gw::app
