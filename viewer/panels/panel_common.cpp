#include "panels/panel_common.hpp"

#include <algorithm>
#include <cstdio>
#include <exception>

namespace gw::viewer {

std::string numbered(const char* prefix, long long n) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s%lld", prefix, n);
  return buf;
}

std::string no_plan_message(const debug::Session& s) {
  switch (s.plan_source()) {
    case debug::PlanSource::Planner: {
      const std::string status = s.plan_status();
      const auto* q = s.external_planner();
      if (!q->fault().empty()) return "The planner failed: " + q->fault();
      return "Waiting for the planner" + (status.empty() ? std::string(".") : ": " + status);
    }
    case debug::PlanSource::Recorded:
      return "plan source: recorded; this frame has no recorded plan";
    case debug::PlanSource::Model:
      break;
  }
  return "No model loaded: File > Open model, drop a .safetensors file here, or pass --model "
         "FILE.";
}

int input_row(const debug::Session& s, std::int64_t id) {
  if (!s.has_plan()) return -1;
  const auto& ids = s.inputs().agent_ids;
  const auto it = std::find(ids.begin(), ids.end(), id);
  return it == ids.end() ? -1 : static_cast<int>(it - ids.begin());
}

void apply_settings(debug::Session& s, HostLink& h, const model::InferenceSettings& next) {
  try {
    s.set_settings(next);
  } catch (const std::exception& e) {
    h.status = std::string("parameters not applied: ") + e.what();
  }
}

}  // namespace gw::viewer
