#include "femxdem/fem/biaxial.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "femxdem/error.hpp"
#include "femxdem/fem/assembly.hpp"
#include "femxdem/fem/strain_measures.hpp"
#include "femxdem/settings_table.hpp"

namespace femxdem::fem {

namespace {

// Steps of `size` from `from` to `to`, the last one ending on `to`.
double steps_between(double from, double to, double size) {
  return std::max(0.0, std::ceil((to - from) / size - 1e-9));
}

// macro.load_step's row of the table: a schedule's load_steps are held to its
// range, which is open below (a step of 0 never ends).
const SettingInfo& load_step_row() {
  static const std::vector<SettingInfo> rows =
      FEMXDEM_SETTING_INFOS("macro", FEMXDEM_BIAXIAL_SETTINGS);
  const auto row = std::find_if(rows.begin(), rows.end(),
                                [](const SettingInfo& s) { return s.key == "macro.load_step"; });
  if (row == rows.end()) throw std::logic_error("FEMXDEM_BIAXIAL_SETTINGS has no load_step row");
  return *row;
}

void validate_schedule(const BiaxialConfig& c) {
  const SettingInfo& step_range = load_step_row();
  double before = 0, steps = 0;
  for (std::size_t i = 0; i < c.load_schedule.size(); ++i) {
    const BiaxialConfig::ScheduleSegment& g = c.load_schedule[i];
    std::ostringstream msg;
    msg << "macro.load_schedule[" << i << "] = [" << g.until << ", " << g.load_step << "]: ";
    if (!(g.until > before) || !(g.until <= c.axial_strain_target)) {
      msg << "eps11_until must increase along the list, within (" << before << ", "
          << c.axial_strain_target << "] (above the entry before it, at most "
          << "macro.axial_strain_target)";
      throw InputError(msg.str());
    }
    if (!(g.load_step > step_range.lo) || !(g.load_step <= step_range.hi)) {
      msg << "load_step must be in " << setting_range_text(step_range);
      throw InputError(msg.str());
    }
    steps += steps_between(before, g.until, g.load_step);
    before = g.until;
  }
  steps += steps_between(before, c.axial_strain_target, c.load_step);
  if (!(steps <= kMaxLoadSteps)) {
    std::ostringstream msg;
    msg << "macro.load_schedule gives " << steps << " load steps, more than " << kMaxLoadSteps
        << "; make its load_steps larger";
    throw InputError(msg.str());
  }
}

}  // namespace

int nominal_step_count(const BiaxialConfig& c) {
  if (c.load_schedule.empty())
    return static_cast<int>(std::ceil(c.axial_strain_target / c.load_step - 1e-9));
  double before = 0, steps = 0;
  for (const BiaxialConfig::ScheduleSegment& g : c.load_schedule) {
    steps += steps_between(before, g.until, g.load_step);
    before = g.until;
  }
  return static_cast<int>(steps + steps_between(before, c.axial_strain_target, c.load_step));
}

NominalStep nominal_step(const BiaxialConfig& c, int n) {
  // Without a schedule, as before it existed (the shipped scenes' bits).
  if (c.load_schedule.empty()) {
    const double start = c.load_step * n;
    return {start, std::min(c.load_step, c.axial_strain_target - start)};
  }
  double before = 0;
  for (const BiaxialConfig::ScheduleSegment& g : c.load_schedule) {
    const int k = static_cast<int>(steps_between(before, g.until, g.load_step));
    if (n < k) {
      const double start = before + g.load_step * n;
      return {start, std::min(g.load_step, g.until - start)};
    }
    n -= k;
    before = g.until;
  }
  const double start = before + c.load_step * n;
  return {start, std::min(c.load_step, c.axial_strain_target - start)};
}

void validate(const BiaxialConfig& c) {
  FEMXDEM_CHECK_SETTINGS("macro", c, FEMXDEM_BIAXIAL_SETTINGS);
  require_setting_range("sigma3", c.sigma3, 0, 1e12, true);
  if (c.load_step > c.axial_strain_target) {
    std::ostringstream msg;
    msg << "macro.load_step = " << c.load_step
        << " exceeds macro.axial_strain_target = " << c.axial_strain_target
        << "; allowed range (0, " << c.axial_strain_target << "]";
    throw InputError(msg.str());
  }
  // The step count is an int: a tiny load_step inside (0, 0.5] would
  // overflow it and run no step.
  if (const double steps = std::ceil(c.axial_strain_target / c.load_step - 1e-9);
      !(steps <= kMaxLoadSteps)) {
    std::ostringstream msg;
    msg << "macro.load_step = " << c.load_step << " gives " << steps
        << " load steps to axial_strain_target = " << c.axial_strain_target << ", more than "
        << kMaxLoadSteps << "; allowed range [" << c.axial_strain_target / kMaxLoadSteps << ", "
        << c.axial_strain_target << "]";
    throw InputError(msg.str());
  }
  validate_schedule(c);
  if (c.weak_element > c.nx * c.ny)
    throw InputError("macro.weak_element = " + std::to_string(c.weak_element) +
                     " is out of range: 0 (none) or an element id in [1, nx*ny = " +
                     std::to_string(c.nx * c.ny) + "]");
  if (c.regularisation == Regularisation::SecondGradient) {
    FEMXDEM_CHECK_SETTINGS("macro.second_gradient", c.second_gradient,
                           FEMXDEM_SECOND_GRADIENT_SETTINGS);
  }
  validate(c.newton);
  validate(c.tangent);
}

Problem make_biaxial_problem(const BiaxialConfig& c) {
  validate(c);  // a config made in code meets the scene's ranges too
  Problem pb;
  pb.mesh = make_structured_mesh(c.width, c.height, c.nx, c.ny);
  const Mesh& m = pb.mesh;
  std::vector<int>& fixed = pb.fixed_dofs;
  for (int n : m.base) fixed.push_back(2 * n + 1);
  fixed.push_back(2 * mesh_base_anchor(m));
  for (int n : m.top) {
    fixed.push_back(2 * n + 1);
    if (c.top_platen == TopPlaten::Rough) fixed.push_back(2 * n);
  }
  std::sort(fixed.begin(), fixed.end());
  fixed.erase(std::unique(fixed.begin(), fixed.end()), fixed.end());
  pb.pressure_edges = m.left_edges;
  pb.pressure_edges.insert(pb.pressure_edges.end(), m.right_edges.begin(), m.right_edges.end());
  pb.pressure = c.sigma3;
  pb.weak_points.assign(m.gauss_count(), 0);
  if (c.weak_element > 0)
    for (int g = 0; g < 4; ++g) pb.weak_points[4 * (c.weak_element - 1) + g] = 1;
  if (c.regularisation == Regularisation::SecondGradient)
    pb.second_gradient = std::make_shared<const SecondGradientPart>(
        make_second_gradient_part(pb.mesh, c.second_gradient.modulus));
  return pb;
}

namespace {
// q/σ3 from the top's reaction (the residual's rows there) over the top's
// width, and the lateral pressure.
double q_over_sigma3(const Mesh& m, const Eigen::VectorXd& residual, double width_top,
                     double sigma3) {
  double fy = 0;
  for (int n : m.top) fy += residual(2 * n + 1);
  return (-fy / width_top - sigma3) / sigma3;
}
}  // namespace

MacroRecord biaxial_observe(const BiaxialRun& run) {
  const Mesh& m = run.problem.mesh;
  const FemState& s = run.fem;
  MacroRecord r;
  r.step = s.step;
  r.eps11 = 0.0 - s.u(2 * m.top.front() + 1) / m.height;  // 0 − x: no "-0" in files
  double fy = 0;
  for (int n : m.top) fy += s.residual(2 * n + 1);
  r.axial_force = 0.0 - fy;
  r.width_top = s.x[m.top.back()].x() - s.x[m.top.front()].x();
  r.q_over_sigma3 = q_over_sigma3(m, s.residual, r.width_top, run.config.sigma3);
  r.eps_v = (run.area0 - mesh_area(m, s.x)) / run.area0;
  return r;
}

double biaxial_trial_q(const BiaxialRun& run, const StepSolution& sol) {
  const Mesh& m = run.problem.mesh;
  const FemState& s = run.fem;
  const int a = m.top.front(), b = m.top.back();
  const double width = (s.x[b].x() + sol.du(2 * b)) - (s.x[a].x() + sol.du(2 * a));
  return q_over_sigma3(m, sol.residual, width, run.config.sigma3);
}

BiaxialRun biaxial_start(const BiaxialConfig& c, Material& material) {
  BiaxialRun run;
  run.config = c;
  run.problem = make_biaxial_problem(c);
  check_material_supports(c.tangent, material);
  run.dofs = make_dof_map(run.problem);
  run.fem = make_fem_state(run.problem, material);
  run.tangent = make_tangent_state(run.problem.mesh.gauss_count());
  run.initial_geometry = point_geometry(run.problem.mesh, run.problem.mesh.x0);
  run.area0 = mesh_area(run.problem.mesh, run.problem.mesh.x0);
  run.nominal_steps_total = nominal_step_count(c);
  run.history.push_back(biaxial_observe(run));
  return run;
}

bool biaxial_finished(const BiaxialRun& run) {
  return run.nominal_steps_done >= run.nominal_steps_total;
}

void biaxial_advance(BiaxialRun& run, Material& material) {
  if (biaxial_finished(run)) return;
  const BiaxialConfig& c = run.config;
  // The last nominal step ends exactly on the target (and each schedule
  // segment's on its eps11_until).
  const double deps = nominal_step(c, run.nominal_steps_done).size;
  Eigen::VectorXd du_fixed =
      Eigen::VectorXd::Zero(static_cast<Eigen::Index>(run.problem.fixed_dofs.size()));
  for (std::size_t k = 0; k < run.problem.fixed_dofs.size(); ++k) {
    const int d = run.problem.fixed_dofs[k];
    const bool top_uy = d % 2 == 1 && std::binary_search(run.problem.mesh.top.begin(),
                                                         run.problem.mesh.top.end(), d / 2);
    if (top_uy) du_fixed(static_cast<Eigen::Index>(k)) = -deps * c.height;
  }
  auto on_substep = [&](const StepReport& rep, const SubstepInfo& info) {
    MacroRecord r = biaxial_observe(run);
    r.newton_iterations = rep.iterations;
    r.op = operator_name(rep.op);
    r.converged = rep.converged;
    r.load_step = deps * info.fraction;
    r.wall_s = info.wall_s;
    r.force_ratio = rep.force_ratio;
    r.disp_ratio = rep.disp_ratio;
    r.cuts = info.cuts;
    // This row's work: the material's counters less what earlier rows took.
    const Material::WorkCounters now = material.work_counters();
    r.ve_calls = now.ve_calls;
    r.dem_steps = now.dem_steps;
    r.relax_capped = now.relax_capped;
    r.ve_skipped = now.ve_skipped;
    for (const MacroRecord& h : run.history) {
      r.ve_calls -= h.ve_calls;
      r.dem_steps -= h.dem_steps;
      r.relax_capped -= h.relax_capped;
      r.ve_skipped -= h.ve_skipped;
    }
    std::vector<double> q_before(run.history.size());
    for (std::size_t k = 0; k < q_before.size(); ++k) q_before[k] = run.history[k].q_over_sigma3;
    const bool dropped = below_peak(q_before, r.q_over_sigma3, c.tangent.peak_drop);
    if (dropped && run.peak_step == 0) run.peak_step = run.fem.step;
    if (c.tangent.freeze == FreezeRule::Confirmed) {
      end_step_confirmed(c.tangent, run.tangent, r.q_over_sigma3, rep.converged);
    } else {
      end_step(c.tangent, run.tangent, run.peak_step != 0, rep.converged);
      run.tangent.q_max = std::max(run.tangent.q_max, r.q_over_sigma3);
    }
    r.aeo_frozen = run.tangent.frozen;
    // newton.restart_check: its cost is its own, not the step's.
    r.restart_force_ratio = rep.restart_force_ratio;
    r.restart_ve_calls = rep.restart_cost.ve_calls;
    r.restart_dem_steps = rep.restart_cost.dem_steps;
    run.history.push_back(r);
  };
  // freeze "confirmed": a sub-step that climbs past the frozen level is
  // solved again on the CTO before it is committed (unfreeze_on_climb).
  auto redo = [&](const StepReport&, const StepSolution& sol) {
    return c.tangent.freeze == FreezeRule::Confirmed && run.tangent.frozen &&
           unfreeze_on_climb(c.tangent, run.tangent, biaxial_trial_q(run, sol));
  };
  advance_load_step(run.problem, run.dofs, c.newton, c.tangent, run.tangent, material, run.fem,
                    du_fixed, on_substep, run.on_attempt, redo);
  ++run.nominal_steps_done;
}

std::vector<GaussRecord> biaxial_gauss_records(const BiaxialRun& run, const Material& material) {
  const Mesh& m = run.problem.mesh;
  const FemState& s = run.fem;
  const std::size_t nscalar = material.scalar_names().size();
  std::vector<GaussRecord> out(m.gauss_count());
  for (int e = 0; e < m.element_count(); ++e) {
    const Eigen::Matrix<double, 8, 2> ue = element_values(s.u, m.elements[e]);
    for (int q = 0; q < 4; ++q) {
      const int p = 4 * e + q;
      GaussRecord& g = out[p];
      g.step = s.step;
      g.element = e + 1;
      g.gp = q + 1;
      g.x = s.geometry.x[p].x();
      g.y = s.geometry.x[p].y();
      const Mat2 eps = small_strain(ue.transpose() * run.initial_geometry.dNdX[p]);
      g.e11 = eps(0, 0);
      g.e22 = eps(1, 1);
      g.e12 = eps(0, 1);
      g.eps_invariant = equivalent_deviatoric_strain(eps);
      g.s11 = s.sigma[p](0, 0);
      g.s22 = s.sigma[p](1, 1);
      g.s12 = 0.5 * (s.sigma[p](0, 1) + s.sigma[p](1, 0));
      const Mat2 de = small_strain(s.dF_last[p]);
      g.de11 = de(0, 0);
      g.de22 = de(1, 1);
      g.de12 = de(0, 1);
      g.ds11 = s.dsigma_last[p](0, 0);
      g.ds22 = s.dsigma_last[p](1, 1);
      g.ds12 = 0.5 * (s.dsigma_last[p](0, 1) + s.dsigma_last[p](1, 0));
      g.scalars.resize(nscalar);
      if (nscalar) material.committed_scalars(p, g.scalars);
    }
  }
  return out;
}

}  // namespace femxdem::fem
