// The tiled layout and its draggable borders: a panel edge on a border moves it, every panel
// beside that border follows, and no tile shrinks below a usable size.
#include <gtest/gtest.h>

#include "layout.hpp"
#include "panel_registry.hpp"

namespace gw::viewer {
namespace {

std::vector<const PanelSpec*> all(const std::vector<PanelSpec>& specs) {
  std::vector<const PanelSpec*> out;
  for (const PanelSpec& p : specs) out.push_back(&p);
  return out;
}

class Layout : public ::testing::Test {
 protected:
  std::vector<PanelSpec> specs = make_panels(nullptr);
  std::vector<const PanelSpec*> shown = all(specs);
  static constexpr float W = 1600, H = 900, kMenu = 19;
};

TEST_F(Layout, TilesCoverTheDisplayWithoutOverlap) {
  const auto places = compute_layout(W, H, kMenu, shown);
  ASSERT_EQ(places.size(), specs.size());
  double area = 0;
  for (const auto& [id, p] : places) {
    EXPECT_GE(p.rect.x, 0) << id;
    EXPECT_GE(p.rect.y, kMenu) << id;
    EXPECT_LE(p.rect.x + p.rect.w, W + 0.01f) << id;
    EXPECT_LE(p.rect.y + p.rect.h, H + 0.01f) << id;
    area += p.rect.w * p.rect.h;
  }
  EXPECT_NEAR(area, W * (H - kMenu), 1.0);
}

TEST_F(Layout, DraggingTheSceneViewsRightEdgeMovesTheBorderForEveryoneBesideIt) {
  const auto before = compute_layout(W, H, kMenu, shown);
  const PanelPlace& scene = before.at("scene");
  ASSERT_EQ(scene.right, Border::SceneRight);
  PanelRect dragged = scene.rect;
  dragged.w -= 100;
  const LayoutSplits s = moved_splits({}, scene, dragged, W, H, kMenu, tracks_shown(shown));
  EXPECT_NEAR(s.scene * W, scene.rect.w - 100, 0.01);
  const auto after = compute_layout(W, H, kMenu, shown, s);
  EXPECT_NEAR(after.at("scene").rect.w, scene.rect.w - 100, 0.01);
  EXPECT_NEAR(after.at("parameters").rect.x, scene.rect.w - 100, 0.01);  // the right column
  EXPECT_NEAR(after.at("attention").rect.x, before.at("attention").rect.x, 0.01);
}

TEST_F(Layout, DraggingABottomPanelsTopEdgeResizesTheTracks) {
  const auto before = compute_layout(W, H, kMenu, shown);
  const PanelPlace& metrics = before.at("metrics");
  ASSERT_EQ(metrics.top, Border::TracksBottom);
  PanelRect dragged = metrics.rect;
  dragged.y -= 40;
  dragged.h += 40;
  const LayoutSplits s = moved_splits({}, metrics, dragged, W, H, kMenu, true);
  const auto after = compute_layout(W, H, kMenu, shown, s);
  EXPECT_NEAR(after.at("agent_timeline").rect.h, before.at("agent_timeline").rect.h - 40, 0.01);
  EXPECT_NEAR(after.at("world_state").rect.y, metrics.rect.y - 40, 0.01);
  EXPECT_NEAR(after.at("scene").rect.h, before.at("scene").rect.h, 0.01);
}

TEST_F(Layout, EdgesInsideAStackAreNotBorders) {
  const auto places = compute_layout(W, H, kMenu, shown);
  EXPECT_EQ(places.at("parameters").bottom, Border::None);  // collisions sits under it
  EXPECT_EQ(places.at("inspector").bottom, Border::Top);
  EXPECT_EQ(places.at("parameters").top, Border::None);
}

TEST_F(Layout, ExtremeSplitsKeepEveryTileUsable) {
  LayoutSplits s;
  s.scene = 0.99f;
  s.top = 0.98f;
  s.bottom[0] = 0.95f;
  s.bottom[1] = 0.01f;
  s.bottom[2] = 0.02f;
  for (const auto& [id, p] : compute_layout(W, H, kMenu, shown, s)) {
    EXPECT_GE(p.rect.w, 80) << id;
    EXPECT_GE(p.rect.h, 30) << id;
  }
}

TEST_F(Layout, AMovedEdgeThatIsOnNoBorderChangesNothing) {
  const auto places = compute_layout(W, H, kMenu, shown);
  const PanelPlace& params = places.at("parameters");
  PanelRect dragged = params.rect;
  dragged.h += 30;  // its bottom is the stack's inside edge
  EXPECT_EQ(moved_splits({}, params, dragged, W, H, kMenu, true), LayoutSplits{});
}

}  // namespace
}  // namespace gw::viewer
