#pragma once
// What the explorer needs from a simulation, whatever computes it: one step
// at a time, and a snapshot of plain frame inputs (frame::RunSnapshot, shared
// with the headless frames). MacroSource (macro_source.hpp) drives the real
// coupled FEM×DEM run.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "femxdem/error.hpp"
#include "femxdem/frame/run_view.hpp"

namespace femxdem::explorer {

using SimSnapshot = frame::RunSnapshot;

class SimulationSource {
 public:
  virtual ~SimulationSource() = default;
  virtual std::string name() const = 0;
  // Expensive set-up (preparing the VE, allocating the run), called once on
  // the simulation thread before the first snapshot.
  virtual void start() {}
  virtual void reset() = 0;
  // The speed-accuracy preset (presets.hpp) the next reset() builds the run
  // with; "" = the scene as loaded. Throws InputError on an unknown name.
  virtual void set_preset(const std::string& name) { (void)name; }
  // One increment; returns false once the run is over (nothing done).
  virtual bool step() = 0;
  // After step() returned false: whether more may come later (a run folder
  // another process is still writing), so that Play goes on asking.
  virtual bool waiting() const { return false; }
  // The Gauss point the snapshots report as selected (−1: none).
  virtual void select(std::int32_t gp) = 0;
  virtual void snapshot(SimSnapshot& out) const = 0;
  // Rebuilds gp's VE at committed nominal step `step`, a past step that did
  // not keep it, into the snapshots (RunSnapshot::replayed); how far it is
  // goes into RunSnapshot::replay, and `progress` (if set) is called
  // whenever that is worth showing, with snapshot() callable from it.
  // Between steps only. Default: nothing (a source without VEs).
  virtual void replay(std::int32_t gp, int step, const std::function<void()>& progress) {
    (void)gp, (void)step, (void)progress;
  }
  // Replays of several points to the same step asked for together (the
  // selected and the compared point). Default: one after the other; a
  // source may run them at once (RunDirSource: one thread each).
  virtual void replay_points(const std::vector<std::int32_t>& gps, int step,
                             const std::function<void()>& progress) {
    for (std::int32_t gp : gps) replay(gp, step, progress);
  }
  // Any thread: the replays in progress give up between two VE calls and
  // say "cancelled" (the Cancel button of the VE panel). Default: nothing.
  virtual void cancel_replay() {}
  // Continues the run from committed nominal step `step` (≤ the run's)
  // with the scene changed by `set` ("key=value" as femxdem run --set; a
  // branch may change only the Newton settings, run/branch.hpp); the curve
  // of the run left behind stays on the global plot. Between steps only.
  // Default: InputError (a source that does not compute).
  virtual void branch(int step, const std::vector<std::string>& set) {
    (void)step, (void)set;
    throw InputError(name() + ": this view is not computed here, it cannot continue from a step");
  }
  // Any thread: give up the step in progress as soon as possible (the
  // window is closing). The source is not stepped again.
  virtual void request_stop() {}
};

}  // namespace femxdem::explorer
