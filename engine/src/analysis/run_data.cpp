#include "femxdem/analysis/run_data.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>

#include "femxdem/error.hpp"

namespace femxdem::analysis {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string f;
  while (std::getline(ss, f, ',')) out.push_back(f);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

double to_number(const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  return (end && end != s.c_str() && *end == '\0') ? v : kNaN;
}

// Whether strtod takes the whole cell: "nan" and "inf" do, "cto" does not.
bool is_number_text(const std::string& s) {
  char* end = nullptr;
  std::strtod(s.c_str(), &end);
  return end && end != s.c_str() && *end == '\0';
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot be opened");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The numbers between the '>' closing the DataArray tag found after `marker`
// and the next "</DataArray>".
std::vector<double> data_array_after(const std::string& text, const std::string& marker,
                                     const std::string& path) {
  const auto at = text.find(marker);
  if (at == std::string::npos) throw InputError(path + ": no " + marker);
  const auto open = text.find("<DataArray", at);
  const auto start = text.find('>', open);
  const auto stop = text.find("</DataArray>", start);
  if (open == std::string::npos || start == std::string::npos || stop == std::string::npos)
    throw InputError(path + ": malformed DataArray after " + marker);
  std::istringstream in(text.substr(start + 1, stop - start - 1));
  std::vector<double> v;
  double x;
  while (in >> x) v.push_back(x);
  return v;
}

}  // namespace

int CsvTable::column(const std::string& name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  return it == header.end() ? -1 : static_cast<int>(it - header.begin());
}

std::vector<double> CsvTable::values(const std::string& name) const {
  const int c = column(name);
  std::vector<double> v;
  for (const auto& r : rows) v.push_back(c >= 0 ? r[static_cast<std::size_t>(c)] : kNaN);
  return v;
}

CsvTable read_csv(const std::string& path, bool finite_only) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot be opened");
  CsvTable t;
  std::string line;
  if (!std::getline(in, line)) throw InputError(path + ": empty file");
  t.header = split(line);
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    const auto f = split(line);
    if (f.size() != t.header.size())
      throw InputError(path + ":" + std::to_string(number) + ": " + std::to_string(f.size()) +
                       " fields, the header has " + std::to_string(t.header.size()));
    std::vector<double> row;
    for (std::size_t c = 0; c < f.size(); ++c) {
      row.push_back(to_number(f[c]));
      // A text cell reads as NaN (the operator column); a NaN or inf written as a number is
      // refused.
      // The localisation indicator is NaN at a step whose probes failed
      // (fem/bifurcation.hpp): written so, not damage.
      if (finite_only && is_number_text(f[c]) && !std::isfinite(row.back()) &&
          t.header[c] != "acoustic_det" && t.header[c] != "critical_angle_deg")
        throw InputError(path + ":" + std::to_string(number) + ": " + t.header[c] + " = '" + f[c] +
                         "' is not a finite number (a run writes none: the file is damaged)");
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

void read_mesh_vtu(const std::string& path, std::vector<Vec2>& nodes,
                   std::vector<std::array<std::int32_t, 8>>* connectivity) {
  const std::string text = read_text(path);
  const std::vector<double> p = data_array_after(text, "<Points>", path);
  if (p.size() % 3) throw InputError(path + ": point coordinates are not triples");
  nodes.clear();
  for (std::size_t k = 0; k + 2 < p.size(); k += 3) nodes.emplace_back(p[k], p[k + 1]);
  if (!connectivity) return;
  const std::vector<double> c = data_array_after(text, "<Cells>", path);
  if (c.size() % 8) throw InputError(path + ": connectivity is not Q8 (8 nodes per cell)");
  connectivity->clear();
  for (std::size_t k = 0; k < c.size(); k += 8) {
    std::array<std::int32_t, 8> e;
    for (std::size_t i = 0; i < 8; ++i) {
      e[i] = static_cast<std::int32_t>(c[k + i]);
      if (e[i] < 0 || static_cast<std::size_t>(e[i]) >= nodes.size())
        throw InputError(path + ": cell node id out of range");
    }
    connectivity->push_back(e);
  }
}

const std::vector<double>& RunData::at(const std::string& column, std::size_t s) const {
  const auto it = gauss.find(column);
  if (it == gauss.end()) throw InputError(dir + ": gauss.csv has no column " + column);
  return it->second.at(s);
}

std::vector<double> RunData::element_mean(const std::string& column, std::size_t s) const {
  const std::vector<double>& v = at(column, s);
  std::vector<double> m(static_cast<std::size_t>(elements), 0.0);
  for (std::size_t p = 0; p < v.size(); ++p) m[p / 4] += 0.25 * v[p];
  return m;
}

std::vector<Vec2> RunData::element_centroids(std::size_t s) const {
  const auto& x = at("x", s);
  const auto& y = at("y", s);
  std::vector<Vec2> c(static_cast<std::size_t>(elements), Vec2::Zero());
  for (std::size_t p = 0; p < x.size(); ++p) c[p / 4] += 0.25 * Vec2(x[p], y[p]);
  return c;
}

std::vector<Vec2> RunData::nodes(std::size_t s) const {
  std::vector<Vec2> n;
  if (s >= steps.size()) return n;
  const auto it = mesh_files.find(steps[s]);
  if (it != mesh_files.end()) read_mesh_vtu(it->second, n, nullptr);
  return n;
}

std::size_t RunData::step_at(double e, bool* reached) const {
  std::size_t best = 0;
  for (std::size_t s = 0; s < step_eps11.size(); ++s)
    if (step_eps11[s] <= e + 1e-12) best = s;
  if (reached) *reached = !step_eps11.empty() && step_eps11.back() >= e - 1e-12;
  return best;
}

int RunData::fabric_index(std::size_t s) const {
  if (s >= steps.size()) return -1;
  const auto it = std::find(fabric_steps.begin(), fabric_steps.end(), steps[s]);
  return it == fabric_steps.end() ? -1 : static_cast<int>(it - fabric_steps.begin());
}

RunData load_run(const std::string& dir_in) {
  RunData r;
  fs::path dir(dir_in);
  if (fs::is_regular_file(dir)) dir = dir.parent_path();  // a checkpoint file: its folder
  r.dir = dir.string();
  if (!fs::exists(dir / "macro.csv"))
    throw InputError(r.dir + ": no macro.csv (not the output folder of a macro run)");
  const CsvTable macro = read_csv((dir / "macro.csv").string(), true);
  r.eps11 = macro.values("eps11");
  r.q_over_sigma3 = macro.values("q_over_sigma3");
  r.eps_v = macro.values("eps_v");
  r.converged = macro.values("converged");
  r.restart_force_ratio = macro.values("restart_force_ratio");
  r.aeo_frozen = macro.values("aeo_frozen");
  const std::vector<double> macro_step = macro.values("step");
  std::map<int, double> eps_of_step;
  for (std::size_t k = 0; k < macro_step.size(); ++k)
    eps_of_step[static_cast<int>(macro_step[k])] = r.eps11[k];

  std::vector<std::size_t> rows_of_step;  // [S] gauss.csv rows of each output step
  if (fs::exists(dir / "gauss.csv")) {
    const CsvTable g = read_csv((dir / "gauss.csv").string(), true);
    const int cs = g.column("step"), ce = g.column("element"), cg = g.column("gp");
    if (cs < 0 || ce < 0 || cg < 0)
      throw InputError(r.dir + "/gauss.csv: no step/element/gp columns");
    for (const auto& row : g.rows)
      r.elements = std::max(r.elements, static_cast<int>(row[static_cast<std::size_t>(ce)]));
    const std::size_t np = 4 * static_cast<std::size_t>(r.elements);
    std::map<int, std::size_t> index_of_step;
    for (const auto& row : g.rows) {
      const int step = static_cast<int>(row[static_cast<std::size_t>(cs)]);
      if (!index_of_step.count(step)) {
        index_of_step[step] = r.steps.size();
        r.steps.push_back(step);
        r.step_eps11.push_back(eps_of_step.count(step) ? eps_of_step[step] : kNaN);
        for (std::size_t c = 0; c < g.header.size(); ++c)
          r.gauss[g.header[c]].emplace_back(np, kNaN);
        rows_of_step.push_back(0);
      }
      const std::size_t s = index_of_step[step];
      ++rows_of_step[s];
      const int e = static_cast<int>(row[static_cast<std::size_t>(ce)]);
      const int q = static_cast<int>(row[static_cast<std::size_t>(cg)]);
      if (e < 1 || q < 1 || q > 4) throw InputError(r.dir + "/gauss.csv: bad element/gp");
      const std::size_t p = 4 * static_cast<std::size_t>(e - 1) + static_cast<std::size_t>(q - 1);
      for (std::size_t c = 0; c < g.header.size(); ++c) r.gauss[g.header[c]][s][p] = row[c];
    }
  }

  const std::regex mesh_name(R"(mesh_([0-9]+)\.vtu)");
  std::error_code ec;
  for (fs::directory_iterator it(dir / "vtk", ec), end; !ec && it != end; it.increment(ec)) {
    std::smatch m;
    const std::string name = it->path().filename().string();
    if (std::regex_match(name, m, mesh_name))
      r.mesh_files[std::stoi(m[1].str())] = it->path().string();
  }
  if (!r.mesh_files.empty()) {
    std::vector<Vec2> nodes;
    read_mesh_vtu(r.mesh_files.begin()->second, nodes, &r.connectivity);
  }
  // Maps, the band and the in/out comparisons need every point at every step:
  // a gauss.csv of chosen points only is refused, with the cure. The mesh
  // file gives the element count (the chosen points may all lie in the first
  // elements).
  const std::size_t all = 4 * std::max(static_cast<std::size_t>(r.elements), r.connectivity.size());
  for (std::size_t s = 0; s < rows_of_step.size(); ++s)
    if (rows_of_step[s] < all)
      throw InputError(r.dir + "/gauss.csv has rows for " + std::to_string(rows_of_step[s]) +
                       " of the " + std::to_string(all) + " Gauss points at step " +
                       std::to_string(r.steps[s]) +
                       " (the run's macro.output.gauss_points is a list): the report's maps, "
                       "shear band and in/out comparisons need every point; run again with "
                       "macro.output.gauss_points = \"all\" (the default)");
  if (!r.connectivity.empty()) {
    if (r.elements > 0 && r.connectivity.size() != static_cast<std::size_t>(r.elements))
      throw InputError(r.mesh_files.begin()->second + ": " + std::to_string(r.connectivity.size()) +
                       " cells, gauss.csv has " + std::to_string(r.elements) + " elements");
  }

  if (fs::exists(dir / "fabric.csv") && r.elements > 0) {
    const CsvTable f = read_csv((dir / "fabric.csv").string());
    const int cs = f.column("step"), ce = f.column("element"), cg = f.column("gp"),
              c0 = f.column("b0");
    if (cs < 0 || ce < 0 || cg < 0 || c0 < 0 || f.header.size() < static_cast<std::size_t>(c0) + 36)
      throw InputError(r.dir + "/fabric.csv: missing columns");
    std::map<int, std::size_t> index_of_step;
    for (const auto& row : f.rows) {
      const int step = static_cast<int>(row[static_cast<std::size_t>(cs)]);
      if (!index_of_step.count(step)) {
        index_of_step[step] = r.fabric_steps.size();
        r.fabric_steps.push_back(step);
        r.fabric.emplace_back(4 * static_cast<std::size_t>(r.elements));
      }
      const int e = static_cast<int>(row[static_cast<std::size_t>(ce)]);
      const int q = static_cast<int>(row[static_cast<std::size_t>(cg)]);
      if (e < 1 || e > r.elements || q < 1 || q > 4)
        throw InputError(r.dir + "/fabric.csv: bad element/gp");
      auto& h = r.fabric[index_of_step[step]]
                        [4 * static_cast<std::size_t>(e - 1) + static_cast<std::size_t>(q - 1)];
      for (std::size_t b = 0; b < 36; ++b) h[b] = row[static_cast<std::size_t>(c0) + b];
    }
  }

  if (fs::exists(dir / "ve" / "index.csv")) {
    std::ifstream in(dir / "ve" / "index.csv");
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      const auto f = split(line);
      if (f.size() != 7) throw InputError(r.dir + "/ve/index.csv: expected 7 fields: " + line);
      SnapshotEntry e;
      e.target_eps11 = to_number(f[0]);
      e.step = std::atoi(f[1].c_str());
      e.eps11 = to_number(f[2]);
      e.element = std::atoi(f[3].c_str());
      e.gp = std::atoi(f[4].c_str());
      e.in_band = f[5] == "1";
      e.file = (dir / f[6]).string();
      r.snapshots.push_back(e);
    }
  }

  return r;
}

Band band_at(const RunData& run, std::size_t s, double k) {
  const auto& x = run.at("x", s);
  const auto& y = run.at("y", s);
  std::vector<Vec2> g;
  for (std::size_t p = 0; p < x.size(); ++p) g.emplace_back(x[p], y[p]);
  return detect_band_on_mesh(run.nodes(s), run.connectivity, g, run.at("eps_invariant", s), k);
}

}  // namespace femxdem::analysis
