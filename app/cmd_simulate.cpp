#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "gw/closedloop/closed_loop_score.hpp"
#include "gw/closedloop/run_scene.hpp"
#include "gw/closedloop/simulation.hpp"
#include "gw/debug/frame_planner.hpp"
#include "gw/model/model_weights.hpp"
#include "gw/planner/external_planner.hpp"
#include "gw/scene_io.hpp"
#include "inference_options.hpp"
#include "planner_options.hpp"
#include "usage_error.hpp"
#include "view_options.hpp"

namespace gw::app {

namespace {

struct SimulateOptions {
  std::string scene, out, model, planner, baseline;
  bool reactive = false, quiet = false, force = false;
  std::size_t start = 0;
  int replan_every = 0;
  double planner_timeout_s = 10;
  InferenceOptions inference;
};

std::string value_text(const closedloop::ClMetricValue& v) {
  if (!v.value) return "n/a";
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", *v.value);
  return b;
}

std::unique_ptr<closedloop::ClosedLoopPlanner> make_planner(const SimulateOptions& o,
                                                            const Scene& scene) {
  if (!o.baseline.empty() && !o.planner.empty())
    throw UsageError("--baseline", "give either --baseline or --planner, not both");
  if (o.baseline == "cv" || o.baseline == "constant-velocity")
    return closedloop::constant_velocity_planner();
  if (o.baseline == "pdm-closed") return closedloop::pdm_closed_planner();
  if (o.baseline == "human") return closedloop::log_replay_planner(scene);
  if (!o.baseline.empty())
    throw UsageError("--baseline", "expected cv, pdm-closed or human, found '" + o.baseline + "'");
  const std::string model_path = !o.model.empty() ? o.model : default_model_path();
  if (!o.planner.empty()) {
    auto p = std::make_unique<planner::ExternalPlanner>(o.planner,
                                                        app_planner_options(o.planner_timeout_s));
    p->set_wanted_outputs({"plan_traj", "plan_prob"});
    model::InferenceSettings defaults;
    if (std::filesystem::exists(model_path))
      defaults = model::ModelWeights::load(model_path)->config.defaults;
    return closedloop::backend_planner(std::move(p), o.inference.resolve(defaults));
  }
  if (!std::filesystem::exists(model_path))
    throw UsageError("--model",
                     "no weights at " + model_path + " (give --model, --planner or --baseline)");
  auto weights = model::ModelWeights::load(model_path);
  const auto settings = o.inference.resolve(weights->config.defaults);
  return closedloop::backend_planner(std::make_unique<debug::FramePlanner>(weights), settings);
}

int run_simulate(const SimulateOptions& o) {
  const Scene scene = load_scene(o.scene);
  closedloop::ClosedLoopOptions options;
  options.start_frame = o.start;
  options.replan_every = o.replan_every;
  options.reactive = o.reactive;
  if (const std::string bad = closedloop::check_options(scene, options); !bad.empty())
    throw UsageError(o.scene + ": " + bad);
  if (!o.out.empty() && !o.force && std::filesystem::exists(o.out))
    throw UsageError("--out", o.out + " already exists (pass --force to replace it)");
  auto planner = make_planner(o, scene);
  const map::RoadMap map(scene);
  int last = -1;
  const auto progress = [&](double done) {
    const int pct = static_cast<int>(done * 100);
    if (!o.quiet && pct / 10 != last / 10) {
      std::cerr << "\rsimulating " << pct << " %" << std::flush;
      last = pct;
    }
    return true;
  };
  const closedloop::ClosedLoopRun run =
      closedloop::simulate(scene, map, *planner, options, progress);
  if (!o.quiet) std::cerr << "\r                \r";
  const closedloop::ClosedLoopScore score = closedloop::score_run(scene, map, run);

  char line[160];
  std::cout << "scene      " << scene.name << " from frame " << o.start << ", "
            << (o.reactive ? "reactive" : "non-reactive") << " agents\n";
  std::snprintf(line, sizeof line, "planner    %s: %zu steps (%.1f s), %zu replans\n",
                run.planner.c_str(), run.steps.size(),
                static_cast<double>(run.steps.size() - 1) * closedloop::kStepDt,
                run.replans.size());
  std::cout << line;
  if (!run.left_out.empty())
    std::cout << "left out   " << run.left_out.size()
              << " vehicles not on a lane or overlapping at the start (as nuPlan does)\n";
  std::cout << "CLS        " << (score.cls ? value_text({score.cls, "", -1}) : std::string("n/a"))
            << "\n";
  for (int m = 0; m < closedloop::kClMetrics; ++m) {
    const auto metric = static_cast<closedloop::ClMetric>(m);
    const closedloop::ClMetricValue& v = score[metric];
    std::string name(closedloop::column_name(metric));
    name.resize(16, ' ');
    std::cout << "  " << name << value_text(v) << (v.why.empty() ? "" : "  " + v.why) << "\n";
  }
  std::snprintf(line, sizeof line, "divergence mean %.2f m, max %.2f m from the logged ego\n",
                score.divergence_mean, score.divergence_max);
  std::cout << line;
  for (const closedloop::Infraction& i : score.infractions) {
    std::snprintf(line, sizeof line, "  step %3d (%.1f s): ", i.step,
                  run.steps[static_cast<std::size_t>(i.step)].time);
    std::cout << line << i.what << "\n";
  }
  if (!o.out.empty()) {
    SafeTensorsWriter tensors;
    const Scene out = closedloop::run_scene(scene, run, score, tensors);
    save_scene(out, o.out, tensors.empty() ? nullptr : &tensors);
    std::cout << "wrote      " << o.out << "\n";
  }
  if (!run.error.empty()) {
    std::cerr << "error: " << o.scene << ": the planner failed after " << run.steps.size()
              << " steps: " << run.error << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

Action add_simulate_command(CLI::App& app) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "simulate",
      "Closed loop: let a planner drive the scene at 10 Hz, with logged or reactive "
      "traffic, and score the run as nuPlan does (docs/closed-loop.md)");
  cmd->add_option("scene", o->scene, "NAME.gwscene.json")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out,
                  "Write the simulated run as a scene (NAME.gwscene.json): the simulated ego and "
                  "agents, the plans, the logged ego and the scores");
  cmd->add_flag("--force", o->force, "Replace the --out scene when it exists");
  cmd->add_flag("--reactive", o->reactive,
                "Vehicles follow their lanes with nuPlan's IDM and react to the ego (default: "
                "the log is replayed)");
  cmd->add_option("--start", o->start, "The frame to start from (default 0)");
  cmd->add_option("--replan-every", o->replan_every,
                  "Steps of 0.1 s between replans (default: one scene period)")
      ->check(CLI::Range(0, closedloop::kMaxReplanEvery));
  cmd->add_option("--model", o->model, "Weights (default: the demo model)");
  cmd->add_option("--baseline", o->baseline,
                  "Drive with a baseline instead of the model: cv (constant velocity), "
                  "pdm-closed, or human (the logged ego's poses from wherever the ego is)");
  add_planner_option(*cmd, o->planner,
                     "Drive with your planner: a command speaking docs/planner-protocol.md");
  add_planner_timeout_option(*cmd, o->planner_timeout_s);
  cmd->add_flag("--quiet", o->quiet, "No progress");
  o->inference.add_to(*cmd);
  return [o]() { return run_simulate(*o); };
}

}  // namespace gw::app
