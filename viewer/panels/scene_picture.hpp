#pragma once

#include <imgui.h>

#include <array>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "gw/debug/session.hpp"
#include "host_link.hpp"
#include "label_layout.hpp"
#include "render/render_target.hpp"
#include "render/scene_renderer.hpp"
#include "view_state.hpp"

namespace gw::viewer {

// One picture of the session's current frame and shown plan, rendered offscreen at a given size
// and shown as an image with labels, the legend and the plan source's banner on top. Wheel zooms,
// left-drag pans, right-drag rotates, a click inspects the nearest agent (all on the ViewState,
// so two pictures side by side share camera and selection).
class ScenePicture {
 public:
  // `variant` tells two pictures of one session apart in the render cache. `caption`, when set,
  // is written in a box at the top (the split view: each side's plan and its figures); `legend`
  // draws the colour legend.
  void draw(debug::Session& s, ViewState& v, HostLink& host, const ImVec2& size, int variant,
            const std::vector<std::string>& caption = {}, bool legend = true);
  void set_meshes(const MeshLibrary* m) { renderer_.set_meshes(m); }

 private:
  void interact(const debug::Session& s, ViewState& v, const ImVec2& origin, const ImVec2& size);
  void overlay_text(const debug::Session& s, const ViewState& v, const ImVec2& origin,
                    const ImVec2& size, const std::vector<std::string>& caption, bool legend);

  // Everything the picture depends on; the scene is re-rendered only when it changes (an idle or
  // hovering UI frame reuses the texture).
  struct Key {
    const void* scene = nullptr;
    const void* model = nullptr;
    std::size_t frame = 0;
    int replans = 0;
    std::uint64_t shown_plan = 0;  // Session::shown_plan_serial
    float flow_t = 0;
    std::array<float, 8> camera{};
    std::array<bool, 12> flags{};
    int collision_row = -1;
    int source = 0;
    int head = 0, query = 0;
    std::int64_t selected = -1;
    int width = 0, height = 0;
    int variant = 0;
    std::set<std::int64_t> marked;
    // The driving score's overlays: its serial, the reason shown, the road and tracked toggles.
    std::uint64_t driving_score = 0;
    int score_focus = -1, score_focus_step = -1;
    bool road = true, tracked = true;
    bool operator==(const Key&) const = default;
  };
  static Key key_of(const debug::Session& s, const ViewState& v, int w, int h);

  // While the picture changes frame after frame (playing, dragging a slider or the view), it is
  // drawn without multisampling, which costs a software rasteriser about as much as all the rest
  // of the UI; once it has held still for kSettleSeconds, and for a change after a pause, with 4×
  // MSAA. Snapshots always get the multisampled picture.
  static constexpr double kSettleSeconds = 0.25;
  void render(const debug::Session& s, const ViewState& v, int w, int h, bool smooth);
  void note_for_tests(const debug::Session& s, const ViewState& v, const ImVec2& origin, int w,
                      int h) const;
  RenderTarget smooth_{4}, fast_{0};
  const RenderTarget* shown_ = nullptr;
  double changed_at_ = -1e9;
  std::optional<Key> rendered_;
  SceneRenderer renderer_;
  std::vector<SceneLabel> labels_;
  std::vector<LabelPlacement> placed_;  // one per label, in picture pixels
  bool lasso_active_ = false;           // a Shift+drag is drawing a lasso from lasso_from_
  ImVec2 lasso_from_;
};

}  // namespace gw::viewer
