#pragma once
// The simulation stepped cooperatively by the GUI's own loop: the browser
// build's SimControl (WebAssembly without threads needs no SharedArrayBuffer,
// hence no cross-origin-isolation headers from the web server). Each frame,
// pump() applies the queued requests and steps while the frame's time budget
// lasts. A load step is one indivisible call (fem::biaxial_advance), so a
// frame that steps takes at least one whole load step: the page is frozen
// for that long (about a second for femxdem-tiny in the browser), and
// responsive between steps and whenever the run is paused.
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
  // Preset) is shown first: that call returns without stepping, the next
  // one steps. Returns true if a new snapshot is ready.
  bool pump(double budget_ms);

 private:
  SimDriver driver_;
  std::deque<Request> requests_;
  SimSnapshot latest_;
  bool started_ = false;
};

}  // namespace femxdem::explorer
