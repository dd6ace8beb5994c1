#include "gw/sim/relative_angle.hpp"

#include <cmath>
#include <numbers>

namespace gw::sim {

namespace {
constexpr double kAheadDegrees = 30, kBehindDegrees = 150;
}

double agent_relative_angle(double x, double y, double heading, const Point2& agent) {
  const double dx = agent.x - x, dy = agent.y - y;
  const double norm = std::hypot(dx, dy);
  return std::acos((std::cos(heading) * dx + std::sin(heading) * dy) / norm);
}

bool agent_ahead(double x, double y, double heading, const Point2& agent) {
  return agent_relative_angle(x, y, heading, agent) < kAheadDegrees * std::numbers::pi / 180;
}

bool agent_behind(double x, double y, double heading, const Point2& agent) {
  return agent_relative_angle(x, y, heading, agent) > kBehindDegrees * std::numbers::pi / 180;
}

}  // namespace gw::sim
