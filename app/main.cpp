// gwdebug: the GraphWorld scenario debugger. Without a sub-command it opens SCENE; the
// sub-commands cover everything that needs no window.

#include <malloc.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <string>

#include "commands.hpp"
#include "gw/scene_io.hpp"
#include "gw/scene_summary.hpp"

int main(int argc, char** argv) {
  // Eigen allocates its GEMM blocking buffers on every large product; keep such blocks in the heap
  // instead of fresh mmap pages so that a replan does not pay page faults each time.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  CLI::App app{"gwdebug - GraphWorld scenario debugger"};
  app.require_subcommand(0, 1);
  std::string scene_path;
  app.add_option("scene", scene_path, "Scene to open (NAME.gwscene.json)");

  const gw::app::Action info = gw::app::add_info_command(app);
  const gw::app::Action generate = gw::app::add_generate_command(app);
  const gw::app::Action bench = gw::app::add_bench_command(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "error: " << e.what() << "\n";
    std::cerr << "Run with --help for the options.\n";
    return 2;
  }

  try {
    if (app.got_subcommand("info")) return info();
    if (app.got_subcommand("generate")) return generate();
    if (app.got_subcommand("bench")) return bench();
    if (scene_path.empty()) {
      std::cerr << "error: no scene given\nRun with --help for the options.\n";
      return 2;
    }
    // The interactive viewer is not part of this build yet: opening a scene shows its summary.
    std::cout << gw::summarize_scene(gw::load_scene(scene_path));
    std::cout << "(the interactive viewer is not built yet; this is the scene's summary)\n";
    return 0;
  } catch (const CLI::ValidationError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
