#include "gw/eval/sweep_run.hpp"

#include <stdexcept>

namespace gw::eval {

namespace {

struct Cancelled {};

std::string axis(const std::string& key, const std::vector<std::string>& values) {
  std::string out = key + "=";
  for (std::size_t i = 0; i < values.size(); ++i) out += (i ? "," : "") + values[i];
  return out;
}

}  // namespace

SweepRun::SweepRun(SweepRequest request) : request_(std::move(request)) {
  if (request_.scenes.empty()) throw std::invalid_argument("sweep: no scenes");
  if (!request_.weights) throw std::invalid_argument("sweep: no model");
  if (request_.x_key == request_.y_key)
    throw std::invalid_argument("sweep: the two axes are both " + request_.x_key);
  points_ = expand_grid(
      axis(request_.x_key, request_.x_values) + " " + axis(request_.y_key, request_.y_values),
      request_.base);
  long frames = 0;
  for (const Scene& s : request_.scenes) frames += static_cast<long>(s.frames.size());
  frames_total_ = frames * static_cast<long>(points_.size() + 1);
  started_ = std::chrono::steady_clock::now();
  thread_ = std::thread([this] { run(); });
}

SweepRun::~SweepRun() {
  cancelled_ = true;
  if (thread_.joinable()) thread_.join();
}

double SweepRun::progress() const {
  return frames_total_ > 0 ? static_cast<double>(frames_done_) / static_cast<double>(frames_total_)
                           : 0;
}

double SweepRun::seconds_left() const {
  const long done = frames_done_;
  if (done == 0) return -1;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  return elapsed / static_cast<double>(done) * static_cast<double>(frames_total_ - done);
}

std::string SweepRun::error() const {
  std::lock_guard lock(mutex_);
  return error_;
}

std::shared_ptr<const SweepResult> SweepRun::result() const {
  std::lock_guard lock(mutex_);
  return result_;
}

void SweepRun::run() {
  auto result = std::make_shared<SweepResult>();
  result->points = points_;
  result->nx = request_.x_values.size();
  result->ny = request_.y_values.size();
  try {
    long before = 0;
    const auto evaluate = [&](const model::InferenceSettings& settings, const std::string& label) {
      EvalHooks hooks;
      hooks.frames = &result->frames;
      hooks.score_navsim = request_.score;
      hooks.progress = [&](int done, int) {
        if (cancelled_) throw Cancelled{};
        frames_done_ = before + done;
      };
      EvalRow row = evaluate_model(request_.scenes, request_.weights, settings, label, 1, hooks);
      before = frames_done_;
      return row;
    };
    for (const SweepPoint& p : points_) result->rows.push_back(evaluate(p.settings, p.label));
    result->defaults = evaluate(request_.weights->config.defaults, "defaults");
    result->seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    std::lock_guard lock(mutex_);
    result_ = result;
  } catch (const Cancelled&) {
  } catch (const std::exception& e) {
    std::lock_guard lock(mutex_);
    error_ = e.what();
  }
  finished_ = true;
}

}  // namespace gw::eval
