#include "scenarios.hpp"

#include <string>

namespace gw::gen {

const std::vector<BuiltinScene>& builtin_scenes() {
  static const std::vector<BuiltinScene> scenes = {
      {"highway_cut_in",
       "Three-lane highway at 25 m/s; a faster car from the left lane cuts in 9 m ahead of the ego "
       "and slows down.",
       101, &build_highway_cut_in},
      {"unprotected_left_turn",
       "Four-way intersection; the ego turns left across a platoon of oncoming cars and must wait "
       "at the stop line for a gap.",
       102, &build_unprotected_left_turn},
      {"pedestrian_crossing",
       "Urban street with a zebra crossing; two groups of pedestrians cross from both sides while "
       "the ego approaches at 10 m/s.",
       103, &build_pedestrian_crossing},
      {"highway_merge",
       "The ego merges from an on-ramp into a busy right lane with about 20 m gaps.", 104,
       &build_highway_merge},
      {"urban_stop_and_go",
       "Dense two-way street with parked cars on both kerbs; the queue ahead stops and goes, and a "
       "pedestrian steps out between parked cars.",
       105, &build_urban_stop_and_go},
      {"overtake_slow_vehicle",
       "Two-lane road with bends; a slow truck blocks the right lane and the ego overtakes through "
       "the faster left lane.",
       106, &build_overtake_slow_vehicle},
  };
  return scenes;
}

Scene make_builtin_scene(const BuiltinScene& b) {
  return b.build({b.name, b.description, b.seed, false});
}

namespace {

Rng corpus_rng(std::uint64_t seed) {
  return Rng(seed ^ 0x6a09e667f3bcc909ull);
}

std::size_t draw_kind(Rng& rng) {
  return static_cast<std::size_t>(rng.integer(0, static_cast<int>(builtin_scenes().size()) - 1));
}

}  // namespace

std::size_t corpus_kind(std::uint64_t seed) {
  Rng rng = corpus_rng(seed);
  return draw_kind(rng);
}

Scene make_corpus_scene(std::uint64_t seed) {
  Rng rng = corpus_rng(seed);
  const auto& kind = builtin_scenes()[draw_kind(rng)];
  const std::string name = "corpus_" + kind.name + "_" + std::to_string(seed);
  return kind.build({name, "Generated corpus scene (" + kind.name + " family, randomised knobs).",
                     rng.next(), true});
}

}  // namespace gw::gen
