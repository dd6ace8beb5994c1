#include "scenarionet_importer.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <iostream>
#include <stdexcept>

#include "build_paths.hpp"

namespace gw::app {

int ScenarioNetImporter::import_all(const std::vector<std::string>& files,
                                    const import::ImportOptions& o, const std::string& out_dir,
                                    std::ostream& log) const {
  const char* python_env = std::getenv("GW_PYTHON");
  const std::string python = python_env ? python_env : python_interpreter();
  std::vector<std::string> args = {python, "-m", "gwimport.scenarionet"};
  args.insert(args.end(), files.begin(), files.end());
  args.insert(args.end(), {"-o", out_dir, "--period", std::to_string(o.period), "--future-steps",
                           std::to_string(o.future_steps)});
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
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

}  // namespace gw::app
