#pragma once

#include <cstddef>
#include <string>

#include "gw/model/model_config.hpp"
#include "gw/model/trace.hpp"
#include "gw/scene.hpp"

namespace gw::debug {

// Something that replans one scene frame into a trace: the C++ head (FramePlanner) or a user's
// planner in another process (planner::ExternalPlanner). Evaluation and the views take either.
// A backend may fill only part of the trace; the decoded ego plans are always there.
class PlanBackend {
 public:
  virtual ~PlanBackend() = default;
  // Throws on failure (an invalid frame, a planner fault), with a one-line message.
  virtual void plan(const Scene& scene, std::size_t frame, const model::InferenceSettings& s) = 0;
  virtual const model::Trace& trace() const = 0;
  // The last plan's time as a user compares it across backends: the head's replan, or the
  // planner's round trip (its own compute plus the protocol).
  virtual double replan_ms() const = 0;
  // Ego plan steps the backend returns (the metrics skip frames with a shorter ground truth).
  virtual int horizon() const = 0;
  virtual std::string name() const = 0;
};

}  // namespace gw::debug
