#include "sim_driver.hpp"

#include <exception>

#include "femxdem/error.hpp"
#include "open_source.hpp"

namespace femxdem::explorer {

SimDriver::SimDriver(std::unique_ptr<SimulationSource> src)
    : src_(std::move(src)), name_(src_->name()) {}

SimSnapshot SimDriver::placeholder() {
  SimSnapshot s;
  s.version = ++version_;
  s.source = source_;
  s.scene = name_;
  s.message = "preparing " + name_ + "...";
  return s;
}

template <class F>
bool SimDriver::guarded(F&& f) {
  try {
    f();
    return true;
  } catch (const std::exception& e) {
    stop();
    error_ = std::string("error: ") + e.what();
    changed_ = true;
    return false;
  }
}

void SimDriver::stop() {
  playing_ = false;
  run_to_ = -1;
  pending_steps_ = 0;
}

void SimDriver::request_stop() {
  std::lock_guard<std::mutex> lock(src_mutex_);
  stop_requested_ = true;
  src_->request_stop();
}

void SimDriver::cancel_replay() {
  std::lock_guard<std::mutex> lock(src_mutex_);
  src_->cancel_replay();
}

void SimDriver::open(const std::string& path) {
  std::unique_ptr<SimulationSource> next;
  try {
    next = open_source(path);
    next->start();  // the expensive part (preparing a VE), before the swap
  } catch (const std::exception& e) {
    note_ = "cannot open " + path + ": " + e.what();  // the source there stays
    return;
  }
  stop();
  error_.clear();
  note_.clear();
  std::lock_guard<std::mutex> lock(src_mutex_);
  if (stop_requested_) next->request_stop();
  src_ = std::move(next);
  name_ = src_->name();
  ++source_;
}

void SimDriver::start() {
  guarded([this] { src_->start(); });
  changed_ = true;
}

void SimDriver::apply(const std::deque<Request>& requests) {
  for (const auto& r : requests) {
    // A refused Branch or Open is said until the user does something else
    // (a click on a point or its replay leaves it).
    if (r.kind != Request::Kind::Select && r.kind != Request::Kind::Replay) note_.clear();
    switch (r.kind) {
      case Request::Kind::Play:
        playing_ = true;
        break;
      case Request::Kind::Pause:
        stop();
        break;
      case Request::Kind::StepOnce:
        ++pending_steps_;
        break;
      case Request::Kind::Reset:
        stop();
        error_.clear();
        guarded([this] { src_->reset(); });
        changed_ = true;
        break;
      case Request::Kind::Select:
        src_->select(r.gp);
        changed_ = true;
        break;
      case Request::Kind::RunTo:
        run_to_ = r.eps11;
        playing_ = true;
        break;
      case Request::Kind::Preset:
        guarded([&] { src_->set_preset(r.preset); });
        changed_ = true;
        break;
      case Request::Kind::Branch:
        stop();
        try {
          src_->branch(r.step, r.set);
        } catch (const InputError& e) {
          note_ =
              std::string("cannot continue from step ") + std::to_string(r.step) + ": " + e.what();
        } catch (const std::exception& e) {  // the run itself failed: as any source error
          error_ = std::string("error: ") + e.what();
        }
        changed_ = true;
        break;
      case Request::Kind::Open:
        open(r.path);
        changed_ = true;
        break;
      case Request::Kind::Replay:
        guarded([&] {
          if (r.gp2 >= 0 && r.gp2 != r.gp)
            src_->replay_points({r.gp, r.gp2}, r.step, progress_);
          else
            src_->replay(r.gp, r.step, progress_);
        });
        changed_ = true;
        break;
    }
  }
}

bool SimDriver::busy() const {
  if (!error_.empty()) return false;
  if (pending_steps_ > 0) return true;
  return playing_ && !(run_to_ >= 0 && last_eps11_ >= run_to_ - 1e-9);
}

void SimDriver::step() {
  if (playing_ && run_to_ >= 0 && last_eps11_ >= run_to_ - 1e-9) playing_ = false, run_to_ = -1;
  if (!busy()) return;
  if (pending_steps_ > 0) --pending_steps_;
  bool stepped = false;
  if (!guarded([&] { stepped = src_->step(); })) return;
  changed_ = true;  // a new step, or a message saying why there is none
  // The run is over, unless the source waits for a run still being written:
  // then Play goes on asking (it used to stop at the first re-read that
  // found nothing new, still labelled live, and its message never showed).
  if (!stepped && !src_->waiting()) stop();
}

void SimDriver::snapshot(SimSnapshot& out) {
  out = SimSnapshot();
  src_->snapshot(out);
  if (!note_.empty()) out.message = note_ + (out.message.empty() ? "" : "\n" + out.message);
  if (!error_.empty()) out.message = error_, out.finished = true;
  out.version = ++version_;
  out.source = source_;
  last_eps11_ = out.eps11;
  // A RunTo target reached by the step just shown: say so at once.
  if (playing_ && run_to_ >= 0 && last_eps11_ >= run_to_ - 1e-9) playing_ = false, run_to_ = -1;
  changed_ = false;
}

}  // namespace femxdem::explorer
