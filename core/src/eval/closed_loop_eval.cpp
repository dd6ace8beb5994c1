#include "gw/eval/closed_loop_eval.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

#include "gw/debug/frame_planner.hpp"
#include "gw/load_error.hpp"
#include "gw/map/road_map.hpp"
#include "gw/output_file.hpp"
#include "gw/planner/external_planner.hpp"

namespace gw::eval {

namespace {

std::unique_ptr<closedloop::ClosedLoopPlanner> planner_of(const RunSpec& spec, const RowSpec& row,
                                                          const Scene& scene) {
  switch (row.kind) {
    case RowKind::ConstantVelocity:
      return closedloop::constant_velocity_planner();
    case RowKind::PdmClosed:
      return closedloop::pdm_closed_planner();
    case RowKind::Human:
      return closedloop::log_replay_planner(scene);
    case RowKind::Recorded:
      throw std::invalid_argument(
          "--recorded: recorded plans are open-loop only (they cannot react to a simulated ego)");
    case RowKind::Planner: {
      auto p =
          std::make_unique<planner::ExternalPlanner>(spec.planner_command, spec.planner_options);
      p->set_wanted_outputs({"plan_traj", "plan_prob"});
      return closedloop::backend_planner(std::move(p), row.settings);
    }
    case RowKind::Model:
      break;
  }
  return closedloop::backend_planner(
      std::make_unique<debug::FramePlanner>(spec.models.at(row.model).weights), row.settings);
}

std::string num(std::optional<double> v, const char* f = "%.3f") {
  if (!v) return "n/a";
  char b[32];
  std::snprintf(b, sizeof b, f, *v);
  return b;
}

struct RowMeans {
  std::string row;
  std::size_t scenes = 0;
  std::optional<double> cls;
  std::array<std::optional<double>, closedloop::kClMetrics> metrics;
  double divergence = 0;
};

std::vector<RowMeans> row_means(const std::vector<ClosedLoopUnitRecord>& units) {
  std::vector<RowMeans> out;
  for (std::size_t i = 0; i < units.size();) {
    std::size_t j = i;
    RowMeans m;
    m.row = units[i].method;
    double cls_sum = 0, div = 0;
    int cls_n = 0;
    std::array<double, closedloop::kClMetrics> sum{};
    std::array<int, closedloop::kClMetrics> n{};
    for (; j < units.size() && units[j].method == m.row; ++j) {
      const ClosedLoopUnitRecord& s = units[j];
      if (s.cls) {
        cls_sum += *s.cls;
        ++cls_n;
      }
      for (int k = 0; k < closedloop::kClMetrics; ++k) {
        if (const auto& v = s.metrics[static_cast<std::size_t>(k)]) {
          sum[static_cast<std::size_t>(k)] += *v;
          ++n[static_cast<std::size_t>(k)];
        }
      }
      div += s.divergence_mean;
      ++m.scenes;
    }
    if (cls_n) m.cls = cls_sum / cls_n;
    for (int k = 0; k < closedloop::kClMetrics; ++k) {
      const auto ku = static_cast<std::size_t>(k);
      if (n[ku]) m.metrics[ku] = sum[ku] / n[ku];
    }
    m.divergence = m.scenes ? div / static_cast<double>(m.scenes) : 0.0;
    out.push_back(m);
    i = j;
  }
  return out;
}

}  // namespace

ClosedLoopOutcome run_closed_loop_units(
    const RunSpec& spec, const std::vector<Scene>& scenes, bool reactive, Shard shard,
    const RunStore* store, const std::function<void(double, const std::string&)>& progress) {
  for (const RowSpec& row : spec.rows) {
    if (row.kind == RowKind::Recorded)
      throw std::invalid_argument(
          "--recorded: recorded plans are open-loop only (they cannot react to a simulated ego)");
  }
  ClosedLoopOutcome out;
  const auto units = shard_units(spec.rows.size(), scenes.size(), shard);
  for (const auto& mine : units) out.units_mine += mine.size();
  std::vector<std::unique_ptr<map::RoadMap>> maps(scenes.size());
  closedloop::ClosedLoopOptions options;
  options.reactive = reactive;
  std::size_t done = 0;
  for (std::size_t j = 0; j < spec.rows.size(); ++j) {
    const RowSpec& row = spec.rows[j];
    std::vector<std::size_t> mine = units[j];
    std::sort(mine.begin(), mine.end());
    for (const std::size_t k : mine) {
      if (progress)
        progress(static_cast<double>(done) /
                     static_cast<double>(std::max<std::size_t>(out.units_mine, 1)),
                 row.label + " on " + scenes[k].name);
      ++done;
      if (store) {
        try {
          if (auto finished = store->load_closed_loop(j, k)) {
            out.units.push_back(std::move(*finished));
            ++out.units_resumed;
            continue;
          }
        } catch (const LoadError& e) {
          const std::string kept = move_aside(store->closed_loop_unit_path(j, k));
          out.warnings.push_back(std::string(e.what()) + "; kept as " + kept +
                                 " and evaluated again");
        }
      }
      if (const std::string bad = closedloop::check_options(scenes[k], options); !bad.empty())
        throw std::invalid_argument(scenes[k].json_path + ": " + bad);
      if (!maps[k]) maps[k] = std::make_unique<map::RoadMap>(scenes[k]);
      auto planner = planner_of(spec, row, scenes[k]);
      const closedloop::ClosedLoopRun run =
          closedloop::simulate(scenes[k], *maps[k], *planner, options);
      if (!run.error.empty())
        throw std::runtime_error(scenes[k].json_path + ": " + row.label + " failed after " +
                                 std::to_string(run.steps.size()) + " steps: " + run.error);
      const closedloop::ClosedLoopScore score = closedloop::score_run(scenes[k], *maps[k], run);
      ClosedLoopUnitRecord r = unit_record(row.label, scenes[k].name, run, score);
      if (store) store->save_closed_loop(j, k, r);
      out.units.push_back(std::move(r));
    }
  }
  if (progress) progress(1.0, "");
  return out;
}

MergedClosedLoop merge_closed_loop_runs(const std::vector<std::string>& dirs) {
  if (dirs.empty()) throw LoadError("eval merge", "", "no folders to merge");
  std::vector<RunStore> stores;
  for (const std::string& d : dirs) stores.push_back(RunStore::read(d));
  MergedClosedLoop out;
  out.plan = stores.front().plan();
  for (std::size_t i = 1; i < stores.size(); ++i) {
    if (const std::string c = plan_conflict(out.plan, stores[i].plan()); !c.empty())
      throw LoadError(stores[i].manifest_path(), "",
                      "not a shard of the run in " + dirs.front() + ": " + c);
  }
  for (std::size_t j = 0; j < out.plan.rows.size(); ++j) {
    for (std::size_t k = 0; k < out.plan.scenes.size(); ++k) {
      std::optional<ClosedLoopUnitRecord> unit;
      std::size_t from = 0;
      for (std::size_t i = 0; i < stores.size(); ++i) {
        auto found = stores[i].load_closed_loop(j, k);
        if (!found) continue;
        if (!unit) {
          unit = std::move(found);
          from = i;
          continue;
        }
        if (!(*found == *unit))
          throw LoadError(stores[i].closed_loop_unit_path(j, k), "",
                          "differs from " + stores[from].closed_loop_unit_path(j, k) +
                              " (the same unit with other results)");
        out.duplicated.add(out.plan, j, k, " in " + dirs[from] + " and " + dirs[i]);
      }
      if (!unit) {
        out.missing.add(out.plan, j, k);
        continue;
      }
      ++out.found;
      out.units.push_back(std::move(*unit));
    }
  }
  return out;
}

std::string closed_loop_markdown(const std::vector<ClosedLoopUnitRecord>& units, bool reactive) {
  std::string md = std::string("Closed loop, ") + (reactive ? "reactive" : "non-reactive") +
                   " agents (nuPlan's CLS, docs/closed-loop.md): means over scenes.\n\n";
  md +=
      "| method | scenes | CLS | NC | DAC | DDC | MP | progress | TTC | speed | comfort | "
      "divergence (m) |\n| --- |";
  for (int i = 0; i < 11; ++i) md += " ---: |";
  md += "\n";
  for (const RowMeans& m : row_means(units)) {
    md += "| " + m.row + " | " + std::to_string(m.scenes) + " | " + num(m.cls);
    for (const auto& v : m.metrics) md += " | " + num(v);
    md += " | " + num(m.divergence, "%.2f") + " |\n";
  }
  return md;
}

std::string closed_loop_csv(const std::vector<ClosedLoopUnitRecord>& units) {
  std::string csv = "method,scene,steps,cls";
  for (int k = 0; k < closedloop::kClMetrics; ++k) {
    csv.append(",");
    csv.append(closedloop::column_name(static_cast<closedloop::ClMetric>(k)));
  }
  csv.append(",divergence_m\n");
  const auto cell = [&csv](const std::string& v) {
    csv.append(",");
    if (v != "n/a") csv.append(v);
  };
  const auto name = [&csv](const std::string& v) {
    csv.append("\"");
    csv.append(v);
    csv.append("\",");
  };
  // A row's means over its scenes ("all"), then each scene's run.
  const std::vector<RowMeans> means = row_means(units);
  for (const RowMeans& m : means) {
    std::size_t steps = 0;
    for (const ClosedLoopUnitRecord& u : units)
      if (u.method == m.row) steps += u.steps.size();
    name(m.row);
    csv.append("all,");
    csv.append(std::to_string(steps));
    cell(num(m.cls, "%.6f"));
    for (const auto& v : m.metrics) cell(num(v, "%.6f"));
    cell(num(m.divergence, "%.6f"));
    csv.append("\n");
  }
  for (const ClosedLoopUnitRecord& u : units) {
    name(u.method);
    csv.append(u.scene);
    csv.append(",");
    csv.append(std::to_string(u.steps.size()));
    cell(num(u.cls, "%.6f"));
    for (const auto& v : u.metrics) cell(num(v, "%.6f"));
    cell(num(u.divergence_mean, "%.6f"));
    csv.append("\n");
  }
  return csv;
}

std::string closed_loop_steps_csv(const std::vector<ClosedLoopUnitRecord>& units) {
  std::string csv = "method,scene,step,time,x,y,heading,speed,divergence_m,infractions\n";
  char line[256];
  for (const ClosedLoopUnitRecord& u : units) {
    for (std::size_t i = 0; i < u.steps.size(); ++i) {
      const ClosedLoopStepRow& e = u.steps[i];
      std::snprintf(line, sizeof line, "%zu,%.2f,%.4f,%.4f,%.5f,%.4f,%.4f,", i, e.time, e.x, e.y,
                    e.heading, e.speed, e.divergence);
      std::string what = e.infractions;
      for (char& c : what)
        if (c == '"') c = '\'';
      csv += "\"" + u.method + "\"," + u.scene + "," + line + "\"" + what + "\"\n";
    }
  }
  return csv;
}

}  // namespace gw::eval
