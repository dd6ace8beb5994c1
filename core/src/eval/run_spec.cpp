#include "gw/eval/run_spec.hpp"

#include <map>
#include <optional>

#include "gw/load_error.hpp"
#include "gw/output_file.hpp"
#include "gw/settings/settings_io.hpp"

namespace gw::eval {

std::vector<std::vector<std::size_t>> shard_units(std::size_t rows, std::size_t scenes,
                                                  Shard shard) {
  std::vector<std::vector<std::size_t>> mine(rows);
  const auto N = static_cast<std::size_t>(shard.count), I = static_cast<std::size_t>(shard.index);
  for (std::size_t j = 0; j < rows; ++j) {
    for (std::size_t k = 0; k < scenes; ++k) {
      if ((j * scenes + (k + j) % scenes) % N == I) mine[j].push_back(k);
    }
  }
  return mine;
}

RunPlan run_plan(const RunSpec& spec, const std::vector<Scene>& scenes) {
  RunPlan plan;
  plan.period = scenes.empty() ? 0 : scenes.front().period;
  std::vector<std::string> fingerprints(spec.models.size());
  for (const RowSpec& row : spec.rows) {
    const bool planned = row.kind == RowKind::Model || row.kind == RowKind::Planner;
    std::string source;
    switch (row.kind) {
      case RowKind::Model: {
        std::string& fp = fingerprints.at(row.model);
        if (fp.empty()) fp = file_fingerprint(spec.models[row.model].path);
        source = "weights " + fp;
        break;
      }
      case RowKind::Planner:
        source = "planner: " + spec.planner_command;
        break;
      case RowKind::Recorded:
        source = "recorded";
        break;
      case RowKind::PdmClosed:
        source = "pdm-closed";
        break;
      case RowKind::Human:
        source = "human";
        break;
      case RowKind::ConstantVelocity:
        break;
    }
    plan.rows.push_back(
        {row.label, planned ? settings::settings_text(row.settings) : "", std::move(source)});
  }
  for (const Scene& s : scenes) {
    plan.scenes.push_back(s.name);
    plan.scene_frames.push_back(s.frames.size());
  }
  plan.score = spec.score;
  return plan;
}

namespace {

// A unit of an earlier run that cannot be read is kept aside and evaluated again.
std::optional<std::vector<FrameResult>> finished_unit(const RunStore& store, std::size_t row,
                                                      std::size_t scene, const RunHooks& hooks) {
  try {
    return store.load(row, scene);
  } catch (const LoadError& e) {
    const std::string kept = move_aside(store.unit_path(row, scene));
    if (hooks.warning)
      hooks.warning(std::string(e.what()) + "; kept as " + kept + " and evaluated again");
    return std::nullopt;
  }
}

// Evaluates one row over `scenes`; the name the row's results carry.
std::string evaluate_row(const RunSpec& spec, const RowSpec& row, const std::vector<Scene>& scenes,
                         const EvalHooks& hooks) {
  switch (row.kind) {
    case RowKind::Recorded:
      return evaluate_recorded(scenes, hooks).method;
    case RowKind::Planner: {
      auto make = [&]() -> std::unique_ptr<debug::PlanBackend> {
        auto p =
            std::make_unique<planner::ExternalPlanner>(spec.planner_command, spec.planner_options);
        p->set_wanted_outputs({"plan_traj", "plan_prob"});
        return p;
      };
      return evaluate_backend(scenes, make, row.settings, "", spec.jobs, hooks).method;
    }
    case RowKind::ConstantVelocity:
      return evaluate_constant_velocity(scenes, hooks).method;
    case RowKind::PdmClosed:
      return evaluate_pdm_closed(scenes, hooks).method;
    case RowKind::Human:
      return evaluate_human(scenes, hooks).method;
    case RowKind::Model:
      break;
  }
  return evaluate_model(scenes, spec.models.at(row.model).weights, row.settings, row.label,
                        spec.jobs, hooks)
      .method;
}

}  // namespace

RunOutcome run_units(const RunSpec& spec, const std::vector<Scene>& scenes, Shard shard,
                     const RunStore* store, const RunHooks& hooks) {
  RunOutcome out;
  const auto units = shard_units(spec.rows.size(), scenes.size(), shard);
  const std::size_t R = spec.rows.size();
  for (std::size_t j = 0; j < R; ++j) {
    const RowSpec& row = spec.rows[j];
    const std::vector<std::size_t>& mine = units[j];
    if (mine.empty()) continue;
    out.units_mine += mine.size();
    std::map<std::size_t, std::vector<FrameResult>> done;
    std::vector<std::size_t> todo;
    for (const std::size_t k : mine) {
      auto finished = store ? finished_unit(*store, j, k, hooks) : std::nullopt;
      if (finished) {
        done[k] = std::move(*finished);
        ++out.units_resumed;
      } else {
        todo.push_back(k);
      }
    }
    std::string name = done.empty() || done.begin()->second.empty()
                           ? row.label
                           : done.begin()->second.front().method;
    if (!todo.empty()) {
      // The scenes of this row's units: all of them (no copy) unless a shard or a resumed run
      // leaves out some.
      std::vector<Scene> subset;
      if (todo.size() != scenes.size()) {
        for (const std::size_t k : todo) subset.push_back(scenes[k]);
      }
      const std::vector<Scene>& these = todo.size() == scenes.size() ? scenes : subset;
      EvalHooks eh;
      eh.score_navsim = spec.score == "navsim";
      eh.progress = [&](int frames_done, int total) {
        if (hooks.progress) {
          hooks.progress(
              static_cast<double>(j) / R + static_cast<double>(frames_done) / total / R,
              "row " + std::to_string(j + 1) + "/" + std::to_string(R) + " " + row.label);
        }
      };
      eh.scene_done = [&](std::size_t s, const std::vector<FrameResult>& results) {
        if (store) store->save(j, todo[s], results);
        done[todo[s]] = results;
      };
      name = evaluate_row(spec, row, these, eh);
    }
    // The row from its units in scene order, whether evaluated now or finished before.
    std::vector<FrameResult> row_results;
    for (auto& [k, results] : done)
      row_results.insert(row_results.end(), results.begin(), results.end());
    out.rows.push_back(summarise(name, row_results));
    out.per_frame.insert(out.per_frame.end(), row_results.begin(), row_results.end());
  }
  return out;
}

}  // namespace gw::eval
