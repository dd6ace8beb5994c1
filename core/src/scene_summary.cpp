#include "gw/scene_summary.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

namespace gw {

namespace {

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

std::string summarize_scene(const Scene& s) {
  std::ostringstream out;
  out << "scene      " << s.name << "\n";
  if (!s.description.empty()) out << "about      " << s.description << "\n";
  if (!s.source.empty()) out << "source     " << s.source << "\n";
  const double duration = s.frames.back().timestamp - s.frames.front().timestamp + s.period;
  out << "frames     " << s.frames.size() << " at " << fixed(s.period, 3) << " s ("
      << fixed(1.0 / s.period, 1) << " Hz), " << fixed(duration, 1) << " s\n";
  out << "future     " << s.future_steps << " steps (" << fixed(s.future_steps * s.period, 1)
      << " s)";
  std::size_t complete = 0;
  for (const auto& f : s.frames) {
    if (f.ego.future.size() == static_cast<std::size_t>(s.future_steps)) ++complete;
  }
  out << ", complete ego future in " << complete << " of " << s.frames.size() << " frames\n";

  // Distinct tracks per class over the whole scene, and the busiest frame.
  std::array<std::set<std::int64_t>, kAgentClassCount> tracks;
  std::size_t max_agents = 0;
  double ego_distance = 0;
  for (std::size_t i = 0; i < s.frames.size(); ++i) {
    const auto& f = s.frames[i];
    max_agents = std::max(max_agents, f.agents.size());
    for (const auto& a : f.agents) tracks[static_cast<int>(a.cls)].insert(a.id);
    if (i > 0) {
      const auto& p = s.frames[i - 1].ego.pose;
      ego_distance += std::hypot(f.ego.pose.x - p.x, f.ego.pose.y - p.y);
    }
  }
  std::size_t total = 0;
  for (const auto& t : tracks) total += t.size();
  out << "agents     " << total << " tracks, up to " << max_agents << " in one frame:";
  for (int c = 0; c < kAgentClassCount; ++c) {
    if (!tracks[c].empty())
      out << " " << to_string(static_cast<AgentClass>(c)) << " " << tracks[c].size();
  }
  out << "\n";
  std::size_t agent_states = 0, scored = 0, low = 0;
  double lowest = 1, highest = 0;
  for (const auto& f : s.frames) {
    for (const auto& a : f.agents) {
      ++agent_states;
      if (!a.score) continue;
      ++scored;
      low += *a.score < 0.5;
      lowest = std::min(lowest, *a.score);
      highest = std::max(highest, *a.score);
    }
  }
  if (scored > 0) {
    out << "scores     " << scored << " of " << agent_states
        << " agent states are detections with a score (" << fixed(lowest, 2) << " to "
        << fixed(highest, 2) << "), " << low << " below 0.5\n";
  }
  out << "ego        drives " << fixed(ego_distance, 1) << " m, size "
      << fixed(s.ego_size.length, 2) << " x " << fixed(s.ego_size.width, 2) << " m\n";
  std::map<std::string_view, int> commands;
  for (const auto& f : s.frames) ++commands[to_string(f.command)];
  out << "commands  ";
  for (const auto& [name, n] : commands) out << " " << name << " " << n;
  out << "\n";

  std::array<int, kMapElementTypeCount> map_counts{};
  for (const auto& m : s.map) ++map_counts[static_cast<int>(m.type)];
  out << "map        " << s.map.size() << " elements:";
  for (int t = 0; t < kMapElementTypeCount; ++t) {
    if (map_counts[t])
      out << " " << to_string(static_cast<MapElementType>(t)) << " " << map_counts[t];
  }
  out << "\n";
  out << "road       ";
  if (s.drivable_area.empty() && s.lanes.empty()) {
    out << "no drivable area and no lanes (the driving score says n/a where it needs them)\n";
  } else {
    std::array<int, 3> areas{};
    for (const auto& a : s.drivable_area) ++areas[static_cast<int>(a.kind)];
    out << s.drivable_area.size() << " drivable areas:";
    for (int k = 0; k < 3; ++k) {
      if (areas[k]) out << " " << to_string(static_cast<AreaKind>(k)) << " " << areas[k];
    }
    int in_intersection = 0, limited = 0;
    for (const Lane& l : s.lanes) {
      in_intersection += l.intersection;
      limited += l.speed_limit.has_value();
    }
    out << "; " << s.lanes.size() << " lanes (" << in_intersection << " in intersections, "
        << limited << " with a speed limit); route " << s.route.size() << " lanes\n";
  }
  std::set<std::int64_t> lights;
  std::array<int, kSignalStateCount> states{};
  for (const auto& f : s.frames) {
    for (const Signal& sig : f.signals) {
      lights.insert(sig.map_id);
      ++states[static_cast<int>(sig.state)];
    }
  }
  if (!lights.empty()) {
    out << "signals    " << lights.size() << " traffic lights; states over the frames:";
    for (int k = 0; k < kSignalStateCount; ++k) {
      if (states[k]) out << " " << to_string(static_cast<SignalState>(k)) << " " << states[k];
    }
    out << "\n";
  }

  if (!s.tensors) {
    out << "tensors    none (states only)\n";
  } else {
    std::map<std::string, std::pair<int, std::string>> kinds;  // kind -> frames, example shape
    for (const auto& t : s.tensors->tensors()) {
      std::string kind = t.name;
      if (kind.rfind("frames.", 0) == 0) {
        const auto dot = kind.find('.', 7);
        kind = kind.substr(dot + 1);
      }
      auto& k = kinds[kind];
      ++k.first;
      if (k.second.empty()) k.second = std::string(dtype_name(t.dtype)) + " " + t.shape_string();
    }
    out << "tensors    " << s.tensors->tensors().size() << " in " << s.tensors->path() << "\n";
    for (const auto& [kind, info] : kinds) {
      out << "           " << kind << ": " << info.first << " frames, e.g. " << info.second << "\n";
    }
  }
  return out.str();
}

}  // namespace gw
