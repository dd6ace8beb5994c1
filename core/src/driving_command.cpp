#include "gw/driving_command.hpp"

#include <cmath>
#include <numbers>

namespace gw {

Command derive_command(const Pose& ego, const std::vector<Pose>& future) {
  if (future.empty()) return Command::Straight;
  double turn = future.back().yaw - ego.yaw;
  turn = std::remainder(turn, 2 * std::numbers::pi);
  if (turn > kTurnCommandThreshold) return Command::Left;
  if (turn < -kTurnCommandThreshold) return Command::Right;
  return Command::Straight;
}

}  // namespace gw
