#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "gw/debug/recorded_plan.hpp"
#include "gw/eval/evaluation.hpp"
#include "gw/eval/report.hpp"
#include "gw/eval/sweep_grid.hpp"
#include "gw/output_file.hpp"
#include "gw/planner/external_planner.hpp"
#include "gw/scene_io.hpp"
#include "inference_options.hpp"
#include "planner_options.hpp"
#include "progress_bar.hpp"
#include "usage_error.hpp"
#include "view_options.hpp"

namespace gw::app {

namespace {

struct EvalOptions {
  std::vector<std::string> inputs;
  std::string model, csv, markdown, grid, title, planner, per_frame, shard;
  double planner_timeout_s = 10;
  std::vector<std::string> compare;  // NAME=WEIGHTS
  std::vector<int> horizons{1, 2, 3, 4, 5, 6};
  bool no_baseline = false, quiet = false, recorded = false;
  int jobs = 1;
  InferenceOptions inference;
};

std::vector<std::string> scene_paths(const std::vector<std::string>& inputs) {
  namespace fs = std::filesystem;
  std::vector<std::string> paths;
  for (const std::string& in : inputs) {
    if (fs::is_directory(in)) {
      std::vector<std::string> found;
      for (const auto& e : fs::directory_iterator(in)) {
        const std::string name = e.path().filename().string();
        if (name.size() > 13 && name.ends_with(".gwscene.json")) found.push_back(e.path().string());
      }
      if (found.empty()) throw UsageError(in, "no NAME.gwscene.json files in this folder");
      std::sort(found.begin(), found.end());
      paths.insert(paths.end(), found.begin(), found.end());
    } else if (fs::exists(in)) {
      paths.push_back(in);
    } else {
      throw UsageError(in, "no such file or folder");
    }
  }
  return paths;
}

void write_file(const std::string& path, const std::string& text) {
  write_file_atomically(path, text);
}

int run_eval(const EvalOptions& o) {
  Eigen::setNbThreads(1);
  const std::string model_path = !o.model.empty() ? o.model
                                 : std::filesystem::exists(default_model_path())
                                     ? default_model_path()
                                     : "";
  std::vector<std::pair<std::string, std::string>> models;  // (row name, weights)
  if (!model_path.empty()) models.emplace_back("GraphWorld", model_path);
  for (const std::string& c : o.compare) {
    const auto eq = c.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == c.size())
      throw UsageError("--compare", "expected NAME=WEIGHTS, found '" + c + "'");
    models.emplace_back(c.substr(0, eq), c.substr(eq + 1));
  }
  if (!o.grid.empty() && model_path.empty())
    throw UsageError("--grid", "needs a model (--model W)");

  for (const int h : o.horizons) {
    if (h < 1 || h > 6) throw UsageError("--horizons", "whole seconds in [1, 6]");
  }
  std::vector<Scene> scenes;
  for (const std::string& p : scene_paths(o.inputs)) scenes.push_back(load_scene(p));
  std::vector<std::shared_ptr<const model::ModelWeights>> weights;
  for (const auto& m : models) weights.push_back(model::ModelWeights::load(m.second));

  std::vector<eval::EvalRow> rows;
  struct Job {
    std::string label;
    int model = -1;  // -1: constant velocity, -2: the recorded plans, -3: the external planner
    model::InferenceSettings settings;
  };
  std::vector<Job> jobs;
  if (o.recorded) {
    if (std::none_of(scenes.begin(), scenes.end(), debug::has_recorded_plans))
      throw UsageError("--recorded", "none of these scenes has recorded.plan tensors");
    jobs.push_back({"recorded", -2, {}});
  }
  if (!o.grid.empty()) {
    const auto base = o.inference.resolve(weights[0]->config.defaults);
    std::vector<eval::SweepPoint> points;
    try {
      points = eval::expand_grid(o.grid, base);
    } catch (const std::invalid_argument& e) {
      throw UsageError("--grid", e.what());
    }
    for (auto& p : points) jobs.push_back({p.label, 0, p.settings});
  } else {
    if (!o.no_baseline) jobs.push_back({"constant velocity", -1, {}});
    for (std::size_t i = 0; i < models.size(); ++i) {
      jobs.push_back(
          {models[i].first, static_cast<int>(i), o.inference.resolve(weights[i]->config.defaults)});
    }
  }
  const auto planner_options = app_planner_options(o.planner_timeout_s);
  if (!o.planner.empty()) {
    const model::InferenceSettings defaults =
        weights.empty() ? model::InferenceSettings{} : weights[0]->config.defaults;
    jobs.push_back({"planner", -3, o.inference.resolve(defaults)});
  }
  if (jobs.empty()) throw UsageError("eval", "nothing to evaluate (no model, --no-baseline)");

  // --shard I/N: the work units are (row, scene) pairs in row-major order; this run takes every
  // N-th from the I-th. Any N splits the run's per-frame lines exactly, each once.
  int shard_index = 0, shard_count = 1;
  if (!o.shard.empty()) {
    const auto slash = o.shard.find('/');
    try {
      if (slash == std::string::npos) throw std::invalid_argument("no slash");
      std::size_t used = 0;
      shard_index = std::stoi(o.shard.substr(0, slash), &used) - 1;
      if (used != slash) throw std::invalid_argument("index");
      const std::string n = o.shard.substr(slash + 1);
      shard_count = std::stoi(n, &used);
      if (used != n.size()) throw std::invalid_argument("count");
    } catch (const std::exception&) {
      throw UsageError("--shard", "expected I/N with 1 <= I <= N, found '" + o.shard + "'");
    }
    if (shard_count < 1 || shard_index < 0 || shard_index >= shard_count)
      throw UsageError("--shard", "expected I/N with 1 <= I <= N, found '" + o.shard + "'");
  }
  const int frames = eval::evaluable_frames(scenes, 1);
  std::vector<eval::FrameResult> per_frame;
  ProgressBar bar(std::cerr, !o.quiet);
  std::vector<std::size_t> rows_run;  // the jobs this shard has units of
  const std::vector<Scene> all_scenes = std::move(scenes);
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    const Job& job = jobs[j];
    scenes.clear();
    for (std::size_t k = 0; k < all_scenes.size(); ++k) {
      if ((j * all_scenes.size() + k) % static_cast<std::size_t>(shard_count) ==
          static_cast<std::size_t>(shard_index))
        scenes.push_back(all_scenes[k]);
    }
    if (scenes.empty()) continue;
    rows_run.push_back(j);
    auto progress = [&](int done, int total) {
      bar.update(
          static_cast<double>(j) / jobs.size() + static_cast<double>(done) / total / jobs.size(),
          "row " + std::to_string(j + 1) + "/" + std::to_string(jobs.size()) + " " + job.label);
    };
    std::vector<eval::FrameResult>* keep = o.per_frame.empty() ? nullptr : &per_frame;
    if (job.model == -2) {
      rows.push_back(eval::evaluate_recorded(scenes, progress, keep));
    } else if (job.model == -3) {
      auto make = [&]() -> std::unique_ptr<debug::PlanBackend> {
        auto p = std::make_unique<planner::ExternalPlanner>(o.planner, planner_options);
        p->set_wanted_outputs({"plan_traj", "plan_prob"});
        return p;
      };
      rows.push_back(
          eval::evaluate_backend(scenes, make, job.settings, "", o.jobs, progress, keep));
    } else if (job.model < 0) {
      rows.push_back(eval::evaluate_constant_velocity(scenes, progress, keep));
    } else {
      rows.push_back(eval::evaluate_model(scenes, weights[static_cast<std::size_t>(job.model)],
                                          job.settings, job.label, o.jobs, progress, keep));
    }
  }
  bar.finish();
  scenes = all_scenes;
  const bool all = o.horizons.size() == 6;
  if (rows.empty()) throw UsageError("--shard", o.shard + " has no work: fewer units than shards");
  std::string md = o.title.empty() ? "" : "### " + o.title + "\n\n";
  if (shard_count > 1) {
    md += "Shard " + o.shard + ": a part of the units (rows x scenes); merge the shards' " +
          "--per-frame files for the whole table.\n\n";
  }
  md += eval::markdown_table(rows, o.horizons, all, true);
  md += "\n" + std::to_string(scenes.size()) + " scenes, " + std::to_string(frames) +
        " frames with a ground-truth future; " + std::to_string(rows.front().frames) +
        " with the complete one the metrics need.\n";
  std::cout << md;
  if (!o.csv.empty()) write_file(o.csv, eval::csv_table(rows));
  if (!o.per_frame.empty())
    write_file(o.per_frame, eval::per_frame_csv(per_frame, scenes.front().period));
  if (!o.markdown.empty()) write_file(o.markdown, md);
  return 0;
}

}  // namespace

Action add_eval_command(CLI::App& app) {
  auto o = std::make_shared<EvalOptions>();
  CLI::App* cmd = app.add_subcommand(
      "eval", "Open-loop planning metrics (L2, collision rate) over scenes, with sweeps");
  cmd->add_option("scenes", o->inputs, "Scene files or folders of them")->required();
  cmd->add_option("--model", o->model, "Weights (default: the demo model)");
  cmd->add_option("--compare", o->compare, "More models as rows: NAME=WEIGHTS (repeatable)");
  cmd->add_flag("--no-baseline", o->no_baseline, "Leave out the constant-velocity row");
  cmd->add_flag("--recorded", o->recorded,
                "A row for the plans recorded in the scenes (recorded.plan, most confident mode)");
  cmd->add_option("--grid", o->grid,
                  "Sweep: \"tau=5,10 K=4,8 S=1,2 solver=euler,heun strategy=radius,nearest\"");
  cmd->add_option("--horizons", o->horizons, "Seconds shown in the Markdown table (1..6)")
      ->delimiter(',');
  cmd->add_option("--csv", o->csv, "Write every row with all columns as CSV");
  cmd->add_option("--shard", o->shard,
                  "I/N: evaluate the I-th of N deterministic parts of the (row, scene) units");
  cmd->add_option("--per-frame", o->per_frame,
                  "Write one CSV line per scene, frame and row: L2 and collision per horizon, the "
                  "collision partner, the chosen mode, its confidence, the replan time");
  cmd->add_option("--markdown", o->markdown, "Write the Markdown table to this file");
  cmd->add_option("--title", o->title, "Heading above the Markdown table");
  cmd->add_option("--jobs", o->jobs, "Threads, one head each (replan times compare within a run)")
      ->check(CLI::Range(1, 64));
  cmd->add_flag("--quiet", o->quiet, "No progress bar");
  cmd->add_option("--planner", o->planner,
                  "A row for your planner: a command speaking docs/planner-protocol.md, e.g. "
                  "\"python3 -m graphworld.serve --weights W\"");
  add_planner_timeout_option(*cmd, o->planner_timeout_s);
  o->inference.add_to(*cmd);
  return [o]() { return run_eval(*o); };
}

}  // namespace gw::app
