#include "sim_thread.hpp"

#include <exception>

namespace femxdem::explorer {

SimThread::SimThread(std::unique_ptr<SimulationSource> src) : src_(std::move(src)) {
  name_ = src_->name();
  shared_.version = ++version_;  // a placeholder until the source has started
  shared_.scene = name_;
  shared_.message = "preparing " + name_ + "...";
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

void SimThread::publish(const std::string& error) {
  SimSnapshot s;
  src_->snapshot(s);  // built without holding the lock
  if (!error.empty()) s.message = error, s.finished = true;
  s.version = ++version_;
  last_eps11_ = s.eps11;
  std::lock_guard<std::mutex> lock(snap_mutex_);
  std::swap(shared_, s);
}

// Source calls that may throw (preparing a VE from a bad packing file, a
// failed step the source did not handle): reported in the snapshot, never
// thrown through the thread.
template <class F>
bool SimThread::guarded(F&& f) {
  try {
    f();
    return true;
  } catch (const std::exception& e) {
    playing_ = false;
    run_to_ = -1;
    broken_ = true;
    publish(std::string("error: ") + e.what());
    return false;
  }
}

void SimThread::run() {
  if (guarded([this] { src_->start(); })) publish();
  while (!quit_) {
    std::deque<Request> todo;
    {
      std::unique_lock<std::mutex> lock(req_mutex_);
      if (requests_.empty() && !playing_ && pending_steps_ == 0)
        req_cv_.wait(lock, [this] { return quit_ || !requests_.empty() || playing_; });
      std::swap(todo, requests_);
    }
    if (quit_) break;
    bool changed = false;
    for (const auto& r : todo) {  // applied between steps, in order
      switch (r.kind) {
        case Request::Kind::Play: playing_ = true; break;
        case Request::Kind::Pause:
          playing_ = false;
          run_to_ = -1;
          pending_steps_ = 0;
          break;
        case Request::Kind::StepOnce: ++pending_steps_; break;
        case Request::Kind::Reset:
          playing_ = false;
          run_to_ = -1;
          pending_steps_ = 0;
          broken_ = false;
          changed = guarded([this] { src_->reset(); }) || changed;
          break;
        case Request::Kind::Select: src_->select(r.gp); changed = true; break;
        case Request::Kind::RunTo: run_to_ = r.eps11; playing_ = true; break;
        case Request::Kind::Preset: changed = guarded([&] { src_->set_preset(r.preset); }) || changed; break;
      }
    }
    if (playing_ && run_to_ >= 0 && last_eps11_ >= run_to_ - 1e-9) playing_ = false, run_to_ = -1;
    if (broken_) playing_ = false, pending_steps_ = 0;
    if (playing_ || pending_steps_ > 0) {  // one step, then look at the requests again
      if (pending_steps_ > 0) --pending_steps_;
      bool stepped = false;
      if (!guarded([&] { stepped = src_->step(); })) continue;
      if (stepped) {
        changed = true;
      } else {
        playing_ = false;
        run_to_ = -1;
        pending_steps_ = 0;
      }
    }
    if (changed) publish();
  }
}

}  // namespace femxdem::explorer
