#include "gw/eval/closed_loop_unit.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "gw/json_input.hpp"
#include "gw/load_error.hpp"

namespace gw::eval {

namespace {

using json = nlohmann::json;

json optional_number(const std::optional<double>& v) {
  return v ? json(*v) : json();
}

// A score in [0, 1], or null.
std::optional<double> score_field(const json& o, const char* key, const std::string& path,
                                  const std::string& where) {
  const auto it = o.find(key);
  if (it == o.end() || it->is_null()) return std::nullopt;
  if (!it->is_number()) throw LoadError(path, where + key, "expected a number or null");
  const double v = it->get<double>();
  if (!(v >= 0 && v <= 1)) throw LoadError(path, where + key, "expected a score in [0, 1]");
  return v;
}

double finite_field(const json& o, const char* key, const std::string& path,
                    const std::string& where, bool non_negative) {
  const auto it = o.find(key);
  if (it == o.end() || !it->is_number()) throw LoadError(path, where + key, "expected a number");
  const double v = it->get<double>();
  if (!std::isfinite(v) || (non_negative && v < 0))
    throw LoadError(path, where + key,
                    non_negative ? "expected a finite number >= 0" : "expected a finite number");
  return v;
}

std::string string_field(const json& o, const char* key, const std::string& path,
                         const std::string& where) {
  const auto it = o.find(key);
  if (it == o.end() || !it->is_string()) throw LoadError(path, where + key, "expected a string");
  return it->get<std::string>();
}

}  // namespace

ClosedLoopUnitRecord unit_record(const std::string& method, const std::string& scene,
                                 const closedloop::ClosedLoopRun& run,
                                 const closedloop::ClosedLoopScore& score) {
  ClosedLoopUnitRecord r;
  r.method = method;
  r.scene = scene;
  r.cls = score.cls;
  for (int k = 0; k < closedloop::kClMetrics; ++k)
    r.metrics[static_cast<std::size_t>(k)] = score.metrics[static_cast<std::size_t>(k)].value;
  r.divergence_mean = score.divergence_mean;
  r.divergence_max = score.divergence_max;
  for (std::size_t i = 0; i < run.steps.size(); ++i) {
    const auto& e = run.steps[i].ego;
    ClosedLoopStepRow s{run.steps[i].time,   e.x, e.y, e.heading, std::hypot(e.vx, e.vy),
                        score.divergence[i], ""};
    for (const auto& inf : score.infractions) {
      if (static_cast<std::size_t>(inf.step) != i) continue;
      if (!s.infractions.empty()) s.infractions += "; ";
      s.infractions += inf.what;
    }
    r.steps.push_back(std::move(s));
  }
  return r;
}

std::string closed_loop_unit_json(const ClosedLoopUnitRecord& r) {
  json j;
  j["method"] = r.method;
  j["scene"] = r.scene;
  j["cls"] = optional_number(r.cls);
  json m;
  for (int k = 0; k < closedloop::kClMetrics; ++k)
    m[std::string(closedloop::column_name(static_cast<closedloop::ClMetric>(k)))] =
        optional_number(r.metrics[static_cast<std::size_t>(k)]);
  j["metrics"] = m;
  j["divergence_m"] = r.divergence_mean;
  j["divergence_max_m"] = r.divergence_max;
  json steps = json::array();
  for (const ClosedLoopStepRow& s : r.steps)
    steps.push_back({s.time, s.x, s.y, s.heading, s.speed, s.divergence, s.infractions});
  j["steps"] = steps;
  return j.dump() + "\n";
}

ClosedLoopUnitRecord parse_closed_loop_unit(std::string_view text, const std::string& path) {
  const json j = parse_json_input(text, path, "");
  if (!j.is_object()) throw LoadError(path, "", "expected a JSON object");
  ClosedLoopUnitRecord r;
  r.method = string_field(j, "method", path, "");
  r.scene = string_field(j, "scene", path, "");
  r.cls = score_field(j, "cls", path, "");
  const auto m = j.find("metrics");
  if (m == j.end() || !m->is_object()) throw LoadError(path, "metrics", "expected an object");
  for (int k = 0; k < closedloop::kClMetrics; ++k) {
    const std::string name(closedloop::column_name(static_cast<closedloop::ClMetric>(k)));
    r.metrics[static_cast<std::size_t>(k)] = score_field(*m, name.c_str(), path, "metrics.");
  }
  r.divergence_mean = finite_field(j, "divergence_m", path, "", true);
  r.divergence_max = finite_field(j, "divergence_max_m", path, "", true);
  const auto steps = j.find("steps");
  if (steps == j.end() || !steps->is_array() || steps->empty())
    throw LoadError(path, "steps", "expected a non-empty array");
  if (steps->size() > 1000000) throw LoadError(path, "steps", "more than 1,000,000 steps");
  for (std::size_t i = 0; i < steps->size(); ++i) {
    const json& s = (*steps)[i];
    const std::string where = "steps[" + std::to_string(i) + "]";
    if (!s.is_array() || s.size() != 7 || !s[6].is_string())
      throw LoadError(path, where, "expected [time, x, y, heading, speed, divergence, text]");
    ClosedLoopStepRow row;
    double* fields[] = {&row.time, &row.x, &row.y, &row.heading, &row.speed, &row.divergence};
    for (std::size_t c = 0; c < 6; ++c) {
      if (!s[c].is_number() || !std::isfinite(s[c].get<double>()))
        throw LoadError(path, where + "[" + std::to_string(c) + "]", "expected a finite number");
      *fields[c] = s[c].get<double>();
    }
    if (row.speed < 0 || row.divergence < 0)
      throw LoadError(path, where, "a negative speed or divergence");
    row.infractions = s[6].get<std::string>();
    r.steps.push_back(std::move(row));
  }
  return r;
}

}  // namespace gw::eval
