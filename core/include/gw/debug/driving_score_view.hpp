#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "gw/debug/session.hpp"
#include "gw/map/road_map.hpp"
#include "gw/score/driving_score.hpp"

namespace gw::debug {

// NAVSIM's driving score of what the window shows (docs/driving-score.md): the shown plan, the
// model's plan with its default settings and PDM-Closed, on the current frame. Computed when
// asked (the Driving score panel and its scene overlays ask) and kept until the scene, the frame
// or a plan changes; the map is built once per scene. Extended comfort compares with the
// previous frame's plan of the per-frame series when it has that frame with the same settings.
class DrivingScoreView {
 public:
  void update(const Session& s);

  // "" when the frame is scored, else why not ("frame 38 has 1.5 s of logged future; the score
  // needs 4 s").
  const std::string& unavailable() const { return unavailable_; }
  const score::PlanScore* shown() const { return shown_ ? &*shown_ : nullptr; }
  const score::PlanScore* defaults() const { return defaults_ ? &*defaults_ : nullptr; }
  const score::PlanScore* pdm_closed() const { return pdm_ ? &*pdm_ : nullptr; }
  const score::FrameScorer* scorer() const { return scorer_.get(); }
  const map::RoadMap* map() const { return map_.get(); }
  // The scene whose map() this is (null before the first update).
  const Scene* scene() const { return scene_.get(); }
  std::size_t frame() const { return frame_; }
  // Changes whenever a score above does.
  std::uint64_t serial() const { return serial_; }

 private:
  std::shared_ptr<const Scene> scene_;
  std::unique_ptr<map::RoadMap> map_;
  // The frame's scorer and the one before (extended comfort) live while the frame does: a new
  // plan of the same frame only tracks and scores that plan.
  std::unique_ptr<score::FrameScorer> scorer_, before_;
  sim::EgoTrajectory previous_pdm_;
  std::size_t frame_ = 0;
  std::uint64_t plan_serial_ = 0, serial_ = 0;
  bool has_default_ = false, previous_known_ = false;
  std::optional<score::PlanScore> shown_, defaults_, pdm_;
  std::string unavailable_;
};

}  // namespace gw::debug
