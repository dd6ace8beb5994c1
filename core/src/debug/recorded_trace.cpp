#include "gw/debug/recorded_trace.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "gw/debug/recorded_plan.hpp"

namespace gw::debug {

namespace {

nn::Mat as_mat(const TensorView& t, Eigen::Index rows, Eigen::Index cols) {
  nn::Mat m(rows, cols);
  t.copy_to(std::span<float>(m.data(), static_cast<std::size_t>(m.size())));
  return m;
}

void neighbour_slots(const Scene& scene, std::size_t frame, const model::ModelInputs& in,
                     model::NeighbourSelection& sel) {
  const int N = in.agents();
  sel.from_rules = false;
  sel.distance.resize(static_cast<std::size_t>(N));
  for (int i = 0; i < N; ++i)
    sel.distance[static_cast<std::size_t>(i)] = std::hypot(in.x(i), in.y(i));
  std::vector<int> rows;
  if (const TensorView* nb = scene.frame_tensor(frame, tensor_names::kRecordedNeighbours)) {
    for (const float v : nb->to_floats()) rows.push_back(static_cast<int>(v));
  } else if (const TensorView* a = scene.frame_tensor(frame, tensor_names::kRecordedAttention)) {
    // The agents that received attention, nearest first.
    const std::vector<float> v = a->to_floats();
    const auto M_ego = static_cast<std::size_t>(a->shape[0]);
    for (int i = 0; i < N; ++i) {
      bool any = false;
      for (std::size_t q = 0; q < M_ego; ++q)
        any |= v[q * static_cast<std::size_t>(N) + static_cast<std::size_t>(i)] > 0;
      if (any) rows.push_back(i);
    }
    std::stable_sort(rows.begin(), rows.end(), [&](int x, int y) {
      return sel.distance[static_cast<std::size_t>(x)] < sel.distance[static_cast<std::size_t>(y)];
    });
  }
  for (const int i : rows) {
    sel.index.push_back(i);
    sel.mask.push_back(i >= 0);
    sel.slot_distance.push_back(i >= 0 ? sel.distance[static_cast<std::size_t>(i)] : 0.0f);
    if (i >= 0) sel.candidates.push_back(i);
  }
}

void attention(const Scene& scene, std::size_t frame, int N, int M_ego, model::Trace& tr) {
  const auto K = static_cast<Eigen::Index>(tr.selection.index.size());
  if (K == 0) return;
  if (const TensorView* h = scene.frame_tensor(frame, tensor_names::kRecordedAttentionHeads);
      h && h->shape[1] == M_ego && h->shape[2] == K) {
    tr.ecig_attn = as_mat(*h, h->shape[0] * M_ego, K);
  } else if (const TensorView* a = scene.frame_tensor(frame, tensor_names::kRecordedAttention);
             a && a->shape[0] == M_ego) {
    const nn::Mat full = as_mat(*a, M_ego, N);
    tr.ecig_attn = nn::Mat::Zero(M_ego, K);
    for (Eigen::Index k = 0; k < K; ++k) {
      const int i = tr.selection.index[static_cast<std::size_t>(k)];
      if (i >= 0) tr.ecig_attn.col(k) = full.col(i);
    }
  }
}

void motions(const Scene& scene, std::size_t frame, int N, model::Decoded& d) {
  const TensorView* m = scene.frame_tensor(frame, tensor_names::kRecordedMotions);
  if (!m) return;
  const Pose& ego = scene.frames.at(frame).ego.pose;
  const double c = std::cos(ego.yaw), s = std::sin(ego.yaw);
  const auto M = m->shape[1], T = m->shape[2];
  const std::vector<float> v = m->to_floats();
  d.motion_traj.resize(N * M, T * 2);
  for (Eigen::Index r = 0; r < N * M; ++r) {
    for (Eigen::Index k = 0; k < T; ++k) {
      const std::size_t at = static_cast<std::size_t>((r * T + k) * 2);
      const double dx = v[at] - ego.x, dy = v[at + 1] - ego.y;
      d.motion_traj(r, 2 * k) = static_cast<float>(c * dx + s * dy);
      d.motion_traj(r, 2 * k + 1) = static_cast<float>(-s * dx + c * dy);
    }
  }
  if (const TensorView* p = scene.frame_tensor(frame, tensor_names::kRecordedMotionConfidence))
    d.motion_prob = as_mat(*p, N, M);
}

}  // namespace

bool recorded_trace(const Scene& scene, std::size_t frame, model::ModelInputs& inputs,
                    model::Trace& trace) {
  const std::optional<RecordedPlan> plan = recorded_plan(scene, frame);
  if (!plan) return false;
  inputs = model::build_model_inputs(scene, frame, model::Architecture{});
  trace = model::Trace{};
  const int N = inputs.agents();
  const auto M_ego = static_cast<Eigen::Index>(plan->modes.size());
  const auto T = static_cast<Eigen::Index>(plan->modes.front().size());
  model::Decoded& d = trace.decoded;
  d.plan_traj.resize(M_ego, T * 2);
  for (Eigen::Index m = 0; m < M_ego; ++m) {
    for (Eigen::Index k = 0; k < T; ++k) {
      const Point2& p = plan->modes[static_cast<std::size_t>(m)][static_cast<std::size_t>(k)];
      d.plan_traj(m, 2 * k) = static_cast<float>(p.x);
      d.plan_traj(m, 2 * k + 1) = static_cast<float>(p.y);
    }
  }
  d.plan_prob = nn::Vec::Constant(M_ego, 1.0f / static_cast<float>(M_ego));
  if (!plan->confidence.empty()) {
    for (Eigen::Index m = 0; m < M_ego; ++m)
      d.plan_prob[m] = plan->confidence[static_cast<std::size_t>(m)];
  }
  d.chosen_mode = plan->chosen;

  neighbour_slots(scene, frame, inputs, trace.selection);
  attention(scene, frame, N, static_cast<int>(M_ego), trace);
  if (const TensorView* a = scene.frame_tensor(frame, tensor_names::kRecordedAlpha))
    d.alpha = as_mat(*a, N, a->shape[1]);
  motions(scene, frame, N, d);
  if (const TensorView* w = scene.frame_tensor(frame, tensor_names::kRecordedWorldState)) {
    const auto steps = w->shape[0], R = w->shape[1], C = w->shape[2];
    const std::vector<float> v = w->to_floats();
    for (Eigen::Index k = 0; k < steps; ++k) {
      nn::Mat m(R, C);
      std::copy_n(v.begin() + k * R * C, R * C, m.data());
      trace.w_steps.push_back(std::move(m));
    }
    trace.w_cur = trace.w_steps.front();
    trace.row_mask.assign(static_cast<std::size_t>(R), 0);
    for (Eigen::Index r = 0; r < R; ++r)
      trace.row_mask[static_cast<std::size_t>(r)] =
          r == R - 1 || trace.w_cur.row(r).cwiseAbs().maxCoeff() > 0;
  }
  return true;
}

}  // namespace gw::debug
