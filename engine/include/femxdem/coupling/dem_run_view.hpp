#pragma once
// What a front end (the CLI's run and bench, the explorer, the recorders of
// a run's files, the trade study) needs of a DEM macro run's material: its
// counters, the VE every point starts from, which points are weak, the
// committed VEs, and the queue of committed paths it drains. Narrow on
// purpose: the Newton's side (fem::Material), the store of trials and
// iterates and the distribution over processes stay behind it, so a front
// end cannot change what the solver computes (MacroRun::dem_view()).
#include "femxdem/coupling/committed_paths.hpp"
#include "femxdem/coupling/dem_material_stats.hpp"
#include "femxdem/dem/state.hpp"
#include "femxdem/dem/ve_source.hpp"

namespace femxdem {

class DemRunView {
 public:
  virtual ~DemRunView() = default;
  virtual DemMaterialStats stats() const = 0;
  // The VE every point started from (a replay's start, ve_start.bin).
  virtual const dem::VeState& prepared() const = 0;
  virtual int point_count() const = 0;
  // Whether point p is in the imperfection element.
  virtual bool weak(int point) const = 0;
  // Each point's committed VE (fetched first where it lives in another process).
  virtual const dem::VeSource& ves() const = 0;
  // The one thing a front end changes: the paths queue it turns on and drains.
  virtual CommittedPaths& committed_paths() = 0;
};

}  // namespace femxdem
