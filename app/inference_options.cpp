#include "inference_options.hpp"

#include <CLI/CLI.hpp>

#include "usage_error.hpp"

namespace gw::app {

void InferenceOptions::add_to(CLI::App& cmd) {
  cmd.add_option("--k", K, "Neighbours kept by PadOrTrim")->check(CLI::Range(1, 256));
  cmd.add_option("--radius", tau, "Neighbour radius tau, metres")->check(CLI::Range(0.01, 200.0));
  cmd.add_option("--steps", steps, "Flow-matching solver steps S")->check(CLI::Range(1, 64));
  cmd.add_option("--solver", solver, "euler | heun")->check(CLI::IsMember({"euler", "heun"}));
  cmd.add_option("--strategy", strategy, "radius (within tau, nearest K) | nearest (nearest K)")
      ->check(CLI::IsMember({"radius", "nearest"}));
  cmd.add_option("--graph", graph, "star | full")->check(CLI::IsMember({"star", "full"}));
  cmd.add_option("--exclude", exclude, "Track ids to treat as absent (counterfactual)")
      ->delimiter(',');
  cmd.add_flag("--ignore-static", ignore_static,
               "Keep barriers, traffic cones and 'other' agents out of the K neighbours");
  cmd.add_option("--min-score", min_score,
                 "Keep detections scoring below this out of the K neighbours (0 keeps all)")
      ->check(CLI::Range(0.0, 1.0));
}

model::InferenceSettings InferenceOptions::resolve(const model::InferenceSettings& defaults) const {
  model::InferenceSettings s = defaults;
  if (K) s.K = *K;
  if (tau) s.tau = *tau;
  if (steps) s.S = *steps;
  if (solver) s.solver = *model::parse_solver(*solver);
  if (strategy) s.strategy = *model::parse_strategy(*strategy);
  if (graph) s.graph = *model::parse_graph(*graph);
  s.excluded.insert(exclude.begin(), exclude.end());
  if (ignore_static) s.ignore_static = true;
  if (min_score) s.min_score = *min_score;
  if (auto p = s.problem(); !p.empty()) throw UsageError(p);
  return s;
}

}  // namespace gw::app
