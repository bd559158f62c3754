#pragma once
// The simulation on its own thread (MuJoCo simulate's pattern): GUI requests
// are queued and applied between steps (SimDriver); after each step the
// thread builds a snapshot without any lock and publishes it under a mutex
// held only for the swap; the GUI copies the latest snapshot under that
// mutex. The desktop explorer's SimControl.
#include <atomic>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>

#include "sim_control.hpp"

namespace femxdem::explorer {

class SimThread final : public SimControl {
 public:
  explicit SimThread(std::unique_ptr<SimulationSource> src);
  ~SimThread() override;  // stops and joins
  void post(const Request& r) override;
  bool latest(SimSnapshot& out) override;
  bool playing() const override { return playing_; }
  void cancel_replay() override { driver_.cancel_replay(); }

 private:
  void run();
  void publish();
  SimDriver driver_;  // touched by the simulation thread only (after the constructor)
  std::thread thread_;
  std::mutex req_mutex_;
  std::condition_variable req_cv_;
  std::deque<Request> requests_;
  std::mutex snap_mutex_;
  SimSnapshot shared_;
  std::atomic<bool> playing_{false}, quit_{false};
};

}  // namespace femxdem::explorer
