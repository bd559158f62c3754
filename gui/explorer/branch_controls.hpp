#pragma once
// "Continue from this step": the explorer's widgets that branch the run at
// the step the timeline shows (SimulationSource::branch) with other Newton
// settings — tolerances, iterations, cuts, predictor, displacement test —
// so that a user can go back before the band forms and try again; the run
// left behind stays on the global plot, dashed. The fields start from the
// live run's settings and follow them (after a branch or a Reset) until
// edited. Key B does the same as the button.
#include <array>
#include <string>
#include <vector>

#include "event_log.hpp"
#include "femxdem/fem/newton.hpp"
#include "sim_control.hpp"

namespace femxdem::explorer {

class BranchControls {
 public:
  // Inside a window. `shown_step` is the load step the views show (the
  // timeline's history entry; fem.step differs once a step was cut), `live`
  // the run's latest snapshot.
  void draw(SimControl& sim, const SimSnapshot& live, int shown_step, EventLog& log);
  // The "key=value" changes the fields make to `base` (none if equal).
  std::vector<std::string> changes(const fem::NewtonSettings& base) const;

 private:
  void take(const fem::NewtonSettings& s);
  bool seen_ = false;
  int refused_step_ = -1;  // B pressed at this step of an opened run folder (-1: not)
  std::array<int, 2> header_at_{}, field_at_{};  // where they were logged last
  fem::NewtonSettings base_;                     // the live run's settings the fields started from
  float tol_force_ = 0, tol_disp_ = 0;
  int max_iterations_ = 0, max_cuts_ = 0;
  int predictor_ = 0, disp_test_ = 0;  // indices into the choices (branch_controls.cpp)
};

}  // namespace femxdem::explorer
