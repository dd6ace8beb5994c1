#include "gw/debug/recorded_plan.hpp"

#include <cmath>

#include "gw/safetensors.hpp"

namespace gw::debug {

std::optional<RecordedPlan> recorded_plan(const Scene& scene, std::size_t frame) {
  const TensorView* plan = scene.frame_tensor(frame, tensor_names::kRecordedPlan);
  if (!plan || plan->shape.size() != 3 || plan->shape[0] < 1) return std::nullopt;
  const Pose& ego = scene.frames.at(frame).ego.pose;
  const double c = std::cos(ego.yaw), s = std::sin(ego.yaw);
  const std::vector<float> v = plan->to_floats();
  const auto M = static_cast<std::size_t>(plan->shape[0]);
  const auto T = static_cast<std::size_t>(plan->shape[1]);
  RecordedPlan out;
  out.modes.resize(M);
  for (std::size_t m = 0; m < M; ++m) {
    for (std::size_t k = 0; k < T; ++k) {
      const double dx = v[(m * T + k) * 2] - ego.x, dy = v[(m * T + k) * 2 + 1] - ego.y;
      out.modes[m].push_back({c * dx + s * dy, -s * dx + c * dy});
    }
  }
  if (const TensorView* conf = scene.frame_tensor(frame, tensor_names::kRecordedPlanConfidence)) {
    out.confidence = conf->to_floats();
    for (std::size_t m = 1; m < out.confidence.size() && m < M; ++m) {
      if (out.confidence[m] > out.confidence[static_cast<std::size_t>(out.chosen)])
        out.chosen = static_cast<int>(m);
    }
  }
  return out;
}

bool has_recorded_plans(const Scene& scene) {
  for (std::size_t k = 0; k < scene.frames.size(); ++k) {
    if (scene.frame_tensor(k, tensor_names::kRecordedPlan)) return true;
  }
  return false;
}

}  // namespace gw::debug
