#include "bench_score.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <vector>

#include "gw/load_error.hpp"
#include "gw/map/road_map.hpp"
#include "gw/metrics/planning_metrics.hpp"
#include "gw/score/driving_score.hpp"
#include "gw/score/logged_ego.hpp"

namespace gw::app {

namespace {

double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int run_score_bench(const Scene& scene, int frame, int repeat, int warmup, bool json) {
  std::vector<std::size_t> frames;
  for (std::size_t k = 0; k < scene.frames.size(); ++k) {
    if ((frame < 0 || k == static_cast<std::size_t>(frame)) && score::scores_frame(scene, k))
      frames.push_back(k);
  }
  if (frames.empty()) {
    std::cerr << "error: bench --score: "
              << (scene.json_path.empty() ? scene.name : scene.json_path)
              << ": no frame with the 4 s of logged future the score needs\n";
    return 1;
  }
  using clock = std::chrono::steady_clock;
  const auto t_map = clock::now();
  const map::RoadMap map(scene);
  const double map_ms = std::chrono::duration<double, std::milli>(clock::now() - t_map).count();
  std::vector<double> per_frame;  // each frame's median
  double checksum = 0;
  for (std::size_t k : frames) {
    const auto plan = score::plan_poses(metrics::constant_velocity_plan(scene, k));
    std::vector<double> runs;
    for (int r = 0; r < warmup + repeat; ++r) {
      const auto t0 = clock::now();
      const score::FrameScorer scorer(scene, k, map);
      const score::PlanScore p = scorer.score(plan);
      const double ms = std::chrono::duration<double, std::milli>(clock::now() - t0).count();
      checksum += p.pdms.value_or(0);
      if (r >= warmup) runs.push_back(ms);
    }
    per_frame.push_back(median_of(runs));
  }
  const double med = median_of(per_frame);
  const double worst = *std::max_element(per_frame.begin(), per_frame.end());
  std::size_t agents = 0;
  for (std::size_t k : frames) agents += scene.frames[k].agents.size();
  const double mean_agents = static_cast<double>(agents) / static_cast<double>(frames.size());
  if (json) {
    nlohmann::ordered_json j;
    j["scene"] = scene.name;
    j["frames"] = frames.size();
    j["agents_per_frame"] = mean_agents;
    j["map_build_ms"] = map_ms;
    j["score_ms_median"] = med;
    j["score_ms_worst_frame"] = worst;
    j["per_frame_ms"] = per_frame;
    j["checksum"] = checksum;
    std::cout << j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    return 0;
  }
  std::printf("%s: %zu frames, %.0f agents per frame; map built in %.1f ms\n",
              printable(scene.name, 80).c_str(), frames.size(), mean_agents, map_ms);
  std::printf(
      "driving score of one frame (observation, PDM-Closed, human, one plan), one thread:\n");
  std::printf("  median over frames %.3f ms, slowest frame %.3f ms (each frame: median of %d)\n",
              med, worst, repeat);
  return 0;
}

}  // namespace gw::app
