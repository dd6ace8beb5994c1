#include "panel_registry.hpp"

#include <memory>

#include "panels/agent_timeline_panel.hpp"
#include "panels/attention_panel.hpp"
#include "panels/bookmarks_panel.hpp"
#include "panels/closed_loop_panel.hpp"
#include "panels/collisions_panel.hpp"
#include "panels/compare_panel.hpp"
#include "panels/driving_score_panel.hpp"
#include "panels/failure_finder_panel.hpp"
#include "panels/importance_panel.hpp"
#include "panels/inspector_panel.hpp"
#include "panels/kinematics_panel.hpp"
#include "panels/metrics_panel.hpp"
#include "panels/parameters_panel.hpp"
#include "panels/scene_view_panel.hpp"
#include "panels/sweep_panel.hpp"
#include "panels/timeline_panel.hpp"
#include "panels/world_state_panel.hpp"

namespace gw::viewer {

std::vector<PanelSpec> make_panels(const MeshLibrary* meshes) {
  using N = PanelNeeds;
  auto scene_view = std::make_shared<SceneViewPanel>();
  scene_view->set_meshes(meshes);
  auto bookmarks = std::make_shared<BookmarksPanel>();
  auto sweep = std::make_shared<SweepPanel>();
  std::vector<PanelSpec> p = {
      {"timeline", "Timeline", Tile::Timeline, 1, N::Scene,
       [](PanelContext& c) { draw_timeline_panel(c.session, c.view, c.host, c.dt); }, true},
      {"scene", "Scene", Tile::Scene, 1, N::Nothing,
       [scene_view](PanelContext& c) { scene_view->draw(c.session, c.view, c.host); }, false,
       ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse, 4},
      {"parameters", "Parameters", Tile::Right, 0.52f, N::Scene,
       [](PanelContext& c) { draw_parameters_panel(c.session, c.view, c.host); }},
      {"collisions", "Collisions of the plan", Tile::Right, 0.4f, N::Scene,
       [](PanelContext& c) { draw_collisions_panel(c.session, c.view); }},
      {"inspector", "Inspector", Tile::Right, 0.48f, N::Nothing,
       [](PanelContext& c) { draw_inspector_panel(c.session, c.view, c.host); }},
      {"attention", "Attention", Tile::FarRight, 0.46f, N::Plan,
       [](PanelContext& c) { draw_attention_panel(c.session, c.view); }},
      {"importance", "Importance alpha", Tile::FarRight, 0.54f, N::Plan,
       [](PanelContext& c) { draw_importance_panel(c.session, c.view); }},
      {"world_state", "World state over flow time", Tile::Bottom1, 1, N::Plan,
       [](PanelContext& c) { draw_world_state_panel(c.session, c.view); }},
      {"metrics", "Metrics", Tile::Bottom2, 1, N::Plan,
       [](PanelContext& c) { draw_metrics_panel(c.session, c.view); }},
      {"agent_timeline", "Agent over the scene", Tile::Tracks, 1, N::Scene,
       [](PanelContext& c) { draw_agent_timeline_panel(c.session, c.view); }},
      {"compare", "Compare", Tile::Bottom3, 1, N::Plan,
       [](PanelContext& c) { draw_compare_panel(c.session, c.view); }},
      {"kinematics", "Ego kinematics", Tile::Bottom3, 1.2f, N::Scene,
       [](PanelContext& c) { draw_kinematics_panel(c.session, c.view); }},
      {"failures", "Failure finder", Tile::Bottom4, 0.6f, N::Plan,
       [](PanelContext& c) { draw_failure_finder_panel(c.session, c.view); }},
      {"bookmarks", "Bookmarks", Tile::Bottom4, 0.4f, N::Model,
       [bookmarks](PanelContext& c) { bookmarks->draw(c.session, c.view, c.host); }},
      {"sweep", "Sweep", Tile::FarRight, 1.0f, N::Model,
       [sweep](PanelContext& c) { sweep->draw(c.session, c.view, c.host); }, false, 0, -1, true},
      {"driving_score", "Driving score", Tile::FarRight, 1.0f, N::Scene,
       [](PanelContext& c) { draw_driving_score_panel(c.session, c.view); }, false, 0, -1, true},
      {"closed_loop", "Closed loop", Tile::FarRight, 1.0f, N::Scene,
       [](PanelContext& c) { draw_closed_loop_panel(c.session, c.view, c.host); }, false, 0, -1,
       true},
  };
  return p;
}

}  // namespace gw::viewer
