#include "femxdem/coupling/dem_material.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <exception>
#include <stdexcept>
#include <string>

#include "femxdem/dem/measures.hpp"
#include "femxdem/dem/state_io.hpp"
#include "femxdem/error.hpp"
#include "femxdem/io/checkpoint_format.hpp"

namespace femxdem {
namespace {

Mat2 symmetric(const Mat2& s) {
  return 0.5 * (s + s.transpose());
}

std::string lost_message(int point) {
  return "the committed VE of Gauss point " + std::to_string(point) +
         " was lost with the process that held it";
}

// DemMaterial::scalar_names() of one VE.
std::array<double, 9> scalars_of(const dem::VeState& st) {
  const dem::ContactCounts n = dem::count_contacts(st);
  const dem::Fragmentation f = dem::fragmentation(st);
  return {void_ratio(st),         double(n.contacts),  double(n.strong_bonds),
          double(n.weak_bonds),   double(n.unbonded),  double(n.broken_inter),
          double(n.broken_intra), double(f.fragments), double(f.released)};
}

}  // namespace

DemMaterial::DemMaterial(dem::VeModel model, dem::VeState prepared, dem::DriverSettings driver,
                         double weak_pstar_factor, bool continue_trials)
    : model_(std::move(model)),
      prepared_(std::move(prepared)),
      driver_(driver),
      tangent_driver_(driver),
      weak_factor_(weak_pstar_factor),
      continue_(continue_trials) {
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

void DemMaterial::set_weak_packing(dem::VeState prepared) {
  if (prepared.discs.size() != prepared_.discs.size())
    throw InputError("material.weak_packing_seed: the imperfection element's packing has " +
                     std::to_string(prepared.discs.size()) + " discs, the scene's " +
                     std::to_string(prepared_.discs.size()));
  weak_prepared_ = std::move(prepared);
}

dem::VeState DemMaterial::start_state(bool weak) const {
  return point_start_state(weak && weak_prepared_ ? *weak_prepared_ : prepared_, weak,
                           weak_factor_);
}

void DemMaterial::allocate(const std::vector<fem::PointInfo>& points) {
  committed_.clear();
  committed_.reserve(points.size());
  weak_.assign(points.size(), 0);
  for (std::size_t p = 0; p < points.size(); ++p) {
    weak_[p] = points[p].weak ? 1 : 0;
    committed_.push_back(start_state(points[p].weak));
  }
  attempt_.reset(points.size());
  paths_.forget();
  local_.assign(points.size(), 1);
  away_.assign(points.size(), 0);
  summaries_.assign(points.size(), VeSummary{});
  step_cost_.assign(points.size(), 0);
  last_step_cost_.assign(points.size(), 0);
  pending_.assign(points.size(), Mat2::Zero());
  pending_sigma_.assign(points.size(), Mat2::Zero());
  has_pending_.assign(points.size(), 0);
  skipped_commits_.assign(points.size(), 0);
  elastic_.assign(skip_.enabled ? points.size() : 0, VeElasticResponse{});
  if (skip_.enabled) {
    const auto n = static_cast<std::int64_t>(points.size());
#pragma omp parallel for schedule(dynamic, 1)
    for (std::int64_t p = 0; p < n; ++p) rebuild_elastic(static_cast<std::size_t>(p));
  }
  if (dist_) set_distribution(dist_);
}

void DemMaterial::rebuild_elastic(std::size_t point) {
  elastic_[point] = relaxed_elastic_response(model_of(point), committed_[point]);
}

Mat2 DemMaterial::whole_increment(std::size_t point, const Mat2& dF) const {
  // The same bits as before the skip existed when nothing is pending.
  if (!has_pending_[point]) return dF;
  return (Mat2::Identity() + dF) * (Mat2::Identity() + pending_[point]) - Mat2::Identity();
}

bool DemMaterial::try_skip(const fem::TrialRequest& req, VeTrial& result) const {
  const auto p = static_cast<std::size_t>(req.point);
  if (!skip_.enabled || skipped_commits_[p] >= skip_.check_every) return false;
  const Mat2 total = whole_increment(p, req.dF);
  const VeElasticResponse& e = elastic_[p];
  if (elastic_increment(model_of(p), committed_[p], e, total, skip_.safety, skip_.tolerance) !=
      InelasticReason::None)
    return false;
  const Eigen::Vector4d ds = e.C * flatten(total);
  Mat2 sigma = symmetric(committed_[p].stress);
  sigma(0, 0) += ds(0);
  sigma(0, 1) += ds(1);
  sigma(1, 0) += ds(2);
  sigma(1, 1) += ds(3);
  result = VeTrial{req.dF, dem::VeState{}, VePath{}, true, total, sigma};
  return true;
}

void DemMaterial::set_distribution(VeDistribution* dist) {
  if (dist && skip_.enabled)
    throw InputError(
        "material.elastic_skip.enabled: the elastic skip runs in one process only (no ranks)");
  // The VEs that live where the old distribution put them come back first;
  // if they cannot, the material lets go of it all the same (those VEs then
  // read as lost, never as a stale copy).
  std::exception_ptr failed;
  try {
    fetch_all();
  } catch (...) {
    failed = std::current_exception();
  }
  dist_ = dist;
  refresh_local();
  attempt_.forget();
  if (failed) std::rethrow_exception(failed);
  if (dist_) dist_->push(committed_);
}

void DemMaterial::refresh_local() {
  for (std::size_t p = 0; p < local_.size(); ++p)
    local_[p] = !dist_ || dist_->local(static_cast<int>(p)) ? 1 : 0;
}

void DemMaterial::set_local_points(std::vector<std::uint8_t> local) {
  if (local.size() != committed_.size())
    throw std::invalid_argument("DemMaterial::set_local_points: one flag per point");
  if (skip_.enabled)
    throw InputError(
        "material.elastic_skip.enabled: the elastic skip runs in one process only (no ranks)");
  local_ = std::move(local);
  for (std::size_t p = 0; p < local_.size(); ++p)
    if (!local_[p]) committed_[p] = dem::VeState{};  // a worker holds only its own points
  attempt_.forget();
}

void DemMaterial::set_committed(int point, dem::VeState state) {
  const auto p = static_cast<std::size_t>(point);
  committed_[p] = std::move(state);
  away_[p] = 0;
  has_pending_[p] = 0;
  pending_[p] = Mat2::Zero();
  skipped_commits_[p] = 0;
  if (skip_.enabled) rebuild_elastic(p);
  attempt_.forget();
}

const dem::VeState& DemMaterial::committed(int point) const {
  if (away_[static_cast<std::size_t>(point)]) fetch(std::span<const int>(&point, 1));
  return committed_[static_cast<std::size_t>(point)];
}

std::array<int, 36> DemMaterial::committed_normals(int point) const {
  const auto p = static_cast<std::size_t>(point);
  return away_[p] ? summaries_[p].normals : dem::contact_normal_histogram(committed_[p]);
}

void DemMaterial::prefetch(std::span<const int> points) const {
  fetch(points);
}

void DemMaterial::fetch(std::span<const int> points) const {
  std::vector<int> missing;
  for (const int p : points)
    if (away_[static_cast<std::size_t>(p)]) missing.push_back(p);
  if (missing.empty()) return;
  std::sort(missing.begin(), missing.end());
  missing.erase(std::unique(missing.begin(), missing.end()), missing.end());
  if (!dist_) throw std::logic_error(lost_message(missing[0]));
  dist_->fetch(missing, committed_);
  for (const int p : missing) away_[static_cast<std::size_t>(p)] = 0;
}

void DemMaterial::fetch_all() const {
  std::vector<int> all;
  for (std::size_t p = 0; p < away_.size(); ++p)
    if (away_[p]) all.push_back(static_cast<int>(p));
  fetch(all);
}

VeSummary DemMaterial::summary(int point) const {
  const auto p = static_cast<std::size_t>(point);
  const dem::VeState& st = committed_[p];
  return VeSummary{st.stress, scalars_of(st), contact_stiffness_operator(model_of(p), st),
                   dem::contact_normal_histogram(st)};
}

void DemMaterial::set_continue_trials(bool on) {
  continue_ = on;
  if (dist_) dist_->set_continue_trials(on);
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
    if (!local_[p]) continue;  // computed where the distribution put it
    try {
      // Between VE calls, the run may be asked to stop: the calls not begun
      // are skipped and the batch ends in RunStopped (committed_ untouched).
      if (stop_requested()) throw RunStopped();
      if (away_[p]) throw std::logic_error(lost_message(req.point));
      if (dist_) dist_->before_local_call(req.point);
      // An iterate that ran the DEM goes on with the DEM; otherwise the
      // elastic response may answer the whole increment from the committed VE.
      const bool dem_iterate = from_iterate && !attempt_.iterate(p).skipped;
      if (!dem_iterate && try_skip(req, results[k])) {
        sigma[k] = results[k].sigma;
        stats[k].skipped = 1;
        continue;
      }
      dem::VeState st;
      VePath path;
      Mat2 dF = whole_increment(p, req.dF);
      if (dem_iterate) {
        // Only the correction from the last iterate: (I + ΔF)(I + ΔF_last)⁻¹ − I.
        const VeTrial& it = attempt_.iterate(p);
        st = it.state;
        path = it.path;
        dF = (Mat2::Identity() + req.dF) * (Mat2::Identity() + it.dF).inverse() - Mat2::Identity();
      } else {
        st = committed_[p];
      }
      const dem::IncrementReport rep = apply_ve_increment(model_of(p), st, dF, driver);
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
  std::vector<fem::TrialRequest> remote;
  std::vector<std::size_t> slots;
  if (dist_) {
    for (std::size_t k = 0; k < requests.size(); ++k) {
      if (local_[static_cast<std::size_t>(requests[k].point)]) continue;
      remote.push_back(requests[k]);
      slots.push_back(k);
    }
  }
  if (!remote.empty()) {
    if (from_committed)
      dist_->start_from_committed(remote);
    else
      dist_->start(remote, advance);
  }
  compute_local(requests, sigma, stats, errors, results, advance, from_committed);
  if (dist_) {
    for (std::size_t k = 0; k < requests.size(); ++k)
      if (errors[k]) errors[k] = dist_->local_failure(requests[k].point, errors[k]);
  }
  if (!remote.empty()) {
    std::vector<RemoteAnswer> answers(remote.size());
    dist_->finish(answers);
    for (std::size_t i = 0; i < slots.size(); ++i) {
      const std::size_t k = slots[i];
      sigma[k] = answers[i].sigma;
      stats[k] = DemMaterialStats{1, answers[i].dem_steps, answers[i].capped ? 1 : 0};
      errors[k] = answers[i].error;
    }
  }
}

void DemMaterial::run_requests(std::span<const fem::TrialRequest> requests, std::span<Mat2> sigma,
                               std::vector<VeTrial>& results, bool advance, bool count) {
  stats_.assign(requests.size(), DemMaterialStats{});
  std::vector<std::exception_ptr> errors(requests.size());
  run_batch(requests, sigma, stats_, errors, results, advance, false);
  // The first failure in request order, whichever process computed it, so
  // the failure a run reports does not depend on the partition.
  for (const auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  if (!count) return;
  for (std::size_t k = 0; k < stats_.size(); ++k) {
    const DemMaterialStats& st = stats_[k];
    total_.ve_calls += st.ve_calls;
    total_.dem_steps += st.dem_steps;
    total_.capped_calls += st.capped_calls;
    total_.skipped += st.skipped;
    step_cost_[static_cast<std::size_t>(requests[k].point)] += st.dem_steps;
  }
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
  if (dist_) dist_->begin_attempt();
}

void DemMaterial::mark_iterate() {
  if (!continue_) return;  // every evaluation starts from the committed VE
  attempt_.mark();
  if (dist_) dist_->mark_iterate();
}

void DemMaterial::return_to_mark() {
  if (!continue_) return;
  attempt_.return_to_mark();  // the trials since were of the iterates taken back
  if (dist_) dist_->return_to_mark();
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
    if (!local_[k]) continue;
    VeTrial* match = attempt_.match(k, dF[k]);
    if (match && match->skipped) {
      // Answered elastically: the committed VE stays the last one the DEM
      // computed, and nothing is recorded for it (its path is empty); the
      // whole increment waits for the point's next DEM call, whose path
      // entry then holds it, so a replay reaches the same VEs.
      pending_[k] = match->total;
      pending_sigma_[k] = match->sigma;
      has_pending_[k] = 1;
      ++skipped_commits_[k];
      continue;
    }
    if (match) {
      committed_[k] = std::move(match->state);
      paths[k] = std::move(match->path);
    } else {
      // No trial ran this ΔF (a solver that commits without a final trial):
      // compute it now. The solver only commits admissible ΔF it has seen work.
      const Mat2 total = whole_increment(k, dF[k]);
      apply_ve_increment(model_of(k), committed_[k], total, driver_);
      paths[k] = VePath{total};
    }
    has_pending_[k] = 0;
    pending_[k] = Mat2::Zero();
    skipped_commits_[k] = 0;
    if (skip_.enabled) rebuild_elastic(k);
  }
  attempt_.forget();
  return paths;
}

void DemMaterial::commit(std::span<const Mat2> dF) {
  std::vector<VePath> paths = commit_local(dF);
  if (dist_) {
    // The remote points' new VEs stay where they were computed; here only
    // what every step reads of them (and their paths, if recorded).
    dist_->commit(dF, summaries_,
                  paths_.recording() ? std::span<VePath>(paths) : std::span<VePath>());
    for (std::size_t p = 0; p < committed_.size(); ++p) {
      if (local_[p]) continue;
      committed_[p] = dem::VeState{};
      away_[p] = 1;
    }
  }
  paths_.push(std::move(paths));
  last_step_cost_.swap(step_cost_);
  std::fill(step_cost_.begin(), step_cost_.end(), 0);
  if (dist_ && dist_->rebalance(last_step_cost_, committed_, away_)) refresh_local();
}

void DemMaterial::committed_stress(std::span<Mat2> sigma) const {
  for (std::size_t p = 0; p < committed_.size(); ++p)
    sigma[p] = has_pending_[p] ? pending_sigma_[p]
                               : symmetric(away_[p] ? summaries_[p].stress : committed_[p].stress);
}

fem::Tangent4 contact_stiffness_operator(const dem::VeModel& model, const dem::VeState& st) {
  fem::Tangent4 C = fem::Tangent4::Zero();
  const dem::ContactArrays& c = st.contacts;
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (!c.active[k]) continue;
    const Vec2 l(c.bx[k], c.by[k]);
    const Vec2 n = l.normalized();
    const Vec2 t(-n.y(), n.x());
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j)
        for (int kk = 0; kk < 2; ++kk)
          for (int ll = 0; ll < 2; ++ll) {
            C(fem::pair_index(i, j), fem::pair_index(kk, ll)) +=
                (model.contact.kn * n[i] * n[kk] + model.contact.kt * t[i] * t[kk]) * l[j] * l[ll];
          }
  }
  return C / st.area();
}

void DemMaterial::elastic_operator(std::span<fem::Tangent4> C) const {
  for (std::size_t p = 0; p < committed_.size(); ++p)
    C[p] =
        away_[p] ? summaries_[p].elastic : contact_stiffness_operator(model_of(p), committed_[p]);
}

std::vector<std::string> DemMaterial::scalar_names() const {
  return {"void_ratio",   "contacts",     "strong_bonds", "weak_bonds", "unbonded",
          "broken_inter", "broken_intra", "fragments",    "released"};
}

void DemMaterial::committed_scalars(int point, std::span<double> out) const {
  const auto p = static_cast<std::size_t>(point);
  const std::array<double, 9> v = away_[p] ? summaries_[p].scalars : scalars_of(committed_[p]);
  for (std::size_t k = 0; k < out.size() && k < v.size(); ++k) out[k] = v[k];
}

DemMaterialStats DemMaterial::stats() const {
  return total_;
}

fem::Material::WorkCounters DemMaterial::work_counters() const {
  return WorkCounters{total_.ve_calls, total_.dem_steps, total_.capped_calls, total_.skipped};
}

void DemMaterial::save(CheckpointWriter& w) const {
  fetch_all();  // a checkpoint holds every committed VE, wherever it lives
  w.section("DEMM");
  w.i64(total_.ve_calls);
  w.i64(total_.dem_steps);
  w.i64(total_.capped_calls);
  w.u64(committed_.size());
  for (const dem::VeState& st : committed_) dem::save_ve_state(w, st);
  if (!skip_.enabled) return;  // the section exists only with the skip (same bytes without)
  w.section("SKIP");
  w.i64(total_.skipped);
  w.pod_vector(has_pending_);
  w.matrices(pending_);
  w.matrices(pending_sigma_);
  w.pod_vector(skipped_commits_);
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
    if (st.discs.size() != prepared_.discs.size())
      r.fail("holds VEs of " + std::to_string(st.discs.size()) + " discs, the scene's VE has " +
             std::to_string(prepared_.discs.size()));
  }
  committed_ = std::move(states);
  std::fill(away_.begin(), away_.end(), 0);
  if (skip_.enabled) {
    r.section("SKIP");
    total.skipped = r.i64();
    std::vector<std::uint8_t> has;
    std::vector<Mat2> pending, pending_sigma;
    std::vector<std::int32_t> count;
    r.pod_vector(has);
    r.matrices(pending);
    r.matrices(pending_sigma);
    r.pod_vector(count);
    if (has.size() != committed_.size() || pending.size() != committed_.size() ||
        pending_sigma.size() != committed_.size() || count.size() != committed_.size())
      r.fail("holds an elastic-skip record of another number of Gauss points");
    has_pending_ = std::move(has);
    pending_ = std::move(pending);
    pending_sigma_ = std::move(pending_sigma);
    skipped_commits_ = std::move(count);
    // The responses are functions of the committed VEs: rebuilt, same bits.
    const auto points = static_cast<std::int64_t>(committed_.size());
#pragma omp parallel for schedule(dynamic, 1)
    for (std::int64_t p = 0; p < points; ++p) rebuild_elastic(static_cast<std::size_t>(p));
  }
  attempt_.forget();
  if (dist_) dist_->push(committed_);
  paths_.forget();  // the loaded VEs' paths are recorded with the run that made them
  stats_.clear();
  total_ = total;
}

}  // namespace femxdem
