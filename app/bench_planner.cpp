#include "bench_planner.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <vector>

#include "gw/load_error.hpp"
#include "gw/median.hpp"

namespace gw::app {

int run_planner_bench(const Scene& scene, std::size_t frame, const std::string& command,
                      const planner::PlannerOptions& options, const model::InferenceSettings& s,
                      int repeat, int warmup, bool json, bool plan_only) {
  planner::ExternalPlanner p(command, options);
  if (plan_only) p.set_wanted_outputs({"plan_traj", "plan_prob"});
  std::vector<double> round_trip, compute, overhead, codec;
  std::size_t reply_bytes = 0;
  for (int i = 0; i < warmup + repeat; ++i) {
    p.plan(scene, frame, s);
    if (i < warmup) continue;
    round_trip.push_back(p.replan_ms());
    codec.push_back(p.codec_ms());
    const double c = p.last_reply().compute_ms;
    if (c >= 0) {
      compute.push_back(c);
      overhead.push_back(p.replan_ms() - c);
    }
  }
  reply_bytes = p.last_reply().bytes;
  const int N = p.inputs().agents();
  if (json) {
    nlohmann::ordered_json j;
    j["planner"] = p.name();
    j["scene"] = scene.name;
    j["frame"] = frame;
    j["agents"] = N;
    j["repeat"] = repeat;
    j["outputs"] = plan_only ? "plan" : "all";
    j["reply_bytes"] = reply_bytes;
    j["round_trip_ms"] = median(round_trip);
    j["planner_compute_ms"] =
        compute.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(median(compute));
    j["overhead_ms"] =
        overhead.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(median(overhead));
    j["codec_ms"] = median(codec);
    std::cout << j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    return 0;
  }
  std::printf("planner %s on scene %s, frame %zu: %d agents, %s (%zu-byte replies)\n",
              printable(p.name(), 80).c_str(), printable(scene.name, 80).c_str(), frame, N,
              plan_only ? "plans only" : "every output it offers", reply_bytes);
  std::printf("median over %d requests (after %d warm-up):\n", repeat, warmup);
  std::printf("  round trip            %8.3f ms\n", median(round_trip));
  if (compute.empty()) {
    std::printf("  planner compute       (not reported: the reply has no compute_ms)\n");
  } else {
    std::printf("  planner compute       %8.3f ms   (its own time, from the reply)\n",
                median(compute));
    std::printf(
        "  protocol overhead     %8.3f ms   (round trip - compute: encoding, pipes, "
        "decoding on both sides)\n",
        median(overhead));
  }
  std::printf("  of which our codec    %8.3f ms   (request encoding, reply checks and decoding)\n",
              median(codec));
  return 0;
}

}  // namespace gw::app
