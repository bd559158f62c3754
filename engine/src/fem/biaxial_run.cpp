// biaxial_run: the step loop with its files (CSV, VTK, PVD).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>

#include "femxdem/error.hpp"
#include "femxdem/fem/biaxial.hpp"
#include "femxdem/fem/bifurcation.hpp"
#include "femxdem/fem/output_csv.hpp"
#include "femxdem/fem/output_vtk.hpp"
#include "femxdem/io/atomic_file.hpp"

namespace femxdem::fem {

namespace {

// Gauss-point fields, in gauss.csv order, as name + value getter.
struct GaussColumn {
  const char* name;
  double GaussRecord::*field;
};
constexpr GaussColumn kGaussColumns[] = {
    {"e11", &GaussRecord::e11},   {"e22", &GaussRecord::e22},
    {"e12", &GaussRecord::e12},   {"eps_invariant", &GaussRecord::eps_invariant},
    {"s11", &GaussRecord::s11},   {"s22", &GaussRecord::s22},
    {"s12", &GaussRecord::s12},   {"de11", &GaussRecord::de11},
    {"de22", &GaussRecord::de22}, {"de12", &GaussRecord::de12},
    {"ds11", &GaussRecord::ds11}, {"ds22", &GaussRecord::ds22},
    {"ds12", &GaussRecord::ds12}};

std::string numbered(const char* stem, int step) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s_%06d.vtu", stem, step);
  return buf;
}

// A regularised run's own unknowns (docs/second-gradient.md): the
// microkinematic gradient v (v11 v12 v21 v22) at the nodes, and the
// multipliers λ (λ11 λ12 λ21 λ22, the constraint's force per element). v is
// bilinear on the corners, so a midside node's value is the mean of its
// edge's two corners, exactly.
void add_second_gradient_fields(const BiaxialRun& run, std::vector<VtkField>& nodal,
                                std::vector<VtkField>& cells) {
  const Mesh& m = run.problem.mesh;
  const SgLayout& L = run.problem.second_gradient->layout;
  const Eigen::VectorXd& sg = run.fem.sg;  // [v | λ], from v_offset() on
  const auto at = [&](int dof) { return sg(dof - L.v_offset()); };
  VtkField v{"microgradient_v", 4, std::vector<double>(4 * m.node_count(), 0.0)};
  for (int n = 0; n < m.node_count(); ++n)
    if (const int c = L.corner_of_node[n]; c >= 0)
      for (int k = 0; k < 4; ++k) v.values[4 * n + k] = at(L.v_dof(c, k / 2, k % 2));
  for (const auto& el : m.elements)
    for (int side = 0; side < 4; ++side) {
      const int a = el[side], b = el[(side + 1) % 4], mid = el[4 + side];
      for (int k = 0; k < 4; ++k)
        v.values[4 * mid + k] = 0.5 * (v.values[4 * a + k] + v.values[4 * b + k]);
    }
  VtkField lambda{"multiplier_lambda", 4, std::vector<double>(4 * m.element_count(), 0.0)};
  for (int e = 0; e < m.element_count(); ++e)
    for (int k = 0; k < 4; ++k) lambda.values[4 * e + k] = at(L.lambda_dof(e, k / 2, k % 2));
  nodal.push_back(std::move(v));
  cells.push_back(std::move(lambda));
}

// One output step: the mesh with element averages, and the Gauss points.
void write_vtk_step(const BiaxialRun& run, const std::vector<GaussRecord>& g,
                    const std::vector<std::string>& names, bool bifurcation,
                    const std::filesystem::path& dir) {
  const Mesh& m = run.problem.mesh;
  const int ne = m.element_count(), np = m.gauss_count();
  VtkField disp{"displacement", 3, std::vector<double>(3 * m.node_count(), 0.0)};
  for (int n = 0; n < m.node_count(); ++n) {
    disp.values[3 * n] = run.fem.u(2 * n);
    disp.values[3 * n + 1] = run.fem.u(2 * n + 1);
  }
  std::vector<VtkField> cells, points;
  VtkField id{"element", 1, {}};
  for (int e = 0; e < ne; ++e) id.values.push_back(e + 1);
  cells.push_back(id);
  auto add = [&](const std::string& name, auto value_of) {
    VtkField c{name, 1, std::vector<double>(ne, 0.0)}, p{name, 1, std::vector<double>(np, 0.0)};
    for (int k = 0; k < np; ++k) {
      p.values[k] = value_of(g[k]);
      c.values[k / 4] += 0.25 * p.values[k];  // element average of its 4 Gauss points
    }
    cells.push_back(std::move(c));
    points.push_back(std::move(p));
  };
  for (const GaussColumn& col : kGaussColumns)
    add(col.name, [&](const GaussRecord& r) { return r.*col.field; });
  for (std::size_t s = 0; s < names.size(); ++s)
    add(names[s], [&](const GaussRecord& r) { return r.scalars[s]; });
  if (bifurcation) {
    add("acoustic_det", [](const GaussRecord& r) { return r.acoustic_det; });
    add("critical_angle_deg", [](const GaussRecord& r) { return r.critical_angle_deg; });
  }
  VtkField gp_id{"element", 1, {}}, gp_local{"gp", 1, {}};
  for (const GaussRecord& r : g) {
    gp_id.values.push_back(r.element);
    gp_local.values.push_back(r.gp);
  }
  points.push_back(gp_id);
  points.push_back(gp_local);
  std::vector<Vec2> xg;
  for (const GaussRecord& r : g) xg.emplace_back(r.x, r.y);
  std::vector<VtkField> nodal{disp};
  if (run.problem.second_gradient) add_second_gradient_fields(run, nodal, cells);
  write_mesh_vtu((dir / "vtk" / numbered("mesh", run.fem.step)).string(), m, run.fem.x, nodal,
                 cells);
  write_points_vtu((dir / "vtk" / numbered("gauss", run.fem.step)).string(), xg, points);
}

}  // namespace

void biaxial_run(BiaxialRun& run, Material& material, const std::string& output_dir,
                 const std::function<void(const BiaxialRun&)>& after_step,
                 const BiaxialRunOptions& options) {
  auto checkpoint_due = [&]() {
    return options.checkpoint_every > 0 && options.checkpoint &&
           run.nominal_steps_done % options.checkpoint_every == 0;
  };
  if (output_dir.empty()) {
    while (!biaxial_finished(run)) {
      biaxial_advance(run, material);
      if (after_step) after_step(run);
      if (checkpoint_due()) options.checkpoint(run);
    }
    return;
  }
  const std::filesystem::path dir(output_dir);
  std::error_code ec;
  std::filesystem::create_directories(dir / "vtk", ec);
  if (ec)
    throw OutputError("cannot create output directory '" + (dir / "vtk").string() +
                      "': " + ec.message());

  const std::vector<std::string> names = material.scalar_names();
  BiaxialOutputLog& log = run.output;

  // The CSV files are rewritten whole from what the run carries (history,
  // log.gauss_rows): a run restored from a checkpoint writes the same bytes
  // as one that never stopped.
  auto write_csv = [&]() {
    AtomicFile macro((dir / "macro.csv").string()), gauss((dir / "gauss.csv").string());
    macro.stream().precision(12);
    macro.stream() << macro_csv_header();
    for (const MacroRecord& r : run.history) write_macro_row(macro.stream(), r);
    gauss.stream() << gauss_csv_header(names, run.bifurcation) << log.gauss_rows;
    macro.commit();
    gauss.commit();
  };

  auto output = [&]() {
    const int step = run.fem.step;
    const int last_output = log.last_output;
    if (step != last_output && (step - std::max(last_output, 0) >= run.config.output_every ||
                                step == 0 || biaxial_finished(run))) {
      std::vector<GaussRecord> g = biaxial_gauss_records(run, material);
      if (run.bifurcation) {
        update_bifurcation(run, material);  // the probes leave the committed state as it is
        for (std::size_t p = 0; p < g.size(); ++p) {
          g[p].acoustic_det = log.acoustic_det[p];
          g[p].critical_angle_deg = log.critical_angle_deg[p];
        }
      }
      std::ostringstream rows;
      rows.precision(12);
      if (options.gauss_csv_points.empty()) {
        write_gauss_rows(rows, g, run.bifurcation);
      } else {
        std::vector<GaussRecord> chosen;
        for (int p : options.gauss_csv_points) chosen.push_back(g.at(static_cast<std::size_t>(p)));
        write_gauss_rows(rows, chosen, run.bifurcation);
      }
      log.gauss_rows += rows.str();
      write_vtk_step(run, g, names, run.bifurcation, dir);
      const double eps11 = run.history.back().eps11;
      log.mesh_series.emplace_back(eps11, "vtk/" + numbered("mesh", step));
      log.gauss_series.emplace_back(eps11, "vtk/" + numbered("gauss", step));
      write_pvd((dir / "mesh.pvd").string(), log.mesh_series);
      write_pvd((dir / "gauss_points.pvd").string(), log.gauss_series);
      log.last_output = step;
    }
  };
  output();
  while (!biaxial_finished(run)) {
    try {
      biaxial_advance(run, material);
    } catch (...) {
      // Keep every step committed before the failure: the CSV files are
      // completed (renamed) before the error goes on.
      write_csv();
      throw;
    }
    output();
    if (after_step) after_step(run);
    if (checkpoint_due()) {
      write_csv();
      options.checkpoint(run);
    }
  }
  write_csv();
}

}  // namespace femxdem::fem
