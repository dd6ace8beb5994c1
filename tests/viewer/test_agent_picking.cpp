#include <gtest/gtest.h>

#include "agent_picking.hpp"

namespace gw::viewer {
namespace {

Frame three_agents() {
  Frame f;
  for (auto [id, x, y] : {std::tuple{1, 5.0, 0.0}, {2, 10.0, 2.0}, {3, -20.0, 0.0}}) {
    AgentState a;
    a.id = id;
    a.pose = {x, y, 0};
    f.agents.push_back(a);
  }
  return f;
}

Camera bird_eye() {
  Camera c;
  c.mode = Camera::Mode::Bev;
  c.centre = {0, 0};
  c.up_heading = 1.5708f;  // north up
  c.pixels_per_metre = 10;
  return c;
}

TEST(AgentPicking, AClickPicksTheNearestAgentWithinReach) {
  const Frame f = three_agents();
  const Camera c = bird_eye();
  const auto p = c.project({5, 0, 0.5f}, 400, 300);
  ASSERT_TRUE(p);
  EXPECT_EQ(agent_at(f, c, 400, 300, p->x() + 3, p->y() - 2, 24), 1);
  EXPECT_FALSE(agent_at(f, c, 400, 300, p->x() + 30, p->y() + 60, 24));
}

TEST(AgentPicking, ALassoMarksEveryAgentInsideInEitherDirection) {
  const Frame f = three_agents();
  const Camera c = bird_eye();
  const auto a = c.project({3, -3, 0.5f}, 400, 300), b = c.project({12, 4, 0.5f}, 400, 300);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(agents_in_rect(f, c, 400, 300, a->x(), a->y(), b->x(), b->y()),
            (std::set<std::int64_t>{1, 2}));
  EXPECT_EQ(agents_in_rect(f, c, 400, 300, b->x(), b->y(), a->x(), a->y()),
            (std::set<std::int64_t>{1, 2}));
  EXPECT_TRUE(agents_in_rect(f, c, 400, 300, 0, 0, 1, 1).empty());
}

}  // namespace
}  // namespace gw::viewer
