#pragma once
// The simulation runs on its own thread (MuJoCo simulate's pattern): GUI
// requests are queued and applied between steps; after each step the thread
// builds a snapshot without any lock and publishes it under a mutex held
// only for the swap; the GUI copies the latest snapshot under that mutex.
#include <atomic>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "sim_source.hpp"

namespace femxdem::explorer {

struct Request {
  enum class Kind { Play, Pause, StepOnce, Reset, Select, RunTo, Preset };
  Kind kind;
  std::int32_t gp = -1;   // Select
  double eps11 = 0;       // RunTo
  std::string preset{};   // Preset: used from the next Reset ("" = the scene's own)
};

class SimThread {
 public:
  explicit SimThread(std::unique_ptr<SimulationSource> src);
  ~SimThread();  // stops and joins
  void post(const Request& r);
  // Copies the latest snapshot into `out` if it is newer than out.version.
  bool latest(SimSnapshot& out);
  bool playing() const { return playing_; }
  std::string source_name() const { return name_; }

 private:
  void run();
  void publish(const std::string& error = {});
  template <class F>
  bool guarded(F&& f);
  std::unique_ptr<SimulationSource> src_;
  std::string name_;
  std::thread thread_;
  std::mutex req_mutex_;
  std::condition_variable req_cv_;
  std::deque<Request> requests_;
  std::mutex snap_mutex_;
  SimSnapshot shared_;
  std::uint64_t version_ = 0;
  std::atomic<bool> playing_{false}, quit_{false};
  double run_to_ = -1;   // touched by the simulation thread only
  bool broken_ = false;
  int pending_steps_ = 0;     // StepOnce requests not done yet
  double last_eps11_ = 0;     // of the last published snapshot  // a source call threw: no stepping until a reset
};

}  // namespace femxdem::explorer
