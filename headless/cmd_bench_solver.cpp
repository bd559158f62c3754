// `femxdem bench solver`: is the shear band the problem's or the solver's?
// The same scene is run with two converging solution strategies (A: the
// scene as it is; B: the scene with --b overrides, by default the CTO at
// every iteration instead of the AEO frozen at the peak), and their answers
// are compared (docs/solver.md):
//   - the band at the end: elements in common (|A∩B| / |A∪B|), angle and
//     width of the main segment;
//   - q/σ3 over ε11: B interpolated at A's strains, the largest relative
//     difference |qA − qB| / max(|qA|, |qB|) (steps after the first);
//   - the steps each accepted without converging (must be none for the
//     comparison to mean anything).
// A strategy that stops (a step that cannot converge) leaves no comparison;
// the other one still runs. The exit status is the first stopped one's.
// Both runs are written in full under OUT/a and OUT/b (femxdem report works
// on them); the table goes to stdout and OUT/solver.md.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "femxdem/analysis/band.hpp"
#include "femxdem/analysis/run_data.hpp"
#include "femxdem/error.hpp"
#include "femxdem/io/atomic_file.hpp"
#include "run_folder.hpp"

namespace femxdem::cli {
namespace {

struct Side {
  std::string label;
  std::vector<std::string> sets;
  analysis::RunData data;
  analysis::Band band;
  int flagged = 0;
  double seconds = 0;
};

double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (x.empty()) return std::nan("");
  if (at <= x.front()) return y.front();
  for (std::size_t k = 1; k < x.size(); ++k)
    if (at <= x[k]) {
      const double t = (at - x[k - 1]) / (x[k] - x[k - 1]);
      return y[k - 1] + t * (y[k] - y[k - 1]);
    }
  return std::nan("");  // past B's last strain
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : " ") + ("--set " + x);
  return s.empty() ? "(the scene as it is)" : s;
}

std::string elements_list(const std::vector<int>& e) {
  std::string s;
  for (int x : e) s += (s.empty() ? "" : " ") + std::to_string(x + 1);
  return s;
}

// OUT/solver.md, whole or not at all (AtomicFile: a FIFO or symlink there is refused).
void write_solver_md(const std::string& out, const std::string& text) {
  AtomicFile f((std::filesystem::path(out) / "solver.md").string());
  f.stream() << text;
  f.commit();
}

}  // namespace

int bench_solver_command(const BenchSolverOptions& o) {
  check_output_folder(o.out);
  // Before the two runs, not after them.
  refuse_non_regular_output((std::filesystem::path(o.out) / "solver.md").string(), "--out");
  std::filesystem::create_directories(o.out);
  Side sides[2] = {{"A", o.a_sets, {}, {}, 0, 0}, {"B", o.b_sets, {}, {}, 0, 0}};
  // Both strategies run even when one stops: a strategy that cannot
  // converge is a result, and the other one's run (the twin a study over
  // packings needs) is still worth having.
  int failed_rc = 0;
  std::ostringstream failures;
  for (Side& s : sides) {
    RunOptions run;
    run.scene = o.scene;
    run.out = (std::filesystem::path(o.out) / (s.label == "A" ? "a" : "b")).string();
    run.sets = s.sets;
    run.preset = o.preset;
    std::fprintf(stderr, "bench solver: strategy %s: femxdem run %s %s\n", s.label.c_str(),
                 o.scene.c_str(), joined(s.sets).c_str());
    const auto t0 = std::chrono::steady_clock::now();
    int rc = 0;
    try {
      rc = run_command(run);
    } catch (const SimulationError& e) {  // a step that cannot converge (run_command kept failed/)
      std::fprintf(stderr, "femxdem: simulation failed: %s\n", e.what());
      rc = 3;
    }
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (rc != 0) {
      failures << "strategy " << s.label << " (" << joined(s.sets) << ") failed after " << s.seconds
               << " s (exit " << rc << ", the message is on stderr; its converged steps are in "
               << run.out << "/failed)\n";
      std::fprintf(stderr, "bench solver: strategy %s failed (exit %d)\n", s.label.c_str(), rc);
      if (failed_rc == 0) failed_rc = rc;
      continue;
    }
    s.data = analysis::load_run(run.out);
    if (s.data.steps.empty()) throw InputError("bench solver: " + run.out + " has no Gauss output");
    s.band = analysis::band_at(s.data, s.data.steps.size() - 1);
    for (double c : s.data.converged)
      if (c == 0) ++s.flagged;
  }
  if (failed_rc != 0) {
    std::ostringstream md;
    md << "# bench solver: " << o.scene << "\n\n" << failures.str() << "\nno comparison\n";
    write_solver_md(o.out, md.str());
    std::fprintf(stderr, "bench solver: no comparison\n");
    return failed_rc;
  }
  const Side &a = sides[0], &b = sides[1];
  std::vector<int> both, either;
  std::set_intersection(a.band.elements.begin(), a.band.elements.end(), b.band.elements.begin(),
                        b.band.elements.end(), std::back_inserter(both));
  std::set_union(a.band.elements.begin(), a.band.elements.end(), b.band.elements.begin(),
                 b.band.elements.end(), std::back_inserter(either));
  const double common = either.empty() ? 0 : double(both.size()) / double(either.size());
  double dq = 0, dq_eps = 0;
  for (std::size_t k = 1; k < a.data.eps11.size(); ++k) {
    const double qb = interpolate(b.data.eps11, b.data.q_over_sigma3, a.data.eps11[k]);
    if (!std::isfinite(qb)) continue;
    const double qa = a.data.q_over_sigma3[k];
    const double d = std::fabs(qa - qb) / std::max(std::fabs(qa), std::fabs(qb));
    if (d > dq) {
      dq = d;
      dq_eps = a.data.eps11[k];
    }
  }
  // A band is an axis: 179° and 1° differ by 2°.
  double dangle = std::fabs(a.band.angle_deg - b.band.angle_deg);
  dangle = std::min(dangle, 180 - dangle);

  std::ostringstream md;
  md.precision(4);
  md << "# bench solver: " << o.scene << (o.preset.empty() ? "" : " --preset " + o.preset)
     << "\n\n";
  md << "| | strategy | wall [s] | steps | flagged | peak q/σ3 | q/σ3 at the end | band elements | "
        "segments | angle [°] | width [m] |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Side& s : sides) {
    const auto& q = s.data.q_over_sigma3;
    md << "| " << s.label << " | " << joined(s.sets) << " | " << s.seconds << " | " << q.size() - 1
       << " | " << s.flagged << " | " << *std::max_element(q.begin(), q.end()) << " | " << q.back()
       << " | " << elements_list(s.band.elements) << " | " << s.band.segments << " | "
       << s.band.angle_deg << " | " << s.band.width << " |\n";
  }
  md << "\nband elements in common (|A∩B| / |A∪B|, at ε11 = " << 100 * a.data.step_eps11.back()
     << " %): " << 100 * common << " %\n";
  md << "angle difference (main segments): " << dangle << "°\n";
  md << "largest difference in q/σ3: " << 100 * dq << " % (at ε11 = " << 100 * dq_eps << " %)\n";
  // The two curves side by side, every 0.5 % of ε11 that both reached.
  md << "\n| ε11 [%] | q/σ3 A | q/σ3 B | difference |\n|---|---|---|---|\n";
  for (int k = 1; k <= 12; ++k) {
    const double e = 0.005 * k;
    const double qa = interpolate(a.data.eps11, a.data.q_over_sigma3, e);
    const double qb = interpolate(b.data.eps11, b.data.q_over_sigma3, e);
    if (!std::isfinite(qa) || !std::isfinite(qb)) break;
    md << "| " << 100 * e << " | " << qa << " | " << qb << " | "
       << 100 * std::fabs(qa - qb) / std::max(std::fabs(qa), std::fabs(qb)) << " % |\n";
  }
  const std::string text = md.str();
  std::fputs(text.c_str(), stdout);
  write_solver_md(o.out, text);
  std::printf("band_common %.4f\nangle_difference_deg %.3f\nmax_q_difference %.4f\nflagged %d %d\n",
              common, dangle, dq, a.flagged, b.flagged);
  return 0;
}

Command add_bench_solver_command(CLI::App& bench) {
  auto o = std::make_shared<BenchSolverOptions>();
  CLI::App* cmd = bench.add_subcommand(
      "solver",
      "One scene, two converging strategies: band and q/sigma3 compared (docs/solver.md)");
  cmd->add_option("--scene", o->scene, "Macro scene (default cgm2-teaching)");
  cmd->add_option("--preset", o->preset, "Preset applied to the scene");
  cmd->add_option("--out", o->out, "Output folder (default out/bench-solver)");
  cmd->add_option("--a", o->a_sets, "Strategy A: a key=value override (repeatable)");
  cmd->add_option("--b", o->b_sets,
                  "Strategy B: a key=value override (repeatable; default "
                  "macro.tangent.operator=cto: the CTO at every iteration)");
  return {cmd, [o] { return bench_solver_command(*o); }};
}

}  // namespace femxdem::cli
