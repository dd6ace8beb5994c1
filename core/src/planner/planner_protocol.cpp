#include "gw/planner/planner_protocol.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "gw/load_error.hpp"
#include "gw/model/neighbour_selection.hpp"
#include "gw/scene_validation.hpp"
#include "gw/settings/settings_io.hpp"

namespace gw::planner {

namespace {

const char* const kHello = "planner handshake";
const char* const kReply = "planner reply";

std::string metadata_or(const SafeTensorsFile& f, const std::string& key, const std::string& dflt) {
  const auto it = f.metadata().find(key);
  return it == f.metadata().end() ? dflt : it->second;
}

int int_field(const SafeTensorsFile& f, const std::string& key, int dflt, int lo, int hi) {
  const auto it = f.metadata().find(key);
  if (it == f.metadata().end()) return dflt;
  int v = 0;
  const auto [end, ec] =
      std::from_chars(it->second.data(), it->second.data() + it->second.size(), v);
  if (ec != std::errc() || end != it->second.data() + it->second.size() || v < lo || v > hi) {
    throw LoadError(kHello, "__metadata__." + key,
                    "expected a whole number in [" + std::to_string(lo) + ", " +
                        std::to_string(hi) + "], found '" + it->second + "'");
  }
  return v;
}

std::set<std::string> name_list(const SafeTensorsFile& f, const std::string& key,
                                const std::set<std::string>& known) {
  std::set<std::string> out;
  const std::string text = metadata_or(f, key, "");
  std::size_t begin = 0;
  while (begin <= text.size()) {
    std::size_t end = text.find(',', begin);
    if (end == std::string::npos) end = text.size();
    const std::string name = text.substr(begin, end - begin);
    if (!name.empty()) {
      if (!known.count(name)) {
        std::string all;
        for (const std::string& k : known) all += (all.empty() ? "" : ", ") + k;
        throw LoadError(kHello, "__metadata__." + key,
                        "unknown name '" + name + "' (known: " + all + ")");
      }
      out.insert(name);
    }
    begin = end + 1;
  }
  return out;
}

std::string join_ids(const std::vector<std::int64_t>& ids) {
  std::string out;
  for (const std::int64_t id : ids) {
    if (!out.empty()) out += ',';
    out += std::to_string(id);
  }
  return out;
}

std::string format_float(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

void add_mat(SafeTensorsWriter& w, const std::string& name, std::vector<std::int64_t> shape,
             const nn::Mat& m) {
  // nn::Mat is row-major, so its storage is the C-order tensor.
  w.add(name, DType::F32, std::move(shape),
        std::span<const float>(m.data(), static_cast<std::size_t>(m.size())));
}

// "i, j, k" of the flat element `flat` of `t`.
std::string element_index(const TensorView& t, std::size_t flat) {
  std::string at;
  for (std::size_t i = t.shape.size(); i-- > 0;) {
    const auto extent = static_cast<std::size_t>(t.shape[i]);
    at = std::to_string(flat % extent) + (at.empty() ? "" : ", ") + at;
    flat /= extent;
  }
  return at;
}

// Trajectories in metres stay within the scene's coordinate bound: a plan of 3e38 m is a fault,
// not an L2 of 4e38.
void check_coordinates(const TensorView& t, const std::string& name) {
  static_assert(kMaxSceneCoordinate == 1e7, "the message below names the bound");
  const std::vector<float> v = t.to_floats();
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (std::abs(v[k]) > kMaxSceneCoordinate) {
      char value[32];
      std::snprintf(value, sizeof value, "%g", static_cast<double>(v[k]));
      throw LoadError(kReply, name,
                      "element [" + element_index(t, k) + "] is " + value +
                          ": beyond the scene coordinate bound (1e7 m)");
    }
  }
}

// Confidences are probabilities: the debugger shows and compares them as such.
void check_confidences(const TensorView& t, const std::string& name) {
  const std::vector<float> v = t.to_floats();
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (!(v[k] >= 0 && v[k] <= 1)) {
      char value[32];
      std::snprintf(value, sizeof value, "%g", static_cast<double>(v[k]));
      throw LoadError(kReply, name,
                      "element [" + element_index(t, k) + "] is " + value +
                          ": expected a confidence in [0, 1]");
    }
  }
}

// The reply's tensor `name` with exactly `shape` (-1: any size there), finite; null when absent.
const TensorView* reply_tensor(const SafeTensorsFile& reply, const std::string& name,
                               const std::vector<std::int64_t>& shape) {
  const TensorView* t = reply.find(name);
  if (!t) return nullptr;
  bool ok = t->shape.size() == shape.size();
  for (std::size_t i = 0; ok && i < shape.size(); ++i) ok = shape[i] < 0 || t->shape[i] == shape[i];
  if (!ok) {
    std::string want = "[";
    for (std::size_t i = 0; i < shape.size(); ++i)
      want += (i ? ", " : "") + (shape[i] < 0 ? std::string("*") : std::to_string(shape[i]));
    throw LoadError(kReply, name, "expected shape " + want + "], found " + t->shape_string());
  }
  if (const auto bad = t->first_non_finite()) {
    throw LoadError(kReply, name,
                    "element [" + element_index(*t, *bad) + "] is " +
                        (std::isnan(t->at(*bad)) ? "NaN" : "infinite"));
  }
  return t;
}

nn::Mat as_mat(const TensorView& t, Eigen::Index rows, Eigen::Index cols) {
  nn::Mat m(rows, cols);
  t.copy_to(std::span<float>(m.data(), static_cast<std::size_t>(m.size())));
  return m;
}

}  // namespace

std::string hello_message() {
  SafeTensorsWriter w;
  w.set_metadata("gw.type", "hello");
  w.set_metadata("gw.protocol", kProtocolVersion);
  return w.bytes();
}

std::string bye_message() {
  SafeTensorsWriter w;
  w.set_metadata("gw.type", "bye");
  return w.bytes();
}

PlannerInfo parse_hello(const SafeTensorsFile& reply) {
  const std::string type = metadata_or(reply, "gw.type", "");
  if (type == "error")
    throw LoadError(
        kHello, "",
        "the planner refused: " + printable(metadata_or(reply, "message", "(no message)"), 200));
  if (type != "hello")
    throw LoadError(kHello, "__metadata__.gw.type",
                    "expected 'hello', found '" + printable(type, 40) + "'");
  const std::string protocol = metadata_or(reply, "gw.protocol", "");
  if (protocol != kProtocolVersion) {
    throw LoadError(kHello, "__metadata__.gw.protocol",
                    std::string("the debugger speaks protocol ") + kProtocolVersion +
                        ", the planner '" + protocol + "'");
  }
  PlannerInfo info;
  info.name = metadata_or(reply, "name", "planner");
  info.version = metadata_or(reply, "version", "");
  info.settings = name_list(reply, "settings", known_settings());
  info.outputs = name_list(reply, "outputs", known_outputs());
  info.outputs.insert("plan_traj");
  info.history = int_field(reply, "history", info.history, 1, 64);
  info.map_points = int_field(reply, "map_points", info.map_points, 2, 256);
  info.horizon = int_field(reply, "horizon", info.horizon, 1, 1000);
  info.reset = int_field(reply, "reset", 0, 0, 1) == 1;
  return info;
}

std::string reset_message(std::uint64_t id, const Scene& scene, std::size_t start_frame,
                          double step_dt, bool reactive) {
  SafeTensorsWriter w;
  w.set_metadata("gw.type", "reset");
  w.set_metadata("gw.id", std::to_string(id));
  w.set_metadata("scene", scene.name);
  w.set_metadata("frame", std::to_string(start_frame));
  w.set_metadata("period", format_float(scene.period));
  w.set_metadata("step_dt", format_float(step_dt));
  w.set_metadata("agents", reactive ? "reactive" : "nonreactive");
  return w.bytes();
}

void parse_reset_reply(const SafeTensorsFile& reply, std::uint64_t id) {
  const std::string type = metadata_or(reply, "gw.type", "");
  if (type == "error")
    throw LoadError(kReply, "",
                    "the planner failed to reset: " +
                        printable(metadata_or(reply, "message", "(no message)"), 200));
  if (type != "reset")
    throw LoadError(kReply, "__metadata__.gw.type",
                    "expected 'reset', found '" + printable(type, 40) + "'");
  if (metadata_or(reply, "gw.id", "") != std::to_string(id))
    throw LoadError(
        kReply, "__metadata__.gw.id",
        "expected " + std::to_string(id) + ", found '" + metadata_or(reply, "gw.id", "") + "'");
}

std::string plan_request(std::uint64_t id, const Scene& scene, std::size_t frame,
                         const model::ModelInputs& in, const model::InferenceSettings& s,
                         float flow_t, const std::set<std::string>& want,
                         const RunContext& context) {
  SafeTensorsWriter w;
  w.set_metadata("gw.type", "plan");
  w.set_metadata("gw.id", std::to_string(id));
  w.set_metadata("period", format_float(scene.period));
  w.set_metadata("mode", context.closed_loop ? "closed_loop" : "open_loop");
  if (context.closed_loop) {
    w.set_metadata("step_dt", format_float(context.step_dt));
    w.set_metadata("sim_time", format_float(context.sim_time));
  }
  w.set_metadata("scene", scene.name);
  w.set_metadata("frame", std::to_string(frame));
  w.set_metadata("timestamp", format_float(scene.frames.at(frame).timestamp));
  w.set_metadata("command", std::string(to_string(scene.frames.at(frame).command)));
  {
    const Pose& e = scene.frames.at(frame).ego.pose;
    w.set_metadata("ego_pose",
                   format_float(e.x) + "," + format_float(e.y) + "," + format_float(e.yaw));
  }
  w.set_metadata("agent_ids", join_ids(in.agent_ids));
  for (const settings::SettingInfo& info : settings::kSettings)
    w.set_metadata(std::string(info.name), settings::protocol_text(s, info));
  w.set_metadata("flow_t", format_float(flow_t));
  std::string wanted;
  for (const std::string& o : want) wanted += (wanted.empty() ? "" : ",") + o;
  if (!wanted.empty()) w.set_metadata("want", wanted);

  const std::int64_t N = in.agents(), L = in.ego_hist.rows(), P = in.map_elements();
  add_mat(w, "inputs.agent_hist", {N, L, model::kStateDim}, in.agent_hist);
  std::vector<float> cls(in.agent_class.begin(), in.agent_class.end());
  w.add("inputs.agent_class", DType::F32, {N}, cls);
  w.add("inputs.agent_score", DType::F32, {N}, in.agent_score);
  add_mat(w, "inputs.agent_size", {N, 2}, in.agent_size);
  add_mat(w, "inputs.ego_hist", {L, model::kStateDim}, in.ego_hist);
  add_mat(w, "inputs.map_pts", {P, in.map_pts.cols() / 2, 2}, in.map_pts);
  std::vector<float> types(in.map_type.begin(), in.map_type.end());
  w.add("inputs.map_type", DType::F32, {P}, types);
  std::vector<float> signals(in.map_signal.begin(), in.map_signal.end());
  w.add("inputs.map_signal", DType::F32, {P}, signals);
  for (const std::string_view name :
       {tensor_names::kInstanceFeatures, tensor_names::kEgoFeature, tensor_names::kMotionQueries,
        tensor_names::kPlanningQueries, tensor_names::kMapEmbedding}) {
    if (const TensorView* t = scene.frame_tensor(frame, name))
      w.add("features." + std::string(name), DType::F32, t->shape, t->to_floats());
  }
  return w.bytes();
}

ReplyInfo parse_plan_reply(const SafeTensorsFile& reply, std::uint64_t id,
                           const model::ModelInputs& in, const PlannerInfo& info,
                           model::Trace& trace) {
  const std::string type = metadata_or(reply, "gw.type", "");
  if (type == "error")
    throw LoadError(
        kReply, "",
        "the planner failed: " + printable(metadata_or(reply, "message", "(no message)"), 200));
  if (type != "plan")
    throw LoadError(kReply, "__metadata__.gw.type",
                    "expected 'plan', found '" + printable(type, 40) + "'");
  if (metadata_or(reply, "gw.id", "") != std::to_string(id)) {
    throw LoadError(
        kReply, "__metadata__.gw.id",
        "expected " + std::to_string(id) + ", found '" + metadata_or(reply, "gw.id", "") + "'");
  }
  ReplyInfo out;
  for (const TensorView& t : reply.tensors()) {
    out.bytes += t.nbytes;
    if (!known_outputs().count(t.name))
      throw LoadError(kReply, t.name, "not a tensor of the protocol");
    out.outputs.insert(t.name);
  }
  const std::string ms = metadata_or(reply, "compute_ms", "");
  if (!ms.empty()) {
    char* end = nullptr;
    const double v = std::strtod(ms.c_str(), &end);
    if (end == ms.c_str() || *end || !std::isfinite(v) || v < 0)
      throw LoadError(kReply, "__metadata__.compute_ms",
                      "expected milliseconds, found '" + ms + "'");
    out.compute_ms = v;
  }

  const std::int64_t N = in.agents(), T = info.horizon;
  const TensorView* plan = reply_tensor(reply, "plan_traj", {-1, T, 2});
  if (!plan) throw LoadError(kReply, "plan_traj", "missing (every reply carries the ego plans)");
  const std::int64_t M_ego = plan->shape[0];
  if (M_ego < 1 || M_ego > 64)
    throw LoadError(kReply, "plan_traj", "expected 1 to 64 modes, found " + std::to_string(M_ego));

  check_coordinates(*plan, "plan_traj");
  trace = model::Trace{};
  model::Decoded& d = trace.decoded;
  d.plan_traj = as_mat(*plan, M_ego, T * 2);
  if (const TensorView* p = reply_tensor(reply, "plan_prob", {M_ego})) {
    check_confidences(*p, "plan_prob");
    d.plan_prob = as_mat(*p, 1, M_ego);
  } else {
    d.plan_prob = nn::Vec::Constant(M_ego, 1.0f / static_cast<float>(M_ego));
  }
  d.plan_prob.maxCoeff(&d.chosen_mode);
  if (!reply.find("plan_prob")) d.chosen_mode = 0;

  const TensorView* alpha = reply_tensor(reply, "alpha", {N, -1});
  const std::int64_t M = alpha ? alpha->shape[1] : -1;
  if (alpha) d.alpha = as_mat(*alpha, N, M);
  if (const TensorView* m = reply_tensor(reply, "motion_traj", {N, M, T, 2})) {
    check_coordinates(*m, "motion_traj");
    d.motion_traj = as_mat(*m, N * m->shape[1], T * 2);
    if (const TensorView* p = reply_tensor(reply, "motion_prob", {N, m->shape[1]})) {
      check_confidences(*p, "motion_prob");
      d.motion_prob = as_mat(*p, N, m->shape[1]);
    }
  }

  model::NeighbourSelection& sel = trace.selection;
  sel.from_rules = false;
  sel.distance.resize(static_cast<std::size_t>(N));
  for (int i = 0; i < N; ++i)
    sel.distance[static_cast<std::size_t>(i)] = std::hypot(in.x(i), in.y(i));
  if (const TensorView* nb = reply_tensor(reply, "neighbours", {-1})) {
    const std::vector<float> idx = nb->to_floats();
    if (idx.empty() || idx.size() > 1024)
      throw LoadError(kReply, "neighbours",
                      "expected 1 to 1024 slots, found " + std::to_string(idx.size()));
    std::set<int> seen;
    for (std::size_t k = 0; k < idx.size(); ++k) {
      const float v = idx[k];
      if (v != std::floor(v) || v < -1 || v >= static_cast<float>(N) ||
          (v >= 0 && !seen.insert(static_cast<int>(v)).second)) {
        throw LoadError(kReply, "neighbours",
                        "slot " + std::to_string(k) + " is " + format_float(v) +
                            ": expected a distinct agent row in [0, " + std::to_string(N) +
                            ") or -1 for padding");
      }
      const int i = static_cast<int>(v);
      sel.index.push_back(i);
      sel.mask.push_back(i >= 0);
      sel.slot_distance.push_back(i >= 0 ? sel.distance[static_cast<std::size_t>(i)] : 0.0f);
      if (i >= 0) sel.candidates.push_back(i);
    }
    const auto K = static_cast<std::int64_t>(idx.size());
    if (const TensorView* a = reply_tensor(reply, "ecig_attn", {-1, M_ego, K})) {
      if (a->shape[0] < 1 || a->shape[0] > 64)
        throw LoadError(kReply, "ecig_attn", "expected 1 to 64 heads");
      trace.ecig_attn = as_mat(*a, a->shape[0] * M_ego, K);
    }
  } else if (reply.find("ecig_attn")) {
    throw LoadError(kReply, "ecig_attn",
                    "needs the neighbours tensor to say which agent each key is");
  }

  if (const TensorView* w = reply_tensor(reply, "w_steps", {-1, N + 1, -1})) {
    const std::int64_t steps = w->shape[0], C = w->shape[2];
    if (steps < 2 || steps > 65 || C < 1)
      throw LoadError(kReply, "w_steps",
                      "expected [S + 1, N + 1, C] with S in [1, 64], found " + w->shape_string());
    const std::vector<float> v = w->to_floats();
    for (std::int64_t k = 0; k < steps; ++k) {
      nn::Mat m(N + 1, C);
      std::copy_n(v.begin() + k * (N + 1) * C, (N + 1) * C, m.data());
      trace.w_steps.push_back(std::move(m));
    }
    trace.w_cur = trace.w_steps.front();
    trace.row_mask.resize(static_cast<std::size_t>(N + 1));
    for (std::int64_t r = 0; r <= N; ++r)
      trace.row_mask[static_cast<std::size_t>(r)] =
          trace.w_cur.row(r).cwiseAbs().maxCoeff() > 0 || r == N;
  }
  return out;
}

}  // namespace gw::planner
