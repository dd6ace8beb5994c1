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

int input_row(const debug::Session& s, std::int64_t id) {
  if (!s.has_model()) return -1;
  const auto& ids = s.planner().inputs().agent_ids;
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
