#pragma once

#include <map>
#include <memory>
#include <string>

#include "gw/model/model_config.hpp"
#include "gw/nn/gru_cell.hpp"
#include "gw/nn/layer_norm.hpp"
#include "gw/nn/linear.hpp"
#include "gw/nn/mlp.hpp"
#include "gw/nn/multihead_attention.hpp"
#include "gw/safetensors.hpp"

namespace gw::model {

// Every parameter of the reference GraphWorldHead, keyed in the file by its state_dict name
// (the member comments give them).
struct ModelWeights {
  ModelConfig config;
  std::map<std::string, std::string> metadata;
  std::string path;

  // encoders.*
  nn::Mlp agent_encoder, ego_encoder, map_encoder;
  nn::Mat command_embedding;  // encoders.command_embedding.weight [3, C]
  nn::Mat plan_queries;       // encoders.plan_queries [M_ego, C]
  nn::Mat mode_queries;       // encoders.mode_queries [M, C]
  // ecig.*
  nn::MultiheadAttention nbr_self_attn, cross_attn, int_attn;
  nn::LayerNorm nbr_self_norm, cross_norm, int_norm;
  nn::Linear hist_ego, hist_nbr;
  nn::GruCell gru;
  nn::Mlp rel_mlp, phi_a, phi_e;
  // wscp.*
  nn::Mlp phi_tgt;
  nn::Vec time_freqs;  // wscp.time_freqs [C / 2]
  nn::Linear time_proj, cond_proj;
  nn::Mlp velocity;
  nn::Linear phi_c;
  nn::LayerNorm motion_norm;
  nn::Mlp f_imp;
  // heads.*
  nn::Mlp motion_head, plan_head;
  nn::Mat plan_anchors;                     // heads.plan_anchors [M_ego, T, 2] as [M_ego, 2T]
  nn::MultiheadAttention plan_motion_attn;  // heads.plan_motion_attn
  nn::LayerNorm plan_motion_norm;           // heads.plan_motion_norm
  nn::Mlp plan_score;                       // heads.plan_score

  // Loads and checks a weight file: format tag, configuration, then every tensor's name, shape
  // and dtype, and no tensor left over. Throws LoadError naming the first mismatch.
  static std::shared_ptr<const ModelWeights> load(const std::string& path);
  // The same checks on a file already parsed (the fuzzer's entry point).
  static std::shared_ptr<const ModelWeights> from_file(const SafeTensorsFile& file);
};

}  // namespace gw::model
