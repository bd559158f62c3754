// Files of a biaxial run: CSV columns, one row per step, VTK and PVD files
// present, no temporary files left behind; gauss.csv values consistent with
// the in-memory records.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include "femxdem/fem/biaxial.hpp"
#include "femxdem/fem/output_csv.hpp"
#include "fem_test_helpers.hpp"

using namespace femxdem;
using namespace femxdem::fem;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("biaxial_run writes macro.csv, gauss.csv, VTU files and PVD series", "[fem]") {
  const fs::path dir = fs::temp_directory_path() / ("femxdem_fem_output_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  BiaxialConfig c = fem_test::tight_config(2, 4, 0.004, 0.001);
  c.output_every = 2;
  c.weak_element = 3;
  NeoHookean mat(NeoHookeanParams{100.0, 0.3, 0.5});
  BiaxialRun run = biaxial_start(c, mat);
  biaxial_run(run, mat, dir.string());

  const auto macro = lines(dir / "macro.csv");
  REQUIRE(macro.size() == 1 + 5);  // header, steps 0 … 4
  CHECK(macro[0] + "\n" == macro_csv_header());
  CHECK(macro[0].rfind("step,eps11,q_over_sigma3,eps_v,newton_iterations,operator,converged,load_step,wall_s", 0) == 0);
  CHECK(macro[3].rfind("2,0.002,", 0) == 0);

  const auto gauss = lines(dir / "gauss.csv");
  CHECK(gauss[0] == "step,element,gp,x,y,e11,e22,e12,eps_invariant,s11,s22,s12,de11,de22,de12,ds11,ds22,ds12,beta_deg,J");
  CHECK(gauss.size() == 1 + 3 * 32);  // steps 0, 2, 4 × 8 elements × 4 points
  CHECK(gauss[1].rfind("0,1,1,", 0) == 0);
  CHECK(gauss.back().rfind("4,8,4,", 0) == 0);

  for (int step : {0, 2, 4}) {
    char name[32];
    std::snprintf(name, sizeof name, "vtk/mesh_%06d.vtu", step);
    const std::string vtu = slurp(dir / name);
    CHECK(vtu.find("NumberOfCells=\"8\"") != std::string::npos);
    CHECK(vtu.find("Name=\"displacement\"") != std::string::npos);
    CHECK(vtu.find("Name=\"s22\"") != std::string::npos);
    std::snprintf(name, sizeof name, "vtk/gauss_%06d.vtu", step);
    CHECK(slurp(dir / name).find("NumberOfPoints=\"32\"") != std::string::npos);
  }
  const std::string pvd = slurp(dir / "mesh.pvd");
  CHECK(pvd.find("vtk/mesh_000004.vtu") != std::string::npos);
  CHECK(fs::exists(dir / "gauss_points.pvd"));
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    CHECK(entry.path().string().find(".tmp") == std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("Gauss records: total strain, invariant and increments of a homogeneous step", "[fem]") {
  BiaxialConfig c = fem_test::tight_config(2, 4, 0.002, 0.001);
  LinearElastic mat(LinearElasticParams{100.0, 0.3, 1.0, 1.0});
  BiaxialRun run = biaxial_start(c, mat);
  while (!biaxial_finished(run)) biaxial_advance(run, mat);
  const auto g = biaxial_gauss_records(run, mat);
  REQUIRE(g.size() == 32);
  const double eps = run.history.back().eps11, ex = run.history.back().width_top - 1.0;
  for (const GaussRecord& r : g) {
    CHECK(r.e22 == Approx(-eps).epsilon(1e-10));   // u_y = −ε·y exactly
    CHECK(r.e11 == Approx(ex).epsilon(1e-10));     // u_x = ex·(x − W/2)
    CHECK(std::abs(r.e12) < 1e-12);
    // √(⅔ e:e) of diag(ex, −ε, 0)
    const double m = (ex - eps) / 3;
    CHECK(r.eps_invariant == Approx(std::sqrt(2.0 / 3 * ((ex - m) * (ex - m) + (eps + m) * (eps + m) + m * m))).epsilon(1e-10));
    CHECK(r.de22 == Approx(-0.001 / (1 - 0.001)).epsilon(1e-9));  // ΔF_yy of step 2 on x_1
    CHECK(r.ds22 == Approx(100.0 / (1 - 0.09) * r.de22).epsilon(1e-9));
    CHECK(std::abs(r.ds11) < 1e-10);
  }
}

TEST_CASE("macro.csv field table matches docs/analysis.md", "[output][field_table]") {
  // The documented column table is the one the field table makes, so a field
  // added, renamed or re-documented in biaxial.hpp must be in the docs too.
  const std::string doc = slurp(fs::path(FEMXDEM_TEST_DATA) / ".." / ".." / "docs" / "analysis.md");
  const std::string begin = "<!-- macro-columns:begin -->\n", end = "<!-- macro-columns:end -->";
  const auto a = doc.find(begin), b = doc.find(end);
  REQUIRE(a != std::string::npos);
  REQUIRE(b != std::string::npos);
  CHECK(doc.substr(a + begin.size(), b - a - begin.size()) == macro_csv_columns_markdown());
  // And the header names the same columns in the same order.
  std::string names;
  std::istringstream rows(macro_csv_columns_markdown());
  std::string row;
  std::getline(rows, row);
  std::getline(rows, row);
  while (std::getline(rows, row)) {
    const auto l = row.find('`'), r = row.find('`', l + 1);
    names += (names.empty() ? "" : ",") + row.substr(l + 1, r - l - 1);
  }
  CHECK(names + "\n" == macro_csv_header());
}
