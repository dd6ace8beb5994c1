#pragma once

#include <vector>

#include "gw/model/neighbour_selection.hpp"
#include "gw/nn/tensor.hpp"

namespace gw::model {

// What the decoder makes of a world state W: re-weighted motion modes and ego plans.
struct Decoded {
  nn::Mat q_motion_prime;  // [N * M, C] LN(Q_motion + phi_c(W))
  nn::Mat alpha;           // [N, M] importance per agent and mode
  nn::Mat motion_logits;   // [N, M]
  nn::Mat motion_prob;     // [N, M] softmax over modes
  nn::Mat motion_traj;     // [N * M, T * 2] ego-frame x, y per step
  nn::Mat q_plan;          // [M_ego, C] Q~_ego + w_ego (then attending to alpha ⊙ Q'_motion)
  // With plan_attends_motion: [heads * M_ego, N * M + 1], row h * M_ego + q, column n * M + m for
  // agent n's mode m (zero for unselected agents), the last column w_ego. Else empty.
  nn::Mat plan_motion_attn;
  nn::Vec plan_logits;  // [M_ego]
  nn::Vec plan_prob;    // [M_ego]
  nn::Mat plan_traj;    // [M_ego, T * 2] ego frame
  int chosen_mode = 0;  // argmax plan_prob
};

struct StageTimes {
  double selection_ms = 0, ecig_ms = 0, world_ms = 0, flow_ms = 0, decode_ms = 0;
  double total_ms() const { return selection_ms + ecig_ms + world_ms + flow_ms + decode_ms; }
};

// Everything one replan computed, in the reference's order (docs/model.md).
struct Trace {
  NeighbourSelection selection;
  nn::Mat f_nbr;               // [K, C] neighbour features (after neighbour self-attention if full)
  nn::Mat q_ego_tilde;         // [M_ego, C]
  nn::Mat ecig_attn;           // [heads * M_ego, K]: row h * M_ego + q
  nn::Vec gru_state;           // [C] s_t
  nn::Vec c_int;               // [C]
  nn::Mat int_attn;            // [heads, M_ego + K]: s_t over Q~_ego then F_nbr
  nn::Mat w_cur;               // [N + 1, C] agents then ego; zero rows for unselected agents
  std::vector<char> row_mask;  // [N + 1]
  nn::Mat w_tgt;               // [N + 1, C]
  nn::Vec flow_cond;           // [C]
  std::vector<nn::Mat> w_steps;  // S + 1 states: W at t = k / S
  std::vector<nn::Mat> v_steps;  // S velocities (Heun: the averaged one)
  Decoded decoded;
  StageTimes times;

  // Mean over heads of the ECIG attention: [M_ego, K].
  nn::Mat ecig_attn_mean(int heads) const;
};

}  // namespace gw::model
