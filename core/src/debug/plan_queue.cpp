#include "gw/debug/plan_queue.hpp"

#include <cstdio>

namespace gw::debug {

PlanQueue::PlanQueue(std::string command, planner::PlannerOptions options)
    : command_(std::move(command)), options_(options), worker_([this] { run(); }) {}

PlanQueue::~PlanQueue() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  worker_.join();
}

std::uint64_t PlanQueue::submit(Request r) {
  std::lock_guard lock(mutex_);
  if (pending_) ++dropped_;
  // "replanning… 23 ms" counts from the first request the user is still waiting for.
  if (!working_ && !pending_) asked_at_ = std::chrono::steady_clock::now();
  r.serial = next_serial_++;
  pending_ = std::move(r);
  wake_.notify_all();
  return pending_->serial;
}

std::optional<PlanQueue::Result> PlanQueue::take() {
  std::lock_guard lock(mutex_);
  std::optional<Result> out = std::move(finished_);
  finished_.reset();
  return out;
}

bool PlanQueue::wait_idle(std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  return idle_.wait_for(lock, timeout,
                        [&] { return !starting_ && !working_ && (!pending_ || stopped_); });
}

std::string PlanQueue::activity() const {
  std::lock_guard lock(mutex_);
  if (starting_) return "starting the planner…";
  if (!working_ && !(pending_ && !stopped_)) return "";
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - asked_at_)
          .count();
  char buf[64];
  std::snprintf(buf, sizeof buf, "replanning… %.0f ms", ms);
  return buf;
}

bool PlanQueue::busy() const {
  std::lock_guard lock(mutex_);
  return starting_ || working_ || (pending_ && !stopped_);
}

bool PlanQueue::in_flight() const {
  std::lock_guard lock(mutex_);
  return working_;
}

std::string PlanQueue::fault() const {
  std::lock_guard lock(mutex_);
  return fault_;
}

std::optional<planner::PlannerInfo> PlanQueue::info() const {
  std::lock_guard lock(mutex_);
  return info_;
}

std::string PlanQueue::name() const {
  std::lock_guard lock(mutex_);
  return name_;
}

int PlanQueue::dropped() const {
  std::lock_guard lock(mutex_);
  return dropped_;
}

void PlanQueue::restart() {
  std::lock_guard lock(mutex_);
  restart_ = true;
  starting_ = true;
  stopped_ = false;
  fault_.clear();
  wake_.notify_all();
}

void PlanQueue::run() {
  std::unique_ptr<planner::ExternalPlanner> planner;
  std::unique_lock lock(mutex_);
  for (;;) {
    if (stop_) break;
    if (restart_ || (!planner && !stopped_)) {
      restart_ = false;
      starting_ = true;
      lock.unlock();
      planner.reset();
      std::string fault;
      try {
        planner = std::make_unique<planner::ExternalPlanner>(command_, options_);
      } catch (const std::exception& e) {
        fault = e.what();
      }
      lock.lock();
      starting_ = false;
      stopped_ = !planner;
      if (planner) {
        info_ = planner->info();
        name_ = planner->name();
      } else {
        fault_ = fault;
      }
      idle_.notify_all();
    }
    wake_.wait(lock, [&] { return stop_ || restart_ || (pending_ && !stopped_); });
    if (stop_) break;
    if (restart_) continue;
    Request r = std::move(*pending_);
    pending_.reset();
    working_ = true;
    lock.unlock();
    std::optional<Result> result;
    std::string fault;
    try {
      planner->plan_at(*r.scene, r.frame, r.settings, r.flow_t);
      result = Result{std::move(r), planner->trace(), planner->inputs(), planner->replan_ms()};
    } catch (const std::exception& e) {
      fault = e.what();
    }
    lock.lock();
    working_ = false;
    if (pending_) asked_at_ = std::chrono::steady_clock::now();  // the next one starts now
    if (result) {
      finished_ = std::move(result);
      fault_.clear();
    } else {
      fault_ = fault;
      // A refusal leaves the planner running; any other fault stopped it until restart().
      stopped_ = !planner->running();
    }
    idle_.notify_all();
  }
}

}  // namespace gw::debug
