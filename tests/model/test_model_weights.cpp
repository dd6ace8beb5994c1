#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <memory>

#include "../support/source_dir.hpp"
#include "../support/test_support.hpp"
#include "gw/debug/session.hpp"
#include "gw/model/model_weights.hpp"
#include "gw/safetensors.hpp"
#include "gw/scene_io.hpp"

namespace gw {

namespace {

std::string good_weights() {
  return std::string(GW_SOURCE_DIR) + "/tests/fixtures/head_small/weights.safetensors";
}

// Rewrites the good weight file with `edit` applied to each tensor (return false to drop it).
void rewrite(const std::string& out,
             const std::function<bool(const TensorView&, SafeTensorsWriter&)>& edit,
             std::map<std::string, std::string> metadata_changes = {}) {
  const SafeTensorsFile in = SafeTensorsFile::open(good_weights());
  SafeTensorsWriter w;
  auto meta = in.metadata();
  for (const auto& [k, v] : metadata_changes) meta[k] = v;
  for (const auto& [k, v] : meta) w.set_metadata(k, v);
  for (const TensorView& t : in.tensors()) {
    if (edit(t, w)) w.add(t.name, t.dtype, t.shape, t.to_floats());
  }
  w.write(out);
}

}  // namespace

TEST(ModelWeights, LoadsTheReferenceExportWithItsConfiguration) {
  const auto w = model::ModelWeights::load(good_weights());
  EXPECT_EQ(w->config.arch.C, 16);
  EXPECT_EQ(w->config.arch.heads, 2);
  EXPECT_EQ(w->config.arch.M, 3);
  EXPECT_EQ(w->config.defaults.K, 3);
  EXPECT_FLOAT_EQ(w->config.defaults.tau, 12.0f);
  EXPECT_EQ(w->config.defaults.solver, model::Solver::Euler);
  EXPECT_EQ(w->cross_attn.in_proj_weight.rows(), 48);
  EXPECT_EQ(w->gru.weight_ih.cols(), 48);
}

TEST(ModelWeights, MissingTensorIsNamed) {
  test::TempDir dir;
  rewrite(dir.file("w.safetensors"),
          [](const TensorView& t, SafeTensorsWriter&) { return t.name != "wscp.phi_c.weight"; });
  test::expect_load_error([&] { model::ModelWeights::load(dir.file("w.safetensors")); },
                          "tensor 'wscp.phi_c.weight'", "missing (expected shape [16, 16])");
}

TEST(ModelWeights, WrongShapeIsNamedWithExpectedAndFound) {
  test::TempDir dir;
  rewrite(dir.file("w.safetensors"), [](const TensorView& t, SafeTensorsWriter& w) {
    if (t.name != "ecig.gru.weight_hh") return true;
    w.add(t.name, t.dtype, {48, 15}, std::vector<float>(48 * 15, 0.0f));
    return false;
  });
  test::expect_load_error([&] { model::ModelWeights::load(dir.file("w.safetensors")); },
                          "tensor 'ecig.gru.weight_hh'", "expected shape [48, 16], found [48, 15]");
}

TEST(ModelWeights, ExtraTensorMeansAnotherArchitecture) {
  test::TempDir dir;
  rewrite(dir.file("w.safetensors"), [](const TensorView& t, SafeTensorsWriter& w) {
    if (t.name == "heads.plan.fc2.bias")
      w.add("heads.plan.fc3.weight", DType::F32, {2}, std::vector<float>{1, 2});
    return true;
  });
  test::expect_load_error([&] { model::ModelWeights::load(dir.file("w.safetensors")); },
                          "tensor 'heads.plan.fc3.weight'", "not a parameter of this architecture");
}

TEST(ModelWeights, NonFiniteWeightIsRejected) {
  test::TempDir dir;
  rewrite(dir.file("w.safetensors"), [](const TensorView& t, SafeTensorsWriter& w) {
    if (t.name != "wscp.f_imp.fc2.bias") return true;
    w.add(t.name, t.dtype, t.shape, std::vector<float>{std::numeric_limits<float>::quiet_NaN()});
    return false;
  });
  test::expect_load_error([&] { model::ModelWeights::load(dir.file("w.safetensors")); },
                          "tensor 'wscp.f_imp.fc2.bias'", "not finite");
}

TEST(ModelWeights, HalfPrecisionWeightsAreAccepted) {
  test::TempDir dir;
  rewrite(dir.file("w.safetensors"), [](const TensorView& t, SafeTensorsWriter& w) {
    w.add(t.name, DType::BF16, t.shape, t.to_floats());
    return false;
  });
  const auto w = model::ModelWeights::load(dir.file("w.safetensors"));
  EXPECT_EQ(w->config.arch.C, 16);
}

TEST(ModelWeights, WrongFormatTagOrConfigIsRejected) {
  test::TempDir dir;
  rewrite(dir.file("a.safetensors"), [](const TensorView&, SafeTensorsWriter&) { return true; },
          {{"format", "resnet"}});
  test::expect_load_error([&] { model::ModelWeights::load(dir.file("a.safetensors")); },
                          "__metadata__.format", "graphworld-head");
  rewrite(dir.file("b.safetensors"), [](const TensorView&, SafeTensorsWriter&) { return true; },
          {{"config", R"({"C": 16, "heads": 3})"}});
  test::expect_load_error([&] { model::ModelWeights::load(dir.file("b.safetensors")); },
                          "__metadata__.config.heads", "divisible by heads");
  rewrite(dir.file("c.safetensors"), [](const TensorView&, SafeTensorsWriter&) { return true; },
          {{"config", "{nope"}});
  test::expect_load_error([&] { model::ModelWeights::load(dir.file("c.safetensors")); },
                          "__metadata__.config", "not valid JSON");
  rewrite(dir.file("d.safetensors"), [](const TensorView&, SafeTensorsWriter&) { return true; },
          {{"format_version", "2"}});
  test::expect_load_error([&] { model::ModelWeights::load(dir.file("d.safetensors")); },
                          "__metadata__.format_version", "expected \"1\", found \"2\"");
}

// Weights that overflow give a plan of infinities: an error naming the frame and the settings,
// not an "n/a" metric.
TEST(ModelWeights, OverflowingWeightsGiveAnErrorNotAMetric) {
  test::TempDir dir;
  rewrite(dir.file("huge.safetensors"), [](const TensorView& t, SafeTensorsWriter& w) {
    if (t.name != "heads.plan.fc2.bias") return true;
    std::vector<float> v(t.numel(), 3e38f);
    w.add(t.name, t.dtype, t.shape, v);
    return false;
  });
  const auto weights = model::ModelWeights::load(dir.file("huge.safetensors"));
  Scene scene =
      load_scene(std::string(GW_SOURCE_DIR) + "/scenes/builtin/highway_merge.gwscene.json");
  debug::Session s;
  s.set_series_in_background(false);
  s.set_scene(std::make_shared<Scene>(scene));
  s.set_model(weights);
  s.set_frame(10);
  s.update();
  EXPECT_NE(s.plan_problem().find("frame 10: the model's output is not finite (plan_traj["),
            std::string::npos)
      << s.plan_problem();
  EXPECT_NE(s.plan_problem().find("with strategy=radius tau="), std::string::npos);
}

TEST(ModelWeights, TruncatedOrForeignFilesAreErrorsNotCrashes) {
  test::TempDir dir;
  const std::string bytes = test::read_file(good_weights());
  for (std::size_t n :
       {std::size_t{0}, std::size_t{7}, std::size_t{100}, bytes.size() / 2, bytes.size() - 1}) {
    test::write_file(dir.file("cut.safetensors"), bytes.substr(0, n));
    EXPECT_THROW(model::ModelWeights::load(dir.file("cut.safetensors")), LoadError) << n;
  }
  test::expect_load_error(
      [&] {
        model::ModelWeights::load(std::string(GW_SOURCE_DIR) +
                                  "/scenes/builtin/highway_merge.gwscene.json");
      },
      "header", "");
}

}  // namespace gw
