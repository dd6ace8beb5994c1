#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "gw/model/model_weights.hpp"
#include "gw/scene_io.hpp"
#include "gw/scene_summary.hpp"
#include "training_history.hpp"

namespace gw::app {

namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// A weight file: its architecture, default settings and how it was trained.
std::string summarize_weights(const model::ModelWeights& w) {
  const auto& a = w.config.arch;
  const auto& d = w.config.defaults;
  std::string out = "weights    " + w.path + "\n";
  out += "model      C " + std::to_string(a.C) + ", heads " + std::to_string(a.heads) + ", M " +
         std::to_string(a.M) + ", M_ego " + std::to_string(a.M_ego) + ", T " + std::to_string(a.T) +
         ", L " + std::to_string(a.L) + (a.ecig ? "" : ", without ECIG") +
         (a.wscp ? "" : ", without WSCP") + (a.velocity_prior ? ", velocity prior" : "") +
         (a.plan_anchors ? ", anchor plans" : "") +
         (a.plan_attends_motion ? ", plans attend to alpha-weighted motion" : "") +
         (a.plan_score_head ? ", plan score head" : "") +
         (a.map_signals ? ", traffic lights in the map" : "") + "\n";
  out += "defaults   K " + std::to_string(d.K) + ", tau " + std::to_string(d.tau).substr(0, 4) +
         " m, S " + std::to_string(d.S) + ", " + std::string(model::to_string(d.solver)) + ", " +
         std::string(model::to_string(d.strategy)) + ", " + std::string(model::to_string(d.graph)) +
         "\n";
  for (const char* key :
       {"summary", "variant", "training_seed", "corpus", "corpus_scenes", "training_frames",
        "epochs_stage1", "epochs_stage2", "batch", "lr", "max_agents", "lambda_world",
        "training_seconds", "seed", "plan_selection", "soft_temperature", "target_seconds"}) {
    const auto it = w.metadata.find(key);
    if (it == w.metadata.end()) continue;
    std::string label = key;
    label.resize(std::max<std::size_t>(label.size() + 1, 17), ' ');
    out += "  " + label + it->second + "\n";
  }
  return out + training_history_table(w.metadata);
}

}  // namespace

Action add_info_command(CLI::App& app) {
  auto files = std::make_shared<std::vector<std::string>>();
  CLI::App* cmd =
      app.add_subcommand("info", "Print a summary of scenes or weight files (.safetensors)");
  cmd->add_option("files", *files, "NAME.gwscene.json or weight files")
      ->required()
      ->check(CLI::ExistingFile);
  return [files]() {
    int status = 0;
    for (std::size_t i = 0; i < files->size(); ++i) {
      try {
        const std::string& f = (*files)[i];
        if (i) std::cout << "\n";
        if (ends_with(f, ".safetensors") && !ends_with(f, ".gwscene.safetensors")) {
          std::cout << summarize_weights(*model::ModelWeights::load(f));
        } else {
          std::cout << summarize_scene(load_scene(f));
        }
      } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        status = 1;
      }
    }
    return status;
  };
}

}  // namespace gw::app
