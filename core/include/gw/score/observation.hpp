#pragma once

#include <cstdint>
#include <set>
#include <vector>

#include "gw/map/road_map.hpp"
#include "gw/scene.hpp"

namespace gw::score {

// NAVSIM's proposal sampling (default_scoring_parameters.yaml): 40 poses at 0.1 s.
inline constexpr double kScoreDt = 0.1;
inline constexpr int kScorePoses = 40;
// The observation runs 1 s longer for the time-to-collision look-ahead (PDMObservation).
inline constexpr int kObservationPoses = kScorePoses + 10;

// What a track is to the scorer: nuPlan's AGENT_TYPES (vehicles, pedestrians, bicycles) or a
// static object, and its state where it first appears (NAVSIM keeps that TrackedObject in
// unique_objects and classifies collisions with its speed and heading).
struct TrackInfo {
  std::int64_t id = 0;
  AgentClass cls = AgentClass::Car;
  bool is_agent = true;
  double first_speed = 0, first_heading = 0;
};

// One track's box at one time: corners in NAVSIM's order, centre, and the radius of a circle
// around the centre that holds the box (for a cheap first test).
struct TrackBox {
  int track = 0;  // into Observation::tracks
  map::Quad corners;
  Point2 centre;
  double radius = 0;
};

// NAVSIM's PDMObservation: occupancy per time index (0.1 s) from now to kObservationPoses,
// and the on-route lanes whose light is red (NAVSIM adds those lanes' polygons to the occupancy
// as "red_light" objects; here they are kept apart).
struct Observation {
  std::vector<TrackInfo> tracks;
  std::vector<std::vector<TrackBox>> maps;  // occupancy maps
  std::vector<int> map_of_step;             // time index -> maps (observation_sample_res)
  std::vector<std::vector<int>> red_lanes;  // per time index: RoadMap lane indices
  std::set<int> collided;                   // tracks to ignore (PDMObservation.collided_track_ids)
  std::set<int> ignored_red_lanes;          // red lanes the ego is already inside (the same)

  const std::vector<TrackBox>& at(int time_index) const {
    return maps[static_cast<std::size_t>(map_of_step[static_cast<std::size_t>(time_index)])];
  }
  int steps() const { return static_cast<int>(map_of_step.size()); }
};

bool is_agent_class(AgentClass c);  // vehicles, pedestrians, bicycles

// The log as NAVSIM's metric cache replays it: every track of frames `frame`, `frame + 1`, ...
// (beyond the scene's last frame: the current frame's agents' recorded futures), linearly
// interpolated between consecutive keyframes to 0.1 s (heading the short way round); a track
// is present at a time when both keyframes around it hold it. A light's state holds from its
// keyframe until the next.
Observation log_observation(const Scene& scene, std::size_t frame, const map::RoadMap& map);

// PDM-Closed's own forecast (PDMObservation.update, PDMObjectManager): the current frame's
// objects within 50 m of the ego's centre (at most 50 vehicles, 25 pedestrians, 10 bicycles and
// 50 static objects, nearest first), agents moved at constant velocity along their heading (or
// against it when they drive backwards), one map every 0.2 s; the current red lights; the
// tracks the ego box already overlaps are ignored.
Observation constant_velocity_observation(const Scene& scene, std::size_t frame,
                                          const map::RoadMap& map, const map::Quad& ego_box,
                                          const Point2& ego_centre);

// A box's corners in NAVSIM's order from its centre pose and size.
map::Quad box_corners(const Pose& centre, double length, double width);

}  // namespace gw::score
