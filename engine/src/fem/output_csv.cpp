#include "femxdem/fem/output_csv.hpp"

#include <cmath>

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
  std::string h;
#define FEMXDEM_MACRO_COLUMN(type, name, column, init, unit, doc) \
  h += std::string(h.empty() ? "" : ",") + column;
  FEMXDEM_MACRO_RECORD_FIELDS(FEMXDEM_MACRO_COLUMN)
#undef FEMXDEM_MACRO_COLUMN
  return h + "\n";
}

std::string macro_csv_columns_markdown() {
  std::string t = "| column | unit | meaning |\n|---|---|---|\n";
#define FEMXDEM_MACRO_DOC(type, name, column, init, unit, doc) \
  t += std::string("| `") + column + "` | " + unit + " | " + doc + " |\n";
  FEMXDEM_MACRO_RECORD_FIELDS(FEMXDEM_MACRO_DOC)
#undef FEMXDEM_MACRO_DOC
  return t;
}

namespace {
template <class T>
void put_csv(std::ostream& out, const T& v) {
  out << v;
}
void put_csv(std::ostream& out, bool v) {
  out << (v ? 1 : 0);
}
// Not measured (restart_force_ratio without newton.restart_check): an empty
// cell, which a reader of finite numbers takes as absent, not as damage.
void put_csv(std::ostream& out, double v) {
  if (!std::isnan(v)) out << v;
}
}  // namespace

void write_macro_row(std::ostream& out, const MacroRecord& r) {
  bool first = true;
#define FEMXDEM_MACRO_VALUE(type, name, column, init, unit, doc) \
  if (!first) out << ',';                                        \
  first = false;                                                 \
  put_csv(out, r.name);
  FEMXDEM_MACRO_RECORD_FIELDS(FEMXDEM_MACRO_VALUE)
#undef FEMXDEM_MACRO_VALUE
  out << '\n';
}

std::string gauss_csv_header(const std::vector<std::string>& scalar_names, bool bifurcation) {
  std::string h =
      "step,element,gp,x,y,e11,e22,e12,eps_invariant,s11,s22,s12,de11,de22,de12,ds11,ds22,ds12,"
      "beta_deg";
  for (const auto& n : scalar_names) h += "," + n;
  if (bifurcation) h += ",acoustic_det,critical_angle_deg";
  return h + "\n";
}

void write_gauss_rows(std::ostream& out, const std::vector<GaussRecord>& rows, bool bifurcation) {
  for (const GaussRecord& g : rows) {
    out << g.step << ',' << g.element << ',' << g.gp << ',' << g.x << ',' << g.y << ',' << g.e11
        << ',' << g.e22 << ',' << g.e12 << ',' << g.eps_invariant << ',' << g.s11 << ',' << g.s22
        << ',' << g.s12 << ',' << g.de11 << ',' << g.de22 << ',' << g.de12 << ',' << g.ds11 << ','
        << g.ds22 << ',' << g.ds12 << ',' << gauss_beta_deg(g);
    for (double s : g.scalars) out << ',' << s;
    if (bifurcation) out << ',' << g.acoustic_det << ',' << g.critical_angle_deg;
    out << '\n';
  }
}

}  // namespace femxdem::fem
