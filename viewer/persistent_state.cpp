#include "persistent_state.hpp"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "gw/input_file.hpp"
#include "gw/json_input.hpp"
#include "gw/output_file.hpp"
#include "gw/settings/settings_io.hpp"

namespace gw::viewer {

using nlohmann::json;

std::string to_json(const ViewState& v, const std::string& model_path,
                    const model::InferenceSettings* s) {
  json j;
  j["view"] = {{"chase", v.camera.mode == Camera::Mode::Chase},
               {"pixels_per_metre", v.camera.pixels_per_metre},
               {"follow_ego", v.follow_ego},
               {"ego_up", v.ego_up},
               {"tau_circle", v.show_tau_circle},
               {"edges", v.show_edges},
               {"history", v.show_history},
               {"gt_future", v.show_gt_future},
               {"agent_modes", v.show_agent_modes},
               {"all_agent_modes", v.modes_of_all_agents},
               {"plans", v.show_plans},
               {"default_plan", v.show_default_plan},
               {"labels", v.show_labels},
               {"all_labels", v.all_labels},
               {"failure_metric", v.failure_metric},
               {"metrics_horizon", v.metrics_horizon},
               {"hidden_panels", v.hidden_panels},
               {"recent_files", v.recent_files}};
  const LayoutSplits& l = v.splits;
  j["layout"] = {{"scene", l.scene},
                 {"right", l.right},
                 {"top", l.top},
                 {"tracks", l.tracks},
                 {"bottom", {l.bottom[0], l.bottom[1], l.bottom[2]}}};
  j["model"] = model_path;
  if (s) {
    // Exclusions name one scene's tracks; the state keeps every other setting.
    model::InferenceSettings kept = *s;
    kept.excluded.clear();
    j["parameters"] = settings::to_json(kept);
  }
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

PersistentState from_json(const std::string& text) {
  PersistentState st;
  json j;
  try {
    j = parse_json_input(text, "state.json");
  } catch (const std::exception&) {
    st.readable = false;
    return st;
  }
  if (!j.is_object()) {
    st.readable = false;
    return st;
  }
  auto get = [](const json& o, const char* key, auto fallback) {
    if (!o.is_object() || !o.contains(key)) return fallback;
    const json& x = o[key];
    if constexpr (std::is_same_v<decltype(fallback), bool>) {
      return x.is_boolean() ? x.get<bool>() : fallback;
    } else if constexpr (std::is_same_v<decltype(fallback), std::string>) {
      return x.is_string() ? x.get<std::string>() : fallback;
    } else {
      return json_number_as<decltype(fallback)>(x).value_or(fallback);
    }
  };
  const json view = j.value("view", json::object());
  ViewState& v = st.view;
  v.camera.mode = get(view, "chase", false) ? Camera::Mode::Chase : Camera::Mode::Bev;
  const float ppm = get(view, "pixels_per_metre", v.camera.pixels_per_metre);
  if (ppm >= 0.5f && ppm <= 80.0f) v.camera.pixels_per_metre = ppm;
  v.follow_ego = get(view, "follow_ego", v.follow_ego);
  v.ego_up = get(view, "ego_up", v.ego_up);
  v.show_tau_circle = get(view, "tau_circle", v.show_tau_circle);
  v.show_edges = get(view, "edges", v.show_edges);
  v.show_history = get(view, "history", v.show_history);
  v.show_gt_future = get(view, "gt_future", v.show_gt_future);
  v.show_agent_modes = get(view, "agent_modes", v.show_agent_modes);
  v.modes_of_all_agents = get(view, "all_agent_modes", v.modes_of_all_agents);
  v.show_plans = get(view, "plans", v.show_plans);
  v.show_default_plan = get(view, "default_plan", v.show_default_plan);
  v.show_labels = get(view, "labels", v.show_labels);
  v.all_labels = get(view, "all_labels", v.all_labels);
  const int fm = get(view, "failure_metric", 0);
  if (fm >= 0 && fm <= 5) v.failure_metric = fm;
  const int mh = get(view, "metrics_horizon", v.metrics_horizon);
  if (mh >= 0 && mh <= 5) v.metrics_horizon = mh;
  if (view.contains("recent_files") && view["recent_files"].is_array()) {
    for (const json& f : view["recent_files"]) {
      if (f.is_string() && v.recent_files.size() < ViewState::kRecentFiles)
        v.recent_files.push_back(f.get<std::string>());
    }
  }
  if (view.contains("hidden_panels") && view["hidden_panels"].is_array()) {
    for (const json& id : view["hidden_panels"]) {
      if (id.is_string()) v.hidden_panels.insert(id.get<std::string>());
    }
  }
  // A border outside (0, 1) is ignored: the default is used for it.
  const json layout = j.value("layout", json::object());
  auto fraction = [&](const json& o, const char* key) {
    const float f = get(o, key, 0.0f);
    return f > 0 && f < 1 ? f : 0.0f;
  };
  if (layout.is_object()) {
    v.splits.scene = fraction(layout, "scene");
    v.splits.right = fraction(layout, "right");
    v.splits.top = fraction(layout, "top");
    v.splits.tracks = fraction(layout, "tracks");
    if (layout.contains("bottom") && layout["bottom"].is_array() && layout["bottom"].size() == 3) {
      for (int i = 0; i < 3; ++i) {
        const json& b = layout["bottom"][static_cast<std::size_t>(i)];
        const float f = json_number_as<float>(b).value_or(0.0f);
        v.splits.bottom[i] = f > 0 && f < 1 ? f : 0.0f;
      }
    }
  }
  st.model_path = get(j, "model", std::string());
  if (j.contains("parameters") && j["parameters"].is_object()) {
    st.parameters = j["parameters"];
  }
  return st;
}

std::optional<model::InferenceSettings> PersistentState::settings(
    const model::InferenceSettings& defaults) const {
  if (!parameters.is_object()) return std::nullopt;
  model::InferenceSettings s = settings::from_json_lenient(parameters, defaults);
  s.excluded = defaults.excluded;
  return s;
}

bool save_persistent_state(const std::string& path, const std::string& json_text) {
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
  try {
    write_file_atomically(path, json_text);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

std::optional<std::string> read_persistent_state(const std::string& path) {
  try {
    return std::string(FileBytes::read(path, kMaxJsonFileBytes)->text());
  } catch (const std::exception&) {
    return std::nullopt;  // missing, or not a file the window should read
  }
}

}  // namespace gw::viewer
