#include "scenarionet_importer.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <vector>

#include "build_paths.hpp"
#include "gw/load_error.hpp"
#include "gw/scene_io.hpp"

namespace gw::app {

int ScenarioNetImporter::import_all(const std::vector<std::string>& files,
                                    const import::ImportOptions& o, const std::string& out_dir,
                                    std::ostream& log) const {
  // The importer writes into a staging folder; every scene there is then checked by the scene
  // rules (as `gwdebug info` would load it) before any of them is moved into out_dir.
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw std::runtime_error(out_dir + ": cannot make the folder: " + ec.message());
  const fs::path staging = fs::path(out_dir) / (".gwimport-staging-" + std::to_string(::getpid()));
  fs::remove_all(staging, ec);
  fs::create_directories(staging, ec);
  if (ec) throw std::runtime_error(staging.string() + ": cannot make the folder: " + ec.message());
  struct RemoveStaging {
    fs::path dir;
    ~RemoveStaging() {
      std::error_code ignored;
      fs::remove_all(dir, ignored);
    }
  } remove_staging{staging};

  const char* python_env = std::getenv("GW_PYTHON");
  const std::string python = python_env ? python_env : python_interpreter();
  std::vector<std::string> args = {python, "-m", "gwimport.scenarionet"};
  args.insert(args.end(), files.begin(), files.end());
  args.insert(args.end(),
              {"-o", out_dir, "--staging", staging.string(), "--period", std::to_string(o.period),
               "--future-steps", std::to_string(o.future_steps)});
  if (o.force) args.push_back("--force");
  log << std::flush;
  std::cout << std::flush;
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("import: cannot start " + python);
  if (pid == 0) {
    const char* old = std::getenv("PYTHONPATH");
    const std::string path = python_dir() + (old ? ":" + std::string(old) : "");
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
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 1;
  if (code != 0) return code;

  std::vector<fs::path> staged;
  for (const auto& e : fs::directory_iterator(staging)) staged.push_back(e.path());
  std::sort(staged.begin(), staged.end());
  for (const fs::path& p : staged) {
    const std::string final_path = (fs::path(out_dir) / p.filename()).string();
    try {
      load_scene(p.string());
    } catch (const LoadError& e) {
      // Named as the file it would have been; nothing of this import is written.
      std::string what = e.what();
      if (what.rfind(p.string(), 0) == 0) what = final_path + what.substr(p.string().size());
      std::cerr << "error: " << printable(what, 280) << " (the importer wrote a scene the scene "
                << "rules refuse; nothing was imported)\n";
      return 1;
    }
  }
  for (const fs::path& p : staged) {
    const fs::path final_path = fs::path(out_dir) / p.filename();
    fs::rename(p, final_path, ec);
    if (ec) throw std::runtime_error(final_path.string() + ": cannot write: " + ec.message());
    log << "  wrote " << final_path.string() << "\n";
  }
  return 0;
}

}  // namespace gw::app
