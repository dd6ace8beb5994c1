#pragma once

#include <memory>
#include <string>

#include "gw/debug/closed_loop_job.hpp"
#include "gw/debug/session.hpp"
#include "host_link.hpp"
#include "view_state.hpp"

namespace gw::viewer {

// What the Closed loop panel keeps between frames: the run in the background, the log it
// started from, the first run and a branch of it.
struct ClosedLoopState {
  debug::ClosedLoopJob job;
  std::uint64_t seen = 0;  // the job serial last taken in
  int driver = 0;          // debug::ClosedLoopDriver
  bool reactive = false;
  int replan_every = 0;
  bool branching = false;  // the job in flight is a branch of the open run
  std::shared_ptr<const Scene> log, first, branch;
  std::string log_path;
};

// Closed loop (docs/closed-loop.md): simulate from the current frame with the model, constant
// velocity, PDM-Closed or the log's ego, non-reactive or reactive, in the background; then the
// run's CLS and metrics with their reasons and its infractions (a click opens the run at that
// step). On a run, branch from the current frame with other settings and compare the two runs.
void draw_closed_loop_panel(debug::Session& s, ViewState& v, HostLink& h);

// --closed-loop on the command line: simulates from the current frame with `driver` (a
// debug::ClosedLoopDriver) and the session's model and settings, waits, and shows the run (at its
// first infraction, else its start). On a run, the same branches from the current frame and shows
// the branch there. "" or the error.
std::string run_closed_loop_now(debug::Session& s, ViewState& v, bool reactive, int driver);

}  // namespace gw::viewer
