#include "gw/model/model_weights.hpp"

#include <set>

#include "gw/load_error.hpp"
#include "gw/safetensors.hpp"

namespace gw::model {

namespace {

constexpr const char* kFormat = "graphworld-head";
constexpr const char* kFormatVersion = "1";

class ParameterReader {
 public:
  explicit ParameterReader(const SafeTensorsFile& file) : file_(file) {}

  nn::Mat matrix(const std::string& name, int rows, int cols) {
    const TensorView& t = take(name, {rows, cols});
    nn::Mat m(rows, cols);
    t.copy_to(std::span<float>(m.data(), static_cast<std::size_t>(m.size())));
    return m;
  }
  // A [a, b, c] tensor as an [a, b * c] matrix (row-major, like the file).
  nn::Mat tensor3(const std::string& name, int a, int b, int c) {
    const TensorView& t = take(name, {a, b, c});
    nn::Mat m(a, b * c);
    t.copy_to(std::span<float>(m.data(), static_cast<std::size_t>(m.size())));
    return m;
  }
  nn::Vec vector(const std::string& name, int n) {
    const TensorView& t = take(name, {n});
    nn::Vec v(n);
    t.copy_to(std::span<float>(v.data(), static_cast<std::size_t>(v.size())));
    return v;
  }
  nn::Linear linear(const std::string& prefix, int in, int out) {
    nn::Linear l{matrix(prefix + ".weight", out, in), vector(prefix + ".bias", out), {}};
    l.prepare();
    return l;
  }
  nn::Mlp mlp(const std::string& prefix, int in, int hidden, int out) {
    return {linear(prefix + ".fc1", in, hidden), linear(prefix + ".fc2", hidden, out)};
  }
  nn::LayerNorm layer_norm(const std::string& prefix, int n) {
    return {vector(prefix + ".weight", n), vector(prefix + ".bias", n), 1e-5f};
  }
  nn::MultiheadAttention attention(const std::string& prefix, int C, int heads) {
    nn::MultiheadAttention a;
    a.heads = heads;
    a.in_proj_weight = matrix(prefix + ".in_proj_weight", 3 * C, C);
    a.in_proj_bias = vector(prefix + ".in_proj_bias", 3 * C);
    a.out_proj = linear(prefix + ".out_proj", C, C);
    a.prepare();
    return a;
  }
  nn::GruCell gru(const std::string& prefix, int in, int hidden) {
    nn::GruCell g{matrix(prefix + ".weight_ih", 3 * hidden, in),
                  matrix(prefix + ".weight_hh", 3 * hidden, hidden),
                  vector(prefix + ".bias_ih", 3 * hidden),
                  vector(prefix + ".bias_hh", 3 * hidden),
                  {},
                  {}};
    g.prepare();
    return g;
  }
  void check_nothing_left() const {
    for (const auto& t : file_.tensors()) {
      if (!used_.count(t.name)) {
        throw LoadError(file_.path(), "tensor '" + t.name + "'",
                        "not a parameter of this architecture (a weight file of another model?)");
      }
    }
  }

 private:
  const TensorView& take(const std::string& name, std::vector<std::int64_t> shape) {
    const TensorView* t = file_.find(name);
    std::string expected = "[";
    for (std::size_t i = 0; i < shape.size(); ++i)
      expected += (i ? ", " : "") + std::to_string(shape[i]);
    expected += "]";
    if (!t)
      throw LoadError(file_.path(), "tensor '" + name + "'",
                      "missing (expected shape " + expected + ")");
    if (t->shape != shape) {
      throw LoadError(file_.path(), "tensor '" + name + "'",
                      "expected shape " + expected + ", found " + t->shape_string());
    }
    if (auto bad = t->first_non_finite()) {
      throw LoadError(file_.path(), "tensor '" + name + "'",
                      "element " + std::to_string(*bad) + " is not finite");
    }
    used_.insert(name);
    return *t;
  }

  const SafeTensorsFile& file_;
  std::set<std::string> used_;
};

}  // namespace

std::shared_ptr<const ModelWeights> ModelWeights::load(const std::string& path) {
  return reading_file(path, [&] { return from_file(SafeTensorsFile::open(path)); });
}

std::shared_ptr<const ModelWeights> ModelWeights::from_file(const SafeTensorsFile& file) {
  const std::string& path = file.path();
  auto w = std::make_shared<ModelWeights>();
  w->path = path;
  w->metadata = file.metadata();
  auto meta = w->metadata.find("format");
  if (meta == w->metadata.end() || meta->second != kFormat) {
    throw LoadError(
        path, "__metadata__.format",
        std::string("expected \"") + kFormat + "\" (is this a GraphWorld head weight file?)");
  }
  // Version 1 is the only layout this reader knows; a file without the key predates it.
  auto version = w->metadata.find("format_version");
  if (version != w->metadata.end() && version->second != kFormatVersion) {
    throw LoadError(path, "__metadata__.format_version",
                    std::string("expected \"") + kFormatVersion + "\", found \"" +
                        printable(version->second, 40) + "\" (written by a newer gwdebug?)");
  }
  auto cfg = w->metadata.find("config");
  if (cfg == w->metadata.end()) throw LoadError(path, "__metadata__.config", "missing");
  w->config = parse_model_config(cfg->second, path);
  const Architecture& a = w->config.arch;
  const int C = a.C, L = a.L, T = a.T;
  ParameterReader r(file);
  w->plan_queries = r.matrix("encoders.plan_queries", a.M_ego, C);
  w->mode_queries = r.matrix("encoders.mode_queries", a.M, C);
  w->agent_encoder = r.mlp("encoders.agent_encoder", L * kStateDim + kNumClasses + 2, C, C);
  w->ego_encoder = r.mlp("encoders.ego_encoder", L * kStateDim, C, C);
  w->command_embedding = r.matrix("encoders.command_embedding.weight", kNumCommands, C);
  w->map_encoder = r.mlp("encoders.map_encoder", a.map_input_width(), C, C);
  w->nbr_self_attn = r.attention("ecig.nbr_self_attn", C, a.heads);
  w->nbr_self_norm = r.layer_norm("ecig.nbr_self_norm", C);
  w->cross_attn = r.attention("ecig.cross_attn", C, a.heads);
  w->cross_norm = r.layer_norm("ecig.cross_norm", C);
  w->hist_ego = r.linear("ecig.hist_ego", kStateDim, C);
  w->hist_nbr = r.linear("ecig.hist_nbr", kStateDim, C);
  w->gru = r.gru("ecig.gru", 3 * C, C);
  w->int_attn = r.attention("ecig.int_attn", C, a.heads);
  w->int_norm = r.layer_norm("ecig.int_norm", C);
  w->rel_mlp = r.mlp("ecig.rel_mlp", C + 2, C, C);
  w->phi_a = r.mlp("ecig.phi_a", 2 * C, C, C);
  w->phi_e = r.mlp("ecig.phi_e", C, C, C);
  w->phi_tgt = r.mlp("wscp.phi_tgt", 3 * C, C, C);
  w->time_freqs = r.vector("wscp.time_freqs", C / 2);
  w->time_proj = r.linear("wscp.time_proj", C, C);
  w->cond_proj = r.linear("wscp.cond_proj", 3 * C, C);
  w->velocity = r.mlp("wscp.velocity", 2 * C, C, C);
  w->phi_c = r.linear("wscp.phi_c", C, C);
  w->motion_norm = r.layer_norm("wscp.motion_norm", C);
  w->f_imp = r.mlp("wscp.f_imp", 2 * C, C, 1);
  w->motion_head = r.mlp("heads.motion", C, C, 1 + 2 * T);
  w->plan_head = r.mlp("heads.plan", C, C, 1 + 2 * T);
  if (a.plan_score_head) w->plan_score = r.mlp("heads.plan_score", C, C, 1);
  if (a.plan_anchors) w->plan_anchors = r.tensor3("heads.plan_anchors", a.M_ego, T, 2);
  if (a.plan_attends_motion) {
    w->plan_motion_attn = r.attention("heads.plan_motion_attn", C, a.heads);
    w->plan_motion_norm = r.layer_norm("heads.plan_motion_norm", C);
  }
  r.check_nothing_left();
  return w;
}

}  // namespace gw::model
