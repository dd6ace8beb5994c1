#include "render/scene_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "gw/debug/driving_score_view.hpp"
#include "gw/score/ego_box.hpp"
#include "gw/sim/vehicle.hpp"
#include "render/polygon_fill.hpp"
#include "run_summary_cache.hpp"

namespace gw::viewer {

namespace {

using V2 = Eigen::Vector2f;

// Layers on the ground, drawn in this order (z only matters in the chase view).
constexpr float kMapZ = 0.01f, kTrailZ = 0.03f, kEdgeZ = 0.05f, kModeZ = 0.07f, kPlanZ = 0.09f,
                kOverlayZ = 0.12f;

V2 v2(const Pose& p) {
  return V2(static_cast<float>(p.x), static_cast<float>(p.y));
}
V2 v2(const Point2& p) {
  return V2(static_cast<float>(p.x), static_cast<float>(p.y));
}

V2 ego_to_world(const Pose& ego, float x, float y) {
  const float c = std::cos(static_cast<float>(ego.yaw)), s = std::sin(static_cast<float>(ego.yaw));
  return V2(static_cast<float>(ego.x) + c * x - s * y, static_cast<float>(ego.y) + s * x + c * y);
}

bool is_small_agent(AgentClass c) {
  return c == AgentClass::Pedestrian || c == AgentClass::TrafficCone;
}

}  // namespace

debug::AgentFrameRole agent_role(const debug::Session& s, std::int64_t id) {
  const Frame& f = s.current_frame();
  for (std::size_t i = 0; i < f.agents.size(); ++i) {
    if (f.agents[i].id == id) return s.agent_roles()[i];
  }
  return debug::AgentFrameRole::Absent;
}

std::optional<Rgba> role_colour(debug::AgentFrameRole role, const AgentState& agent,
                                const model::InferenceSettings& settings) {
  using debug::AgentFrameRole;
  if (role == AgentFrameRole::Neighbour) return palette::kSelected;
  if (role == AgentFrameRole::Trimmed) return palette::kCandidate;
  if (debug::drawn_as_excluded(role, agent, settings)) return palette::kExcluded;
  return std::nullopt;
}

const metrics::PlanCollision* shown_collision(const debug::Session& s, const ViewState& v) {
  const auto& all = s.plan_collisions();
  if (v.collision_row >= 0 && v.collision_row < static_cast<int>(all.size())) {
    return &all[static_cast<std::size_t>(v.collision_row)];
  }
  for (const auto& c : all) {
    if (c.counted) return &c;
  }
  return nullptr;
}

std::vector<float> edge_weights(const debug::Session& s, const ViewState& v) {
  const auto& tr = s.trace();
  const int heads = s.heads();
  // A source without attention still has its neighbours: equal weights.
  if (heads == 0) return std::vector<float>(tr.selection.index.size(), 1.0f);
  const int q_count = static_cast<int>(tr.ecig_attn.rows()) / heads;
  const int K = static_cast<int>(tr.ecig_attn.cols());
  std::vector<float> w(static_cast<std::size_t>(K), 0.0f);
  int terms = 0;
  for (int h = 0; h < heads; ++h) {
    if (v.attention_head >= 0 && h != v.attention_head) continue;
    for (int q = 0; q < q_count; ++q) {
      if (v.attention_query >= 0 && q != v.attention_query) continue;
      for (int j = 0; j < K; ++j)
        w[static_cast<std::size_t>(j)] += tr.ecig_attn(h * q_count + q, j);
      ++terms;
    }
  }
  for (float& x : w) x /= std::max(terms, 1);
  return w;
}

void SceneRenderer::add_map(const Scene& scene) {
  for (const MapElement& m : scene.map) {
    std::vector<V2> pts;
    for (const Point2& p : m.points) pts.push_back(v2(p));
    switch (m.type) {
      case MapElementType::LaneCenterline:
        ground_.dashed(pts, 0.12f, 1.0f, 1.5f, palette::kLaneCentre, kMapZ);
        break;
      case MapElementType::LaneDivider:
        ground_.dashed(pts, 0.15f, 3.0f, 4.0f, palette::kDivider, kMapZ);
        break;
      case MapElementType::RoadBoundary:
        ground_.polyline(pts, 0.25f, palette::kBoundary, kMapZ);
        break;
      case MapElementType::Crosswalk:
        ground_.convex_polygon(pts, palette::kCrosswalk.with_alpha(0.18f), kMapZ);
        ground_.polyline(pts, 0.15f, palette::kCrosswalk, kMapZ, true);
        break;
      case MapElementType::StopLine:
        ground_.polyline(pts, 0.4f, palette::kStopLine, kMapZ);
        break;
    }
  }
}

void SceneRenderer::add_road(const std::shared_ptr<const Scene>& shared) {
  const Scene& scene = *shared;
  if (road_scene_ != shared) {
    road_scene_ = shared;
    area_triangles_.clear();
    for (const DrivableArea& a : scene.drivable_area) {
      std::vector<V2> ring;
      for (const Point2& p : a.polygon) ring.push_back(v2(p));
      const auto t = fill_triangles(std::move(ring));
      area_triangles_.insert(area_triangles_.end(), t.begin(), t.end());
    }
  }
  const float z = kMapZ * 0.5f;
  for (std::size_t i = 0; i + 2 < area_triangles_.size(); i += 3) {
    const auto at = [&](std::size_t j) {
      return Eigen::Vector3f(area_triangles_[j].x(), area_triangles_[j].y(), z);
    };
    const V2 lo =
        area_triangles_[i].cwiseMin(area_triangles_[i + 1]).cwiseMin(area_triangles_[i + 2]);
    const V2 hi =
        area_triangles_[i].cwiseMax(area_triangles_[i + 1]).cwiseMax(area_triangles_[i + 2]);
    if (hi.x() < view_lo_.x() || lo.x() > view_hi_.x() || hi.y() < view_lo_.y() ||
        lo.y() > view_hi_.y())
      continue;  // out of view
    ground_.triangle(at(i), at(i + 1), at(i + 2), palette::kRoadSurface);
  }
  for (std::int64_t id : scene.route) {
    const Lane* lane = scene.find_lane(id);
    if (!lane) continue;
    std::vector<V2> pts;
    for (const Point2& p : lane->centerline) pts.push_back(v2(p));
    ground_.polyline(pts, 2.6f, palette::kRoute, kMapZ);
  }
}

void SceneRenderer::add_driving_score(const debug::Session& s, const ViewState& v,
                                      std::vector<SceneLabel>& labels) {
  const debug::DrivingScoreView* d = v.driving_score.get();
  if (!d || d->scene() != &s.scene() || d->frame() != s.frame() || !d->shown() || !d->scorer())
    return;
  const score::PlanScore& p = *d->shown();
  const score::FrameScorer& scorer = *d->scorer();
  if (v.show_tracked && !p.simulated.empty()) {
    std::vector<V2> pts;
    for (const sim::EgoSimState& st : p.simulated)
      pts.push_back(V2(static_cast<float>(st.x), static_cast<float>(st.y)));
    overlay_.polyline(pts, 0.14f, palette::kTracked, kPlanZ + 0.005f);
  }
  if (v.score_focus < 0) return;
  const auto focus = static_cast<score::SubScore>(v.score_focus);
  const score::ProposalMetrics& m = p.metrics;
  const auto quad_outline = [&](const map::Quad& q, float width, const Rgba& col) {
    std::vector<V2> pts;
    for (const Point2& c : q) pts.push_back(v2(c));
    overlay_.polyline(pts, width, col, kOverlayZ + 0.02f, true);
  };
  // Progress and lane keeping are about the route's centerline: the stretch the plan covered.
  if ((focus == score::SubScore::EP || focus == score::SubScore::LK) && p.simulated.size() > 1) {
    const map::Path& line = scorer.pdm_closed().centerline;
    if (!line.empty()) {
      const auto box0 = score::ego_box(p.simulated.front(), scorer.vehicle());
      const auto box1 = score::ego_box(p.simulated.back(), scorer.vehicle());
      const double a = line.project(box0.centre), b = line.project(box1.centre);
      std::vector<V2> pts;
      for (double t = a; t <= b; t += 0.5) pts.push_back(v2(line.at(t)));
      pts.push_back(v2(line.at(b)));
      overlay_.polyline(pts, 0.5f, palette::kScoreFailure.with_alpha(0.8f), kOverlayZ);
    }
  }
  const int step = v.score_focus_step;
  if (step < 0 || step >= static_cast<int>(p.simulated.size())) return;
  const sim::EgoSimState& st = p.simulated[static_cast<std::size_t>(step)];
  const score::EgoBox box = score::ego_box(st, scorer.vehicle());
  quad_outline(box.corners, 0.25f, palette::kScoreFailure);
  const score::Observation* obs = &scorer.observation();
  const auto track_box = [&](int t, int track) -> const score::TrackBox* {
    if (t < 0 || t >= obs->steps()) return nullptr;
    for (const score::TrackBox& b : obs->at(t)) {
      if (b.track == track) return &b;
    }
    return nullptr;
  };
  std::string label = std::string(score::column_name(focus)) + " at " + std::to_string(step / 10) +
                      "." + std::to_string(step % 10) + " s";
  if (focus == score::SubScore::DAC && m.off_road) {
    overlay_.disc(v2(box.corners[static_cast<std::size_t>(m.off_road->corner)]), 0.45f,
                  palette::kScoreFailure, kOverlayZ + 0.03f);
  } else if (focus == score::SubScore::TTC && m.ttc_event) {
    const double speed = std::hypot(st.vx, st.vy), ahead = m.ttc_event->look_ahead_s;
    map::Quad moved = box.corners;
    for (Point2& c : moved) {
      c.x += std::cos(st.heading) * speed * ahead;
      c.y += std::sin(st.heading) * speed * ahead;
    }
    quad_outline(moved, 0.12f, palette::kScoreFailure.with_alpha(0.8f));
    const int at = step + static_cast<int>(std::lround(ahead / score::kScoreDt));
    if (const auto* b = track_box(at, m.ttc_event->track))
      quad_outline(b->corners, 0.2f, palette::kCollision);
  } else if (focus == score::SubScore::NC && m.collision) {
    if (const auto* b = track_box(step, m.collision->track))
      quad_outline(b->corners, 0.25f, palette::kCollision);
  }
  labels.push_back(
      {Eigen::Vector3f(static_cast<float>(box.centre.x), static_cast<float>(box.centre.y), 2.0f),
       label, palette::kScoreFailure, label_priority::kCollision});
}

void SceneRenderer::add_logged_ego(const debug::Session& s, std::vector<SceneLabel>& labels) {
  const closedloop::RunSummary* run = cached_run_summary(s.scene());
  if (!run || s.frame() >= run->logged_ego.size()) return;
  const Pose& log = run->logged_ego[s.frame()];
  const Pose& ego = s.current_frame().ego.pose;
  const sim::VehicleParameters vehicle = sim::VehicleParameters::of_size(s.scene().ego_size);
  sim::EgoSimState rear;
  rear.x = log.x;
  rear.y = log.y;
  rear.heading = log.yaw;
  const score::EgoBox box = score::ego_box(rear, vehicle);
  std::vector<V2> ring;
  for (const Point2& c : box.corners) ring.push_back(v2(c));
  overlay_.polyline(ring, 0.12f, palette::kGroundTruth.with_alpha(0.9f), kOverlayZ, true);
  overlay_.polyline({V2(static_cast<float>(ego.x), static_cast<float>(ego.y)),
                     V2(static_cast<float>(log.x), static_cast<float>(log.y))},
                    0.08f, palette::kScoreFailure.with_alpha(0.8f), kOverlayZ);
  char text[48];
  std::snprintf(text, sizeof text, "log %.1f m", std::hypot(ego.x - log.x, ego.y - log.y));
  labels.push_back(
      {Eigen::Vector3f(static_cast<float>(box.centre.x), static_cast<float>(box.centre.y), 1.5f),
       text, palette::kGroundTruth, label_priority::kAlways});
}

// Each signal of the frame over the element it controls: a stop line in the light's colour, or
// the last stretch of a lane (where it meets its stop line), with a lamp and its state in words.
void SceneRenderer::add_signals(const debug::Session& s, std::vector<SceneLabel>& labels) {
  const Frame& f = s.current_frame();
  for (const Signal& sig : f.signals) {
    const auto m = std::find_if(s.scene().map.begin(), s.scene().map.end(),
                                [&](const MapElement& e) { return e.id == sig.map_id; });
    if (m == s.scene().map.end() || m->points.size() < 2) continue;
    std::vector<V2> pts;
    if (m->type == MapElementType::StopLine) {
      for (const Point2& p : m->points) pts.push_back(v2(p));
    } else {
      pts = {v2(m->points[m->points.size() - 2]), v2(m->points.back())};
      const V2 along = pts[1] - pts[0];
      if (along.norm() > 4.0f) pts[0] = pts[1] - along.normalized() * 4.0f;
    }
    const Rgba colour = signal_colour(sig.state);
    ground_.polyline(pts, 0.7f, colour, kMapZ + 0.005f);
    const V2 lamp = m->type == MapElementType::StopLine ? pts.front() : pts.back();
    ground_.disc(lamp, 0.9f, palette::kBackground, kOverlayZ, 16);
    ground_.disc(lamp, 0.65f, colour, kOverlayZ + 0.001f, 16);
    labels.push_back({Eigen::Vector3f(lamp.x(), lamp.y(), 0.5f), std::string(to_string(sig.state)),
                      colour, label_priority::kEdge});
  }
}

void SceneRenderer::add_history(const debug::Session& s) {
  constexpr int kTrail = 8;
  const Scene& scene = s.scene();
  const std::size_t k = s.frame();
  const std::size_t first = k >= kTrail ? k - kTrail : 0;
  std::map<std::int64_t, std::vector<V2>> tracks;
  std::vector<V2> ego;
  for (std::size_t f = first; f <= k; ++f) {
    for (const AgentState& a : scene.frames[f].agents) tracks[a.id].push_back(v2(a.pose));
    ego.push_back(v2(scene.frames[f].ego.pose));
  }
  auto trail = [&](const std::vector<V2>& pts, const Rgba& col) {
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      const float age = float(pts.size() - 1 - i) / float(kTrail);
      ground_.segment(pts[i], pts[i + 1], 0.18f, col.with_alpha(0.55f * (1.0f - age)), kTrailZ);
    }
  };
  for (const AgentState& a : s.current_frame().agents) trail(tracks[a.id], class_colour(a.cls));
  trail(ego, palette::kEgo);
}

void SceneRenderer::add_ground_truth(const debug::Session& s) {
  const Frame& f = s.current_frame();
  std::vector<V2> ego{v2(f.ego.pose)};
  for (const Pose& p : f.ego.future) ego.push_back(v2(p));
  ground_.dashed(ego, 0.16f, 0.5f, 0.5f, palette::kGroundTruth, kPlanZ + 0.01f);
  for (const Pose& p : f.ego.future) ground_.disc(v2(p), 0.16f, palette::kGroundTruth, kPlanZ, 10);
  for (const AgentState& a : f.agents) {
    if (a.future.empty()) continue;
    std::vector<V2> pts{v2(a.pose)};
    for (const Pose& p : a.future) pts.push_back(v2(p));
    ground_.dashed(pts, 0.08f, 0.4f, 0.6f, palette::kGroundTruth.with_alpha(0.35f), kTrailZ);
  }
}

void SceneRenderer::add_ecig_overlay(const debug::Session& s, const ViewState& v,
                                     std::vector<SceneLabel>& labels) {
  const Frame& f = s.current_frame();
  const V2 ego = v2(f.ego.pose);
  // The circle is a setting of the source; a recording's radius is not known.
  if (v.show_tau_circle && s.settings().strategy == model::NeighbourStrategy::Radius &&
      s.source_accepts("tau")) {
    ground_.ring(ego, s.settings().tau, 0.12f, palette::kTauCircle, kOverlayZ);
    ground_.disc(ego, s.settings().tau, palette::kTauCircle.with_alpha(0.05f), kMapZ, 96);
  }
  if (!v.show_edges) return;
  const auto& sel = s.trace().selection;
  const auto& in = s.inputs();
  const std::vector<float> w = edge_weights(s, v);
  if (w.empty()) return;
  const float top = std::max(1e-6f, *std::max_element(w.begin(), w.end()));
  for (std::size_t j = 0; j < sel.index.size(); ++j) {
    const int row = sel.index[j];
    if (row < 0 || !sel.mask[j]) continue;
    const V2 p = ego_to_world(f.ego.pose, in.x(row), in.y(row));
    const float u = w[j] / top;
    const Rgba col = attention_colour(u);
    // Star graph: the neighbour sends its feature to the ego, so the arrow points at the ego.
    const V2 dir = ego - p;
    const float len = dir.norm();
    if (len < 1e-3f) continue;
    const V2 tip = ego - dir / len * 1.6f;
    ground_.segment(p, tip, 0.08f + 0.5f * u, col, kEdgeZ);
    ground_.arrow_head(tip + dir / len * 0.5f, dir, 0.6f + 0.6f * u, col, kEdgeZ);
    // The weights worth reading: a quarter of the strongest edge or more (all with all labels).
    if (v.show_labels && (v.all_labels || u >= 0.25f)) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.2f", w[j]);
      const V2 mid = 0.5f * (p + ego);
      labels.push_back({Eigen::Vector3f(mid.x(), mid.y(), 0.3f), buf, attention_colour(1.0f),
                        label_priority::kEdge});
    }
  }
}

void SceneRenderer::add_predictions(const debug::Session& s, const ViewState& v) {
  const Frame& f = s.current_frame();
  const auto& d = s.decoded_at_flow_t();
  const auto& in = s.inputs();
  const int N = in.agents();
  const int M = N > 0 ? static_cast<int>(d.motion_traj.rows()) / N : 0;
  const bool has_prob = d.motion_prob.rows() == N && d.motion_prob.cols() == M;
  const bool has_alpha = d.alpha.rows() == N && d.alpha.cols() == M;
  if (v.show_agent_modes && M > 0) {
    const std::vector<debug::AgentFrameRole> roles = s.agent_roles();
    for (int i = 0; i < in.agents() && i < static_cast<int>(roles.size()); ++i) {
      const std::int64_t id = in.agent_ids[static_cast<std::size_t>(i)];
      const bool neighbour = roles[static_cast<std::size_t>(i)] == debug::AgentFrameRole::Neighbour;
      const bool inspected = v.selected_agent && *v.selected_agent == id;
      if (!v.modes_of_all_agents && !neighbour && !inspected) continue;
      const AgentState& a = f.agents[static_cast<std::size_t>(i)];
      Eigen::Index best = 0;
      if (has_prob) d.motion_prob.row(i).maxCoeff(&best);
      for (int m = 0; m < M; ++m) {
        std::vector<V2> pts{v2(a.pose)};
        const auto row = d.motion_traj.row(i * M + m);
        for (Eigen::Index k = 0; k + 1 < row.size(); k += 2) {
          pts.push_back(ego_to_world(f.ego.pose, row(k), row(k + 1)));
        }
        const float alpha = has_alpha ? std::clamp(d.alpha(i, m), 0.06f, 1.0f) : 0.7f;
        ground_.polyline(pts, m == best ? 0.2f : 0.12f, class_colour(a.cls).with_alpha(alpha),
                         kModeZ);
      }
    }
  }
  auto plan_line = [&](const model::Decoded& dec, int m) {
    std::vector<V2> pts{v2(f.ego.pose)};
    const auto row = dec.plan_traj.row(m);
    for (Eigen::Index k = 0; k + 1 < row.size(); k += 2) {
      pts.push_back(ego_to_world(f.ego.pose, row(k), row(k + 1)));
    }
    return pts;
  };
  if (v.show_default_plan && s.has_model()) {
    const auto& dd = s.default_trace().decoded;
    ground_.dashed(plan_line(dd, dd.chosen_mode), 0.3f, 0.8f, 0.5f, palette::kDefaultPlan, kPlanZ);
  }
  if (!v.show_plans) return;
  std::vector<std::vector<V2>> modes;
  std::vector<float> confidence;
  for (int m = 0; m < static_cast<int>(d.plan_traj.rows()); ++m) {
    modes.push_back(plan_line(d, m));
    confidence.push_back(d.plan_prob(m));
  }
  add_plan_modes(modes, confidence, d.chosen_mode);
}

void SceneRenderer::add_plan_modes(const std::vector<std::vector<V2>>& modes,
                                   const std::vector<float>& confidence, int chosen_mode) {
  if (chosen_mode < 0 || chosen_mode >= static_cast<int>(modes.size())) return;
  float top = 1e-6f;
  for (float c : confidence) top = std::max(top, c);
  for (std::size_t m = 0; m < modes.size(); ++m) {
    if (static_cast<int>(m) == chosen_mode) continue;
    const float u = m < confidence.size() ? confidence[m] / top : 0.5f;
    ground_.polyline(modes[m], 0.18f, sequential(u).with_alpha(0.85f), kPlanZ);
  }
  const auto& chosen = modes[static_cast<std::size_t>(chosen_mode)];
  ground_.polyline(chosen, 0.6f, Rgba{0.05f, 0.05f, 0.05f, 1}, kPlanZ + 0.005f);
  ground_.polyline(chosen, 0.36f, sequential(1.0f), kPlanZ + 0.01f);
  for (std::size_t k = 1; k < chosen.size(); ++k) {
    ground_.disc(chosen[k], 0.22f, Rgba{0.05f, 0.05f, 0.05f, 1}, kPlanZ + 0.015f, 10);
  }
}

std::vector<std::size_t> SceneRenderer::nearness_rank(const Frame& f, const V2& centre) {
  std::vector<std::size_t> order(f.agents.size()), rank(f.agents.size());
  std::vector<float> d2(f.agents.size());
  for (std::size_t i = 0; i < f.agents.size(); ++i) {
    order[i] = i;
    d2[i] = (v2(f.agents[i].pose) - centre).squaredNorm();
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return d2[a] < d2[b]; });
  for (std::size_t r = 0; r < order.size(); ++r) rank[order[r]] = r;
  return rank;
}

bool SceneRenderer::in_view(const V2& p, float reach) const {
  return p.x() + reach >= view_lo_.x() && p.x() - reach <= view_hi_.x() &&
         p.y() + reach >= view_lo_.y() && p.y() - reach <= view_hi_.y();
}

void SceneRenderer::add_agents(const debug::Session& s, const ViewState& v,
                               std::vector<SceneLabel>& labels) {
  const Frame& f = s.current_frame();
  const std::vector<std::size_t> rank = nearness_rank(f, v.camera.centre);
  const std::vector<debug::AgentFrameRole> roles = s.agent_roles();
  // Every agent the plan hits is named; the one the collision overlay names already is not.
  std::set<std::int64_t> partners;
  const metrics::PlanCollision* drawn = v.show_collisions ? shown_collision(s, v) : nullptr;
  if (s.has_plan()) {
    for (const auto& h : s.plan_collisions()) {
      if (h.counted && (!drawn || h.agent_id != drawn->agent_id)) partners.insert(h.agent_id);
    }
  }
  auto body = [&](const V2& c, float yaw, const BoxSize& size, AgentClass cls, const Rgba& col,
                  bool small, bool detailed) {
    const float L = static_cast<float>(size.length), W = static_cast<float>(size.width);
    const float H = static_cast<float>(size.height > 0.1 ? size.height : 1.5);
    const AgentMesh* mesh = meshes_ && detailed ? &meshes_->for_class(cls) : nullptr;
    if (mesh && !mesh->empty()) {
      solids_.mesh(*mesh, c, yaw, L, W, H, col);
    } else if (chase_) {
      solids_.prism(c, yaw, L, W, H, col);
    } else if (small) {
      solids_.disc(c, 0.5f * std::max(L, W), col, kOverlayZ - 0.02f, 14);
    } else {
      solids_.box(c, yaw, L, W, col, kOverlayZ - 0.02f);
      // Windscreen mark: the heading at a glance.
      const V2 fwd(std::cos(yaw), std::sin(yaw));
      solids_.box(c + fwd * (0.22f * L), yaw, 0.12f * L, 0.8f * W,
                  Rgba{col.r * 0.45f, col.g * 0.45f, col.b * 0.45f, 1}, kOverlayZ - 0.015f);
    }
  };
  for (std::size_t i = 0; i < f.agents.size(); ++i) {
    const AgentState& a = f.agents[i];
    const V2 c = v2(a.pose);
    if (!in_view(c, static_cast<float>(std::max(a.size.length, a.size.width)))) continue;
    const bool neighbour = roles[i] == debug::AgentFrameRole::Neighbour;
    const std::optional<Rgba> marked_as = role_colour(roles[i], a, s.settings());
    const bool inspected = v.selected_agent && *v.selected_agent == a.id;
    // Cones, barriers and the like are a few pixels across from above: flat shapes, no meshes.
    const bool clutter = model::is_static_class(static_cast<int>(a.cls)) && !chase_;
    const bool detailed = !clutter && (rank[i] < kDetailedAgents || neighbour || inspected);
    Rgba col = class_colour(a.cls);
    if (!marked_as && s.has_plan()) col = {col.r * 0.6f, col.g * 0.6f, col.b * 0.6f, 1};
    const float yaw = static_cast<float>(a.pose.yaw);
    body(c, yaw, a.size, a.cls, col, is_small_agent(a.cls), detailed);
    const float L = static_cast<float>(a.size.length) + 0.5f;
    const float W = static_cast<float>(a.size.width) + 0.5f;
    auto outline = [&](const Rgba& oc, float width) {
      if (is_small_agent(a.cls)) {
        overlay_.ring(c, 0.5f * std::max(L, W), width, oc, kOverlayZ, 24);
      } else {
        overlay_.box_outline(c, yaw, L, W, width, oc, kOverlayZ);
      }
    };
    if (neighbour) outline(*marked_as, 0.22f);
    if (roles[i] == debug::AgentFrameRole::Trimmed) outline(*marked_as, 0.18f);
    if (marked_as && roles[i] == debug::AgentFrameRole::Excluded) {
      outline(palette::kExcluded, 0.2f);
      const V2 d1(0.5f * L, 0.5f * W), d2(0.5f * L, -0.5f * W);
      overlay_.segment(c - d1, c + d1, 0.2f, palette::kExcluded, kOverlayZ);
      overlay_.segment(c - d2, c + d2, 0.2f, palette::kExcluded, kOverlayZ);
    }
    if (inspected) outline(palette::kInspected, 0.3f);
    const bool marked = v.marked_agents.count(a.id) > 0;
    if (marked && !inspected) outline(palette::kInspected.with_alpha(0.8f), 0.15f);
    // By default only who matters to the plan is named; "all labels" names the nearest crowd.
    const bool partner = partners.count(a.id) > 0;
    const bool named = neighbour || inspected || partner || v.marked_agents.count(a.id) > 0;
    if (v.show_labels && (named || (v.all_labels && rank[i] < kLabelledAgents))) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "#%lld", static_cast<long long>(a.id));
      const int priority = inspected   ? label_priority::kInspected
                           : partner   ? label_priority::kCollision
                           : neighbour ? label_priority::kNeighbour
                                       : label_priority::kOther;
      labels.push_back({Eigen::Vector3f(c.x(), c.y(), static_cast<float>(a.size.height) + 0.3f),
                        buf,
                        inspected   ? palette::kInspected
                        : partner   ? palette::kCollision
                        : neighbour ? palette::kSelected
                                    : Rgba{0.85f, 0.85f, 0.85f, 1},
                        priority});
    }
  }
  const Pose& e = f.ego.pose;
  body(v2(e), static_cast<float>(e.yaw), s.scene().ego_size, AgentClass::Car, palette::kEgo, false,
       true);
  if (v.show_labels) {
    labels.push_back({Eigen::Vector3f(static_cast<float>(e.x), static_cast<float>(e.y), 2.0f),
                      "ego", palette::kEgo, label_priority::kEgo});
  }
}

void SceneRenderer::add_collision(const debug::Session& s, const ViewState& v,
                                  std::vector<SceneLabel>& labels) {
  const metrics::PlanCollision* c = shown_collision(s, v);
  if (!c) return;
  auto outline = [&](const OrientedBox& b, float width) {
    overlay_.box_outline(V2(static_cast<float>(b.x), static_cast<float>(b.y)),
                         static_cast<float>(b.yaw), static_cast<float>(b.length),
                         static_cast<float>(b.width), width, palette::kCollision,
                         kOverlayZ + 0.01f);
  };
  outline(c->ego_box, 0.3f);
  outline(c->agent_box, 0.3f);
  char buf[96];
  std::snprintf(buf, sizeof buf, "collision %.1f s: %s #%lld", c->time_s,
                std::string(to_string(c->agent_class)).c_str(),
                static_cast<long long>(c->agent_id));
  labels.push_back({Eigen::Vector3f(static_cast<float>(c->agent_box.x),
                                    static_cast<float>(c->agent_box.y), 2.5f),
                    buf, palette::kCollision, label_priority::kCollision});
}

void SceneRenderer::render(const debug::Session& s, const ViewState& v, int width, int height,
                           std::vector<SceneLabel>& labels) {
  labels.clear();
  ground_.clear();
  solids_.clear();
  overlay_.clear();
  chase_ = v.camera.mode == Camera::Mode::Chase;
  const Rgba& bg = palette::kBackground;
  glClearColor(bg.r, bg.g, bg.b, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (!s.has_scene() || s.frame_count() == 0) return;

  // What the camera can see, with a margin: 1.5 times the BEV picture's half diagonal (the view
  // turns with the ego), or the chase camera's horizon; map lines and areas are cut to it.
  const float half_view =
      chase_ ? 2000.0f
             : 0.75f * std::hypot(static_cast<float>(width), static_cast<float>(height)) /
                   std::max(v.camera.pixels_per_metre, 0.1f);
  const Eigen::Vector2f margin(half_view, half_view);
  view_lo_ = v.camera.centre - margin;
  view_hi_ = v.camera.centre + margin;
  ground_.set_view(view_lo_, view_hi_,
                   chase_ ? 0.0f : 1.0f / std::max(v.camera.pixels_per_metre, 0.1f));
  if (v.show_road) add_road(s.scene_ptr());
  add_map(s.scene());
  add_signals(s, labels);
  if (v.show_history) add_history(s);
  if (v.show_gt_future) add_ground_truth(s);
  if (s.has_plan()) {
    add_ecig_overlay(s, v, labels);
    add_predictions(s, v);
  }
  add_agents(s, v, labels);
  if (v.show_collisions) add_collision(s, v, labels);
  add_driving_score(s, v, labels);
  add_logged_ego(s, labels);

  const Eigen::Matrix4f vp = v.camera.view_projection(width, height);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);
  ground_.draw(vp, false);
  // Solids occlude each other in both views (meshes have roofs and sides).
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  solids_.draw(vp, true);
  glDisable(GL_DEPTH_TEST);
  overlay_.draw(vp, false);
}

}  // namespace gw::viewer
