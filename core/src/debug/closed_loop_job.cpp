#include "gw/debug/closed_loop_job.hpp"

#include "gw/closedloop/closed_loop_planner.hpp"
#include "gw/closedloop/run_scene.hpp"
#include "gw/debug/frame_planner.hpp"
#include "gw/input_file.hpp"
#include "gw/map/road_map.hpp"

namespace gw::debug {

std::string_view to_string(ClosedLoopDriver d) {
  static constexpr std::string_view names[] = {"the model", "constant velocity", "PDM-Closed",
                                               "human (log replay)"};
  return names[static_cast<int>(d)];
}

ClosedLoopJob::~ClosedLoopJob() {
  cancel();
  join();
}

void ClosedLoopJob::join() {
  if (worker_.joinable()) worker_.join();
}

void ClosedLoopJob::cancel() {
  cancel_ = true;
}

void ClosedLoopJob::wait() {
  join();
}

void ClosedLoopJob::start(Request request) {
  cancel();
  join();
  cancel_ = false;
  progress_ = 0;
  running_ = true;
  {
    std::lock_guard lock(mutex_);
    request_ = request;
    result_.reset();
    score_.reset();
    error_.clear();
  }
  worker_ = std::thread([this, request = std::move(request)]() {
    std::shared_ptr<const Scene> result;
    std::optional<closedloop::ClosedLoopScore> score;
    std::string error;
    try {
      const Scene& scene = *request.scene;
      if (const std::string bad = closedloop::check_options(scene, request.options); !bad.empty())
        throw std::invalid_argument(bad);
      std::unique_ptr<closedloop::ClosedLoopPlanner> planner;
      switch (request.driver) {
        case ClosedLoopDriver::ConstantVelocity:
          planner = closedloop::constant_velocity_planner();
          break;
        case ClosedLoopDriver::PdmClosed:
          planner = closedloop::pdm_closed_planner();
          break;
        case ClosedLoopDriver::Human:
          planner = closedloop::log_replay_planner(scene);
          break;
        case ClosedLoopDriver::Model:
          if (!request.weights) throw std::invalid_argument("no model loaded");
          planner = closedloop::backend_planner(std::make_unique<FramePlanner>(request.weights),
                                                request.settings);
          break;
      }
      const map::RoadMap map(scene);
      const closedloop::ClosedLoopRun run =
          closedloop::simulate(scene, map, *planner, request.options, [this](double done) {
            progress_ = done;
            return !cancel_.load();
          });
      if (run.cancelled) throw std::runtime_error("cancelled");
      score = closedloop::score_run(scene, map, run);
      SafeTensorsWriter tensors;
      auto out = std::make_shared<Scene>(closedloop::run_scene(scene, run, *score, tensors));
      if (!tensors.empty()) {
        out->tensors = std::make_shared<const SafeTensorsFile>(SafeTensorsFile::parse(
            FileBytes::of(out->name + ".gwscene.safetensors", tensors.bytes())));
      }
      result = std::move(out);
      if (!run.error.empty())
        error =
            "the planner failed after " + std::to_string(run.steps.size()) + " steps: " + run.error;
    } catch (const std::exception& e) {
      error = e.what();
    }
    {
      std::lock_guard lock(mutex_);
      result_ = std::move(result);
      score_ = std::move(score);
      error_ = std::move(error);
    }
    running_ = false;
    ++serial_;
  });
}

std::shared_ptr<const Scene> ClosedLoopJob::result() const {
  std::lock_guard lock(mutex_);
  return result_;
}

std::optional<closedloop::ClosedLoopScore> ClosedLoopJob::score() const {
  std::lock_guard lock(mutex_);
  return score_;
}

std::string ClosedLoopJob::error() const {
  std::lock_guard lock(mutex_);
  return error_;
}

}  // namespace gw::debug
