#include "panels/sweep_panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <thread>
#include <tuple>

#include "eval_results.hpp"
#include "gw/debug/failure_ranking.hpp"
#include "gw/debug/frame_planner.hpp"
#include "gw/eval/report.hpp"
#include "gw/output_file.hpp"
#include "gw/scene_io.hpp"
#include "gw/settings/settings_io.hpp"
#include "panels/panel_common.hpp"
#include "panels/sweep_heatmap.hpp"
#include "theme.hpp"
#include "ui_probe.hpp"

namespace gw::viewer {

namespace {

namespace fs = std::filesystem;

struct Key {
  const char* name;   // as in eval --grid
  const char* title;  // the axis title, with its unit
  const char* values;
};
constexpr Key kKeys[] = {
    {"tau", "tau (m)", "4,6,8,10,12,16"},       {"K", "K (neighbours)", "1,2,3,4,8,16"},
    {"S", "S (flow steps)", "1,2,3,4"},         {"solver", "solver", "euler,heun"},
    {"strategy", "strategy", "radius,nearest"}, {"graph", "graph", "star,full"}};
constexpr int kKeyCount = static_cast<int>(sizeof kKeys / sizeof kKeys[0]);

int key_index(const std::string& name) {
  for (int i = 0; i < kKeyCount; ++i) {
    if (name == kKeys[i].name) return i;
  }
  return -1;
}

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string v; std::getline(in, v, ',');) {
    v.erase(0, v.find_first_not_of(' '));
    v.erase(v.find_last_not_of(' ') + 1);
    if (!v.empty()) out.push_back(v);
  }
  return out;
}

Rgba lerp(const Rgba& a, const Rgba& b, float u) {
  return {a.r + u * (b.r - a.r), a.g + u * (b.g - a.g), a.b + u * (b.b - a.b), 1};
}

}  // namespace

std::string SweepPanel::memory_key(const ViewState& v) const {
  return v.scene_path + "\n" + v.model_path;
}

double SweepPanel::metric(const eval::EvalRow& row) const {
  const auto h = static_cast<std::size_t>(std::clamp(horizon_s_, 1, 6) - 1);
  if (metric_ == 0) return row.l2[h];
  if (metric_ == 1) return row.collision[h];
  // The driving score, as 1 - score so that lower is better like the others.
  if (metric_ == 3) return row.driving ? 1.0 - row.driving->pdms : std::nan("");
  if (metric_ == 4) return row.driving ? 1.0 - row.driving->epdms : std::nan("");
  return row.l2[h] + collision_weight_ * row.collision[h];
}

void SweepPanel::start(debug::Session& s, HostLink& h) {
  eval::SweepRequest r;
  r.weights = s.weights_ptr();
  r.base = s.settings();
  r.x_key = kKeys[x_.key].name;
  r.y_key = kKeys[y_.key].name;
  r.x_values = split(x_.values);
  r.y_values = split(y_.values);
  r.score = metric_ >= 3;
  try {
    if (scope_ == 0) {
      Scene one = s.scene();
      one.frames = {s.scene().frames.at(s.frame())};
      r.scenes.push_back(std::move(one));
    } else if (scope_ == 1) {
      r.scenes.push_back(s.scene());
    } else {
      std::vector<std::string> paths;
      for (const auto& e : fs::directory_iterator(folder_)) {
        if (e.path().string().ends_with(".gwscene.json")) paths.push_back(e.path().string());
      }
      std::sort(paths.begin(), paths.end());
      if (paths.empty()) throw std::invalid_argument(std::string(folder_) + ": no scene files");
      for (const std::string& p : paths) r.scenes.push_back(load_scene(p));
    }
    running_ = {nullptr,
                r.x_key,
                r.y_key,
                scope_ == 0   ? "frame " + std::to_string(s.frame())
                : scope_ == 1 ? "this scene"
                              : std::to_string(r.scenes.size()) + " scenes in " + folder_,
                r.x_values,
                r.y_values,
                settings::settings_text(r.base)};
    run_ = std::make_unique<eval::SweepRun>(std::move(r));
    error_.clear();
  } catch (const std::exception& e) {
    error_ = e.what();
    h.status = "error: sweep: " + error_;
  }
}

void SweepPanel::draw_controls(debug::Session& s, HostLink& h) {
  const float w = ImGui::GetContentRegionAvail().x;
  for (Axis* a : {&x_, &y_}) {
    ImGui::PushID(a);
    ImGui::SetNextItemWidth(w * 0.3f);
    if (ImGui::Combo(
            "##key", &a->key,
            [](void*, int i, const char** out) {
              *out = kKeys[i].name;
              return true;
            },
            nullptr, kKeyCount))
      std::snprintf(a->values, sizeof a->values, "%s", kKeys[a->key].values);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-1);
    ImGui::InputText("##values", a->values, sizeof a->values);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("values, comma-separated (%s axis)", a == &x_ ? "x" : "y");
    ImGui::PopID();
  }
  ImGui::SetNextItemWidth(w * 0.3f);
  ImGui::Combo("##scope", &scope_, "this frame\0this scene\0a folder\0");
  ImGui::SameLine();
  if (scope_ == 2) {
    ImGui::SetNextItemWidth(w * 0.45f);
    ImGui::InputTextWithHint("##folder", "folder of .gwscene.json", folder_, sizeof folder_);
    ImGui::SameLine();
  }
  if (run_ && !run_->finished()) {
    if (ImGui::Button("cancel")) run_->cancel();
  } else if (ImGui::Button("run sweep")) {
    start(s, h);
  }
  ImGui::SetNextItemWidth(w * 0.3f);
  ImGui::Combo("##metric", &metric_,
               "L2 (m)\0collision (%)\0score\0"
               "1 - PDMS (NAVSIM)\0"
               "1 - EPDMS (NAVSIM)\0");
  if (ImGui::IsItemHovered() && metric_ >= 3)
    ImGui::SetTooltip(
        "NAVSIM's driving score (docs/driving-score.md): the sweep scores every "
        "frame's plan (about 4 ms a frame); over one frame it has no history and no "
        "frame before (history and extended comfort look at the plan alone)");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(w * 0.3f);
  ImGui::SliderInt("##h", &horizon_s_, 1, 6, "at %d s");
  if (metric_ == 2) {
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-1);
    ImGui::SliderFloat("##weight", &collision_weight_, 0.0f, 1.0f, "%.2f m per %%");
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(
          "score = L2 + weight x collision rate: what one percent of collisions costs");
  }
}

void SweepPanel::draw_result(debug::Session& s, ViewState& v, HostLink& h, const Kept& k) {
  const eval::SweepResult& r = *k.result;
  std::vector<double> values, diffs;
  int best = -1, current = -1;
  const double base = metric(r.defaults);
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    values.push_back(metric(r.rows[i]));
    diffs.push_back(values.back() - base);
    if (std::isfinite(values[i]) &&
        (best < 0 || values[i] < values[static_cast<std::size_t>(best)]))
      best = static_cast<int>(i);
    if (r.points[i].settings == s.settings()) current = static_cast<int>(i);
  }
  double lo = INFINITY, hi = -INFINITY, spread = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) continue;
    lo = std::min(lo, values[i]);
    hi = std::max(hi, values[i]);
    spread = std::max(spread, std::abs(diffs[i]));
  }
  const int xk = key_index(k.x_key), yk = key_index(k.y_key);
  HeatmapSpec map;
  map.x_title = xk >= 0 ? kKeys[xk].title : k.x_key;
  map.y_title = yk >= 0 ? kKeys[yk].title : k.y_key;
  for (std::size_t ix = 0; ix < r.nx; ++ix) {
    const std::string& l = r.points[ix * r.ny].label;
    map.x_labels.push_back(l.substr(l.find('=') + 1, l.find(' ') - l.find('=') - 1));
  }
  for (std::size_t iy = 0; iy < r.ny; ++iy) {
    const std::string& l = r.points[iy].label;
    map.y_labels.push_back(l.substr(l.rfind('=') + 1));
  }
  map.outlined = current;
  map.starred = best;
  const bool pct = metric_ == 1;
  map.format = pct ? "%.1f" : "%.2f";
  map.narrow_format = pct ? "%.0f" : "%.1f";
  const float avail = ImGui::GetContentRegionAvail().x;
  const bool side = avail > 520 * ui_scale();
  const float each = side ? avail / 2 - ImGui::GetStyle().ItemSpacing.x : avail;
  // Side by side when the panel is wide, else one above the other; the footer line stays in view.
  const float line = ImGui::GetTextLineHeightWithSpacing();
  const float tall = ImGui::GetContentRegionAvail().y - 3.5f * line;
  const float height = std::max(60.0f * ui_scale(), std::min(each, side ? tall : tall / 2 - line));
  std::optional<std::pair<std::size_t, std::size_t>> hovered;
  std::optional<HeatmapClick> click;
  auto cell_tooltip = [&](std::size_t i) {
    const eval::EvalRow& row = r.rows[i];
    const auto hz = static_cast<std::size_t>(std::clamp(horizon_s_, 1, 6) - 1);
    ImGui::SetTooltip(
        "%s over %s (%d frames)\nL2@%ds %.2f m, collision@%ds %.2f %%\nmetric %.3f, "
        "defaults %.3f (%+.3f)\nclick: apply these settings; Shift+click: its worst "
        "frames in the failure finder",
        r.points[i].label.c_str(), k.scope.c_str(), row.frames, horizon_s_, row.l2[hz], horizon_s_,
        row.collision[hz], values[i], base, diffs[i]);
  };
  ImGui::BeginGroup();
  ImGui::PushItemWidth(each);
  map.values = values;
  map.height = height;
  map.colour = [&](double x) {
    return sequential(hi > lo ? static_cast<float>(1 - (x - lo) / (hi - lo)) : 1.0f);
  };
  ImGui::BeginChild("map", ImVec2(each, height + ImGui::GetTextLineHeight()), false);
  if (metric_ >= 3) {
    if (!(lo <= hi)) {
      ImGui::TextDisabled("no driving score: run the sweep again with this metric chosen");
    } else {
      ImGui::Text("1 - %s %.3f to %.3f, lower is better", metric_ == 3 ? "PDMS" : "EPDMS", lo, hi);
    }
  } else {
    ImGui::Text("%s@%ds%s %.2f to %.2f, lower is better",
                pct            ? "collision"
                : metric_ == 0 ? "L2"
                               : "score",
                horizon_s_,
                pct            ? " (%)"
                : metric_ == 0 ? " (m)"
                               : "",
                lo, hi);
  }
  click = draw_heatmap(map, &hovered);
  if (hovered) cell_tooltip(hovered->first * r.ny + hovered->second);
  ImGui::EndChild();
  ImGui::PopItemWidth();
  ImGui::EndGroup();
  if (side) ImGui::SameLine();
  HeatmapSpec diff = map;
  diff.values = diffs;
  diff.format = pct ? "%+.1f" : "%+.2f";
  diff.narrow_format = pct ? "%+.0f" : "%+.1f";
  diff.colour = [&](double d) {
    const float u = spread > 0 ? static_cast<float>(std::min(1.0, std::abs(d) / spread)) : 0;
    return lerp(palette::kBackground, d <= 0 ? palette::kEgo : palette::kCollision,
                0.25f + 0.75f * u);
  };
  ImGui::BeginChild("diffmap", ImVec2(each, height + ImGui::GetTextLineHeight()), false);
  ImGui::Text("minus the defaults' %.2f: green better", base);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("the model's defaults: %s",
                      describe_settings_short(s.default_settings()).c_str());
  if (auto c = draw_heatmap(diff, &hovered)) click = c;
  if (hovered) cell_tooltip(hovered->first * r.ny + hovered->second);
  ImGui::EndChild();

  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  // No clock in a snapshot: its picture must not depend on the machine's load.
  char took[32] = "";
  if (!v.deterministic) std::snprintf(took, sizeof took, " in %.1f s", r.seconds);
  ImGui::TextWrapped(
      "%zu cells over %s%s; best (dot) %s: %.2f; outlined: the current "
      "settings",
      r.rows.size(), k.scope.c_str(), took,
      best >= 0 ? r.points[static_cast<std::size_t>(best)].label.c_str() : "-",
      best >= 0 ? values[static_cast<std::size_t>(best)] : NAN);
  ImGui::PopStyleColor();
  ImGui::SameLine();
  if (ImGui::SmallButton("export CSV")) {
    const fs::path scene(v.scene_path.empty() ? "sweep" : v.scene_path);
    std::string name = scene.filename().string();
    if (const auto at = name.find(".gwscene.json"); at != std::string::npos) name.resize(at);
    const std::string path =
        (scene.parent_path() / (name + ".sweep-" + k.x_key + "-" + k.y_key + ".csv")).string();
    try {
      write_file_atomically(path, eval::csv_table(r.rows));
      h.status = "wrote the sweep's table (eval --grid's CSV) to " + path;
    } catch (const std::exception& e) {
      h.status = std::string("error: ") + e.what();
    }
  }
  if (click) {
    const std::size_t i = click->ix * r.ny + click->iy;
    if (click->shift) {
      std::vector<eval::FrameResult> frames;
      for (const auto& f : r.frames) {
        if (f.method == r.points[i].label) frames.push_back(f);
      }
      v.eval_results = EvalResults::of("sweep " + r.points[i].label, std::move(frames),
                                       scope_ == 2 ? std::string(folder_) : "");
      h.status = "the failure finder ranks the frames of " + r.points[i].label;
    } else {
      apply_settings(s, h, r.points[i].settings);
    }
  }
}

void SweepPanel::draw(debug::Session& s, ViewState& v, HostLink& h) {
  if (!initialised_) {
    initialised_ = true;
    std::snprintf(x_.values, sizeof x_.values, "%s", kKeys[0].values);
    y_.key = 1;
    std::snprintf(y_.values, sizeof y_.values, "%s", kKeys[1].values);
    horizon_s_ = debug::failure_horizon_seconds(s.horizon_steps(), s.scene().period);
    if (!v.sweep_grid.empty()) {  // --sweep "tau=4,6,8 K=1,2,4": set up and run at once
      std::stringstream in(v.sweep_grid);
      Axis* axes[] = {&x_, &y_};
      std::string part;
      for (Axis* a : axes) {
        if (!(in >> part)) break;
        const auto eq = part.find('=');
        a->key = std::max(0, key_index(part.substr(0, eq)));
        std::snprintf(a->values, sizeof a->values, "%s", part.substr(eq + 1).c_str());
      }
      scope_ = v.sweep_scope;
      metric_ = v.sweep_metric;
      start(s, h);
    }
  }
  draw_controls(s, h);
  if (run_) {
    if (v.deterministic) {  // a snapshot shows the finished sweep
      while (!run_->finished()) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    if (!run_->finished()) {
      const double left = run_->seconds_left();
      char text[64];
      std::snprintf(text, sizeof text, left >= 0 ? "%.0f %%, %.1f s left" : "%.0f %%",
                    100 * run_->progress(), left);
      ImGui::ProgressBar(static_cast<float>(run_->progress()), ImVec2(-1, 0), text);
      h.redraw_requested = true;
    } else {
      if (!run_->error().empty()) {
        error_ = run_->error();
        h.status = "error: sweep: " + error_;
      } else if (auto r = run_->result()) {
        running_.result = r;
        kept_[memory_key(v)] = running_;
        h.status = "sweep: " + std::to_string(r->rows.size()) + " cells";
        if (!v.deterministic) h.status += " in " + std::to_string(r->seconds).substr(0, 4) + " s";
        try {
          save_sweep(v.state_dir, v.scene_path, v.model_path, running_);
        } catch (const std::exception& e) {
          // First, and in the panel too: a status line cut at the window's edge must still say it.
          error_ = std::string("the sweep is not kept for the next session: ") + e.what();
          h.status = "error: " + error_ + " (" + h.status + ")";
        }
      }
      run_.reset();
    }
  }
  probe::value("sweep", run_ ? "running" : kept_.count(memory_key(v)) ? "done" : "none");
  if (!error_.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, to_imvec4(palette::kCollision));
    ImGui::TextWrapped("%s", error_.c_str());
    ImGui::PopStyleColor();
  }
  if (const std::string key = memory_key(v); !kept_.count(key) && looked_up_.insert(key).second) {
    try {
      if (auto k = load_sweep(v.state_dir, v.scene_path, v.model_path, s.default_settings())) {
        // The controls show what the kept sweep swept, ready to run again.
        for (auto [axis, name, values] :
             {std::tuple{&x_, k->x_key, k->x_values}, std::tuple{&y_, k->y_key, k->y_values}}) {
          std::string text;
          for (const std::string& value : values) text += (text.empty() ? "" : ",") + value;
          axis->key = std::max(0, key_index(name));
          std::snprintf(axis->values, sizeof axis->values, "%s", text.c_str());
        }
        kept_[key] = std::move(*k);
      }
    } catch (const std::exception& e) {
      h.status = std::string("error: ") + e.what();
    }
  }
  if (const auto it = kept_.find(memory_key(v)); it != kept_.end() && it->second.result) {
    draw_result(s, v, h, it->second);
  } else if (!run_) {
    ImGui::TextDisabled("Pick two settings and their values, then run the sweep.");
  }
}

}  // namespace gw::viewer
