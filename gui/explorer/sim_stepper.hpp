#pragma once
// The simulation stepped cooperatively by the GUI's own loop: the browser
// build's SimControl (WebAssembly without threads needs no SharedArrayBuffer,
// hence no cross-origin-isolation headers from the web server). Each frame,
// pump() applies the queued requests and steps while the frame's time budget
// lasts. A load step is one indivisible call (fem::biaxial_advance), so a
// frame that steps takes at least one whole load step: the page is frozen
// for that long (about a second for femxdem-tiny in the browser), and
// responsive between steps and whenever the run is paused. A Replay request
// (a past step's VE of a point not watched then) is one blocking call too:
// the page shows the VE panel's "replaying ..." line of the frame that
// posted it, freezes for the replay (about as long as the point's share of
// the steps replayed) and shows the VE; no sub-step progress in between.
#include <deque>
#include <memory>

#include "sim_control.hpp"

namespace femxdem::explorer {

class SimStepper final : public SimControl {
 public:
  explicit SimStepper(std::unique_ptr<SimulationSource> src);
  void post(const Request& r) override { requests_.push_back(r); }
  bool latest(SimSnapshot& out) override;
  bool playing() const override { return driver_.playing(); }
  // Once per frame. The first call starts the source (after the caller has
  // drawn a frame with the "preparing" placeholder); later calls apply the
  // requests, then step until budget_ms has passed (at least one step if
  // there is work). A request that changes the snapshot (Select, Reset,
  // Preset, Replay) is shown first: that call returns without stepping, the next
  // one steps. Returns true if a new snapshot is ready.
  bool pump(double budget_ms);

 private:
  SimDriver driver_;
  std::deque<Request> requests_;
  SimSnapshot latest_;
  bool started_ = false;
};

}  // namespace femxdem::explorer
