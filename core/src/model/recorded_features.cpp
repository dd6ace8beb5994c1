#include "gw/model/recorded_features.hpp"

#include <span>

#include "gw/load_error.hpp"

namespace gw::model {

namespace {

const TensorView& require(const Scene& scene, std::size_t k, std::string_view name,
                          std::vector<std::int64_t> shape) {
  const TensorView* t = scene.frame_tensor(k, name);
  const std::string field = "tensor '" + frame_tensor_name(k, name) + "'";
  const std::string file = scene.tensors ? scene.tensors->path() : scene.json_path;
  std::string expected = "[";
  for (std::size_t i = 0; i < shape.size(); ++i)
    expected += (i ? ", " : "") + std::to_string(shape[i]);
  expected += "]";
  if (!t) throw LoadError(file, field, "missing; the model needs it with shape " + expected);
  if (t->shape != shape) {
    throw LoadError(file, field,
                    "the model needs shape " + expected + ", found " + t->shape_string());
  }
  return *t;
}

template <typename M>
void copy(const TensorView& t, M& m) {
  t.copy_to(std::span<float>(m.data(), static_cast<std::size_t>(m.size())));
}

}  // namespace

bool has_recorded_features(const Scene& scene, std::size_t k) {
  return scene.frame_tensor(k, tensor_names::kInstanceFeatures) != nullptr;
}

void encoded_from_recorded(const Scene& scene, std::size_t k, const Architecture& a,
                           EncodedFrame& out) {
  const auto N = static_cast<std::int64_t>(scene.frames.at(k).agents.size());
  out.f.resize(N, a.C);
  copy(require(scene, k, tensor_names::kInstanceFeatures, {N, a.C}), out.f);
  out.f_ego.resize(a.C);
  copy(require(scene, k, tensor_names::kEgoFeature, {a.C}), out.f_ego);
  out.q_motion.resize(N * a.M, a.C);
  copy(require(scene, k, tensor_names::kMotionQueries, {N, a.M, a.C}), out.q_motion);
  out.q_motion_is_f_plus_mode = false;
  out.q_ego.resize(a.M_ego, a.C);
  copy(require(scene, k, tensor_names::kPlanningQueries, {a.M_ego, a.C}), out.q_ego);
  out.map_pooled = nn::Vec::Zero(a.C);
  out.map_elements.resize(0, a.C);
  if (const TensorView* m = scene.frame_tensor(k, tensor_names::kMapEmbedding)) {
    const auto P = m->shape.at(0);
    const TensorView& map = require(scene, k, tensor_names::kMapEmbedding, {P, a.C});
    out.map_elements.resize(P, a.C);
    copy(map, out.map_elements);
    if (P > 0) out.map_pooled = out.map_elements.colwise().sum() / static_cast<float>(P);
  }
}

}  // namespace gw::model
