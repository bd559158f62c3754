#pragma once
// NewtonSettings::refresh_on_stall: modified Newton with a CTO computed only
// where a frozen operator stalls, and taken back where it diverges.
//
// After a DEM peak the frozen AEO is far stiffer than a band sliding at its
// residual strength, and its corrections contract the residual by 1–3 % per
// iteration. An attempt whose FNORM/RNORM fell by less than 10 % over the
// window (NewtonSettings::stall_test) computes one perturbation CTO at its
// current iterate and corrects with it from then on (5 VE trials per point
// per stall, not per iteration); a later stall refreshes it again.
//
// On a true softening slope a CTO diverges where the stiff frozen operator
// still contracts. So the refresh first marks the iterate (VEs included,
// Material::mark_iterate), and a refreshed CTO whose corrections diverge is
// taken back: the attempt returns to the mark, displacements, stresses and
// VEs bit for bit (a continued VE would otherwise keep the bonds the
// diverging iterates broke), forgets what the taken-back iterates taught it
// (their corrections, their best iterate), and goes on with the frozen
// operator alone.
#include <cstddef>
#include <vector>

#include "fem/newton_criteria.hpp"
#include "femxdem/fem/newton.hpp"

namespace femxdem::fem::newton {

// What a take-back restores: the iterate the CTO was computed at, its norms,
// and what the attempt had learnt by then.
struct RefreshMark {
  StepSolution iterate;
  IterationNorms norms;
  std::size_t corrections = 0;  // how many corrections the attempt had recorded
  BestIterate best;
};

class StallRefresh {
 public:
  // Whether iteration history.size() + 1, about to correct with the frozen
  // operator op, should refresh: refresh_on_stall is on, no refreshed CTO
  // was taken back since the last re-run, and the last refresh_on_stall
  // iterates since the window started show a stall (stalled_window). The
  // caller checks that the iterate has been evaluated and is no re-run.
  bool due(const NewtonSettings& ns, Operator op, const std::vector<IterationNorms>& history) const;

  // Marks the current iterate sol (norms: its row; corrections, best: what
  // the attempt knows), computes the CTO at it and starts a new window.
  void refresh(Material& material, double epsilon, const StepSolution& sol,
               const IterationNorms& norms, std::size_t corrections, const BestIterate& best,
               std::size_t done);

  // A refreshed CTO is in use: the iteration corrects with it.
  bool active() const { return !cto_.empty(); }
  const std::vector<Tangent4>& cto() const { return cto_; }

  // A refreshed CTO's iterate has gone wrong: FNORM/RNORM fifty times that
  // of the mark (after a DEM peak a refreshed CTO's first corrections can
  // raise it up to 19-fold before it converges: docs/solver.md), or the
  // divergence test tripped.
  bool diverged(double force_ratio, bool diverging) const {
    return force_ratio > 50 * mark_.norms.force_ratio || diverging;
  }

  // Drops the CTO, returns the material to the mark and refreshes no more
  // (until a re-run); returns what the attempt must restore.
  const RefreshMark& take_back(Material& material);

  // A re-run of the increment from the committed state (final_restarts):
  // the CTO and its mark belonged to VEs the re-run forgets; the new descent
  // starts with the frozen operator and its own window, and may refresh.
  void restart(std::size_t done);

 private:
  std::vector<Tangent4> cto_;     // [points] the refreshed CTO in use, or empty
  std::size_t window_start_ = 0;  // history index where the current stall window starts
  bool off_ = false;              // a refreshed CTO was taken back: the frozen operator only
  RefreshMark mark_;
};

}  // namespace femxdem::fem::newton
