#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench_planner.hpp"
#include "bench_score.hpp"
#include "commands.hpp"
#include "gw/debug/frame_planner.hpp"
#include "gw/median.hpp"
#include "gw/model/encoders.hpp"
#include "gw/model/flop_count.hpp"
#include "gw/model/graphworld_head.hpp"
#include "gw/model/recorded_features.hpp"
#include "gw/nn/streamed_product.hpp"
#include "gw/scene_io.hpp"
#include "gw/settings/settings_io.hpp"
#include "inference_options.hpp"
#include "planner_options.hpp"
#include "usage_error.hpp"

namespace gw::app {

namespace {

struct BenchOptions {
  std::string model, scene, planner;
  double planner_timeout_s = 10;
  int frame = -1;  // -1: the middle frame
  int repeat = 50, warmup = 5, threads = 1;
  bool json = false, plan_only = false, score = false;
  InferenceOptions inference;
};

// The machine's float GEMM rate for a shape like the head's largest product.
double measured_peak_gflops(int C, int rows) {
  nn::Mat a = nn::Mat::Random(rows, C), b = nn::Mat::Random(C, C), c(rows, C);
  std::vector<double> t;
  for (int i = 0; i < 25; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    c.noalias() = a * b.transpose();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  volatile float sink = c(0, 0);
  (void)sink;
  return 2.0 * rows * C * C / median(t) / 1e9;
}

int run_bench(const BenchOptions& o) {
  if (o.score) {
    if (!o.model.empty() || !o.planner.empty())
      throw UsageError("bench", "--score times the driving score alone: no --model or --planner");
    const Scene scene = load_scene(o.scene);
    if (o.frame >= static_cast<int>(scene.frames.size())) {
      std::cerr << "error: --frame: " << o.frame << " is past the last frame ("
                << scene.frames.size() - 1 << ")\n";
      return 2;
    }
    return run_score_bench(scene, o.frame, o.repeat, o.warmup, o.json);
  }
  if (o.model.empty() == o.planner.empty())
    throw UsageError("bench", "give either --model W or --planner CMD");
  const Scene scene = load_scene(o.scene);
  const std::size_t k = o.frame < 0 ? scene.frames.size() / 2 : static_cast<std::size_t>(o.frame);
  if (k >= scene.frames.size()) {
    std::cerr << "error: --frame: " << o.frame << " is past the last frame ("
              << scene.frames.size() - 1 << ")\n";
    return 2;
  }
  if (!o.planner.empty()) {
    return run_planner_bench(scene, k, o.planner, app_planner_options(o.planner_timeout_s),
                             o.inference.resolve({}), o.repeat, o.warmup, o.json, o.plan_only);
  }
  const auto weights = model::ModelWeights::load(o.model);
  const model::InferenceSettings s = o.inference.resolve(weights->config.defaults);
  Eigen::setNbThreads(o.threads);
  const auto& arch = weights->config.arch;
  const model::ModelInputs in = model::build_model_inputs(scene, k, arch);
  model::EncodedFrame enc;
  const bool recorded = model::has_recorded_features(scene, k);
  std::vector<double> encode_ms;
  model::Encoders encoders(weights);
  for (int i = 0; i < (recorded ? 1 : o.warmup + o.repeat); ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    if (recorded) {
      model::encoded_from_recorded(scene, k, arch, enc);
    } else {
      encoders.run(in, enc);
    }
    encode_ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  model::GraphWorldHead head(weights);
  model::Trace tr;
  std::vector<double> total, sel, ecig, world, flow, dec;
  for (int i = 0; i < o.warmup + o.repeat; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    head.replan(in, enc, s, tr);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (i < o.warmup) continue;
    total.push_back(ms);
    sel.push_back(tr.times.selection_ms);
    ecig.push_back(tr.times.ecig_ms);
    world.push_back(tr.times.world_ms);
    flow.push_back(tr.times.flow_ms);
    dec.push_back(tr.times.decode_ms);
  }
  const int rows = tr.selection.selected() + 1;
  const double flops = model::replan_flops(arch, s, in.agents(), rows, enc.q_motion_is_f_plus_mode);
  const double med = median(total);
  const double peak = measured_peak_gflops(arch.C, std::max(512, in.agents() * arch.M));
  const double gflops = flops / (med * 1e-3) / 1e9;
  if (o.json) {
    nlohmann::ordered_json j;
    j["scene"] = o.scene;
    j["frame"] = k;
    j["agents"] = in.agents();
    j["selected"] = rows - 1;
    j["threads"] = o.threads;
    j["features"] = recorded ? "recorded" : "encoders";
    j["encode_ms"] = median(encode_ms);
    j["median_ms"] = med;
    j["stages_ms"] = {{"selection", median(sel)},
                      {"ecig", median(ecig)},
                      {"world", median(world)},
                      {"flow", median(flow)},
                      {"decode", median(dec)}};
    j["flops"] = flops;
    j["gflops"] = gflops;
    j["peak_gflops"] = peak;
    j["product_kernel"] = std::string(nn::to_string(nn::product_kernel()));
    std::cout << j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    return 0;
  }
  std::printf(
      "scene %s, frame %zu: %d agents, %d selected neighbours, %d thread(s), features from %s\n",
      scene.name.c_str(), k, in.agents(), rows - 1, o.threads,
      recorded ? "recorded tensors" : "encoders");
  std::printf("settings: %s\n", settings::settings_words(s).c_str());
  std::printf(
      "product kernel: %s (for this CPU; GW_PRODUCT_KERNEL=sse2|avx2|avx512 asks for one)\n",
      std::string(nn::to_string(nn::product_kernel())).c_str());
  std::printf("median over %d replans (after %d warm-up):\n", o.repeat, o.warmup);
  std::printf("  neighbour selection  %8.3f ms\n", median(sel));
  std::printf("  ECIG attention       %8.3f ms\n", median(ecig));
  std::printf("  world encoder        %8.3f ms\n", median(world));
  std::printf("  flow (%d steps)       %8.3f ms\n", s.S, median(flow));
  std::printf("  decode               %8.3f ms\n", median(dec));
  std::printf(
      "  replan total         %8.3f ms   (%.1f GFLOP/s on %.3f GFLOP; GEMM peak here %.1f)\n", med,
      gflops, flops / 1e9, peak);
  std::printf("  encoders             %8.3f ms   (once per frame, cached between replans)\n",
              median(encode_ms));
  return 0;
}

}  // namespace

Action add_bench_command(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand("bench", "Replan latency per stage on your weights and scene");
  cmd->add_option("--model", o->model, "Weight file (.safetensors)")->check(CLI::ExistingFile);
  add_planner_option(*cmd, o->planner,
                     "Instead of --model: your planner's command; prints the protocol's overhead "
                     "on top of its compute");
  add_planner_timeout_option(*cmd, o->planner_timeout_s);
  cmd->add_flag("--plan-only", o->plan_only,
                "With --planner: ask for the plans only, as eval does (default: every output)");
  cmd->add_option("scene", o->scene, "NAME.gwscene.json")->required()->check(CLI::ExistingFile);
  cmd->add_option("--frame", o->frame, "Frame to replan (default: the middle one)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--repeat", o->repeat, "Timed replans")->check(CLI::Range(1, 100000));
  cmd->add_option("--warmup", o->warmup, "Untimed replans first")->check(CLI::Range(0, 1000));
  cmd->add_option("--threads", o->threads, "Threads for matrix products")->check(CLI::Range(1, 64));
  cmd->add_flag("--json", o->json, "One JSON line instead of the table");
  cmd->add_flag("--score", o->score,
                "Time NAVSIM's driving score of a frame instead (docs/driving-score.md): every "
                "frame it can take, or --frame");
  o->inference.add_to(*cmd);
  return [o]() { return run_bench(*o); };
}

}  // namespace gw::app
