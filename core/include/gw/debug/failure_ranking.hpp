#pragma once

#include <string>
#include <vector>

#include "gw/debug/frame_planner.hpp"

namespace gw::debug {

// What the failure finder ranks frames by; larger scores are worse.
enum class FailureCriterion {
  Collision,  // fraction of planned steps that collide
  L2,         // L2 over the longest horizon
  AttentionEntropy,
  AlphaCollapse,
  StaticAttention,  // the largest attention a static object received
  UnseenCollision,  // the nearest colliding agent that was not a neighbour
  Pdms,             // NAVSIM's PDMS below 1, lowest first (docs/driving-score.md)
  Epdms
};

// -1: the frame has nothing to rank by this criterion. `steps` is the horizon of Collision and L2.
double failure_score(const FrameStats& st, FailureCriterion c, int steps);
// The score as the user reads it: "0.42 #198", "#12 14.1 m", or a plain number.
std::string failure_score_text(const FrameStats& st, FailureCriterion c, double score);
// The done frames worst first (ties by frame); for the criteria most frames have no score for
// (static attention, unseen collision) only the frames that have one.
std::vector<int> rank_failures(const std::vector<FrameStats>& stats, const std::vector<char>& done,
                               FailureCriterion c, int steps);
// The horizon in steps the failure finder scores Collision and L2 over: the longest whole second
// the plan covers, at most 6 s.
int failure_horizon_seconds(int horizon_steps, double period);

}  // namespace gw::debug
