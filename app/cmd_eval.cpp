#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "gw/debug/recorded_plan.hpp"
#include "gw/eval/closed_loop_eval.hpp"
#include "gw/eval/evaluation.hpp"
#include "gw/eval/partner_roles.hpp"
#include "gw/eval/per_frame_csv.hpp"
#include "gw/eval/report.hpp"
#include "gw/eval/run_merge.hpp"
#include "gw/eval/run_spec.hpp"
#include "gw/eval/run_store.hpp"
#include "gw/eval/sweep_grid.hpp"
#include "gw/load_error.hpp"
#include "gw/output_file.hpp"
#include "gw/planner/external_planner.hpp"
#include "gw/scene_io.hpp"
#include "gw/settings/settings_io.hpp"
#include "inference_options.hpp"
#include "planner_options.hpp"
#include "progress_bar.hpp"
#include "terminal_escaping.hpp"
#include "usage_error.hpp"
#include "view_options.hpp"

namespace gw::app {

namespace {

// What a run and a merge print and write: the same tables from the same per-frame results.
struct TableOutputs {
  std::string csv, markdown, per_frame, title;
  std::vector<int> horizons{1, 2, 3, 4, 5, 6};
  double ci = 95;      // percent; 0: no intervals
  std::string paired;  // the row the others are paired with ("" : the first)

  void add_to(CLI::App& cmd, const char* per_frame_help) {
    cmd.add_option("--csv", csv, "Write every row with all columns as CSV");
    cmd.add_option("--per-frame", per_frame, per_frame_help);
    cmd.add_option("--markdown", markdown, "Write the Markdown table to this file");
    cmd.add_option("--title", title, "Heading above the Markdown table");
    // One value per occurrence: without a required positional (eval merge has none of eval's),
    // CLI11 would let a list take the scene paths that follow it.
    cmd.add_option("--horizons", horizons, "Seconds shown in the Markdown table (1..6)")
        ->delimiter(',')
        ->allow_extra_args(false);
    cmd.add_option("--ci", ci,
                   "Confidence level (percent) of the intervals beside every mean, from a "
                   "bootstrap over scenes (default 95; 0: none)")
        ->check(CLI::Range(0.0, 99.9));
    cmd.add_option("--paired", paired,
                   "The row every other row is compared with, frame by frame (default: the "
                   "first row)");
  }

  void check() const {
    for (const int h : horizons) {
      if (h < 1 || h > 6) throw UsageError("--horizons", "whole seconds in [1, 6]");
    }
  }

  // Prints the Markdown report and writes the files asked for.
  // The row --paired names (the first without it); a usage error naming the rows otherwise.
  std::size_t paired_row(const std::vector<eval::EvalRow>& rows) const {
    if (paired.empty()) return 0;
    std::string names;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (rows[i].method == paired) return i;
      names += (names.empty() ? "" : ", ") + rows[i].method;
    }
    throw UsageError("--paired", "no row '" + paired + "' (rows: " + names + ")");
  }

  void write(const std::string& preface, const std::vector<eval::EvalRow>& rows,
             const std::vector<eval::FrameResult>& frames, const std::string& footer) const {
    std::optional<eval::TableStatistics> stats;
    const std::size_t base = paired_row(rows);
    if (ci > 0) {
      eval::Bootstrap b;
      b.level = ci / 100;
      stats = eval::table_statistics(rows, frames, b, base);
    }
    const eval::TableStatistics* st = stats ? &*stats : nullptr;
    std::string md = title.empty() ? "" : "### " + title + "\n\n";
    md += preface + eval::markdown_table(rows, horizons, horizons.size() == 6, true, st);
    if (st) {
      char level[16];
      std::snprintf(level, sizeof level, "%g", ci);
      md += "\nIn brackets: " + std::string(level) + " % intervals from " +
            std::to_string(st->bootstrap.resamples) + " bootstrap resamples of the " +
            std::to_string(st->scenes) +
            " scenes (frames of a scene are not independent; fixed seed; none with fewer than "
            "two scenes).\n";
      if (const std::string p = eval::paired_table(rows, *st, horizons, horizons.size() == 6);
          !p.empty())
        md += "\n" + p;
    }
    if (const std::string d = eval::driving_table(rows, st); !d.empty())
      md += "\nNAVSIM driving score (means over the frames scored; docs/driving-score.md):\n\n" + d;
    md += "\n" + footer;
    std::cout << md;
    if (!csv.empty()) write_file_atomically(csv, eval::csv_table(rows, st));
    if (!per_frame.empty()) write_file_atomically(per_frame, eval::per_frame_csv(frames));
    if (!markdown.empty()) write_file_atomically(markdown, md);
  }
};

struct EvalOptions {
  std::vector<std::string> inputs;
  std::string model, grid, planner, shard, resume;
  TableOutputs out;
  double planner_timeout_s = 10;
  std::vector<std::string> compare;    // NAME=WEIGHTS
  std::vector<std::string> baselines;  // --baseline: pdm-closed, human
  std::string score;                   // --score navsim
  std::string closed_loop;             // --closed-loop nonreactive|reactive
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

// --shard I/N.
eval::Shard parse_shard(const std::string& shard) {
  if (shard.empty()) return {};
  const std::string usage = "expected I/N with 1 <= I <= N, found '" + shard + "'";
  int index = 0, count = 0;
  const auto slash = shard.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t used = 0;
    index = std::stoi(shard.substr(0, slash), &used) - 1;
    if (used != slash) throw std::invalid_argument("index");
    const std::string n = shard.substr(slash + 1);
    count = std::stoi(n, &used);
    if (used != n.size()) throw std::invalid_argument("count");
  } catch (const std::exception&) {
    throw UsageError("--shard", usage);
  }
  if (count < 1 || index < 0 || index >= count) throw UsageError("--shard", usage);
  return {index, count};
}

// eval --closed-loop: one run per row and scene, scored as nuPlan does.
// Prints the closed-loop table and writes the files asked for.
void write_closed_loop(const TableOutputs& out,
                       const std::vector<eval::ClosedLoopUnitRecord>& units, bool reactive,
                       const std::string& preface) {
  std::string md = out.title.empty() ? "" : "### " + out.title + "\n\n";
  md += preface + eval::closed_loop_markdown(units, reactive);
  std::cout << md;
  if (!out.markdown.empty()) write_file_atomically(out.markdown, md);
  if (!out.csv.empty()) write_file_atomically(out.csv, eval::closed_loop_csv(units));
  if (!out.per_frame.empty())
    write_file_atomically(out.per_frame, eval::closed_loop_steps_csv(units));
}

// eval --closed-loop: one run per row and scene, scored as nuPlan does; sharded and resumed as
// open loop is.
int run_closed_loop_eval(const EvalOptions& o, const eval::RunSpec& spec,
                         const std::vector<Scene>& scenes, eval::Shard shard) {
  if (o.closed_loop != "nonreactive" && o.closed_loop != "reactive")
    throw UsageError("--closed-loop",
                     "expected nonreactive or reactive, found '" + o.closed_loop + "'");
  if (!o.score.empty())
    throw UsageError("--score", "not with --closed-loop (its CLS and metrics replace it)");
  eval::RunPlan plan = eval::run_plan(spec, scenes);
  plan.closed_loop = o.closed_loop;
  std::optional<eval::RunStore> store;
  if (!o.resume.empty()) store = eval::RunStore::open(o.resume, plan);
  ProgressBar bar(raw_stderr(), !o.quiet);
  eval::ClosedLoopOutcome run;
  try {
    run = eval::run_closed_loop_units(
        spec, scenes, o.closed_loop == "reactive", shard, store ? &*store : nullptr,
        [&](double done, const std::string& what) { bar.update(done, what); });
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  bar.finish();
  for (const std::string& w : run.warnings) std::cerr << "gwdebug: " << w << "\n";
  if (run.units_mine == 0)
    throw UsageError("--shard", o.shard + " has no work: fewer units than shards");
  if (store) {
    std::cerr << "gwdebug: " << run.units_resumed << " of " << run.units_mine
              << " units were finished in " << o.resume << ", "
              << run.units_mine - run.units_resumed << " evaluated now\n";
  }
  const std::string preface =
      shard.count > 1 ? "Shard " + o.shard + ": a part of the units (rows x scenes); merge the " +
                            "shards' --resume folders (eval merge) for the whole table.\n\n"
                      : "";
  write_closed_loop(o.out, run.units, o.closed_loop == "reactive", preface);
  return 0;
}

int run_eval(const EvalOptions& o) {
  Eigen::setNbThreads(1);
  if (o.inputs.empty())
    throw UsageError("scenes", "give scene files or folders (or: eval merge DIR...)");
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
  o.out.check();
  const eval::Shard shard = parse_shard(o.shard);

  std::vector<Scene> all_scenes;
  for (const std::string& p : scene_paths(o.inputs)) all_scenes.push_back(load_scene(p));
  eval::RunSpec spec;
  for (const auto& [name, path] : models)
    spec.models.push_back({name, path, model::ModelWeights::load(path)});
  spec.planner_command = o.planner;
  spec.planner_options = app_planner_options(o.planner_timeout_s);
  spec.jobs = o.jobs;
  if (!o.score.empty() && o.score != "navsim")
    throw UsageError("--score", "expected navsim, found '" + o.score + "'");
  spec.score = o.score;
  using eval::RowKind;
  if (o.recorded) {
    if (std::none_of(all_scenes.begin(), all_scenes.end(), debug::has_recorded_plans))
      throw UsageError("--recorded", "none of these scenes has recorded.plan tensors");
    spec.rows.push_back({"recorded", RowKind::Recorded, 0, {}});
  }
  if (!o.grid.empty()) {
    const auto base = o.inference.resolve(spec.models[0].weights->config.defaults);
    std::vector<eval::SweepPoint> points;
    try {
      points = eval::expand_grid(o.grid, base);
    } catch (const std::invalid_argument& e) {
      throw UsageError("--grid", e.what());
    }
    for (auto& p : points) spec.rows.push_back({p.label, RowKind::Model, 0, p.settings});
  } else {
    if (!o.no_baseline)
      spec.rows.push_back({"constant velocity", RowKind::ConstantVelocity, 0, {}});
    for (const std::string& b : o.baselines) {
      if (b == "pdm-closed") {
        spec.rows.push_back({"PDM-Closed", RowKind::PdmClosed, 0, {}});
      } else if (b == "human") {
        spec.rows.push_back({"human", RowKind::Human, 0, {}});
      } else if (b != "constant-velocity") {
        throw UsageError("--baseline",
                         "expected pdm-closed, human or constant-velocity, found '" + b + "'");
      }
    }
    for (std::size_t i = 0; i < spec.models.size(); ++i) {
      spec.rows.push_back({spec.models[i].name, RowKind::Model, i,
                           o.inference.resolve(spec.models[i].weights->config.defaults)});
    }
  }
  if (!o.planner.empty()) {
    const model::InferenceSettings defaults =
        spec.models.empty() ? model::InferenceSettings{} : spec.models[0].weights->config.defaults;
    spec.rows.push_back({"planner", RowKind::Planner, 0, o.inference.resolve(defaults)});
  }
  if (spec.rows.empty()) throw UsageError("eval", "nothing to evaluate (no model, --no-baseline)");

  if (!o.closed_loop.empty()) return run_closed_loop_eval(o, spec, all_scenes, shard);

  const eval::RunPlan plan = eval::run_plan(spec, all_scenes);
  std::optional<eval::RunStore> store;
  if (!o.resume.empty()) store = eval::RunStore::open(o.resume, plan);

  ProgressBar bar(raw_stderr(), !o.quiet);
  eval::RunHooks hooks;
  hooks.progress = [&](double done, const std::string& what) { bar.update(done, what); };
  hooks.warning = [](const std::string& m) { std::cerr << "gwdebug: " << m << "\n"; };
  const eval::RunOutcome run =
      eval::run_units(spec, all_scenes, shard, store ? &*store : nullptr, hooks);
  bar.finish();
  const std::vector<eval::EvalRow>& rows = run.rows;
  const std::vector<eval::FrameResult>& per_frame = run.per_frame;
  const std::size_t units_mine = run.units_mine, units_resumed = run.units_resumed;
  const int shard_count = shard.count;
  if (rows.empty()) throw UsageError("--shard", o.shard + " has no work: fewer units than shards");
  if (store) {
    std::cerr << "gwdebug: " << units_resumed << " of " << units_mine << " units were finished in "
              << o.resume << ", " << units_mine - units_resumed << " evaluated now\n";
  }
  const std::string preface =
      shard_count > 1 ? "Shard " + o.shard + ": a part of the units (rows x scenes); merge the " +
                            "shards' --resume folders (eval merge) for the whole table.\n\n"
                      : "";
  const int frames = eval::evaluable_frames(all_scenes, 1);
  const std::string footer =
      shard_count > 1
          ? "This shard: " + std::to_string(units_mine) + " of " + std::to_string(plan.units()) +
                " units (rows x scenes) over " + std::to_string(all_scenes.size()) + " scenes.\n"
          : std::to_string(all_scenes.size()) + " scenes, " + std::to_string(frames) +
                " frames with a ground-truth future; " + std::to_string(rows.front().frames) +
                " with the complete one the metrics need.\n";
  std::string truth;
  if (shard_count <= 1) {
    const eval::GroundTruthOverlaps g = eval::ground_truth_overlaps(all_scenes);
    truth = "The ground-truth ego itself overlaps an agent's box at " +
            std::to_string(g.steps_overlapping) + " of " + std::to_string(g.steps) +
            " future steps (in " + std::to_string(g.frames_overlapping) + " of " +
            std::to_string(g.frames) +
            " frames); the collision rates leave those steps out, as SparseDrive does.\n";
  }
  const std::string roles = shard_count > 1 ? "" : eval::partner_role_summary(per_frame);
  o.out.write(preface, rows, per_frame, footer + truth + (roles.empty() ? "" : "\n" + roles));
  return 0;
}

struct MergeOptions {
  std::vector<std::string> dirs;
  TableOutputs out;
  bool partial = false;
};

// The counts, a short summary of the missing and duplicated units, and without --partial the
// refusal of a run with units missing.
void report_merge(const MergeOptions& o, const eval::RunPlan& plan, std::size_t found,
                  const eval::UnitTally& missing, const eval::UnitTally& duplicated) {
  const std::size_t expected = plan.units();
  std::cerr << "gwdebug eval merge: " << found << " of " << expected << " units found, "
            << missing.size() << " missing, " << duplicated.size() << " duplicated\n";
  for (const std::string& line : duplicated.summary(plan, "duplicated"))
    std::cerr << "  " << line << "\n";
  for (const std::string& line : missing.summary(plan, "missing"))
    std::cerr << "  " << line << "\n";
  if (!missing.empty() && !o.partial) {
    throw UsageError(o.dirs.front(), std::to_string(missing.size()) + " of " +
                                         std::to_string(expected) +
                                         " units missing (first: " + missing.first.front() +
                                         "); wait for every shard, or --partial");
  }
}

int run_closed_loop_merge(const MergeOptions& o) {
  const eval::MergedClosedLoop m = eval::merge_closed_loop_runs(o.dirs);
  const std::size_t expected = m.plan.units();
  report_merge(o, m.plan, m.found, m.missing, m.duplicated);
  if (m.units.empty()) throw UsageError(o.dirs.front(), "no finished units to merge");
  const std::string preface = m.missing.empty()
                                  ? ""
                                  : "Partial: " + std::to_string(m.missing.size()) + " of " +
                                        std::to_string(expected) + " units missing.\n\n";
  write_closed_loop(o.out, m.units, m.plan.closed_loop == "reactive", preface);
  return 0;
}

int run_merge(const MergeOptions& o) {
  o.out.check();
  if (!o.dirs.empty() && !eval::RunStore::read(o.dirs.front()).plan().closed_loop.empty())
    return run_closed_loop_merge(o);
  const eval::MergedRun m = eval::merge_runs(o.dirs);
  const std::size_t expected = m.plan.units();
  report_merge(o, m.plan, m.found, m.missing, m.duplicated);
  if (m.rows.empty()) throw UsageError(o.dirs.front(), "no finished units to merge");
  int frames = 0;
  for (const auto& r : m.rows) frames = std::max(frames, r.frames);
  const std::string preface = m.missing.empty()
                                  ? ""
                                  : "Partial: " + std::to_string(m.missing.size()) + " of " +
                                        std::to_string(expected) + " units missing.\n\n";
  const std::string roles = eval::partner_role_summary(m.per_frame);
  o.out.write(preface, m.rows, m.per_frame,
              "Merged from " + std::to_string(o.dirs.size()) +
                  " folders: " + std::to_string(m.found) + " units over " +
                  std::to_string(m.plan.scenes.size()) + " scenes; " + std::to_string(frames) +
                  " frames with the complete future the metrics need.\n" +
                  (roles.empty() ? "" : "\n" + roles));
  return 0;
}

}  // namespace

Action add_eval_command(CLI::App& app) {
  auto o = std::make_shared<EvalOptions>();
  CLI::App* cmd = app.add_subcommand(
      "eval", "Open-loop planning metrics (L2, collision rate) over scenes, with sweeps");
  cmd->add_option("scenes", o->inputs, "Scene files or folders of them");
  cmd->add_option("--model", o->model, "Weights (default: the demo model)");
  // One value per occurrence for the lists (see TableOutputs::add_to).
  cmd->add_option("--compare", o->compare, "More models as rows: NAME=WEIGHTS (repeatable)")
      ->allow_extra_args(false);
  cmd->add_flag("--no-baseline", o->no_baseline, "Leave out the constant-velocity row");
  cmd->add_option("--baseline", o->baselines,
                  "Another baseline row: pdm-closed (NAVSIM's PDM-Closed on the scene's route) or "
                  "human (the logged ego's future); repeatable")
      ->allow_extra_args(false);
  cmd->add_option("--score", o->score,
                  "navsim: NAVSIM's driving score per frame and row (PDMS, EPDMS and their "
                  "sub-scores; docs/driving-score.md)");
  cmd->add_option("--closed-loop", o->closed_loop,
                  "nonreactive or reactive: drive each row through each scene in closed loop "
                  "and score the runs with nuPlan's CLS (docs/closed-loop.md); --per-frame then "
                  "writes one line per simulated step");
  cmd->add_flag("--recorded", o->recorded,
                "A row for the plans recorded in the scenes (recorded.plan, most confident mode)");
  cmd->add_option("--grid", o->grid,
                  "Sweep: \"tau=5,10 K=4,8 S=1,2 solver=euler,heun strategy=radius,nearest\"");
  cmd->add_option("--shard", o->shard,
                  "I/N: evaluate the I-th of N deterministic parts of the (row, scene) units");
  cmd->add_option("--resume", o->resume,
                  "Write each finished (row, scene) unit into this folder at once, and skip the "
                  "units already there (a killed run loses only the units in flight)");
  o->out.add_to(*cmd,
                "Write one CSV line per scene, frame and row: L2 and collision per horizon, the "
                "collision partner, the chosen mode, its confidence, the replan time");
  cmd->add_option("--jobs", o->jobs, "Threads, one head each (replan times compare within a run)")
      ->check(CLI::Range(1, 64));
  cmd->add_flag("--quiet", o->quiet, "No progress bar");
  add_planner_option(*cmd, o->planner,
                     "A row for your planner: a command speaking docs/planner-protocol.md, e.g. "
                     "\"python3 -m graphworld.serve --weights W\"");
  add_planner_timeout_option(*cmd, o->planner_timeout_s);
  o->inference.add_to(*cmd);
  cmd->get_option("--exclude")->allow_extra_args(false);

  auto m = std::make_shared<MergeOptions>();
  CLI::App* merge = cmd->add_subcommand(
      "merge", "Put the --resume folders of a run's shards together into the run's tables");
  merge->add_option("folders", m->dirs, "The shards' --resume folders")->required();
  m->out.add_to(*merge, "Write the run's per-frame CSV");
  merge->add_flag("--partial", m->partial, "Merge what is there when units are missing");
  return [o, m, merge]() { return merge->parsed() ? run_merge(*m) : run_eval(*o); };
}

}  // namespace gw::app
