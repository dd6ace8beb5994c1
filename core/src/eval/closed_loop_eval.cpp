#include "gw/eval/closed_loop_eval.hpp"

#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

#include "gw/debug/frame_planner.hpp"
#include "gw/map/road_map.hpp"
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

std::vector<RowMeans> row_means(const std::vector<ClosedLoopUnit>& units) {
  std::vector<RowMeans> out;
  for (std::size_t i = 0; i < units.size();) {
    std::size_t j = i;
    RowMeans m;
    m.row = units[i].row;
    double cls_sum = 0, div = 0;
    int cls_n = 0;
    std::array<double, closedloop::kClMetrics> sum{};
    std::array<int, closedloop::kClMetrics> n{};
    for (; j < units.size() && units[j].row == m.row; ++j) {
      const auto& s = units[j].score;
      if (s.cls) {
        cls_sum += *s.cls;
        ++cls_n;
      }
      for (int k = 0; k < closedloop::kClMetrics; ++k) {
        if (const auto& v = s.metrics[static_cast<std::size_t>(k)].value) {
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

std::vector<ClosedLoopUnit> evaluate_closed_loop(
    const RunSpec& spec, const std::vector<Scene>& scenes, bool reactive,
    const std::function<void(double, const std::string&)>& progress) {
  std::vector<ClosedLoopUnit> out;
  std::vector<std::unique_ptr<map::RoadMap>> maps;
  for (const Scene& s : scenes) maps.push_back(std::make_unique<map::RoadMap>(s));
  const double total = static_cast<double>(spec.rows.size() * scenes.size());
  closedloop::ClosedLoopOptions options;
  options.reactive = reactive;
  for (const RowSpec& row : spec.rows) {
    for (std::size_t k = 0; k < scenes.size(); ++k) {
      if (progress)
        progress(static_cast<double>(out.size()) / total, row.label + " on " + scenes[k].name);
      if (const std::string bad = closedloop::check_options(scenes[k], options); !bad.empty())
        throw std::invalid_argument(scenes[k].json_path + ": " + bad);
      auto planner = planner_of(spec, row, scenes[k]);
      ClosedLoopUnit u;
      u.row = row.label;
      u.scene = scenes[k].name;
      u.run = closedloop::simulate(scenes[k], *maps[k], *planner, options);
      if (!u.run.error.empty())
        throw std::runtime_error(scenes[k].json_path + ": " + row.label + " failed after " +
                                 std::to_string(u.run.steps.size()) + " steps: " + u.run.error);
      u.score = closedloop::score_run(scenes[k], *maps[k], u.run);
      out.push_back(std::move(u));
    }
  }
  if (progress) progress(1.0, "");
  return out;
}

std::string closed_loop_markdown(const std::vector<ClosedLoopUnit>& units, bool reactive) {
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

std::string closed_loop_csv(const std::vector<ClosedLoopUnit>& units) {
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
    for (const ClosedLoopUnit& u : units)
      if (u.row == m.row) steps += u.run.steps.size();
    name(m.row);
    csv.append("all,");
    csv.append(std::to_string(steps));
    cell(num(m.cls, "%.6f"));
    for (const auto& v : m.metrics) cell(num(v, "%.6f"));
    cell(num(m.divergence, "%.6f"));
    csv.append("\n");
  }
  for (const ClosedLoopUnit& u : units) {
    name(u.row);
    csv.append(u.scene);
    csv.append(",");
    csv.append(std::to_string(u.run.steps.size()));
    cell(num(u.score.cls, "%.6f"));
    for (const auto& v : u.score.metrics) cell(num(v.value, "%.6f"));
    cell(num(u.score.divergence_mean, "%.6f"));
    csv.append("\n");
  }
  return csv;
}

std::string closed_loop_steps_csv(const std::vector<ClosedLoopUnit>& units) {
  std::string csv = "method,scene,step,time,x,y,heading,speed,divergence_m,infractions\n";
  char line[256];
  for (const ClosedLoopUnit& u : units) {
    for (std::size_t i = 0; i < u.run.steps.size(); ++i) {
      const auto& e = u.run.steps[i].ego;
      std::snprintf(line, sizeof line, "%zu,%.2f,%.4f,%.4f,%.5f,%.4f,%.4f,", i, u.run.steps[i].time,
                    e.x, e.y, e.heading, std::hypot(e.vx, e.vy), u.score.divergence[i]);
      std::string what;
      for (const auto& inf : u.score.infractions) {
        if (static_cast<std::size_t>(inf.step) != i) continue;
        if (!what.empty()) what += "; ";
        what += inf.what;
      }
      for (char& c : what)
        if (c == '"') c = '\'';
      csv += "\"" + u.row + "\"," + u.scene + "," + line + "\"" + what + "\"\n";
    }
  }
  return csv;
}

}  // namespace gw::eval
