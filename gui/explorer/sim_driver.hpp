#pragma once
// What the explorer's requests mean, in one place and without threads. The
// GUI queues requests; whoever drives the source applies them in order
// between steps: the simulation thread on the desktop (sim_thread.hpp), the
// browser's main loop, cooperatively (sim_stepper.hpp). A source call that
// throws (preparing a VE from a bad packing file, a failed step the source
// did not handle) is reported in the snapshots and stops stepping until a
// Reset; it never propagates.
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "sim_source.hpp"

namespace femxdem::explorer {

struct Request {
  enum class Kind { Play, Pause, StepOnce, Reset, Select, RunTo, Preset, Replay, Branch, Open };
  Kind kind;
  std::int32_t gp = -1;   // Select, Replay
  double eps11 = 0;       // RunTo
  std::string preset{};   // Preset: used from the next Reset ("" = the scene's own)
  int step = -1;          // Replay: gp's VE at this committed nominal step; Branch: from it
  std::int32_t gp2 = -1;  // Replay: a second point (the compared one), replayed beside gp
  std::vector<std::string> set{};  // Branch: "key=value" changes (macro.newton.*)
  std::string path{};              // Open: a run folder or a scene (open_source.hpp)
};

class SimDriver {
 public:
  explicit SimDriver(std::unique_ptr<SimulationSource> src);
  const std::string& name() const { return name_; }
  // The snapshot shown before start() has returned ("preparing ...").
  SimSnapshot placeholder();
  // The source's expensive set-up, once.
  void start();
  // Requests in order: Select, Reset, Replay and Branch act at once (a
  // Replay takes as long as replaying the point takes,
  // SimulationSource::replay; a Branch as recomputing from the last kept
  // state before its step); a Branch that fails (a bad setting) leaves the
  // run as it was and says why in the snapshots; Open replaces the source
  // (started at once, paused; the snapshots' `source` counts up), or says
  // why it cannot and keeps the one there;
  // Play, Pause, StepOnce and RunTo decide what step() does.
  void apply(const std::deque<Request>& requests);
  // step() has work: playing (and short of a RunTo target), or StepOnce
  // requests pending, and no error since the last Reset.
  bool busy() const;
  // One step of the source if busy(). Stops playing at the end of the run.
  void step();
  bool playing() const { return playing_; }
  // Called during a Replay whenever its progress changed enough to show
  // (SimThread publishes a snapshot); none: the replay is shown when done.
  void on_replay_progress(std::function<void()> f) { progress_ = std::move(f); }
  // Any thread (SimThread's destructor): the source's step in progress gives up.
  void request_stop();
  // Any thread (the GUI's Cancel): the replays in progress give up.
  void cancel_replay();
  // Something a snapshot shows changed since the last snapshot().
  bool changed() const { return changed_; }
  // A snapshot of the source (versions count up), built without any lock.
  void snapshot(SimSnapshot& out);

 private:
  template <class F>
  bool guarded(F&& f);
  void open(const std::string& path);
  void stop();
  std::unique_ptr<SimulationSource> src_;  // replaced by Open only, under src_mutex_
  std::mutex src_mutex_;                   // request_stop() may come from another thread
  bool stop_requested_ = false;            // under src_mutex_: a source opened later stops too
  std::uint64_t source_ = 1;
  std::string name_;
  std::uint64_t version_ = 0;
  bool playing_ = false;
  double run_to_ = -1;     // RunTo target e11 [%], −1 none
  int pending_steps_ = 0;  // StepOnce requests not done yet
  double last_eps11_ = 0;  // of the last snapshot
  std::string error_;      // of the failed source call; cleared by Reset
  std::string note_;       // why the last Branch was refused (the run goes on); cleared by the next
  bool changed_ = false;
  std::function<void()> progress_;
};

}  // namespace femxdem::explorer
