#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gw/closedloop/closed_loop_score.hpp"

namespace gw::eval {

// One simulated step of a closed-loop unit, as --per-frame writes it.
struct ClosedLoopStepRow {
  double time = 0, x = 0, y = 0, heading = 0, speed = 0, divergence = 0;
  std::string infractions;  // "; "-joined, "" when none
  bool operator==(const ClosedLoopStepRow&) const = default;
};

// What one closed-loop run of one row on one scene leaves (eval --closed-loop): its scores and its
// steps. A --resume folder keeps one per finished unit, and eval merge puts them together.
struct ClosedLoopUnitRecord {
  std::string method, scene;
  std::optional<double> cls;
  std::array<std::optional<double>, closedloop::kClMetrics> metrics;
  double divergence_mean = 0, divergence_max = 0;
  std::vector<ClosedLoopStepRow> steps;
  bool operator==(const ClosedLoopUnitRecord&) const = default;
};

ClosedLoopUnitRecord unit_record(const std::string& method, const std::string& scene,
                                 const closedloop::ClosedLoopRun& run,
                                 const closedloop::ClosedLoopScore& score);

// The record as JSON text, numbers in their shortest round-trip form.
std::string closed_loop_unit_json(const ClosedLoopUnitRecord& r);
// Reads it back; throws LoadError(path, FIELD, ...) on anything out of place: a metric outside
// [0, 1], a negative or non-finite divergence, no steps, a step that is not finite.
ClosedLoopUnitRecord parse_closed_loop_unit(std::string_view text, const std::string& path);

}  // namespace gw::eval
