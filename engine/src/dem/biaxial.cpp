#include "femxdem/dem/biaxial.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <string>

#include "femxdem/error.hpp"

namespace femxdem::dem {

BiaxialRow measure_row(const VeModel& model, const VeState& st, int increment) {
  BiaxialRow row;
  row.increment = increment;
  row.eps_axial = 1.0 - st.h(1, 1) / st.h_origin(1, 1);
  row.eps_vol = 1.0 - st.area() / std::abs(st.h_origin.determinant());
  row.s11 = st.stress(0, 0);
  row.s22 = st.stress(1, 1);
  row.s12 = 0.5 * (st.stress(0, 1) + st.stress(1, 0));
  row.q_over_sigma3 = principal_stress(st.stress).q / model.sigma3;
  row.void_ratio = void_ratio(st);
  row.coordination = coordination(st);
  row.counts = count_contacts(st);
  row.frag = fragmentation(st);
  row.frag.fragment_of_disc.clear();
  return row;
}

int run_ve_biaxial(const VeModel& model, VeState& st, const DriverSettings& driver,
                   const BiaxialSettings& test, const BiaxialCallbacks& cb) {
  // Checked first: an int count that overflowed would run no increment.
  const double count = std::ceil(test.axial_strain / test.strain_increment - 1e-9);
  if (!(count >= 1 && count <= kMaxIncrements))  // parse_ve_scene refuses it with the keys
    throw InputError("test.strain_increment: " + std::to_string(count) +
                     " increments, allowed [1, " + std::to_string(kMaxIncrements) + "]");
  VeWorkspace ws;
  StressControl lateral;
  lateral.held = {true, false};
  lateral.target = {-model.sigma3, 0.0};
  std::vector<bool> snapped(test.snapshot_strains.size(), false);
  auto take_snapshots = [&](double eps) {
    for (std::size_t k = 0; k < snapped.size(); ++k) {
      if (!snapped[k] && eps >= test.snapshot_strains[k] - 1e-12) {
        snapped[k] = true;
        if (cb.snapshot) cb.snapshot(test.snapshot_strains[k], st);
      }
    }
  };
  BiaxialRow row = measure_row(model, st, 0);
  if (cb.row) cb.row(row);
  take_snapshots(row.eps_axial);
  const int increments = static_cast<int>(count);
  int capped = 0;
  for (int k = 1; k <= increments; ++k) {
    // Compress so that ε_axial grows by Δε relative to the original height.
    const double eps_now = 1.0 - st.h(1, 1) / st.h_origin(1, 1);
    const double eps_next = std::min(test.axial_strain, k * test.strain_increment);
    Mat2 dF = Mat2::Zero();
    dF(1, 1) = (1.0 - eps_next) / (1.0 - eps_now) - 1.0;
    const IncrementReport rep = apply_increment(model, st, ws, dF, driver, lateral);
    capped += rep.capped;
    row = measure_row(model, st, k);
    row.dem_steps = rep.ramp_steps + rep.relax_steps;
    row.capped = rep.capped;
    row.unbalanced = rep.unbalanced;
    if (cb.row && (k % test.output_every == 0 || k == increments)) cb.row(row);
    take_snapshots(row.eps_axial);
    if (cb.progress) cb.progress(static_cast<double>(k) / increments, row);
  }
  return capped;
}

std::string ve_csv_header() {
  return "increment,eps_axial,eps_vol,s11,s22,s12,q_over_sigma3,void_ratio,coordination,contacts,"
         "strong_bonds,weak_bonds,unbonded,broken_inter,broken_intra,fragments,released,"
         "dem_steps,relax_capped,unbalanced";
}

std::string ve_csv_row(const BiaxialRow& r) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%d,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.6g,%d,%d,%d,%d,%d,%d,%d,%d,%lld,%d,%.4g",
                r.increment, r.eps_axial, r.eps_vol, r.s11, r.s22, r.s12, r.q_over_sigma3,
                r.void_ratio, r.coordination, r.counts.contacts, r.counts.strong_bonds,
                r.counts.weak_bonds, r.counts.unbonded, r.counts.broken_inter,
                r.counts.broken_intra, r.frag.fragments, r.frag.released,
                static_cast<long long>(r.dem_steps), r.capped ? 1 : 0, r.unbalanced);
  return buf;
}

}  // namespace femxdem::dem
