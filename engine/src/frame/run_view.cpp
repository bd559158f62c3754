#include "femxdem/frame/run_view.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "femxdem/analysis/fragments.hpp"
#include "femxdem/dem/measures.hpp"
#include "femxdem/dem/ve_source.hpp"
#include "femxdem/error.hpp"
#include "femxdem/fem/non_coaxiality.hpp"
#include "femxdem/fem/second_gradient.hpp"
#include "femxdem/fem/strain_measures.hpp"
#include "femxdem/fem/tangent.hpp"

namespace femxdem::frame {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Material scalar name → point column (DemMaterial::scalar_names()).
struct ScalarColumn {
  const char* name;
  PointColumn column;
};
constexpr ScalarColumn kScalarColumns[] = {
    {"void_ratio", kColVoidRatio},     {"contacts", kColContacts},
    {"strong_bonds", kColStrongBonds}, {"weak_bonds", kColWeakBonds},
    {"unbonded", kColUnbonded},        {"broken_inter", kColBrokenInter},
    {"broken_intra", kColBrokenIntra}, {"fragments", kColFragments},
    {"released", kColReleased}};

std::vector<double> point_values(const std::vector<fem::GaussRecord>& g,
                                 const std::vector<std::string>& names) {
  std::vector<int> col_of(names.size(), -1);
  for (std::size_t k = 0; k < names.size(); ++k)
    for (const auto& sc : kScalarColumns)
      if (names[k] == sc.name) col_of[k] = sc.column;
  std::vector<double> v(g.size() * kPointColumns, kNaN);
  for (std::size_t p = 0; p < g.size(); ++p) {
    double* row = &v[p * kPointColumns];
    row[kColS11] = g[p].s11;
    row[kColS22] = g[p].s22;
    row[kColS12] = g[p].s12;
    row[kColEpsInvariant] = g[p].eps_invariant;
    for (std::size_t k = 0; k < names.size() && k < g[p].scalars.size(); ++k)
      if (col_of[k] >= 0) row[col_of[k]] = g[p].scalars[k];
  }
  return v;
}

bool has_column(const StepRecord& r, PointColumn c) {
  return !r.values.empty() && std::isfinite(r.values[static_cast<std::size_t>(c)]);
}

// The macro view's fields at the Gauss points of one step, the strain
// invariant first (keys: RunSnapshot::field_keys).
void step_fields(const StepRecord& now, const StepRecord* before,
                 const std::vector<fem::GaussRecord>& last, const std::vector<double>& bonds0,
                 const fem::BiaxialRun& run, std::vector<MacroField>& fields,
                 std::vector<std::string>& keys) {
  const std::size_t np = last.size();
  fields.clear();
  keys.clear();
  auto add = [&](const char* key, const char* label, ColorMap map, auto value) {
    MacroField f;
    f.name = label;
    f.location = FieldLocation::Gauss;
    f.map = map;
    f.values.resize(np);
    for (std::size_t p = 0; p < np; ++p) f.values[p] = value(static_cast<std::int32_t>(p));
    fields.push_back(std::move(f));
    keys.push_back(key);
  };
  add("eps_invariant", "strain invariant [%]", ColorMap::Viridis,
      [&](std::int32_t p) { return 100 * now.at(p, kColEpsInvariant); });
  if (has_column(now, kColVoidRatio))
    add("void_ratio", "void ratio", ColorMap::Viridis,
        [&](std::int32_t p) { return now.at(p, kColVoidRatio); });
  if (has_column(now, kColBrokenInter) && has_column(now, kColBrokenIntra))
    add("broken_fraction", "broken bonds / initial", ColorMap::Viridis, [&](std::int32_t p) {
      const double b0 = bonds0[static_cast<std::size_t>(p)];
      return b0 > 0 ? (now.at(p, kColBrokenInter) + now.at(p, kColBrokenIntra)) / b0 : 0.0;
    });
  add("s22", "s22 [kPa]", ColorMap::Viridis,
      [&](std::int32_t p) { return 1e-3 * now.at(p, kColS22); });
  add("s11", "s11 [kPa]", ColorMap::Viridis,
      [&](std::int32_t p) { return 1e-3 * now.at(p, kColS11); });
  add("s12", "s12 [kPa]", ColorMap::CoolWarm,
      [&](std::int32_t p) { return 1e-3 * now.at(p, kColS12); });
  // β of eqs. 17–19 (as gauss.csv's beta_deg): stress against the last strain increment.
  add("beta_deg", "non-coaxiality beta [deg]", ColorMap::CoolWarm, [&](std::int32_t p) {
    const fem::GaussRecord& g = last[static_cast<std::size_t>(p)];
    Mat2 sig, de;
    sig << g.s11, g.s12, g.s12, g.s22;
    de << g.de11, g.de12, g.de12, g.de22;
    return non_coaxiality_deg(sig, de);
  });
  // Where the band is active now: the last step's strain increment, much
  // sharper than the total strain once the band has formed.
  add("deps_invariant", "strain increment invariant [%]", ColorMap::Viridis, [&](std::int32_t p) {
    const fem::GaussRecord& g = last[static_cast<std::size_t>(p)];
    Mat2 de;
    de << g.de11, g.de12, g.de12, g.de22;
    return 100 * fem::equivalent_deviatoric_strain(de);
  });
  if (has_column(now, kColBrokenInter) && has_column(now, kColBrokenIntra))
    add("broken_last_step", "bonds broken in the last step", ColorMap::Viridis,
        [&](std::int32_t p) {
          const auto broken = [p](const StepRecord& r) {
            return r.at(p, kColBrokenInter) + r.at(p, kColBrokenIntra);
          };
          return before ? broken(now) - broken(*before) : 0.0;
        });
  // Where the residual sits: the out-of-balance force at each node (free
  // DOFs; the fixed ones carry reactions) in % of RNORM, the norm of the
  // reactions: the root of the sum of squares is 100·FNORM/RNORM, the
  // number Newton compares with tol_force.
  MacroField oob;
  oob.name = "out-of-balance force [% of RNORM]";
  oob.location = FieldLocation::Node;
  oob.map = ColorMap::Viridis;
  const auto nn = run.fem.x.size();
  oob.values.assign(nn, 0.0);
  const Eigen::VectorXd& res = run.fem.residual;
  if (res.size() == static_cast<Eigen::Index>(2 * nn)) {
    double r2 = 0;
    for (Eigen::Index d = 0; d < res.size(); ++d)
      if (run.dofs.free_index[static_cast<std::size_t>(d)] < 0) r2 += res(d) * res(d);
    const double rnorm = std::sqrt(r2);
    for (std::size_t n = 0; n < nn && rnorm > 0; ++n) {
      double f2 = 0;
      for (std::size_t d = 2 * n; d < 2 * n + 2; ++d)
        if (run.dofs.free_index[d] >= 0)
          f2 += res(static_cast<Eigen::Index>(d)) * res(static_cast<Eigen::Index>(d));
      oob.values[n] = 100 * std::sqrt(f2) / rnorm;
    }
  }
  fields.push_back(std::move(oob));
  keys.push_back("out_of_balance");
  // macro.regularisation "second_gradient" (docs/second-gradient.md): where
  // the second gradient works, and how far v is from ∇u inside an element.
  if (const auto& part = run.problem.second_gradient) {
    const fem::SgPointFields sg = fem::second_gradient_point_fields(
        run.problem.mesh, part->layout, part->modulus, run.fem.u, run.fem.sg);
    add("double_stress", "double stress D|grad v| [N/m]", ColorMap::Viridis,
        [&](std::int32_t p) { return sg.double_stress[static_cast<std::size_t>(p)]; });
    add("gradient_gap", "|v - grad u| [%] (0 in element means)", ColorMap::Viridis,
        [&](std::int32_t p) { return 100 * sg.gradient_gap[static_cast<std::size_t>(p)]; });
  }
  // macro.output.bifurcation (fem/bifurcation.hpp): the localisation
  // indicator, NaN at a step it was not computed for (output_every > 1).
  if (run.bifurcation) {
    const fem::BiaxialOutputLog& log = run.output;
    const bool here = log.acoustic_step == run.fem.step && log.acoustic_det.size() == np;
    add("acoustic_det", "acoustic det / initial (<= 0: band predicted)", ColorMap::CoolWarm,
        [&](std::int32_t p) {
          return here ? log.acoustic_det[static_cast<std::size_t>(p)] : kNaN;
        });
    add("critical_angle_deg", "predicted band angle [deg]", ColorMap::Viridis, [&](std::int32_t p) {
      return here ? log.critical_angle_deg[static_cast<std::size_t>(p)] : kNaN;
    });
  }
}

}  // namespace

const std::vector<std::string>& macro_field_keys() {
  static const std::vector<std::string> keys = {"eps_invariant",
                                                "void_ratio",
                                                "broken_fraction",
                                                "s22",
                                                "s11",
                                                "s12",
                                                "beta_deg",
                                                "deps_invariant",
                                                "broken_last_step",
                                                "out_of_balance",
                                                "double_stress",
                                                "gradient_gap",
                                                "acoustic_det",
                                                "critical_angle_deg"};
  return keys;
}

namespace {

// Bytes of a VE's arrays (what a kept copy costs).
std::uint64_t ve_bytes(const dem::VeState& ve) {
  std::uint64_t n = sizeof(dem::VeState);
  dem::for_each_leaf(
      [&n](const dem::FieldName&, const auto& leaf) {
        if constexpr (dem::is_array_field_v<std::remove_cvref_t<decltype(leaf)>>)
          n += leaf.size() * sizeof(leaf[0]);
      },
      ve);
  return n;
}

}  // namespace

void RunRecorder::record(const fem::BiaxialRun& run, const fem::Material& material) {
  if (run.fem.step == recorded_step_) return;
  const std::size_t np = static_cast<std::size_t>(run.problem.mesh.gauss_count());
  if (!watched_.empty() && static_cast<std::size_t>(watched_.back()) >= np)
    throw InputError("RunRecorder: watched Gauss point " + std::to_string(watched_.back()) +
                     " beyond the mesh's " + std::to_string(np));
  recorded_step_ = run.fem.step;
  scalar_names_ = material.scalar_names();
  last_ = fem::biaxial_gauss_records(run, material);
  auto rec = std::make_shared<StepRecord>();
  rec->step = run.fem.step;
  rec->eps11 = run.history.empty() ? 0.0 : 100 * run.history.back().eps11;
  rec->values = point_values(last_, scalar_names_);
  if (bonds0_.empty()) {  // step 0: references for broken fractions and broken-bond marks
    bonds0_.assign(np, kNaN);
    for (std::size_t p = 0; p < np; ++p)
      bonds0_[p] = rec->at(static_cast<std::int32_t>(p), kColStrongBonds) +
                   rec->at(static_cast<std::int32_t>(p), kColWeakBonds);
  }
  rec->nodes = run.fem.x;
  rec->gauss_points.resize(last_.size());
  for (std::size_t p = 0; p < last_.size(); ++p)
    rec->gauss_points[p] = Vec2(last_[p].x, last_[p].y);
  step_fields(*rec, history_.empty() ? nullptr : history_.back().get(), last_, bonds0_, run,
              rec->fields, field_keys_);
  rec->history_rows = run.history.size();
  if (!history_.empty()) {  // how the solver got here: the rows and attempts since the last record
    StepSolver& sv = rec->solver;
    for (std::size_t k = history_.back()->history_rows; k < run.history.size(); ++k) {
      const fem::MacroRecord& h = run.history[k];
      ++sv.substeps;
      sv.iterations += h.newton_iterations;
      sv.wall_s += h.wall_s;
      sv.converged = sv.converged && h.converged;
      sv.cuts = h.cuts;
      sv.op = h.op;
      if (!std::isnan(h.restart_force_ratio) && !(h.restart_force_ratio <= sv.restart_force_ratio))
        sv.restart_force_ratio = h.restart_force_ratio;
    }
  }
  rec->solver.attempts = std::move(attempts_);
  attempts_.clear();
  const dem::VeSource* ves = material.ve_source();
  const std::int64_t calls = ves ? ves->ve_calls() : -1;
  if (ves && ve_calls_ >= 0) rec->solver.ve_calls = calls - ve_calls_;
  ve_calls_ = calls;
  if (const dem::VeSource* dem = material.ve_source()) {
    if (ve_step0_.empty()) {  // scalars of every point: any point clicked later needs them
      std::vector<int> all(np);
      for (std::size_t p = 0; p < np; ++p) all[p] = static_cast<int>(p);
      dem->prefetch(all);  // VEs computed in other processes: brought here in one exchange
      ve_step0_.resize(np);
      auto roses = std::make_shared<std::vector<ContactRose>>(np);
      for (std::size_t p = 0; p < np; ++p) {
        const dem::VeState& v = dem->committed(static_cast<int>(p));
        ve_step0_[p] = v.step;
        (*roses)[p] = contact_rose(v);
      }
      normals0_ = std::move(roses);
    }
    // A new set each step: a published snapshot keeps the VEs it was filled with.
    auto ve = std::make_shared<VeSet>(np);
    dem->prefetch(watched_);
    for (std::int32_t p : watched_)
      (*ve)[static_cast<std::size_t>(p)] = std::make_shared<const dem::VeState>(dem->committed(p));
    ve_ = std::move(ve);
  } else {
    ve_.reset();
  }
  history_.push_back(std::move(rec));
  ve_history_.push_back(nullptr);
  ve_history_size_.push_back(0);
  keep_ve_history();
}

void RunRecorder::seed_step_zero(StepZero z) {
  bonds0_ = std::move(z.bonds);
  ve_step0_ = std::move(z.ve_step);
  normals0_ = std::move(z.normals);
}

void RunRecorder::rebase_ve_calls(const fem::Material& material) {
  const dem::VeSource* ves = material.ve_source();
  ve_calls_ = ves ? ves->ve_calls() : -1;
}

void RunRecorder::attach(fem::BiaxialRun& run) {
  fem::AttemptCallback before = std::move(run.on_attempt);
  run.on_attempt = [this, before](const fem::StepReport& rep, double fraction,
                                  fem::AttemptOutcome o) {
    if (before) before(rep, fraction, o);
    SolverAttempt a;
    a.fraction = fraction;
    a.outcome = fem::attempt_outcome_name(o, rep.converged);
    if (!rep.converged) a.reason = fem::failure_kind_name(rep.failure_kind);
    for (const fem::IterationNorms& it : rep.history) {
      a.force_ratio.push_back(it.force_ratio);
      a.disp_ratio.push_back(it.disp_ratio);
      a.op.push_back(it.restart     ? "restart"
                     : it.refreshed ? "cto_refresh"
                                    : fem::operator_name(it.op));
    }
    attempts_.push_back(std::move(a));
  };
}

void RunRecorder::keep_ve_history() {
  ve_bytes_ -= ve_history_size_.back();
  std::uint64_t n = 0;
  if (ve_)
    for (const auto& v : *ve_)
      if (v) n += ve_bytes(*v);
  ve_history_.back() = n > 0 ? ve_ : nullptr;
  ve_history_size_.back() = n;
  ve_bytes_ += n;
  // Oldest first, never the last step's (the live view's).
  while (ve_bytes_ > ve_budget_ && ve_dropped_ + 1 < ve_history_.size()) {
    ve_bytes_ -= ve_history_size_[ve_dropped_];
    ve_history_size_[ve_dropped_] = 0;
    ve_history_[ve_dropped_++].reset();
  }
}

void RunRecorder::watch(const std::vector<std::int32_t>& gps) {
  for (std::int32_t gp : gps)
    if (gp >= 0) watched_.push_back(gp);
  std::sort(watched_.begin(), watched_.end());
  watched_.erase(std::unique(watched_.begin(), watched_.end()), watched_.end());
}

void RunRecorder::watch(std::int32_t gp, const fem::BiaxialRun& run,
                        const fem::Material& material) {
  if (gp < 0 || watched(gp)) return;
  const int np = run.problem.mesh.gauss_count();
  if (gp >= np)
    throw InputError("RunRecorder::watch: Gauss point " + std::to_string(gp) +
                     " beyond the mesh's " + std::to_string(np));
  watched_.insert(std::upper_bound(watched_.begin(), watched_.end(), gp), gp);
  const dem::VeSource* dem = material.ve_source();
  // Mid-step (the run is ahead of the last record) the VE would not match the
  // rest of the snapshot: the next record() copies it instead.
  if (!dem || !ve_ || run.fem.step != recorded_step_) return;
  auto ve = std::make_shared<VeSet>(*ve_);  // the other points' VEs shared, not copied
  (*ve)[static_cast<std::size_t>(gp)] = std::make_shared<const dem::VeState>(dem->committed(gp));
  ve_ = std::move(ve);
  keep_ve_history();
}

void RunRecorder::unwatch(std::int32_t gp) {
  const auto it = std::lower_bound(watched_.begin(), watched_.end(), gp);
  if (it != watched_.end() && *it == gp) watched_.erase(it);
}

bool RunRecorder::watched(std::int32_t gp) const {
  return std::binary_search(watched_.begin(), watched_.end(), gp);
}

void RunRecorder::fill(const fem::BiaxialRun& run, RunSnapshot& out) const {
  if (history_.empty()) throw InputError("RunRecorder::fill: nothing recorded yet");
  const fem::Mesh& mesh = run.problem.mesh;
  show_step_record(out, *history_.back());  // step, ε11, mesh, points, fields, arrows
  out.steps_total = run.nominal_steps_total;
  out.sigma3 = run.config.sigma3;
  out.tol_force = run.config.newton.tol_force;
  out.tol_disp = run.config.newton.tol_disp;
  out.newton = run.config.newton;
  out.finished = fem::biaxial_finished(run);
  out.elements.resize(mesh.elements.size());
  for (std::size_t e = 0; e < mesh.elements.size(); ++e)
    for (int k = 0; k < 8; ++k)
      out.elements[e][static_cast<std::size_t>(k)] = mesh.elements[e][static_cast<std::size_t>(k)];
  out.field_keys = field_keys_;

  // Global response from the run's history (sub-steps included).
  out.global = global_response(run.history);

  out.ve = ve_;
  out.ve_start_step = ve_step0_;
  out.normals_initial = normals0_;
  out.history = history_;
  out.ve_history = ve_history_;
  out.shown = -1;
}

PlotData global_response(const std::vector<fem::MacroRecord>& rows) {
  PlotData g{"global response", "e11 [%]", "", {}};
  PlotSeries q{"q/s3", {30, 80, 200, 255}, {}, {}, -1},
      ev{"ev [%]", {200, 120, 0, 255}, {}, {}, -1};
  for (const auto& r : rows) {
    q.x.push_back(100 * r.eps11);
    q.y.push_back(r.q_over_sigma3);
    ev.x.push_back(100 * r.eps11);
    ev.y.push_back(100 * r.eps_v);
  }
  q.current = ev.current = static_cast<int>(rows.size()) - 1;
  // Steps accepted without converging (newton.accept_unconverged, opt-in):
  // never a silent part of the curve.
  PlotSeries flagged{"unconverged", colors::unconverged, {}, {}, -1, false, 7};
  for (const auto& r : rows)
    if (!r.converged) {
      flagged.x.push_back(100 * r.eps11);
      flagged.y.push_back(r.q_over_sigma3);
    }
  g.series = {std::move(q), std::move(ev)};
  if (!flagged.x.empty()) g.series.push_back(std::move(flagged));
  return g;
}

PlotSeries global_overlay(const std::vector<fem::MacroRecord>& rows, std::string label, int k) {
  static constexpr std::array<Rgba, 4> kColours{
      {{120, 120, 120, 255}, {160, 60, 160, 255}, {40, 150, 120, 255}, {190, 90, 40, 255}}};
  PlotSeries q{
      std::move(label), kColours[static_cast<std::size_t>(k) % kColours.size()], {}, {}, -1};
  for (const auto& r : rows) {
    q.x.push_back(100 * r.eps11);
    q.y.push_back(r.q_over_sigma3);
  }
  q.dash_px = 6;
  q.width_px = 1.5f;
  return q;
}

void show_step_record(RunSnapshot& s, const StepRecord& r) {
  s.step = r.step;
  s.eps11 = r.eps11;
  s.nodes = r.nodes;
  s.gauss_points = r.gauss_points;
  s.fields = r.fields;
  s.arrows = biaxial_arrows(s.nodes, 5);
}

RunSnapshot snapshot_at_step(const RunSnapshot& s, int k) {
  RunSnapshot out = s;
  if (k < 0 || k + 1 >= static_cast<int>(s.history.size())) return out;
  const StepRecord& r = *s.history[static_cast<std::size_t>(k)];
  out.shown = k;
  show_step_record(out, r);
  out.ve = static_cast<std::size_t>(k) < s.ve_history.size()
               ? s.ve_history[static_cast<std::size_t>(k)]
               : nullptr;
  if (!out.ve && s.ve)
    out.ve = std::make_shared<const VeSet>(s.ve->size());  // a DEM run, none kept
  // Replayed VEs fill the step's gaps; the kept set is shared with the live
  // snapshot, so it is copied (pointers only) before it is changed.
  std::shared_ptr<VeSet> filled;
  for (const ReplayedVe& rv : s.replayed) {
    if (rv.step != k || !rv.ve || !out.ve || rv.gp < 0 ||
        static_cast<std::size_t>(rv.gp) >= out.ve->size() ||
        (*out.ve)[static_cast<std::size_t>(rv.gp)])
      continue;
    if (!filled) filled = std::make_shared<VeSet>(*out.ve);
    (*filled)[static_cast<std::size_t>(rv.gp)] = rv.ve;
  }
  if (filled) out.ve = std::move(filled);
  for (PlotSeries& se : out.global.series)
    if (se.current >= 0) se.current = static_cast<int>(r.history_rows) - 1;
  return out;
}

RunSnapshot snapshot_live_at(const RunSnapshot& s, int k) {
  if (k < 0 || k + 1 >= static_cast<int>(s.history.size())) return s;
  RunSnapshot out = snapshot_at_step(s, k);
  out.shown = -1;  // the live step of the run cut there
  out.finished = false;
  const std::size_t n = static_cast<std::size_t>(k) + 1;
  out.history.resize(n);
  if (out.ve_history.size() > n) out.ve_history.resize(n);
  std::erase_if(out.replayed, [&](const ReplayedVe& r) { return r.step > k; });
  // The curves end at the step, as they did then: the rows up to it (the
  // response curves), the markers (unconverged steps) at strains not past it.
  const std::size_t rows = s.history[static_cast<std::size_t>(k)]->history_rows;
  double last_x = -kInf;
  for (PlotSeries& se : out.global.series)
    if (se.current >= 0 && se.x.size() >= rows && rows > 0) {
      se.x.resize(rows), se.y.resize(rows);
      last_x = std::max(last_x, se.x.back());
    }
  for (PlotSeries& se : out.global.series) {
    if (se.current >= 0) continue;
    std::vector<double> x, y;
    for (std::size_t i = 0; i < se.x.size(); ++i)
      if (se.x[i] <= last_x) x.push_back(se.x[i]), y.push_back(se.y[i]);
    se.x = std::move(x), se.y = std::move(y);
  }
  return out;
}

ContactRose contact_rose(const dem::VeState& ve) {
  ContactRose rose{};
  const auto bins = dem::contact_normal_histogram(ve);
  std::copy(bins.begin(), bins.end(), rose.begin());
  return rose;
}

int run_field_index(const RunSnapshot& s, const std::string& key) {
  for (std::size_t k = 0; k < s.field_keys.size(); ++k)
    if (s.field_keys[k] == key) return static_cast<int>(k);
  return -1;
}

int band_onset_index(const RunSnapshot& s) {
  const int f = run_field_index(s, "acoustic_det");
  if (f < 0) return -1;
  for (std::size_t k = 0; k < s.history.size(); ++k) {
    const std::vector<MacroField>& fields = s.history[k]->fields;
    if (static_cast<std::size_t>(f) >= fields.size()) continue;
    for (double v : fields[static_cast<std::size_t>(f)].values)
      if (v <= 0) return static_cast<int>(k);  // NaN (not computed) compares false
  }
  return -1;
}

std::string gauss_point_label(std::int32_t gp) {
  return "element " + std::to_string(gp / 4 + 1) + ", gp " + std::to_string(gp % 4 + 1);
}

MacroInput run_macro_input(const RunSnapshot& s, int field, std::int32_t selected) {
  MacroInput in;
  in.nodes = s.nodes;
  in.elements = s.elements;
  in.gauss_points = s.gauss_points;
  if (!s.fields.empty()) {
    if (field < 0 || field >= static_cast<int>(s.fields.size())) field = 0;
    in.field = s.fields[static_cast<std::size_t>(field)];
  }
  in.arrows = s.arrows;
  in.selected_gp =
      selected >= 0 && static_cast<std::size_t>(selected) < s.gauss_count() ? selected : -1;
  char title[96];
  std::snprintf(title, sizeof title, "%s   e11 = %.2f %%", s.scene.c_str(), s.eps11);
  in.title = title;
  // The strain is what a narrow view keeps (the scene's name is in Controls).
  std::snprintf(title, sizeof title, "e11 = %.2f %%", s.eps11);
  in.title_short = title;
  return in;
}

VeFrame run_ve_frame(const RunSnapshot& s, std::int32_t gp) {
  if (!s.has_ve(gp)) throw InputError("no VE for Gauss point " + std::to_string(gp));
  const dem::VeState& ve = s.ve_of(gp);
  VeFrameOptions o;
  // Stable identities (analysis/fragments.hpp): a fragment keeps its colour as it splits.
  o.fragment = analysis::fragment_identity(ve);
  if (static_cast<std::size_t>(gp) < s.ve_start_step.size())
    o.broken_since_step = s.ve_start_step[static_cast<std::size_t>(gp)];
  o.title = "VE at " + gauss_point_label(gp);
  return build_ve_frame(ve, o);
}

PlotFrame run_global_plot(const RunSnapshot& s) {
  // Earlier branches first, so that the live curves are drawn over them.
  std::vector<PlotSeries> series = s.overlays;
  series.insert(series.end(), s.global.series.begin(), s.global.series.end());
  return make_plot(s.global.title, s.global.xlabel, s.global.ylabel, std::move(series));
}

PlotFrame run_solver_plot(const RunSnapshot& s) {
  PlotSeries f{"FNORM/RNORM", {30, 80, 200, 255}, {}, {}, -1, true, 5};
  PlotSeries u{"UNORM/DNORM", {200, 120, 0, 255}, {}, {}, -1, true, 5};
  const int k = s.shown_index();
  std::string title = "Newton iterations";
  if (k >= 0 && static_cast<std::size_t>(k) < s.history.size()) {
    const StepRecord& r = *s.history[static_cast<std::size_t>(k)];
    title += ", step " + std::to_string(r.step);
    int n = 0;
    for (const SolverAttempt& a : r.solver.attempts) {
      if (n > 0) {  // a gap: the next attempt starts again from the committed state
        f.x.push_back(kNaN), f.y.push_back(kNaN);
        u.x.push_back(kNaN), u.y.push_back(kNaN);
      }
      for (std::size_t i = 0; i < a.force_ratio.size(); ++i) {
        ++n;
        f.x.push_back(n), f.y.push_back(a.force_ratio[i]);
        u.x.push_back(n), u.y.push_back(a.disp_ratio[i]);
      }
    }
  }
  std::vector<PlotSeries> series{f, u};
  const double n_max = std::max(1.0, f.x.empty() ? 1.0 : static_cast<double>(f.x.size()));
  auto tolerance = [&](const char* label, Rgba color, double tol) {
    if (tol > 0)
      series.push_back(PlotSeries{label, color, {1, n_max}, {tol, tol}, -1, true, 0, {}, 1, 5});
  };
  tolerance("tol force", {30, 80, 200, 160}, s.tol_force);
  tolerance("tol disp", {200, 120, 0, 160}, s.tol_disp);
  return make_log_plot(title, "iteration", "", std::move(series), false, true);
}

std::string run_solver_summary(const RunSnapshot& s) {
  const int k = s.shown_index();
  if (k < 0 || static_cast<std::size_t>(k) >= s.history.size()) return "";
  const StepRecord& r = *s.history[static_cast<std::size_t>(k)];
  if (r.solver.substeps == 0) return "step " + std::to_string(r.step) + ": initial state";
  const StepSolver& v = r.solver;
  char buf[256];
  std::snprintf(buf, sizeof buf, "step %d: %d sub-step%s, %d iterations, %s, %d cut%s, %s, %.2f s",
                r.step, v.substeps, v.substeps == 1 ? "" : "s", v.iterations, v.op.c_str(), v.cuts,
                v.cuts == 1 ? "" : "s", v.converged ? "converged" : "FLAGGED (unconverged)",
                v.wall_s);
  std::string out = buf;
  if (v.ve_calls >= 0) out += ", " + std::to_string(v.ve_calls) + " VE calls";
  if (!std::isnan(v.restart_force_ratio)) {
    // newton.restart_check: the committed increment re-run from the committed VEs.
    std::snprintf(buf, sizeof buf, ", path error (re-run FNORM/RNORM) %.3g", v.restart_force_ratio);
    out += buf;
  }
  if (v.attempts.empty()) return out;
  out += ", " + std::to_string(v.attempts.size()) + " attempt(s)";
  // What each attempt did and why it ended, when one did not simply converge:
  // where a step was cut and whether it diverged or ran out of iterations.
  const bool plain = v.attempts.size() == 1 && v.attempts.front().outcome == "converged";
  if (plain) return out;
  out += ":";
  for (std::size_t i = 0; i < v.attempts.size(); ++i) {
    const SolverAttempt& a = v.attempts[i];
    out += i == 0 ? " " : " -> ";
    if (a.fraction < 1 && a.fraction > 0)
      out += "1/" + std::to_string(std::lround(1 / a.fraction)) + " ";
    out += a.outcome;
    if (!a.reason.empty()) out += " (" + a.reason + ")";
  }
  return out;
}

std::vector<PlotFrame> run_point_plots(const RunSnapshot& s, std::int32_t gp) {
  std::vector<PlotFrame> out;
  if (gp < 0 || static_cast<std::size_t>(gp) >= s.gauss_count() || s.history.empty()) return out;
  const int cur = s.shown_index();
  std::vector<double> x;
  for (const auto& r : s.history) x.push_back(r->eps11);
  auto series = [&](const char* label, Rgba color, auto value) {
    PlotSeries se{label, color, x, {}, cur};
    for (const auto& r : s.history) se.y.push_back(value(*r));
    return se;
  };
  const double s3 = s.sigma3 > 0 ? s.sigma3 : 1.0;
  const std::string where = gauss_point_label(gp);
  out.push_back(make_plot("stress at " + where, "e11 [%]", "stress / s3 (tension +)",
                          {series("s11", {30, 80, 200, 255},
                                  [&](const StepRecord& r) { return r.at(gp, kColS11) / s3; }),
                           series("s22", {200, 40, 40, 255},
                                  [&](const StepRecord& r) { return r.at(gp, kColS22) / s3; }),
                           series("s12", {20, 150, 60, 255},
                                  [&](const StepRecord& r) { return r.at(gp, kColS12) / s3; })}));
  const StepRecord& now = *s.history[static_cast<std::size_t>(cur)];
  if (has_column(now, kColVoidRatio))
    out.push_back(make_plot("void ratio at " + where, "e11 [%]", "",
                            {series("void ratio", {120, 60, 160, 255}, [&](const StepRecord& r) {
                              return r.at(gp, kColVoidRatio);
                            })}));
  if (has_column(now, kColContacts))
    out.push_back(make_plot("contacts at " + where, "e11 [%]", "count",
                            {series("contacts", colors::ink,
                                    [&](const StepRecord& r) { return r.at(gp, kColContacts); }),
                             series("strong", colors::strong_bond,
                                    [&](const StepRecord& r) { return r.at(gp, kColStrongBonds); }),
                             series("weak", colors::weak_bond,
                                    [&](const StepRecord& r) { return r.at(gp, kColWeakBonds); }),
                             series("broken", colors::broken_mark, [&](const StepRecord& r) {
                               return r.at(gp, kColBrokenInter) + r.at(gp, kColBrokenIntra);
                             })}));
  return out;
}

std::vector<PlotFrame> run_point_plots(const RunSnapshot& s, std::int32_t gp, std::int32_t other) {
  std::vector<PlotFrame> a = run_point_plots(s, gp);
  if (other < 0 || other == gp) return a;
  std::vector<PlotFrame> b = run_point_plots(s, other);
  const auto tag = [](std::int32_t p) {
    return " " + std::to_string(p / 4 + 1) + ":" + std::to_string(p % 4 + 1);
  };
  for (std::size_t k = 0; k < a.size() && k < b.size(); ++k) {
    std::vector<PlotSeries> series;
    for (PlotSeries se : a[k].series) {
      se.label += tag(gp);
      series.push_back(std::move(se));
    }
    for (PlotSeries se : b[k].series) {  // the compared point dashed, same colours
      se.label += tag(other);
      se.dash_px = 6;
      series.push_back(std::move(se));
    }
    const std::string title = a[k].title + " vs" + tag(other);
    a[k] = make_plot(title, a[k].xlabel, a[k].ylabel, std::move(series));
  }
  return a;
}

FrameSet run_frame_set(const RunSnapshot& s, int field, const std::vector<std::int32_t>& gps,
                       const RunViews& views) {
  FrameSet f;
  const std::int32_t first = gps.empty() ? -1 : gps.front();
  if (views.macro) {
    MacroInput in = run_macro_input(s, field, first);
    views.field_scale.apply(in.field);
    f.macro = build_macro_frame(in);
  }
  if (views.ve)
    for (std::int32_t gp : gps)
      if (s.has_ve(gp)) f.ve.push_back(run_ve_frame(s, gp));
  if (views.plots) {
    f.plots.push_back(run_global_plot(s));
    for (auto& p : run_point_plots(s, first)) f.plots.push_back(std::move(p));
    f.plot_rows = 2;
  }
  return f;
}

}  // namespace femxdem::frame
