#pragma once
// CSV rows of the biaxial test. Columns (in this order):
//
// macro.csv: step, eps11, q_over_sigma3, eps_v, newton_iterations, operator,
//   converged, load_step, wall_s, force_ratio, disp_ratio, cuts,
//   axial_force, width_top
//   (meanings in biaxial.hpp MacroRecord; converged is 1/0).
// gauss.csv: step, element, gp, x, y, e11, e22, e12, eps_invariant,
//   s11, s22, s12, de11, de22, de12, ds11, ds22, ds12, beta_deg, then one
//   column per material scalar (Material::scalar_names()), then, with
//   `bifurcation`, acoustic_det and critical_angle_deg (fem/bifurcation.hpp).
//   Index 1 = x (horizontal), 2 = y (vertical); see biaxial.hpp.
#include <ostream>
#include <string>
#include <vector>

#include "femxdem/fem/biaxial.hpp"

namespace femxdem::fem {

std::string macro_csv_header();
void write_macro_row(std::ostream& out, const MacroRecord& r);
// The macro.csv columns as the Markdown table docs/analysis.md shows
// (column, unit, meaning), from the field table in biaxial.hpp.
std::string macro_csv_columns_markdown();

std::string gauss_csv_header(const std::vector<std::string>& scalar_names,
                             bool bifurcation = false);
void write_gauss_rows(std::ostream& out, const std::vector<GaussRecord>& rows,
                      bool bifurcation = false);

}  // namespace femxdem::fem
