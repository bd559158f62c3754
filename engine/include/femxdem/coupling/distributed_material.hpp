#pragma once
// The two ends of a distribution of the VEs over processes
// (coupling/ve_distribution.hpp), as the DEM material offers them: what the
// process that runs the Newton hands the distribution (VeDistributionClient),
// and what a process that computes some points for it does with them
// (VeDistributionWorker). The MPI code (headless/parallel/mpi/) holds the
// material as these, not as the material the Newton sees; what it reads of
// the run (the number of points, the prepared VE) comes from
// MacroRun::dem_view().
#include <cstdint>
#include <exception>
#include <span>
#include <vector>

#include "femxdem/coupling/dem_material_stats.hpp"
#include "femxdem/coupling/ve_distribution.hpp"
#include "femxdem/coupling/ve_path.hpp"
#include "femxdem/dem/state.hpp"
#include "femxdem/fem/material.hpp"

namespace femxdem {

// The Newton's process.
class VeDistributionClient {
 public:
  virtual ~VeDistributionClient() = default;
  // After allocate(): the points that are not dist->local() are computed
  // where the distribution puts them, and their committed VEs are pushed
  // there now (and again on load()); from their first commit on they live
  // there, and come back when read (committed(), save()) or when the
  // distribution is replaced. Null: every point here. Not owned; it must
  // outlive the material or be unset first.
  virtual void set_distribution(VeDistribution* dist) = 0;
};

// A process that computes some points for a material elsewhere.
class VeDistributionWorker {
 public:
  virtual ~VeDistributionWorker() = default;
  virtual const dem::VeState& committed(int point) const = 0;
  // After allocate(): only the points with local[p] != 0 are computed here,
  // and the others' committed VEs are dropped (the material elsewhere holds
  // them; set_committed brings one back).
  virtual void set_local_points(std::vector<std::uint8_t> local) = 0;
  // Replaces point p's committed VE (a distribution's push); trials and
  // iterates are forgotten.
  virtual void set_committed(int point, dem::VeState state) = 0;
  // Runs the local `requests` as trial() (advance = false) or advance()
  // would, but hands each request's failure back in errors[k] instead of
  // throwing it; the results are kept only if none failed.
  virtual void run_local(std::span<const fem::TrialRequest> requests, bool advance,
                         std::span<Mat2> sigma, std::span<DemMaterialStats> stats,
                         std::span<std::exception_ptr> errors) = 0;
  // evaluate_from_committed() of the local `requests` (a worker's share),
  // failures handed back in errors[k]; nothing is kept.
  virtual void run_local_from_committed(std::span<const fem::TrialRequest> requests,
                                        std::span<Mat2> sigma, std::span<DemMaterialStats> stats,
                                        std::span<std::exception_ptr> errors) = 0;
  // commit() of the local points only; returns their paths ([points], empty
  // for the others).
  virtual std::vector<VePath> commit_local(std::span<const Mat2> dF) = 0;
  // What the distribution hands back for the committed VE of a local point
  // instead of the VE.
  virtual VeSummary summary(int point) const = 0;
  // The attempt's commands, as fem::Material has them, for the local points.
  virtual void set_continue_trials(bool on) = 0;
  virtual void begin_attempt() = 0;
  virtual void mark_iterate() = 0;
  virtual void return_to_mark() = 0;
};

}  // namespace femxdem
