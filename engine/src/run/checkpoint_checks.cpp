#include "run/checkpoint_checks.hpp"

#include <Eigen/Dense>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "femxdem/dem/state.hpp"
#include "femxdem/fem/biaxial.hpp"
#include "femxdem/run/checkpoint.hpp"

namespace femxdem {

namespace {

// A MacroRecord field as a checkpoint may hold it: reals finite, work counts
// non-negative; the rest is checked by name below.
bool plausible(double v) {
  return std::isfinite(v);
}
bool plausible(std::int64_t v) {
  return v >= 0;
}
bool plausible(int) {
  return true;
}
bool plausible(bool) {
  return true;
}
bool plausible(const std::string&) {
  return true;
}

template <class M>
bool finite(const std::vector<M>& v) {
  for (const M& m : v)
    if (!m.allFinite()) return false;
  return true;
}

bool finite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

bool flags(const std::vector<std::uint8_t>& v) {
  for (auto b : v)
    if (b > 1) return false;
  return true;
}

// Pairs (i, j) with 0 ≤ i < j < n, strictly increasing: the neighbour
// search and the bond merge walk them in that order.
bool sorted_pairs(const std::vector<std::int32_t>& i, const std::vector<std::int32_t>& j,
                  std::size_t n) {
  for (std::size_t k = 0; k < i.size(); ++k) {
    if (i[k] < 0 || i[k] >= j[k] || static_cast<std::size_t>(j[k]) >= n) return false;
    if (k > 0 && (i[k] < i[k - 1] || (i[k] == i[k - 1] && j[k] <= j[k - 1]))) return false;
  }
  return true;
}

bool cell(const Mat2& h) {
  return h.allFinite() && h.determinant() > 0;
}

// The checks every array of a VE group gets from its type, over the group's
// field list, so a field added to the list is checked too: doubles finite,
// bytes 0/1 (every std::uint8_t field is a flag; one that is not needs its
// own check). Integer fields are indices and counts with their own meaning:
// check_ve_state checks each by name.
template <class S>
bool finite_values(const S& s) {
  bool ok = true;
  dem::for_each_field(s, [&](const char*, const auto& v) {
    if constexpr (std::is_same_v<std::remove_cvref_t<decltype(v)>, std::vector<double>>)
      ok = ok && finite(v);
  });
  return ok;
}

template <class S>
bool flag_values(const S& s) {
  bool ok = true;
  dem::for_each_field(s, [&](const char*, const auto& v) {
    if constexpr (std::is_same_v<std::remove_cvref_t<decltype(v)>, std::vector<std::uint8_t>>)
      ok = ok && flags(v);
  });
  return ok;
}

}  // namespace

void check_ve_state(const dem::VeState& s, const CheckpointReader& r) {
  auto bad = [&](const std::string& what) { r.fail("corrupt VE state (" + what + ")"); };
  if (!cell(s.h) || !cell(s.h_origin)) bad("cell not finite or not of positive area");
  const dem::DiscArrays& d = s.discs;
  const std::size_t n = d.size();
  if (n < 2) bad("fewer than 2 discs");
  if (!finite_values(d)) bad("a disc value is not finite");
  if (!flag_values(d)) bad("disc flags");
  for (std::size_t i = 0; i < n; ++i) {
    if (!(d.r[i] > 0) || !(d.inv_mass[i] > 0) || !(d.inv_inertia[i] > 0))
      bad("disc " + std::to_string(i) + ": radius or mass not positive");
    if (d.cluster[i] < -1 || d.cluster[i] >= static_cast<std::int32_t>(n))
      bad("disc " + std::to_string(i) + ": meso-grain id out of range");
  }
  const dem::BondArrays& b = s.bonds;
  if (!sorted_pairs(b.i, b.j, n)) bad("bond disc indices out of range or unsorted");
  if (!finite_values(b) || !flag_values(b)) bad("bond values");
  for (std::size_t k = 0; k < b.size(); ++k)
    if (!(b.pstar[k] >= 0) || b.broken_step[k] < -1) bad("bond strength or breakage step");
  const dem::ContactArrays& c = s.contacts;
  if (!sorted_pairs(c.i, c.j, n)) bad("contact disc indices out of range or unsorted");
  if (!flag_values(c)) bad("contact flags");
  if (!finite_values(c)) bad("a contact value is not finite");
  for (std::size_t k = 0; k < c.size(); ++k) {
    const std::int32_t bond = c.bond[k];
    if (bond < -1 || bond >= static_cast<std::int32_t>(b.size()) ||
        (bond >= 0 && (b.i[static_cast<std::size_t>(bond)] != c.i[k] ||
                       b.j[static_cast<std::size_t>(bond)] != c.j[k])))
      bad("contact " + std::to_string(k) + ": bond index does not match its discs");
    // nearest_image picks among the rounded image ± 1: |shift| ≤ 2.
    if (std::abs(c.shx[k]) > 2 || std::abs(c.shy[k]) > 2)
      bad("contact " + std::to_string(k) + ": periodic image beyond the nearest ones");
  }
  // The reference's arrays are one entry per disc (load_ve_state has only
  // checked that they agree with each other).
  const dem::NeighborReference& ref = s.neighbor_ref;
  bool ref_arrays = true;
  dem::for_each_field(ref, [&](const char*, const auto& v) {
    if constexpr (dem::is_array_field_v<std::remove_cvref_t<decltype(v)>>)
      ref_arrays = ref_arrays && v.size() == n;
  });
  if (!ref_arrays || !finite_values(ref) || !cell(ref.h) || !std::isfinite(ref.skin) ||
      ref.skin < 0)
    bad("neighbour-list reference");
  if (!s.stress.allFinite() || !s.affine_stiffness.allFinite()) bad("stress not finite");
  if (s.step < 0 || s.rebuilds < 0) bad("negative counters");
}

void check_restored_run(const fem::BiaxialRun& run, const CheckpointReader& r) {
  auto bad = [&](const std::string& what) { r.fail("corrupt payload (" + what + ")"); };
  const fem::FemState& f = run.fem;
  const int done = run.nominal_steps_done;
  // Each nominal step is at most 2^max_cuts committed sub-steps.
  const double most = static_cast<double>(done) * std::ldexp(1.0, run.config.newton.max_cuts);
  if (f.step < done || f.step > most) bad("step counters disagree");
  if (run.peak_step < 0 || run.peak_step > f.step) bad("peak step out of range");
  for (const Vec2& x : f.x)
    if (!x.allFinite()) bad("a node coordinate is not finite");
  if (!f.u.allFinite() || !f.du_last.allFinite() || !f.residual.allFinite())
    bad("a displacement or reaction is not finite");
  if (!f.sg.allFinite()) bad("a second-gradient value (v or λ) is not finite");
  if (!finite(f.sigma) || !finite(f.dF_last) || !finite(f.dsigma_last) ||
      !finite(f.geometry.dNdX) || !finite(f.geometry.x))
    bad("a Gauss-point value is not finite");
  for (double v : f.geometry.dV)
    if (!(v > 0) || !std::isfinite(v)) bad("a Gauss-point volume is not positive");
  const fem::TangentState& t = run.tangent;
  if (!finite(t.aeo) || !finite(t.hardening_sum) || !finite(t.attempt_sum) ||
      !finite(t.pending_sum) || t.hardening_count < 0 || t.attempt_count < 0 ||
      t.pending_count < 0 || t.steps_below < 0 || std::isnan(t.q_max))
    bad("tangent state");

  // History: one row per committed sub-step, step 0 first.
  if (run.history.size() != static_cast<std::size_t>(f.step) + 1)
    bad("history rows do not match the step count");
  for (std::size_t k = 0; k < run.history.size(); ++k) {
    const fem::MacroRecord& m = run.history[k];
    // Every real field finite, every count non-negative (the field table).
    bool numbers = true;
    // restart_force_ratio: NaN where it was not measured (newton.restart_check
    // off, an unconverged row, a re-run a VE could not take).
#define FEMXDEM_CHECK_FIELD(type, name, column, init, unit, doc)                                \
  numbers = numbers && (std::string_view(column) == "restart_force_ratio"                       \
                            ? (std::isnan(m.restart_force_ratio) || m.restart_force_ratio >= 0) \
                            : plausible(m.name));
    FEMXDEM_MACRO_RECORD_FIELDS(FEMXDEM_CHECK_FIELD)
#undef FEMXDEM_CHECK_FIELD
    const bool op =
        m.op == "none" || m.op == "cto" || m.op == "aeo" || m.op == "elastic" || m.op == "analytic";
    if (m.step != static_cast<int>(k) || !numbers || !op || m.newton_iterations < 0 || m.cuts < 0 ||
        m.cuts > 30)
      bad("history row " + std::to_string(k));
  }

  // The output log names files the run wrote: vtk/mesh_NNNNNN.vtu of steps
  // up to now (a resume copies them, so a forged name must not reach the
  // file system), and gauss.csv text of numbers only.
  const fem::BiaxialOutputLog& log = run.output;
  if (log.last_output < -1 || log.last_output > f.step) bad("last output step");
  if (log.mesh_series.size() != log.gauss_series.size()) bad("output series lengths");
  for (std::size_t k = 0; k < log.mesh_series.size(); ++k) {
    const auto& [e1, mesh] = log.mesh_series[k];
    const auto& [e2, gauss] = log.gauss_series[k];
    const int step = mesh.size() == 19 ? std::atoi(mesh.c_str() + 9) : -1;
    char m[32], g[32];
    std::snprintf(m, sizeof m, "vtk/mesh_%06d.vtu", step);
    std::snprintf(g, sizeof g, "vtk/gauss_%06d.vtu", step);
    if (mesh != m || gauss != g || step < 0 || step > f.step || !std::isfinite(e1) ||
        !std::isfinite(e2))
      bad("output series entry " + std::to_string(k));
  }
  for (char ch : log.gauss_rows)
    if (!(std::isdigit(static_cast<unsigned char>(ch)) || ch == '.' || ch == ',' || ch == '-' ||
          ch == '+' || ch == 'e' || ch == '\n' ||
          // nan, inf: an acoustic_det of a step whose probes failed
          ch == 'n' || ch == 'a' || ch == 'i' || ch == 'f'))
      bad("gauss.csv rows");
}

}  // namespace femxdem
