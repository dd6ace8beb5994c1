#pragma once

#include <vector>

#include "gw/closedloop/world_state.hpp"
#include "gw/scene.hpp"

namespace gw::closedloop {

// The log's agents at any time, as nuPlan's box observation replays them (and NAVSIM interpolates
// 2 Hz keyframes to 10 Hz): linear between the keyframes around the time, heading the short way
// round; an agent is present when both keyframes hold it (at a keyframe itself, when it does).
class LogReplay {
 public:
  explicit LogReplay(const Scene& scene) : scene_(scene) {}

  // Agents at `time` seconds since the first frame; empty past the last frame.
  std::vector<SimAgent> agents_at(double time) const;
  // The logged ego's rear-axle pose at `time`, clamped to the recording.
  Pose ego_at(double time) const;
  // The same, past the recording's end carried on at the last two frames' velocity.
  Pose ego_extrapolated(double time) const;
  double duration() const;

 private:
  const Scene& scene_;
};

}  // namespace gw::closedloop
