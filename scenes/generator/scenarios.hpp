#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gw/scene.hpp"
#include "scenario_common.hpp"

namespace gw::gen {

Scene build_highway_cut_in(const ScenarioRequest& r);
Scene build_unprotected_left_turn(const ScenarioRequest& r);
Scene build_pedestrian_crossing(const ScenarioRequest& r);
Scene build_highway_merge(const ScenarioRequest& r);
Scene build_urban_stop_and_go(const ScenarioRequest& r);
Scene build_overtake_slow_vehicle(const ScenarioRequest& r);

struct BuiltinScene {
  std::string name;
  std::string description;
  std::uint64_t seed;
  Scene (*build)(const ScenarioRequest&);
};

// The scenes shipped in scenes/builtin, in a fixed order.
const std::vector<BuiltinScene>& builtin_scenes();
Scene make_builtin_scene(const BuiltinScene& b);

// One scene of the training/evaluation corpus: the scenario kind and all its knobs are drawn
// from `seed`. Corpus seeds never coincide with a built-in scene's request (randomized = true).
Scene make_corpus_scene(std::uint64_t seed);
// Index into builtin_scenes() of the scenario kind that seed's corpus scene has.
std::size_t corpus_kind(std::uint64_t seed);

}  // namespace gw::gen
