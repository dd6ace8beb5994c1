#pragma once

// Loads a parity fixture written by python/graphworld/make_fixture.py and compares traces.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "gw/model/graphworld_head.hpp"
#include "gw/safetensors.hpp"

namespace gw::test {

struct HeadFixture {
  SafeTensorsFile file;
  nlohmann::json cases;
  std::vector<double> probe_times;

  explicit HeadFixture(const std::string& path)
      : file(SafeTensorsFile::open(path)),
        cases(nlohmann::json::parse(file.metadata().at("cases"))),
        probe_times(
            nlohmann::json::parse(file.metadata().at("probe_times")).get<std::vector<double>>()) {}

  const TensorView& tensor(const std::string& name) const {
    const TensorView* t = file.find(name);
    if (!t) throw std::runtime_error("fixture has no tensor " + name);
    return *t;
  }
  bool has(const std::string& name) const { return file.find(name) != nullptr; }

  model::InferenceSettings settings(std::size_t i) const {
    const auto& c = cases.at(i);
    model::InferenceSettings s;
    s.K = c.at("K").get<int>();
    s.tau = c.at("tau").get<float>();
    s.S = c.at("S").get<int>();
    s.solver = *model::parse_solver(c.at("solver").get<std::string>());
    s.strategy = *model::parse_strategy(c.at("strategy").get<std::string>());
    s.graph = *model::parse_graph(c.at("graph").get<std::string>());
    for (const auto& id : c.at("exclude")) s.excluded.insert(id.get<std::int64_t>());
    return s;
  }
};

inline nn::Mat fixture_matrix(const TensorView& t, Eigen::Index rows, Eigen::Index cols) {
  nn::Mat m(rows, cols);
  EXPECT_EQ(static_cast<std::size_t>(m.size()), t.numel()) << t.name;
  t.copy_to(std::span<float>(m.data(), static_cast<std::size_t>(m.size())));
  return m;
}

// The inputs of the full-size fixture (recorded features, no map polylines).
inline void full_size_inputs(const HeadFixture& fx, const model::Architecture& a,
                             model::ModelInputs& in, model::EncodedFrame& enc) {
  const TensorView& hist = fx.tensor("input.agent_hist");
  const auto N = static_cast<Eigen::Index>(hist.shape[1]);
  in.agent_hist = fixture_matrix(hist, N, a.L * model::kStateDim);
  in.ego_hist = fixture_matrix(fx.tensor("input.ego_hist"), a.L, model::kStateDim);
  for (Eigen::Index i = 0; i < N; ++i) in.agent_ids.push_back(i);
  in.agent_class.assign(static_cast<std::size_t>(N), 0);
  in.agent_size = nn::Mat::Zero(N, 2);
  in.map_pts.resize(0, a.map_points * 2);
  enc.f = fixture_matrix(fx.tensor("input.f_agents"), N, a.C);
  enc.f_ego = fixture_matrix(fx.tensor("input.f_ego"), 1, a.C).row(0);
  enc.q_motion = fixture_matrix(fx.tensor("input.q_motion"), N * a.M, a.C);
  enc.q_ego = fixture_matrix(fx.tensor("input.q_ego"), a.M_ego, a.C);
  enc.map_pooled = fixture_matrix(fx.tensor("input.map_pooled"), 1, a.C).row(0);
}

// max |a - b| / max(max |b|, 1e-6), the measure.
inline double relative_error(const float* a, const TensorView& b) {
  double diff = 0, scale = 0;
  for (std::size_t i = 0; i < b.numel(); ++i) {
    diff = std::max(diff, std::fabs(static_cast<double>(a[i]) - b.at(i)));
    scale = std::max(scale, std::fabs(static_cast<double>(b.at(i))));
  }
  return diff / std::max(scale, 1e-6);
}

// The same measure between two C++ results of one shape.
inline double relative_error(const nn::Mat& a, const nn::Mat& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return INFINITY;
  const double scale = std::max(static_cast<double>(b.cwiseAbs().maxCoeff()), 1e-6);
  return static_cast<double>((a - b).cwiseAbs().maxCoeff()) / scale;
}

inline void expect_matches(const std::string& what, const float* a, std::size_t n,
                           const TensorView& b, double tol) {
  ASSERT_EQ(n, b.numel()) << what << ": C++ has " << n << " values, the reference "
                          << b.shape_string();
  const double err = relative_error(a, b);
  if (std::getenv("GW_PRINT_PARITY"))
    std::printf("%-32s %zu values  rel err %.3g\n", what.c_str(), n, err);
  EXPECT_LE(err, tol) << what << " differs from the reference by " << err << " (relative)";
}

inline void expect_matches(const std::string& what, const nn::Mat& a, const TensorView& b,
                           double tol) {
  expect_matches(what, a.data(), static_cast<std::size_t>(a.size()), b, tol);
}
inline void expect_matches(const std::string& what, const nn::Vec& a, const TensorView& b,
                           double tol) {
  expect_matches(what, a.data(), static_cast<std::size_t>(a.size()), b, tol);
}
template <typename T>
void expect_matches(const std::string& what, const std::vector<T>& a, const TensorView& b,
                    double tol) {
  std::vector<float> f(a.begin(), a.end());
  expect_matches(what, f.data(), f.size(), b, tol);
}

// Compares every tensor of one replan with case `i` of the fixture.
inline void expect_trace_matches(const HeadFixture& fx, std::size_t i, const model::Trace& tr,
                                 double tol) {
  const std::string p = "case" + std::to_string(i) + ".";
  std::vector<float> slot_mask(tr.selection.mask.begin(), tr.selection.mask.end());
  expect_matches(p + "nbr_idx", tr.selection.index, fx.tensor(p + "nbr_idx"), 0);
  expect_matches(p + "nbr_mask", slot_mask.data(), slot_mask.size(), fx.tensor(p + "nbr_mask"), 0);
  expect_matches(p + "nbr_dist", tr.selection.slot_distance, fx.tensor(p + "nbr_dist"), tol);
  expect_matches(p + "f_nbr", tr.f_nbr, fx.tensor(p + "f_nbr"), tol);
  expect_matches(p + "q_ego_tilde", tr.q_ego_tilde, fx.tensor(p + "q_ego_tilde"), tol);
  expect_matches(p + "ecig_attn", tr.ecig_attn, fx.tensor(p + "ecig_attn"), tol);
  expect_matches(p + "gru_state", tr.gru_state, fx.tensor(p + "gru_state"), tol);
  expect_matches(p + "c_int", tr.c_int, fx.tensor(p + "c_int"), tol);
  expect_matches(p + "int_attn", tr.int_attn, fx.tensor(p + "int_attn"), tol);
  expect_matches(p + "w_cur", tr.w_cur, fx.tensor(p + "w_cur"), tol);
  expect_matches(p + "row_mask", tr.row_mask, fx.tensor(p + "row_mask"), 0);
  expect_matches(p + "w_tgt", tr.w_tgt, fx.tensor(p + "w_tgt"), tol);
  expect_matches(p + "flow_cond", tr.flow_cond, fx.tensor(p + "flow_cond"), tol);
  std::vector<float> steps, vels;
  for (const auto& m : tr.w_steps) steps.insert(steps.end(), m.data(), m.data() + m.size());
  for (const auto& m : tr.v_steps) vels.insert(vels.end(), m.data(), m.data() + m.size());
  expect_matches(p + "w_steps", steps.data(), steps.size(), fx.tensor(p + "w_steps"), tol);
  expect_matches(p + "v_steps", vels.data(), vels.size(), fx.tensor(p + "v_steps"), tol);
  const model::Decoded& d = tr.decoded;
  expect_matches(p + "q_motion_prime", d.q_motion_prime, fx.tensor(p + "q_motion_prime"), tol);
  expect_matches(p + "alpha", d.alpha, fx.tensor(p + "alpha"), tol);
  expect_matches(p + "motion_logits", d.motion_logits, fx.tensor(p + "motion_logits"), tol);
  expect_matches(p + "motion_prob", d.motion_prob, fx.tensor(p + "motion_prob"), tol);
  expect_matches(p + "motion_traj", d.motion_traj, fx.tensor(p + "motion_traj"), tol);
  expect_matches(p + "q_plan", d.q_plan, fx.tensor(p + "q_plan"), tol);
  if (fx.has(p + "plan_motion_attn")) {
    expect_matches(p + "plan_motion_attn", d.plan_motion_attn, fx.tensor(p + "plan_motion_attn"),
                   tol);
  } else {
    EXPECT_EQ(d.plan_motion_attn.size(), 0) << p << "plan_motion_attn without the weights for it";
  }
  expect_matches(p + "plan_logits", d.plan_logits, fx.tensor(p + "plan_logits"), tol);
  expect_matches(p + "plan_prob", d.plan_prob, fx.tensor(p + "plan_prob"), tol);
  expect_matches(p + "plan_traj", d.plan_traj, fx.tensor(p + "plan_traj"), tol);
  EXPECT_EQ(d.chosen_mode, static_cast<int>(fx.tensor(p + "chosen_mode").at(0)))
      << p << "chosen_mode";
}

inline void expect_probe_matches(const HeadFixture& fx, std::size_t i, std::size_t j,
                                 const nn::Mat& w_t, const model::Decoded& d, double tol) {
  const std::string p = "case" + std::to_string(i) + ".probe" + std::to_string(j) + ".";
  expect_matches(p + "w_t", w_t, fx.tensor(p + "w_t"), tol);
  expect_matches(p + "alpha", d.alpha, fx.tensor(p + "alpha"), tol);
  expect_matches(p + "plan_traj", d.plan_traj, fx.tensor(p + "plan_traj"), tol);
  expect_matches(p + "plan_prob", d.plan_prob, fx.tensor(p + "plan_prob"), tol);
  expect_matches(p + "motion_traj", d.motion_traj, fx.tensor(p + "motion_traj"), tol);
}

}  // namespace gw::test
