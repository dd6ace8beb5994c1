#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "gw/scene_io.hpp"
#include "gw/scene_summary.hpp"

namespace gw::app {

Action add_info_command(CLI::App& app) {
  auto files = std::make_shared<std::vector<std::string>>();
  CLI::App* cmd = app.add_subcommand("info", "Print a summary of one or more scenes");
  cmd->add_option("scene", *files, "NAME.gwscene.json files")->required()->check(CLI::ExistingFile);
  return [files]() {
    int status = 0;
    for (std::size_t i = 0; i < files->size(); ++i) {
      try {
        const Scene s = load_scene((*files)[i]);
        if (i) std::cout << "\n";
        std::cout << summarize_scene(s);
      } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        status = 1;
      }
    }
    return status;
  };
}

}  // namespace gw::app
