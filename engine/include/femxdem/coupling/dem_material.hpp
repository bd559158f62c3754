#pragma once
// The FEM×DEM coupling: a DEM Volume Element at every Gauss point, as a
// fem::Material. All points start as copies of one prepared VE (paper §3.1).
// A trial copies the committed VE, applies ΔF with the quasi-static driver
// and returns its Love–Weber stress (symmetric part); commit() swaps in the
// end state of the matching unperturbed trial, so no VE is computed twice.
// It can also hand out, for each commit, the exact chain of VE increments
// that produced every point's committed VE (coupling/ve_path.hpp), which a
// run records so that any point can be replayed (docs/replay.md).
//
// Its roles, each an interface of its own so that each user sees one:
// fem::Material (the Newton), dem::VeSource (views, recorders, checkpoint
// checks), DemRunView (the front ends, through MacroRun::dem_view()), and
// the two ends of a distribution over processes, VeDistributionClient and
// VeDistributionWorker (coupling/distributed_material.hpp, the MPI code).
//
// Inside, it is the composition that routes those calls, each part with one
// job: PointModels (what each point's VE starts from and runs with),
// CommittedVeStore (the committed VEs, wherever they live), VeAttemptStore
// (the trials, iterates and marks of an attempt), ElasticSkip (the skip's
// responses and pending increments), VeWorkLedger (what the VE calls cost)
// CommittedPaths (the paths a recorder drains) and VePlacement (which points
// run here, and the distribution the others go through). What stays here is
// how a batch runs: which VE a request starts from, with which driver.
#include <array>
#include <cstdint>
#include <exception>
#include <utility>
#include <vector>

#include "femxdem/coupling/committed_paths.hpp"
#include "femxdem/coupling/committed_ve_store.hpp"
#include "femxdem/coupling/dem_material_stats.hpp"
#include "femxdem/coupling/dem_run_view.hpp"
#include "femxdem/coupling/distributed_material.hpp"
#include "femxdem/coupling/elastic_skip.hpp"
#include "femxdem/coupling/elastic_skip_settings.hpp"
#include "femxdem/coupling/point_models.hpp"
#include "femxdem/coupling/ve_attempt_store.hpp"
#include "femxdem/coupling/ve_distribution.hpp"
#include "femxdem/coupling/ve_elastic.hpp"
#include "femxdem/coupling/ve_path.hpp"
#include "femxdem/coupling/ve_placement.hpp"
#include "femxdem/coupling/ve_work_ledger.hpp"
#include "femxdem/dem/driver.hpp"
#include "femxdem/dem/model.hpp"
#include "femxdem/dem/ve_source.hpp"
#include "femxdem/fem/material.hpp"

namespace femxdem {

class DemMaterial final : public fem::Material,
                          public dem::VeSource,
                          public DemRunView,
                          public VeDistributionClient,
                          public VeDistributionWorker {
 public:
  // `points`: what each point's VE starts from and runs with (the
  // imperfection element's p* factor, packing and model included: the
  // documented trigger for localisation). `continue_trials`: Newton iterates
  // continue from the previous iterate's VE (fem::Material::continues_trials,
  // docs/solver.md) instead of re-running the whole increment from the
  // committed VE. `skip`: the elastic skip; not with a distribution (a
  // point's pending increment lives with the material): set_distribution and
  // set_local_points refuse it.
  DemMaterial(PointModels points, dem::DriverSettings driver, bool continue_trials = false,
              const ElasticSkipSettings& skip = {});

  const ElasticSkipSettings& elastic_skip() const { return skip_.settings(); }
  // The increment point p's committed VE has not been given yet (the
  // composition of the ΔF of the commits answered elastically since its
  // last DEM call; zero if none): its next DEM call applies it first.
  Mat2 pending_increment(int point) const { return skip_.pending(static_cast<std::size_t>(point)); }

  std::string name() const override { return "dem_ve"; }
  void allocate(const std::vector<fem::PointInfo>& points) override;
  void trial(std::span<const fem::TrialRequest> requests, std::span<Mat2> sigma) override;
  // trial() from the committed VEs, neither counted in stats() and the step
  // costs nor kept (a worker of a distribution keeps them as its last
  // trials, which the next attempt's first evaluation replaces).
  void probe(std::span<const fem::TrialRequest> requests, std::span<Mat2> sigma) override;
  void commit(std::span<const Mat2> dF) override;
  bool continues_trials() const override { return continue_; }
  // Between attempts only (bench floor measures both ways on one state).
  void set_continue_trials(bool on) override;
  void begin_attempt() override;
  void advance(std::span<const Mat2> dF, std::span<Mat2> sigma) override;
  // Copies of each point's iterate VE (fem::Material::mark_iterate); where
  // the VEs live (set_distribution) the same is done there.
  void mark_iterate() override;
  void return_to_mark() override;
  void committed_stress(std::span<Mat2> sigma) const override;
  // Each point's committed VE copied and deformed by dF[p] in one ramp; the
  // iterates, the mark and the trials are left as they are, and nothing is
  // counted in work_counters() nor in the points' step costs (the
  // distribution's balance). Points in other processes are re-run where
  // they live (VeDistribution::start_from_committed).
  WorkCounters evaluate_from_committed(std::span<const Mat2> dF, std::span<Mat2> sigma) override;

  // The committed VEs' contact-stiffness operators
  // (contact_stiffness_operator, coupling/ve_elastic.hpp).
  bool has_elastic_operator() const override { return true; }
  void elastic_operator(std::span<fem::Tangent4> C) const override;

  std::vector<std::string> scalar_names() const override;
  void committed_scalars(int point, std::span<double> out) const override;

  // Checkpoint: every committed VeState (all arrays bit-exact) and the stats.
  void save(CheckpointWriter& w) const override;
  void load(CheckpointReader& r) override;

  const dem::VeSource* ve_source() const override { return this; }
  // A point whose VE lives in another process (set_distribution) is fetched
  // from there first, bit-exact: what a serial run holds.
  const dem::VeState& committed(int point) const override;
  std::array<int, 36> committed_normals(int point) const override;
  void prefetch(std::span<const int> points) const override;
  const dem::VeModel& model() const override { return points_.model(); }
  std::int64_t ve_calls() const override { return ledger_.total().ve_calls; }
  int point_count() const override { return static_cast<int>(committed_.size()); }
  DemMaterialStats stats() const override;
  const dem::VeSource& ves() const override { return *this; }
  WorkCounters work_counters() const override;

  // What a point's VE starts from and runs with, for a point inside the
  // imperfection element (`weak`) or not: allocate() and every VE call use
  // these, and so does a replay (run/ve_replay.hpp).
  dem::VeState start_state(bool weak) const { return points_.start_state(weak); }
  const dem::VeModel& model_for(bool weak) const { return points_.model_for(weak); }
  const dem::DriverSettings& driver() const { return driver_; }
  const dem::VeState& prepared() const override { return points_.prepared(); }
  // Whether point p is in the imperfection element (after allocate()).
  bool weak(int point) const override { return points_.weak(static_cast<std::size_t>(point)); }

  // Committed paths (coupling/committed_paths.hpp): while recording is on,
  // every commit() queues one entry per point, the increments that produced
  // its new committed VE; a caller that turns recording on drains it after
  // each step.
  CommittedPaths& committed_paths() override { return paths_; }

  // The distribution's two ends (coupling/distributed_material.hpp, which
  // documents them): here, the Newton's process ...
  void set_distribution(VeDistribution* dist) override;
  // ... and a worker computing the local points for a material elsewhere.
  void set_local_points(std::vector<std::uint8_t> local) override;
  void run_local(std::span<const fem::TrialRequest> requests, bool advance, std::span<Mat2> sigma,
                 std::span<DemMaterialStats> stats, std::span<std::exception_ptr> errors) override;
  void run_local_from_committed(std::span<const fem::TrialRequest> requests, std::span<Mat2> sigma,
                                std::span<DemMaterialStats> stats,
                                std::span<std::exception_ptr> errors) override;
  std::vector<VePath> commit_local(std::span<const Mat2> dF) override;
  void set_committed(int point, dem::VeState state) override;
  VeSummary summary(int point) const override;

 private:
  PointModels points_;
  dem::DriverSettings driver_;
  dem::DriverSettings tangent_driver_;  // driver_ with tangent_relax_steps as its fixed length
  CommittedVeStore committed_;
  VeAttemptStore attempt_;
  bool continue_ = false;
  ElasticSkip skip_;
  VeWorkLedger ledger_;
  CommittedPaths paths_;
  VePlacement placement_;

  // A batch here and where the distribution puts its points: the remote
  // requests go out first and are computed while the local ones are; the
  // answers come back into their slots. stats and errors per request (never
  // throws a request's failure). run_requests and evaluate_from_committed.
  void run_batch(std::span<const fem::TrialRequest> requests, std::span<Mat2> sigma,
                 std::span<DemMaterialStats> stats, std::span<std::exception_ptr> errors,
                 std::vector<VeTrial>& results, bool advance, bool from_committed);
  // Runs every request from its start state (the iterate or the committed
  // VE) into results (end state and path; none for a remote point); sigma
  // and the stats as trial() documents. results[k].dF is requests[k].dF.
  // Throws the first failure in request order. `count`: add the calls to
  // stats() and the step costs (not for probe()).
  void run_requests(std::span<const fem::TrialRequest> requests, std::span<Mat2> sigma,
                    std::vector<VeTrial>& results, bool advance, bool count = true);
  // The local requests of a batch (OpenMP over them); the others are
  // skipped. Never throws a request's failure: errors[k] holds it.
  // advance: the batch is an iterate (kept), not trials (differenced by a
  // perturbation tangent, or looked in by the next commit). from_committed:
  // every request starts from the committed VE, even when the attempt has an
  // iterate (evaluate_from_committed).
  void compute_local(std::span<const fem::TrialRequest> requests, std::span<Mat2> sigma,
                     std::span<DemMaterialStats> stats, std::span<std::exception_ptr> errors,
                     std::vector<VeTrial>& results, bool advance, bool from_committed);
  // The relaxation a batch gets: driver.tangent_relax_steps (a fixed length)
  // for the trials of a continuing material, which only a perturbation
  // tangent asks for; the scene's rule for everything that can be kept.
  const dem::DriverSettings& driver_for(bool advance, bool from_committed) const;
  // Keeps a batch's end states: the iterate (advance of a continuing
  // material) or the trials the next commit looks in.
  void keep(std::span<const fem::TrialRequest> requests, std::vector<VeTrial>& results,
            bool advance) {
    attempt_.keep(requests, results, advance && continue_);
  }
  // Every point's elastic-skip response from its committed VE (the skip on).
  void rebuild_elastic();
};

}  // namespace femxdem
