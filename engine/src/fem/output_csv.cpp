#include "femxdem/fem/output_csv.hpp"

#include "femxdem/fem/non_coaxiality.hpp"

namespace femxdem::fem {

namespace {
// β (eqs. 17–19) of a Gauss point: its stress against its last strain increment.
double gauss_beta_deg(const GaussRecord& g) {
  Mat2 s, de;
  s << g.s11, g.s12, g.s12, g.s22;
  de << g.de11, g.de12, g.de12, g.de22;
  return non_coaxiality_deg(s, de);
}
}  // namespace

std::string macro_csv_header() {
  return "step,eps11,q_over_sigma3,eps_v,newton_iterations,operator,converged,load_step,wall_s,"
         "force_ratio,disp_ratio,cuts,axial_force,width_top\n";
}

void write_macro_row(std::ostream& out, const MacroRecord& r) {
  out << r.step << ',' << r.eps11 << ',' << r.q_over_sigma3 << ',' << r.eps_v << ','
      << r.newton_iterations << ',' << r.op << ',' << (r.converged ? 1 : 0) << ',' << r.load_step
      << ',' << r.wall_s << ',' << r.force_ratio << ',' << r.disp_ratio << ',' << r.cuts << ','
      << r.axial_force << ',' << r.width_top << '\n';
}

std::string gauss_csv_header(const std::vector<std::string>& scalar_names) {
  std::string h =
      "step,element,gp,x,y,e11,e22,e12,eps_invariant,s11,s22,s12,de11,de22,de12,ds11,ds22,ds12,"
      "beta_deg";
  for (const auto& n : scalar_names) h += "," + n;
  return h + "\n";
}

void write_gauss_rows(std::ostream& out, const std::vector<GaussRecord>& rows) {
  for (const GaussRecord& g : rows) {
    out << g.step << ',' << g.element << ',' << g.gp << ',' << g.x << ',' << g.y << ',' << g.e11
        << ',' << g.e22 << ',' << g.e12 << ',' << g.eps_invariant << ',' << g.s11 << ',' << g.s22
        << ',' << g.s12 << ',' << g.de11 << ',' << g.de22 << ',' << g.de12 << ',' << g.ds11 << ','
        << g.ds22 << ',' << g.ds12 << ',' << gauss_beta_deg(g);
    for (double s : g.scalars) out << ',' << s;
    out << '\n';
  }
}

}  // namespace femxdem::fem
