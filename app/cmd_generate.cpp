#include <CLI/CLI.hpp>
#include <atomic>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "commands.hpp"
#include "gw/scene_io.hpp"
#include "scenarios.hpp"
#include "usage_error.hpp"

namespace gw::app {

namespace {

struct GenerateOptions {
  std::string what;
  std::string out_dir;
  std::string only;
  int count = 100;
  std::uint64_t seed = 1;
  int jobs = 2;
};

int generate_builtin(const GenerateOptions& o) {
  bool found = o.only.empty();
  for (const auto& b : gen::builtin_scenes()) {
    if (!o.only.empty() && b.name != o.only) continue;
    found = true;
    const std::string path =
        (std::filesystem::path(o.out_dir) / (b.name + ".gwscene.json")).string();
    save_scene(gen::make_builtin_scene(b), path);
    std::cout << "wrote " << path << "\n";
  }
  if (!found) {
    std::cerr << "error: --only: no built-in scene named '" << o.only << "'\n";
    return 2;
  }
  return 0;
}

int generate_corpus(const GenerateOptions& o) {
  std::atomic<int> next{0}, done{0};
  std::mutex print;
  std::atomic<bool> failed{false};
  auto worker = [&]() {
    for (int i = next++; i < o.count && !failed; i = next++) {
      const std::uint64_t seed = o.seed + static_cast<std::uint64_t>(i);
      try {
        Scene s = gen::make_corpus_scene(seed);
        save_scene(s, (std::filesystem::path(o.out_dir) / (s.name + ".gwscene.json")).string());
      } catch (const std::exception& e) {
        std::lock_guard lock(print);
        std::cerr << "error: corpus seed " << seed << ": " << e.what() << "\n";
        failed = true;
      }
      const int d = ++done;
      if (d % 50 == 0 || d == o.count) {
        std::lock_guard lock(print);
        std::cout << "\rgenerated " << d << "/" << o.count << std::flush;
      }
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < std::max(1, o.jobs); ++j) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  std::cout << "\n";
  return failed ? 1 : 0;
}

}  // namespace

Action add_generate_command(CLI::App& app) {
  auto o = std::make_shared<GenerateOptions>();
  CLI::App* cmd = app.add_subcommand("generate", "Generate the built-in scenes or a random corpus");
  cmd->add_option("what", o->what, "builtin | corpus")
      ->required()
      ->check(CLI::IsMember({"builtin", "corpus"}));
  cmd->add_option("-o,--out", o->out_dir, "Output directory (created if missing)")->required();
  cmd->add_option("--only", o->only, "builtin: generate only the scene of this name");
  cmd->add_option("--count", o->count, "corpus: number of scenes")->check(CLI::Range(1, 1000000));
  cmd->add_option("--seed", o->seed, "corpus: seed of the first scene (scene i uses seed + i)")
      ->check(CLI::Validator(
          [](std::string& v) {  // CLI11 itself would read -1 as 2^64 - 1
            return v.rfind('-', 0) == 0 ? "a seed is 0 to 18446744073709551615, not " + v
                                        : std::string();
          },
          ""));
  cmd->add_option("-j,--jobs", o->jobs, "corpus: worker threads")->check(CLI::Range(1, 64));
  return [o]() {
    const std::uint64_t last_offset = static_cast<std::uint64_t>(o->count - 1);
    if (o->what == "corpus" && o->seed > std::numeric_limits<std::uint64_t>::max() - last_offset) {
      throw UsageError("--seed", std::to_string(o->seed) + " + --count " +
                                     std::to_string(o->count) +
                                     " - 1 passes the largest seed, 18446744073709551615");
    }
    std::error_code ec;
    std::filesystem::create_directories(o->out_dir, ec);
    if (ec) {
      std::cerr << "error: " << o->out_dir << ": cannot create directory: " << ec.message() << "\n";
      return 1;
    }
    return o->what == "builtin" ? generate_builtin(*o) : generate_corpus(*o);
  };
}

}  // namespace gw::app
