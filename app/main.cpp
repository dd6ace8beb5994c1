// gwdebug: the GraphWorld scenario debugger. Without a sub-command it opens SCENE; the
// sub-commands cover everything that needs no window.

#include <malloc.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <string>

#include "build_paths.hpp"
#include "commands.hpp"
#include "gw/load_error.hpp"
#include "snapshot.hpp"
#include "terminal_escaping.hpp"
#include "usage_error.hpp"
#include "view_options.hpp"
#include "window.hpp"

namespace {

// A file whose name starts with '-' reads as an option; say so when one is on the command line.
std::string dash_file_hint(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    std::error_code ec;
    if (argv[i][0] == '-' && std::filesystem::is_regular_file(argv[i], ec)) {
      return " (" + gw::printable(argv[i], 200) + " is a file: write ./" +
             gw::printable(argv[i], 200) + " so that it does not read as an option)";
    }
  }
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  const gw::app::TerminalEscaping escaping;
  // Eigen allocates its GEMM blocking buffers on every large product; keep such blocks in the heap
  // instead of fresh mmap pages so that a replan does not pay page faults each time.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  CLI::App app{"gwdebug - GraphWorld scenario debugger"};
  app.require_subcommand(0, 1);
  app.set_version_flag("--version", gw::app::version_text() + "\ndata: " + gw::app::data_dir(),
                       "Print the version, the git commit and where the data is, and exit");
  gw::app::ViewOptions view;
  gw::app::SnapshotOptions snapshot;
  app.add_option("scene", view.scene, "Scene to open (NAME.gwscene.json)");
  view.add_to(app);
  snapshot.add_to(app);
  std::string screenshot_and_exit;
  app.add_option("--screenshot-and-exit", screenshot_and_exit,
                 "Open the window, save its picture as this PNG after a few frames and quit");

  const gw::app::Action info = gw::app::add_info_command(app);
  const gw::app::Action generate = gw::app::add_generate_command(app);
  const gw::app::Action bench = gw::app::add_bench_command(app);
  const gw::app::Action eval = gw::app::add_eval_command(app);
  const gw::app::Action import = gw::app::add_import_command(app);
  const gw::app::Action check = gw::app::add_check_command(app);
  const gw::app::Action docs = gw::app::add_docs_command(app);
  const gw::app::Action simulate = gw::app::add_simulate_command(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "error: " << gw::printable(e.what(), 1600) << dash_file_hint(argc, argv) << "\n";
    std::cerr << "Run with --help for the options.\n";
    return 2;
  }

  try {
    if (app.got_subcommand("info")) return info();
    if (app.got_subcommand("generate")) return generate();
    if (app.got_subcommand("bench")) return bench();
    if (app.got_subcommand("eval")) return eval();
    if (app.got_subcommand("import")) return import();
    if (app.got_subcommand("check")) return check();
    if (app.got_subcommand("docs")) return docs();
    if (app.got_subcommand("simulate")) return simulate();
    if (view.scene.empty()) {
      std::cerr << "error: no scene given\nRun with --help for the options.\n";
      return 2;
    }
    if (snapshot.requested()) return gw::app::run_snapshot(view, snapshot);
    return gw::app::run_window(view, screenshot_and_exit);
  } catch (const gw::app::UsageError& e) {
    std::cerr << "error: " << gw::printable(e.what(), 1600) << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "error: ran out of memory after the inputs were read (try fewer frames, a "
                 "smaller --k or a smaller scene)\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "error: " << gw::printable(e.what(), 600) << "\n";
    return 1;
  }
}
