#pragma once
// What the GUI panels (panels.hpp) need from whatever runs the simulation:
// queue a request, get the latest snapshot, know whether it plays. The
// desktop runs it on a thread (SimThread), the browser in its main loop
// (SimStepper); both give requests the meaning SimDriver gives them.
#include "sim_driver.hpp"

namespace femxdem::explorer {

class SimControl {
 public:
  virtual ~SimControl() = default;
  virtual void post(const Request& r) = 0;
  // Copies the latest snapshot into `out` if it is newer than out.version.
  virtual bool latest(SimSnapshot& out) = 0;
  virtual bool playing() const = 0;
  // The replays in progress give up now, not after the queued requests
  // (the VE panel's Cancel). Default: nothing (the browser replays between
  // two frames, too quickly to cancel).
  virtual void cancel_replay() {}
};

}  // namespace femxdem::explorer
