#include "sim_stepper.hpp"

#include <chrono>

namespace femxdem::explorer {

SimStepper::SimStepper(std::unique_ptr<SimulationSource> src) : driver_(std::move(src)) {
  latest_ = driver_.placeholder();
}

bool SimStepper::latest(SimSnapshot& out) {
  if (latest_.version == out.version) return false;
  out = latest_;
  return true;
}

bool SimStepper::pump(double budget_ms) {
  if (!started_) {
    started_ = true;
    driver_.start();
    driver_.snapshot(latest_);
    return true;
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::deque<Request> todo;
  std::swap(todo, requests_);
  driver_.apply(todo);
  // A request that changes what is shown (a click: the point's VE is copied
  // now) gets its own frame: the page shows it before it freezes for a step.
  if (driver_.changed()) {
    driver_.snapshot(latest_);
    return true;
  }
  bool fresh = false;
  do {
    driver_.step();
    if (driver_.changed()) {  // a snapshot per step, as the thread publishes
      driver_.snapshot(latest_);
      fresh = true;
    }
  } while (
      driver_.busy() &&
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() <
          budget_ms);
  return fresh;
}

}  // namespace femxdem::explorer
