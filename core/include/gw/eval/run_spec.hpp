#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "gw/eval/evaluation.hpp"
#include "gw/eval/run_store.hpp"
#include "gw/model/model_weights.hpp"
#include "gw/planner/external_planner.hpp"
#include "gw/scene.hpp"

namespace gw::eval {

// What plans one row of an evaluation table.
enum class RowKind { ConstantVelocity, PdmClosed, Human, Recorded, Model, Planner };

struct RowSpec {
  std::string label;
  RowKind kind = RowKind::ConstantVelocity;
  std::size_t model = 0;              // RowKind::Model: index into RunSpec::models
  model::InferenceSettings settings;  // Model and Planner rows
};

// A model a run's rows use: its row name, weight file, weights and fingerprint.
struct ModelSpec {
  std::string name, path;
  std::shared_ptr<const model::ModelWeights> weights;
};

// Everything an evaluation run does: its rows in order, and what plans them.
struct RunSpec {
  std::vector<RowSpec> rows;
  std::vector<ModelSpec> models;
  std::string planner_command;  // RowKind::Planner
  planner::PlannerOptions planner_options;
  int jobs = 1;
  std::string score;  // "navsim": every row also gets NAVSIM's driving score; "" none
};

// --shard I/N, the index from 0.
struct Shard {
  int index = 0, count = 1;
};

// The scenes of each row this shard evaluates: `rows` lists of scene indices. The units are the
// (row, scene) pairs in row-major order, each row's scenes rotated by the row's index, and every
// N-th from the I-th: any N splits the units exactly, each once, in parts that differ by at most
// one unit, and every shard gets each scene of a grid about equally often (the heavy scenes do not
// all land in one shard).
std::vector<std::vector<std::size_t>> shard_units(std::size_t rows, std::size_t scenes,
                                                  Shard shard);

// The RunPlan of a spec over these scenes: what every shard, resumed run and merge agrees on.
RunPlan run_plan(const RunSpec& spec, const std::vector<Scene>& scenes);

// What a run reports back.
struct RunOutcome {
  std::vector<EvalRow> rows;           // the rows this shard has units of
  std::vector<FrameResult> per_frame;  // their frames, row by row, in scene order
  std::size_t units_mine = 0, units_resumed = 0;
};

struct RunHooks {
  // Share of the whole run done, and the row at work ("row 2/5 tau=5 K=4").
  std::function<void(double done, const std::string& what)> progress;
  // A finished unit in the store that could not be read (kept aside, evaluated again).
  std::function<void(const std::string& message)> warning;
};

// Evaluates this shard's units of the spec; with a store, finished units are read from it and
// every unit finished now is written to it at once (eval --resume).
RunOutcome run_units(const RunSpec& spec, const std::vector<Scene>& scenes, Shard shard,
                     const RunStore* store, const RunHooks& hooks = {});

}  // namespace gw::eval
