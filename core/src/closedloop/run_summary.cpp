#include "gw/closedloop/run_summary.hpp"

#include <nlohmann/json.hpp>

#include "gw/closedloop/closed_loop_score.hpp"

namespace gw::closedloop {

namespace {

std::optional<double> number(const nlohmann::json& j) {
  return j.is_number() ? std::optional<double>(j.get<double>()) : std::nullopt;
}

// A string member, "" when missing or of another type (a hand-edited file must not throw here).
std::string text(const nlohmann::json& o, const char* key) {
  const auto it = o.find(key);
  return it != o.end() && it->is_string() ? it->get<std::string>() : std::string();
}

}  // namespace

std::optional<RunSummary> run_summary(const Scene& scene) {
  if (scene.provenance.empty()) return std::nullopt;
  const nlohmann::json p = nlohmann::json::parse(scene.provenance, nullptr, false);
  if (p.is_discarded() || !p.is_object() || !p.contains("closed_loop")) return std::nullopt;
  const nlohmann::json& c = p["closed_loop"];
  if (!c.is_object()) return std::nullopt;
  RunSummary r;
  r.source_scene = text(c, "source_scene");
  r.planner = text(c, "planner");
  r.mode = text(c, "mode");
  r.error = text(c, "error");
  if (c.contains("start_frame") && c["start_frame"].is_number_unsigned())
    r.start_frame = c["start_frame"].get<std::size_t>();
  if (c.contains("scores") && c["scores"].is_object()) {
    const nlohmann::json& sc = c["scores"];
    const auto get = [&sc](const std::string& k) {
      return sc.contains(k) ? number(sc[k]) : std::nullopt;
    };
    r.cls = get("cls");
    r.divergence_m = get("divergence_m").value_or(0);
    r.divergence_max_m = get("divergence_max_m").value_or(0);
    // In the metrics' own order (the table reads them so).
    for (int k = 0; k < kClMetrics; ++k) {
      const std::string name(column_name(static_cast<ClMetric>(k)));
      if (sc.contains(name)) r.scores.emplace_back(name, get(name));
    }
  }
  if (c.contains("infractions") && c["infractions"].is_array()) {
    for (const auto& e : c["infractions"]) {
      if (!e.is_object()) continue;
      RunSummary::Event ev;
      if (e.contains("frame") && e["frame"].is_number_unsigned())
        ev.frame = e["frame"].get<std::size_t>();
      if (e.contains("step") && e["step"].is_number_integer()) ev.step = e["step"].get<int>();
      ev.metric = text(e, "metric");
      ev.what = text(e, "what");
      r.infractions.push_back(std::move(ev));
    }
  }
  if (c.contains("logged_ego") && c["logged_ego"].is_array()) {
    for (const auto& q : c["logged_ego"]) {
      if (q.is_array() && q.size() == 3 && q[0].is_number() && q[1].is_number() && q[2].is_number())
        r.logged_ego.push_back({q[0].get<double>(), q[1].get<double>(), q[2].get<double>()});
    }
  }
  return r;
}

}  // namespace gw::closedloop
