#include "femxdem/coupling/dem_material.hpp"

#include <Eigen/Dense>
#include <exception>
#include <string>

#include "femxdem/dem/state_io.hpp"
#include "femxdem/error.hpp"
#include "femxdem/io/checkpoint_format.hpp"

namespace femxdem {
namespace {

Mat2 symmetric(const Mat2& s) {
  return 0.5 * (s + s.transpose());
}

}  // namespace

DemMaterial::DemMaterial(PointModels points, dem::DriverSettings driver, bool continue_trials,
                         const ElasticSkipSettings& skip)
    : points_(std::move(points)),
      driver_(driver),
      tangent_driver_(driver),
      continue_(continue_trials) {
  skip_.configure(skip);
  if (driver.fixed_relax_steps == 0 && driver.tangent_relax_steps > 0)
    tangent_driver_.fixed_relax_steps = driver.tangent_relax_steps;
}

const dem::DriverSettings& DemMaterial::driver_for(bool advance, bool from_committed) const {
  // With continuing iterates the residual goes through advance() and the
  // commit takes the iterate; a trial is then only ever a perturbation
  // tangent's call (or the localisation indicator's, also one), dropped
  // once differenced. Without continuing, trials are the residual calls too.
  return continue_ && !advance && !from_committed ? tangent_driver_ : driver_;
}

void DemMaterial::allocate(const std::vector<fem::PointInfo>& points) {
  std::vector<std::uint8_t> weak(points.size(), 0);
  std::vector<dem::VeState> start;
  start.reserve(points.size());
  for (std::size_t p = 0; p < points.size(); ++p) {
    weak[p] = points[p].weak ? 1 : 0;
    start.push_back(points_.start_state(points[p].weak));
  }
  points_.assign(std::move(weak));
  committed_.assign(std::move(start));
  attempt_.reset(points.size());
  paths_.forget();
  placement_.reset(points.size());
  ledger_.reset(points.size());
  skip_.reset(points.size());
  rebuild_elastic();
  if (VeDistribution* dist = placement_.distribution()) set_distribution(dist);
}

void DemMaterial::rebuild_elastic() {
  if (!skip_.enabled()) return;
  const auto n = static_cast<std::int64_t>(committed_.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (std::int64_t p = 0; p < n; ++p) {
    const auto k = static_cast<std::size_t>(p);
    skip_.rebuild(k, points_.model_of(k), committed_.local(k));
  }
}

void DemMaterial::set_distribution(VeDistribution* dist) {
  if (dist && skip_.enabled())
    throw InputError(
        "material.elastic_skip.enabled: the elastic skip runs in one process only (no ranks)");
  // The VEs that live where the old distribution put them come back first;
  // if they cannot, the material lets go of it all the same (those VEs then
  // read as lost, never as a stale copy).
  std::exception_ptr failed;
  try {
    committed_.fetch_all(placement_.distribution());
  } catch (...) {
    failed = std::current_exception();
  }
  placement_.set_distribution(dist);
  attempt_.forget();
  if (failed) std::rethrow_exception(failed);
  placement_.push(committed_.states());
}

void DemMaterial::set_local_points(std::vector<std::uint8_t> local) {
  if (skip_.enabled())
    throw InputError(
        "material.elastic_skip.enabled: the elastic skip runs in one process only (no ranks)");
  placement_.set_worker_points(std::move(local));
  for (std::size_t p = 0; p < committed_.size(); ++p)
    if (!placement_.here(p)) committed_.drop(p);  // a worker holds only its own points
  attempt_.forget();
}

void DemMaterial::set_committed(int point, dem::VeState state) {
  const auto p = static_cast<std::size_t>(point);
  committed_.set(p, std::move(state));
  skip_.commit_dem(p, points_.model_of(p), committed_.local(p));
  attempt_.forget();
}

const dem::VeState& DemMaterial::committed(int point) const {
  return committed_.get(static_cast<std::size_t>(point), placement_.distribution());
}

std::array<int, 36> DemMaterial::committed_normals(int point) const {
  return committed_.normals(static_cast<std::size_t>(point));
}

void DemMaterial::prefetch(std::span<const int> points) const {
  committed_.fetch(points, placement_.distribution());
}

VeSummary DemMaterial::summary(int point) const {
  const auto p = static_cast<std::size_t>(point);
  return summary_of(points_.model_of(p), committed_.local(p));
}

void DemMaterial::set_continue_trials(bool on) {
  continue_ = on;
  placement_.set_continue_trials(on);
  begin_attempt();
}

void DemMaterial::compute_local(std::span<const fem::TrialRequest> requests, std::span<Mat2> sigma,
                                std::span<DemMaterialStats> stats,
                                std::span<std::exception_ptr> errors, std::vector<VeTrial>& results,
                                bool advance, bool from_committed) {
  const auto n = static_cast<std::int64_t>(requests.size());
  const dem::DriverSettings& driver = driver_for(advance, from_committed);
  results.assign(requests.size(), VeTrial{});
  const bool from_iterate = continue_ && attempt_.has_iterate() && !from_committed;
  // Each request computes its own VE from its point's start state and
  // writes only its own slots: the result does not depend on the threads.
  // Exceptions may not leave an OpenMP region: each slot keeps its own.
  // Dynamic: a VE call's cost varies with |ΔF| (the ramp length) and with
  // the point's state, so equal static shares leave a thread idle.
#pragma omp parallel for schedule(dynamic, 1)
  for (std::int64_t r = 0; r < n; ++r) {
    const auto k = static_cast<std::size_t>(r);
    const auto& req = requests[k];
    const auto p = static_cast<std::size_t>(req.point);
    results[k].dF = req.dF;
    if (!placement_.here(p)) continue;  // computed where the distribution put it
    try {
      // Between VE calls, the run may be asked to stop: the calls not begun
      // are skipped and the batch ends in RunStopped (committed_ untouched).
      if (stop_requested()) throw RunStopped();
      committed_.require_here(p);
      placement_.before_local_call(req.point);
      // An iterate that ran the DEM goes on with the DEM; otherwise the
      // elastic response may answer the whole increment from the committed VE.
      const bool dem_iterate = from_iterate && !attempt_.iterate(p).skipped;
      const dem::VeModel& model = points_.model_of(p);
      if (!dem_iterate) {
        if (const auto a = skip_.answer(p, req.dF, model, committed_.local(p))) {
          results[k] = VeTrial{req.dF, dem::VeState{}, VePath{}, true, a->total, a->sigma};
          sigma[k] = a->sigma;
          stats[k].skipped = 1;
          continue;
        }
      }
      dem::VeState st;
      VePath path;
      Mat2 dF = skip_.whole_increment(p, req.dF);
      if (dem_iterate) {
        // Only the correction from the last iterate: (I + ΔF)(I + ΔF_last)⁻¹ − I.
        const VeTrial& it = attempt_.iterate(p);
        st = it.state;
        path = it.path;
        dF = (Mat2::Identity() + req.dF) * (Mat2::Identity() + it.dF).inverse() - Mat2::Identity();
      } else {
        st = committed_.local(p);
      }
      const dem::IncrementReport rep = apply_ve_increment(model, st, dF, driver);
      path.push_back(dF);  // the increment exactly as applied
      sigma[k] = symmetric(st.stress);
      stats[k].ve_calls = 1;
      stats[k].dem_steps = rep.ramp_steps + rep.relax_steps;
      stats[k].capped_calls = rep.capped ? 1 : 0;
      results[k] = VeTrial{req.dF, std::move(st), std::move(path)};
    } catch (...) {
      errors[k] = std::current_exception();
    }
  }
}

void DemMaterial::run_batch(std::span<const fem::TrialRequest> requests, std::span<Mat2> sigma,
                            std::span<DemMaterialStats> stats, std::span<std::exception_ptr> errors,
                            std::vector<VeTrial>& results, bool advance, bool from_committed) {
  // The remote requests go out first, so that they are computed while the
  // local ones are; the answers come back into the same slots.
  const VePlacement::RemoteShare remote = placement_.start(requests, advance, from_committed);
  compute_local(requests, sigma, stats, errors, results, advance, from_committed);
  placement_.finish(remote, requests, sigma, stats, errors);
}

void DemMaterial::run_requests(std::span<const fem::TrialRequest> requests, std::span<Mat2> sigma,
                               std::vector<VeTrial>& results, bool advance, bool count) {
  std::vector<DemMaterialStats> stats(requests.size());
  std::vector<std::exception_ptr> errors(requests.size());
  run_batch(requests, sigma, stats, errors, results, advance, false);
  // The first failure in request order, whichever process computed it, so
  // the failure a run reports does not depend on the partition.
  for (const auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  if (count) ledger_.count(requests, stats);
}

void DemMaterial::run_local(std::span<const fem::TrialRequest> requests, bool advance,
                            std::span<Mat2> sigma, std::span<DemMaterialStats> stats,
                            std::span<std::exception_ptr> errors) {
  std::vector<VeTrial> results;
  compute_local(requests, sigma, stats, errors, results, advance, false);
  for (const auto& e : errors)
    if (e) return;  // as trial() and advance(): a failed batch keeps nothing
  keep(requests, results, advance);
}

void DemMaterial::trial(std::span<const fem::TrialRequest> requests, std::span<Mat2> sigma) {
  std::vector<VeTrial> results;
  run_requests(requests, sigma, results, false);
  keep(requests, results, false);
}

void DemMaterial::probe(std::span<const fem::TrialRequest> requests, std::span<Mat2> sigma) {
  // Between steps (after commit(), which forgets the iterates): every call
  // starts from its committed VE.
  std::vector<VeTrial> results;
  run_requests(requests, sigma, results, false, false);
}

void DemMaterial::begin_attempt() {
  attempt_.begin_attempt();
  placement_.begin_attempt();
}

void DemMaterial::mark_iterate() {
  if (!continue_) return;  // every evaluation starts from the committed VE
  attempt_.mark();
  placement_.mark_iterate();
}

void DemMaterial::return_to_mark() {
  if (!continue_) return;
  attempt_.return_to_mark();  // the trials since were of the iterates taken back
  placement_.return_to_mark();
}

void DemMaterial::advance(std::span<const Mat2> dF, std::span<Mat2> sigma) {
  if (!continue_) {
    fem::Material::advance(dF, sigma);
    return;
  }
  const std::vector<fem::TrialRequest> requests = fem::point_requests(dF);
  std::vector<VeTrial> results;
  run_requests(requests, sigma, results, true);  // throws before anything changes
  keep(requests, results, true);
}

fem::Material::WorkCounters DemMaterial::evaluate_from_committed(std::span<const Mat2> dF,
                                                                 std::span<Mat2> sigma) {
  const std::vector<fem::TrialRequest> requests = fem::point_requests(dF);
  std::vector<DemMaterialStats> stats(requests.size());
  std::vector<std::exception_ptr> errors(requests.size());
  // As run_requests, but nothing of this re-run is kept or counted (a
  // diagnostic beside the attempt).
  std::vector<VeTrial> results;
  run_batch(requests, sigma, stats, errors, results, false, true);
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  WorkCounters cost;
  for (const DemMaterialStats& st : stats) {
    cost.ve_calls += st.ve_calls;
    cost.dem_steps += st.dem_steps;
    cost.relax_capped += st.capped_calls;
  }
  return cost;
}

void DemMaterial::run_local_from_committed(std::span<const fem::TrialRequest> requests,
                                           std::span<Mat2> sigma, std::span<DemMaterialStats> stats,
                                           std::span<std::exception_ptr> errors) {
  std::vector<VeTrial> results;  // dropped
  compute_local(requests, sigma, stats, errors, results, false, true);
}

std::vector<VePath> DemMaterial::commit_local(std::span<const Mat2> dF) {
  const auto n = static_cast<std::int64_t>(committed_.size());
  std::vector<VePath> paths(committed_.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t p = 0; p < n; ++p) {
    const auto k = static_cast<std::size_t>(p);
    if (!placement_.here(k)) continue;
    VeTrial* match = attempt_.match(k, dF[k]);
    if (match && match->skipped) {
      // Answered elastically: the committed VE stays the last one the DEM
      // computed, and nothing is recorded for it (its path is empty); the
      // whole increment waits for the point's next DEM call, whose path
      // entry then holds it, so a replay reaches the same VEs.
      skip_.commit_elastic(k, ElasticAnswer{match->total, match->sigma});
      continue;
    }
    const dem::VeModel& model = points_.model_of(k);
    if (match) {
      committed_.local(k) = std::move(match->state);
      paths[k] = std::move(match->path);
    } else {
      // No trial ran this ΔF (a solver that commits without a final trial):
      // compute it now. The solver only commits admissible ΔF it has seen work.
      const Mat2 total = skip_.whole_increment(k, dF[k]);
      apply_ve_increment(model, committed_.local(k), total, driver_);
      paths[k] = VePath{total};
    }
    skip_.commit_dem(k, model, committed_.local(k));
  }
  attempt_.forget();
  return paths;
}

void DemMaterial::commit(std::span<const Mat2> dF) {
  std::vector<VePath> paths = commit_local(dF);
  // The remote points' new VEs stay where they were computed; here only
  // what every step reads of them (and their paths, if recorded).
  placement_.commit(dF, committed_,
                    paths_.recording() ? std::span<VePath>(paths) : std::span<VePath>());
  paths_.push(std::move(paths));
  ledger_.close_step();
  placement_.rebalance(committed_, ledger_.last_step());
}

void DemMaterial::committed_stress(std::span<Mat2> sigma) const {
  for (std::size_t p = 0; p < committed_.size(); ++p)
    sigma[p] = skip_.has_pending(p) ? skip_.pending_sigma(p) : symmetric(committed_.stress(p));
}

void DemMaterial::elastic_operator(std::span<fem::Tangent4> C) const {
  for (std::size_t p = 0; p < committed_.size(); ++p)
    C[p] = committed_.elastic(p, points_.model_of(p));
}

std::vector<std::string> DemMaterial::scalar_names() const {
  return committed_scalar_names();
}

void DemMaterial::committed_scalars(int point, std::span<double> out) const {
  const auto p = static_cast<std::size_t>(point);
  const std::array<double, 9> v = committed_.scalars(p);
  for (std::size_t k = 0; k < out.size() && k < v.size(); ++k) out[k] = v[k];
}

DemMaterialStats DemMaterial::stats() const {
  return ledger_.total();
}

fem::Material::WorkCounters DemMaterial::work_counters() const {
  const DemMaterialStats& t = ledger_.total();
  return WorkCounters{t.ve_calls, t.dem_steps, t.capped_calls, t.skipped};
}

void DemMaterial::save(CheckpointWriter& w) const {
  committed_.fetch_all(
      placement_.distribution());  // a checkpoint holds every committed VE, wherever it lives
  const DemMaterialStats& total = ledger_.total();
  w.section("DEMM");
  w.i64(total.ve_calls);
  w.i64(total.dem_steps);
  w.i64(total.capped_calls);
  w.u64(committed_.size());
  for (const dem::VeState& st : committed_.states()) dem::save_ve_state(w, st);
  if (!skip_.enabled()) return;  // the section exists only with the skip (same bytes without)
  w.section("SKIP");
  w.i64(total.skipped);
  skip_.save(w);
}

void DemMaterial::load(CheckpointReader& r) {
  r.section("DEMM");
  DemMaterialStats total;
  total.ve_calls = r.i64();
  total.dem_steps = r.i64();
  total.capped_calls = r.i64();
  const std::uint64_t n = r.u64();
  if (n != committed_.size())
    r.fail("holds " + std::to_string(n) + " DEM Gauss points, the scene has " +
           std::to_string(committed_.size()));
  std::vector<dem::VeState> states(committed_.size());
  for (dem::VeState& st : states) {
    dem::load_ve_state(r, st);
    if (st.discs.size() != points_.prepared().discs.size())
      r.fail("holds VEs of " + std::to_string(st.discs.size()) + " discs, the scene's VE has " +
             std::to_string(points_.prepared().discs.size()));
  }
  committed_.assign(std::move(states));
  if (skip_.enabled()) {
    r.section("SKIP");
    total.skipped = r.i64();
    skip_.load(r, committed_.size());
    rebuild_elastic();  // the responses are functions of the committed VEs: the same bits
  }
  attempt_.forget();
  placement_.push(committed_.states());
  paths_.forget();  // the loaded VEs' paths are recorded with the run that made them
  ledger_.set_total(total);
}

}  // namespace femxdem
