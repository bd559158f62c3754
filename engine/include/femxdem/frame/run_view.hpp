#pragma once
// What the explorer shows of a macro (FEM×DEM) biaxial run, taken between two
// steps as plain data (RunSnapshot), and the views built from it. One code
// path for the desktop GUI and for `femxdem run --frames`: both record the run
// with a RunRecorder, fill a RunSnapshot and turn it into frame data with the
// run_* functions below, so a view at a given size and state is the same.
//
// Gauss points: global index p = 4·e + g (e the 0-based element, g = 0 … 3,
// mesh.hpp); files and labels use element e + 1 and gp g + 1 (gauss.csv).
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "femxdem/dem/state.hpp"
#include "femxdem/fem/biaxial.hpp"
#include "femxdem/frame/frame_set.hpp"
#include "femxdem/frame/macro.hpp"
#include "femxdem/frame/plot.hpp"
#include "femxdem/frame/ve.hpp"

namespace femxdem::frame {

struct PlotData {
  std::string title, xlabel, ylabel;
  std::vector<PlotSeries> series;
};

// Per-Gauss-point scalars kept at every committed step (the point's history).
// Columns a material does not provide are NaN.
enum PointColumn : int {
  kColS11,  // Cauchy stress, tension positive [Pa]
  kColS22,
  kColS12,
  kColEpsInvariant,  // √(⅔ e:e) of the total strain
  kColVoidRatio,
  kColContacts,     // force-carrying contacts
  kColStrongBonds,  // intact strong bonds
  kColWeakBonds,    // intact weak bonds
  kColUnbonded,     // touching pairs without an intact bond
  kColBrokenInter,  // broken bonds, inter-granular
  kColBrokenIntra,  // broken bonds, intra-granular
  kColFragments,
  kColReleased,
  kPointColumns
};

// How the solver reached one committed step: every Newton attempt since the
// step before (cut, switched to the AEO, or committed), each iteration's
// norms. Filled when the recorder is attached to the run (RunRecorder::attach).
struct SolverAttempt {
  double fraction = 1;  // of the nominal load step
  std::string outcome;  // converged, flagged, cut, to_aeo, to_elastic, failed
  // Why an attempt that did not converge ended (fem::failure_kind_name:
  // diverging, max_iterations, ...), as the Newton log's reason column; empty
  // when it converged, and in journals of layout 1 (written before 114122b).
  std::string reason;
  std::vector<double> force_ratio, disp_ratio;  // FNORM/RNORM, UNORM/DNORM per iteration
  std::vector<std::string> op;                  // per iteration: cto, aeo, elastic, restart
};
struct StepSolver {
  std::vector<SolverAttempt> attempts;
  int substeps = 0;            // committed sub-steps (history rows) of this step
  int iterations = 0;          // Newton iterations of those sub-steps
  int cuts = 0;                // load-step halvings in effect at the last sub-step
  bool converged = true;       // every sub-step converged (false: one was accepted unconverged)
  std::string op;              // operator of the last sub-step
  double wall_s = 0;           // wall time of the step, failed attempts included [s]
  std::int64_t ve_calls = -1;  // VE increments computed in the step (−1: no VEs)
  // The largest restart_force_ratio of its sub-steps (newton.restart_check:
  // the path error of the committed increment); NaN when not measured.
  double restart_force_ratio = std::numeric_limits<double>::quiet_NaN();
};

// One committed step as the views show it: every Gauss point's scalars and
// what the macro view draws, so the timeline can show any step of the run so
// far; shared and never modified once made. About (13 + 2 + fields) doubles
// per Gauss point and 2 per node: 37 KB a step for cgm2's 200 points.
struct StepRecord {
  int step = 0;                // committed steps (fem.step: a cut load step counts its sub-steps)
  double eps11 = 0;            // axial strain [%], compression positive
  std::vector<double> values;  // [gauss points × kPointColumns]
  std::vector<Vec2> nodes;     // current positions [m]
  std::vector<Vec2> gauss_points;  // current positions [m]
  std::vector<MacroField> fields;  // as RunSnapshot::fields at this step
  std::size_t history_rows = 0;    // rows of BiaxialRun::history up to this step (sub-steps too)
  StepSolver solver;               // how it was reached (empty at step 0)
  double at(std::int32_t gp, PointColumn c) const {
    return values[static_cast<std::size_t>(gp) * kPointColumns + static_cast<std::size_t>(c)];
  }
};

// A contact-normal histogram (dem/measures.hpp): 36 bins of 10° from the x axis.
using ContactRose = std::array<double, 36>;

// Committed VEs by Gauss point: a VE only for the watched points (RunRecorder::watch),
// null for the others. Each VE is shared and never modified once copied.
using VeSet = std::vector<std::shared_ptr<const dem::VeState>>;

// The VE of a point at a past step that did not keep it (the point was not
// watched then), rebuilt on demand by whoever made the snapshot (the
// explorer replays the point, run/ve_replay.hpp). Shared, never modified.
struct ReplayedVe {
  int step = 0;  // the load step: its history entry (RunSnapshot::history index)
  std::int32_t gp = -1;
  std::shared_ptr<const dem::VeState> ve;
};
// How far the replay being computed is, or why the last one failed.
struct ReplayProgress {
  std::int32_t gp = -1;     // the point replayed; −1: none running, none failed
  int step = 0;             // to this committed nominal step
  int done = 0, total = 0;  // VE sub-steps replayed, of (0 until the first is)
  std::string error;        // non-empty: the replay of (gp, step) failed, why
};

// A consistent copy of everything the views show, taken between two steps.
// Copying is cheap: the VEs and the history are shared immutable blocks.
struct RunSnapshot {
  std::uint64_t version = 0;  // bumped on each publish (explorer)
  std::uint64_t source = 0;   // which run made it (the explorer: File → Open changes it)
  std::string scene;          // scene name
  std::string message;    // state of the source ("preparing the VE", a failed step), empty if fine
  std::int64_t step = 0;  // committed steps (fem.step: a cut step counts its sub-steps)
  std::int64_t steps_total = 0;  // nominal steps to the target
  double eps11 = 0;              // axial strain [%]
  double sigma3 = 0;             // confining pressure [Pa]
  bool finished = false;
  // Computed here, live (the explorer can continue it from a past step);
  // false for a run read from its folder.
  bool live = false;
  // Macro mesh.
  std::vector<Vec2> nodes;               // [nn] current positions [m]
  std::vector<Q8Connectivity> elements;  // [ne]
  std::vector<Vec2> gauss_points;        // [ne·4] current positions [m]
  std::vector<MacroField>
      fields;  // per Gauss point, eps_invariant first; strains in %, stresses in kPa
  std::vector<std::string>
      field_keys;  // [fields] "eps_invariant", "void_ratio", "broken_fraction", "s22", "s11", "s12"
  std::vector<Arrow> arrows;           // σ3 on the sides, platen on top
  PlotData global;                     // q/σ3 and εv against ε11
  double tol_force = 0, tol_disp = 0;  // the Newton tolerances (macro.newton)
  // The run's Newton settings (the explorer's "continue from this step"
  // starts from them); a run read from a folder has only the tolerances above.
  fem::NewtonSettings newton;
  // Curves of earlier branches of this run, drawn dashed on the global plot
  // under the live one (the explorer's "continue from this step" leaves the
  // run it branched from there). Not per step: the same at every step shown.
  std::vector<PlotSeries> overlays;
  // The selected Gauss point (as the source knows it) and the watched points' VEs.
  std::int32_t selected_gp = -1;
  std::shared_ptr<const VeSet> ve;          // [gauss points] null without DEM
  std::vector<std::int64_t> ve_start_step;  // [gauss points] DEM step when loading began
  // [gauss points] contact normals at the recorder's first step (step 0 unless it
  // started from a checkpoint), of every point: the polar plot's "initial". Null without DEM.
  std::shared_ptr<const std::vector<ContactRose>> normals_initial;
  std::vector<std::shared_ptr<const StepRecord>> history;  // step 0 first
  // [history] the watched points' VEs kept at each step (null: none kept,
  // RunRecorder::set_ve_history_budget); ve is the last one's.
  std::vector<std::shared_ptr<const VeSet>> ve_history;
  // VEs replayed at past steps (a few; snapshot_at_step shows the step's
  // where ve_history has none), and the replay in progress.
  std::vector<ReplayedVe> replayed;
  ReplayProgress replay;
  // Replays run side by side (a run folder's selected and compared points),
  // each point's progress or error; `replay` is then unused.
  std::vector<ReplayProgress> replays;
  // The history entry shown (snapshot_at_step); −1: the last, the run's live state.
  int shown = -1;
  // Cost of the last step.
  double step_ms = 0;
  int iterations = 0;

  std::size_t gauss_count() const { return gauss_points.size(); }
  // The material has VEs (a DEM material), whether or not a point is watched.
  bool has_ves() const { return ve != nullptr; }
  // Gauss point gp's VE is in the snapshot (the point is watched).
  // Index into history of the step shown.
  int shown_index() const { return shown >= 0 ? shown : static_cast<int>(history.size()) - 1; }
  bool has_ve(std::int32_t gp) const {
    return ve && gp >= 0 && static_cast<std::size_t>(gp) < ve->size() &&
           (*ve)[static_cast<std::size_t>(gp)] != nullptr;
  }
  // Requires has_ve(gp).
  const dem::VeState& ve_of(std::int32_t gp) const { return *(*ve)[static_cast<std::size_t>(gp)]; }
};

// Records a run step by step: the scalar history of every Gauss point, and
// full copies of the committed VEs of the watched points only (a cgm2 VE of
// 400 discs with its contacts is 130 KB at step 0; copying all 200 at every
// step is for views that draw one or a few, docs/speed-accuracy.md). Call
// record() after biaxial_start and after each biaxial_advance (a call on an
// already recorded step does nothing).
class RunRecorder {
 public:
  void record(const fem::BiaxialRun& run, const fem::Material& material);
  // Collects every Newton attempt of `run` from now on for the steps'
  // StepSolver (installs BiaxialRun::on_attempt, calling any observer that
  // was there first). The recorder must outlive the run's stepping and not move.
  void attach(fem::BiaxialRun& run);
  // The run goes on with another material object holding the same state (a
  // run reopened from a checkpoint): the next step's VE calls are counted
  // from this one's counter.
  void rebase_ve_calls(const fem::Material& material);
  // What the recorder takes from step 0 as reference for later steps: each
  // point's intact bonds (broken fractions), DEM step (broken-bond marks)
  // and contact-normal rose (the polar plot's "initial"). A recorder of a
  // run resumed from a checkpoint is seeded with those of the run's own step
  // 0 (from its steps.bin) before its first record(), so that its fields are
  // those of the uninterrupted run; unseeded, they are its first step's.
  struct StepZero {
    std::vector<double> bonds;
    std::vector<std::int64_t> ve_step;
    std::shared_ptr<const std::vector<ContactRose>> normals;
  };
  StepZero step_zero() const { return {bonds0_, ve_step0_, normals0_}; }
  void seed_step_zero(StepZero z);
  // Watches these points from the next record() on (e.g. before the first).
  // Points out of the mesh are an InputError at that record().
  void watch(const std::vector<std::int32_t>& gps);
  // Watches gp now: between steps (after record() of the run's current step)
  // its committed VE is copied at once, so a snapshot filled next shows it;
  // otherwise from the next record(). The other VEs are shared, not copied
  // again. gp < 0: nothing; gp beyond the mesh: InputError.
  void watch(std::int32_t gp, const fem::BiaxialRun& run, const fem::Material& material);
  // Stops copying gp's VE from the next record() on (the VE of the current
  // step stays in the snapshots filled until then).
  void unwatch(std::int32_t gp);
  bool watched(std::int32_t gp) const;
  // Everything of the snapshot but version, message, selected_gp, step_ms and
  // iterations. record() must have been called at least once.
  void fill(const fem::BiaxialRun& run, RunSnapshot& out) const;
  std::size_t steps_recorded() const { return history_.size(); }
  // The watched VEs of past steps are kept for the timeline up to this many
  // bytes (default 512 MiB; a cgm2 VE of 400 discs is 130 KB); beyond it the
  // oldest steps' VEs are dropped (the last step's always stays).
  void set_ve_history_budget(std::uint64_t bytes) { ve_budget_ = bytes; }
  std::uint64_t ve_history_bytes() const { return ve_bytes_; }

 private:
  std::vector<std::shared_ptr<const StepRecord>> history_;
  std::vector<fem::GaussRecord> last_;  // Gauss records of the last recorded step
  std::vector<double> bonds0_;          // [gp] bonds at step 0 (strong + weak intact)
  std::vector<std::int64_t> ve_step0_;  // [gp] DEM step at step 0
  std::shared_ptr<const std::vector<ContactRose>> normals0_;  // [gp] at step 0
  std::vector<std::int32_t> watched_;                         // sorted, unique
  std::shared_ptr<const VeSet> ve_;                           // of the last recorded step
  std::vector<std::shared_ptr<const VeSet>> ve_history_;      // [history_], null once dropped
  std::vector<std::uint64_t> ve_history_size_;                // [history_] bytes of each
  std::uint64_t ve_budget_ = 512ull << 20, ve_bytes_ = 0;
  std::size_t ve_dropped_ = 0;           // ve_history_[0, this) dropped
  void keep_ve_history();                // ve_ as the last step's, in budget
  std::vector<std::string> field_keys_;  // of the records' fields
  std::vector<SolverAttempt> attempts_;  // since the last record (attach)
  std::int64_t ve_calls_ = -1;           // at the last record
  std::vector<std::string> scalar_names_;
  int recorded_step_ = -1;
};

// The global response plot of a run's history rows (sub-steps included):
// q/σ3 and εv [%] against ε11 [%], the last row current, rows accepted
// unconverged marked (series "unconverged").
PlotData global_response(const std::vector<fem::MacroRecord>& rows);

// The q/σ3 curve of a run's history rows as an overlay (RunSnapshot::overlays):
// dashed, in the k-th of a few colours, none of them the live curve's.
PlotSeries global_overlay(const std::vector<fem::MacroRecord>& rows, std::string label, int k);

// Sets what the macro view shows of one step (step, ε11, mesh, points,
// fields, loading arrows) from its record.
void show_step_record(RunSnapshot& s, const StepRecord& r);

// The snapshot as it was at history entry k (0 = step 0), for the timeline:
// the mesh, fields and watched VEs of that step (and those of s.replayed at
// that step, for points it kept none of), the plots with that step
// marked (and the curves computed since). What is not per step (scene,
// message, steps_total, finished, the solver's last step) stays the live one.
// k out of range: the live state.
RunSnapshot snapshot_at_step(const RunSnapshot& s, int k);

// The snapshot as it was when history entry k was the live step: that of
// snapshot_at_step with the history and the curves ending at k (what
// `femxdem run --frames` drew at that step; `femxdem render DIR --step`
// draws a run folder's steps with it). k out of range: s.
RunSnapshot snapshot_live_at(const RunSnapshot& s, int k);

// The contact-normal histogram of a VE as a rose (contact_normal_histogram).
ContactRose contact_rose(const dem::VeState& ve);

// Every key a run's macro fields can have (step_fields), in the order they
// are listed; a run has a subset (DEM columns, the second gradient, the
// localisation indicator).
const std::vector<std::string>& macro_field_keys();

// Index of the field with this key in s.field_keys, −1 if none.
int run_field_index(const RunSnapshot& s, const std::string& key);

// The "band onset" of the localisation indicator (macro.output.bifurcation):
// the first history index at which the field acoustic_det is ≤ 0 at any
// point; −1 if it never is or the run has no such field.
int band_onset_index(const RunSnapshot& s);

// Label of a Gauss point as in gauss.csv: "element 3, gp 1".
std::string gauss_point_label(std::int32_t gp);

// The views. `field` indexes snapshot.fields (out of range: the first field);
// `selected` is the highlighted Gauss point (−1 none).
MacroInput run_macro_input(const RunSnapshot& s, int field, std::int32_t selected);
// VE view of Gauss point `gp`; requires s.has_ve(gp) (else InputError).
VeFrame run_ve_frame(const RunSnapshot& s, std::int32_t gp);
// q/σ3 and εv against ε11 with the current step marked.
PlotFrame run_global_plot(const RunSnapshot& s);
// The Newton iterations of the step shown (every attempt in order, a gap
// between attempts): FNORM/RNORM and UNORM/DNORM on a log axis with the two
// tolerances as dashed lines. Empty series at step 0 or without attach().
PlotFrame run_solver_plot(const RunSnapshot& s);
// One line on the step shown: sub-steps, iterations, operator, cuts,
// converged or flagged, wall time, VE calls.
std::string run_solver_summary(const RunSnapshot& s);

// History of Gauss point `gp`: stress/σ3; void ratio; contact counts (the last
// two only when the material provides them). Empty if gp is out of range.
std::vector<PlotFrame> run_point_plots(const RunSnapshot& s, std::int32_t gp);
// The same with a second point's histories overlaid, dashed in the same
// colours, labels tagged "E:G" (the paper's Figs. 7 and 17: one point in the
// band, one outside). other < 0 or == gp: run_point_plots(s, gp).
std::vector<PlotFrame> run_point_plots(const RunSnapshot& s, std::int32_t gp, std::int32_t other);

// Everything one headless frame shows: the macro view (the first of `gps`
// highlighted), the VE of each of `gps` that has one, the global plot and the
// history plots of the first of `gps`, the plots stacked two per column.
struct RunViews {
  bool macro = true, ve = true, plots = true;
  FieldScale field_scale{};  // the macro field's colour scale (default: the data's range)
};
FrameSet run_frame_set(const RunSnapshot& s, int field, const std::vector<std::int32_t>& gps,
                       const RunViews& views = {});

}  // namespace femxdem::frame
