#include "sim_thread.hpp"

namespace femxdem::explorer {

SimThread::SimThread(std::unique_ptr<SimulationSource> src) : driver_(std::move(src)) {
  shared_ = driver_.placeholder();  // until the source has started
  // A replay is one long request: its progress is published as it goes
  // (from the simulation thread, which is the one calling).
  driver_.on_replay_progress([this] { publish(); });
  thread_ = std::thread([this] { run(); });
}

SimThread::~SimThread() {
  quit_ = true;
  driver_.request_stop();  // a long step ends at its next VE call, so join() is quick
  req_cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void SimThread::post(const Request& r) {
  {
    std::lock_guard<std::mutex> lock(req_mutex_);
    requests_.push_back(r);
  }
  req_cv_.notify_all();
}

bool SimThread::latest(SimSnapshot& out) {
  std::lock_guard<std::mutex> lock(snap_mutex_);
  if (shared_.version == out.version) return false;
  out = shared_;
  return true;
}

void SimThread::publish() {
  SimSnapshot s;
  driver_.snapshot(s);  // built without holding the lock
  playing_ = driver_.playing();
  std::lock_guard<std::mutex> lock(snap_mutex_);
  std::swap(shared_, s);
}

void SimThread::run() {
  driver_.start();
  publish();
  while (!quit_) {
    std::deque<Request> todo;
    {
      std::unique_lock<std::mutex> lock(req_mutex_);
      if (requests_.empty() && !driver_.busy())
        req_cv_.wait(lock, [this] { return quit_ || !requests_.empty(); });
      std::swap(todo, requests_);
    }
    if (quit_) break;
    driver_.apply(todo);  // between steps, in order
    // A click served between steps is shown now, not after the next step.
    if (driver_.changed()) publish();
    driver_.step();  // one step at most, then look at the requests again
    playing_ = driver_.playing();
    if (driver_.changed()) publish();
  }
}

}  // namespace femxdem::explorer
