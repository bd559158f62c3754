#include "sim_thread.hpp"

namespace femxdem::explorer {

SimThread::SimThread(std::unique_ptr<SimulationSource> src) : src_(std::move(src)) {
  name_ = src_->name();
  publish();
  thread_ = std::thread([this] { run(); });
}

SimThread::~SimThread() {
  quit_ = true;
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
  src_->snapshot(s);  // built without holding the lock
  s.version = ++version_;
  std::lock_guard<std::mutex> lock(snap_mutex_);
  std::swap(shared_, s);
}

void SimThread::run() {
  while (!quit_) {
    std::deque<Request> todo;
    {
      std::unique_lock<std::mutex> lock(req_mutex_);
      if (requests_.empty() && !playing_)
        req_cv_.wait(lock, [this] { return quit_ || !requests_.empty() || playing_; });
      std::swap(todo, requests_);
    }
    if (quit_) break;
    bool changed = false, step_once = false;
    for (const auto& r : todo) {  // applied between steps, in order
      switch (r.kind) {
        case Request::Kind::Play: playing_ = true; break;
        case Request::Kind::Pause: playing_ = false; run_to_ = -1; break;
        case Request::Kind::StepOnce: step_once = true; break;
        case Request::Kind::Reset:
          src_->reset();
          playing_ = false;
          run_to_ = -1;
          changed = true;
          break;
        case Request::Kind::Select: src_->select(r.gp); changed = true; break;
        case Request::Kind::RunTo: run_to_ = r.eps11; playing_ = true; break;
      }
    }
    if (playing_ || step_once) {
      if (src_->step()) {
        changed = true;
      } else {
        playing_ = false;
      }
    }
    if (changed) publish();
    if (playing_ && run_to_ >= 0) {
      std::lock_guard<std::mutex> lock(snap_mutex_);
      if (shared_.eps11 >= run_to_) playing_ = false, run_to_ = -1;
    }
  }
}

}  // namespace femxdem::explorer
