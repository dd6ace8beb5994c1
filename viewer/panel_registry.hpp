#pragma once

#include <imgui.h>

#include <functional>
#include <string>
#include <vector>

#include "gw/debug/session.hpp"
#include "host_link.hpp"
#include "view_state.hpp"

namespace gw::viewer {

class MeshLibrary;

// Tiles of the layout (layout.cpp): the scene view top left, two columns on the right, the
// timeline across, four columns along the bottom. Panels sharing a tile stack top to bottom.
enum class Tile { Scene, Right, FarRight, Timeline, Tracks, Bottom1, Bottom2, Bottom3, Bottom4 };

// What a panel's content needs before it can draw; without it the window shows why instead.
// What a panel needs before it can draw: a scene, a loaded C++ model, or a plan for the current
// frame from whichever source is in use (model, recording, external planner).
enum class PanelNeeds { Nothing, Scene, Model, Plan };

struct PanelContext {
  debug::Session& session;
  ViewState& view;
  HostLink& host;
  double dt;  // seconds since the last frame
};

struct PanelSpec {
  std::string id;     // for --panels and the View menu
  std::string title;  // the window's title
  Tile tile;
  float weight;  // share of the tile's height among the panels shown in it
  PanelNeeds needs;
  std::function<void(PanelContext&)> content;  // between ImGui::Begin and End
  // Drawn before the session replans, because it changes the frame (the timeline): the rest of the
  // frame then shows the new frame's plan.
  bool before_update = false;
  ImGuiWindowFlags window_flags = 0;
  float padding = -1;  // window padding in pixels; -1: the theme's
  // Shown only when asked for (--panels lists it, or the Panels menu opened it): a panel whose
  // tile would otherwise squeeze the ones there by default.
  bool opt_in = false;
};

// Every panel, in drawing order. Add a panel here: its own files plus one line.
std::vector<PanelSpec> make_panels(const MeshLibrary* meshes);

}  // namespace gw::viewer
