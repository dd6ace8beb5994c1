#include "gw/model/model_inputs.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <tuple>
#include <unordered_map>

namespace gw::model {

namespace {

std::array<double, kStateDim> to_ego(const Pose& ego, const Pose& p, double vx, double vy) {
  const double c = std::cos(ego.yaw), s = std::sin(ego.yaw);
  const double dx = p.x - ego.x, dy = p.y - ego.y;
  const double rel = p.yaw - ego.yaw;
  return {c * dx + s * dy,
          -s * dx + c * dy,
          std::cos(rel),
          std::sin(rel),
          c * vx + s * vy,
          -s * vx + c * vy,
          1.0};
}

// n points equally spaced in arc length (the reference's resample_polyline).
std::vector<Point2> resample(const std::vector<Point2>& pts, int n) {
  std::vector<double> seg(pts.size() - 1), cum(pts.size(), 0.0);
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    seg[i] = std::hypot(pts[i + 1].x - pts[i].x, pts[i + 1].y - pts[i].y);
    cum[i + 1] = cum[i] + seg[i];
  }
  const double total = cum.back();
  std::vector<Point2> out(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double target = n > 1 ? total * i / (n - 1) : 0.0;
    long j = static_cast<long>(std::upper_bound(cum.begin(), cum.end(), target) - cum.begin()) - 1;
    j = std::clamp(j, 0L, static_cast<long>(seg.size()) - 1);
    const auto ju = static_cast<std::size_t>(j);
    const double u = seg[ju] > 0 ? (target - cum[ju]) / seg[ju] : 0.0;
    out[static_cast<std::size_t>(i)] = {pts[ju].x + u * (pts[ju + 1].x - pts[ju].x),
                                        pts[ju].y + u * (pts[ju + 1].y - pts[ju].y)};
  }
  return out;
}

}  // namespace

ModelInputs build_model_inputs(const Scene& scene, std::size_t k, const Architecture& arch) {
  const Frame& frame = scene.frames.at(k);
  const Pose& ego = frame.ego.pose;
  const int L = arch.L;
  const int N = static_cast<int>(frame.agents.size());
  ModelInputs in;
  in.agent_hist = nn::Mat::Zero(N, L * kStateDim);
  in.ego_hist = nn::Mat::Zero(L, kStateDim);
  for (int l = 0; l < L; ++l) {
    const long kk = static_cast<long>(k) - (L - 1 - l);
    if (kk < 0) continue;
    const Frame& past = scene.frames[static_cast<std::size_t>(kk)];
    const auto e = to_ego(ego, past.ego.pose, past.ego.vx, past.ego.vy);
    for (int c = 0; c < kStateDim; ++c)
      in.ego_hist(l, c) = static_cast<float>(e[static_cast<std::size_t>(c)]);
    // By id through a hash map: a linear find per agent made a 10,000-agent frame quadratic.
    std::unordered_map<std::int64_t, const AgentState*> past_by_id;
    past_by_id.reserve(past.agents.size());
    for (const AgentState& a : past.agents) past_by_id.emplace(a.id, &a);
    for (int i = 0; i < N; ++i) {
      const auto found = past_by_id.find(frame.agents[static_cast<std::size_t>(i)].id);
      if (found == past_by_id.end()) continue;
      const AgentState* p = found->second;
      const auto s = to_ego(ego, p->pose, p->vx, p->vy);
      for (int c = 0; c < kStateDim; ++c) {
        in.agent_hist(i, l * kStateDim + c) = static_cast<float>(s[static_cast<std::size_t>(c)]);
      }
    }
  }
  in.agent_size.resize(N, 2);
  for (int i = 0; i < N; ++i) {
    const AgentState& a = frame.agents[static_cast<std::size_t>(i)];
    in.agent_ids.push_back(a.id);
    in.agent_class.push_back(static_cast<int>(a.cls));
    in.agent_score.push_back(static_cast<float>(a.score.value_or(1.0)));
    in.agent_size(i, 0) = static_cast<float>(a.size.length);
    in.agent_size(i, 1) = static_cast<float>(a.size.width);
  }
  in.command = static_cast<int>(frame.command);

  const double c = std::cos(ego.yaw), s = std::sin(ego.yaw);
  struct Kept {
    double distance;
    std::int64_t id;
    int type;
    std::vector<Point2> local;
  };
  std::vector<Kept> kept;
  for (const MapElement& m : scene.map) {
    std::vector<Point2> pts = m.points;
    if (m.type == MapElementType::Crosswalk) pts.push_back(pts.front());
    Kept e{1e300, m.id, static_cast<int>(m.type), {}};
    for (const Point2& p : pts) {
      const Point2 q{c * (p.x - ego.x) + s * (p.y - ego.y), -s * (p.x - ego.x) + c * (p.y - ego.y)};
      e.distance = std::min(e.distance, std::hypot(q.x, q.y));
      e.local.push_back(q);
    }
    if (e.distance <= kMapRange) kept.push_back(std::move(e));
  }
  std::sort(kept.begin(), kept.end(), [](const Kept& a, const Kept& b) {
    return std::tie(a.distance, a.id) < std::tie(b.distance, b.id);
  });
  if (kept.size() > static_cast<std::size_t>(kMaxMapElements)) kept.resize(kMaxMapElements);
  const int P = static_cast<int>(kept.size());
  in.map_pts.resize(P, arch.map_points * 2);
  for (int p = 0; p < P; ++p) {
    const auto pts = resample(kept[static_cast<std::size_t>(p)].local, arch.map_points);
    for (int j = 0; j < arch.map_points; ++j) {
      in.map_pts(p, 2 * j) = static_cast<float>(pts[static_cast<std::size_t>(j)].x);
      in.map_pts(p, 2 * j + 1) = static_cast<float>(pts[static_cast<std::size_t>(j)].y);
    }
    in.map_type.push_back(kept[static_cast<std::size_t>(p)].type);
    in.map_ids.push_back(kept[static_cast<std::size_t>(p)].id);
    const Signal* sig = frame.find_signal(kept[static_cast<std::size_t>(p)].id);
    in.map_signal.push_back(sig ? 1 + static_cast<int>(sig->state) : 0);
  }
  return in;
}

}  // namespace gw::model
