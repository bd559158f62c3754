#include "report_solver.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include "femxdem/analysis/series.hpp"

namespace femxdem::cli {

namespace {

std::string fmt(double v, const char* f = "%.3g") {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// Median and maximum of the finite values (NaN, NaN if none).
std::pair<double, double> median_max(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return {NAN, NAN};
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  const double med = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  return {med, v.back()};
}

}  // namespace

std::string solver_markdown(const analysis::RunData& r) {
  const std::size_t rows = r.eps11.size();
  bool restart = false, frozen = false;
  for (std::size_t k = 1; k < rows; ++k) {
    restart = restart || std::isfinite(r.restart_force_ratio[k]);
    frozen = frozen || r.aeo_frozen[k] == 1;
  }
  if (!restart && !frozen) return "";
  std::ostringstream md;
  md << "\n## Solver: path error and frozen operator\n\n";
  const analysis::Peak peak = analysis::find_peak(r.eps11, r.q_over_sigma3);
  if (restart) {
    // Rows up to the peak row, and after it.
    std::vector<double> pre, post;
    for (std::size_t k = 1; k < rows; ++k)
      (static_cast<int>(k) <= peak.index ? pre : post).push_back(r.restart_force_ratio[k]);
    const auto [pre_med, pre_max] = median_max(pre);
    const auto [post_med, post_max] = median_max(post);
    md << "Path error (`restart_force_ratio`: FNORM/RNORM of each converged increment re-run in "
          "one ramp from the committed state, `newton.restart_check`; docs/solver.md):\n\n"
       << "| steps | median | max |\n|---|---|---|\n"
       << "| up to the peak (e11 <= " << fmt(100 * peak.eps11, "%.3g") << " %) | " << fmt(pre_med)
       << " | " << fmt(pre_max) << " |\n"
       << "| after the peak | " << fmt(post_med) << " | " << fmt(post_max) << " |\n\n";
    md << "| step | e11 [%] | q/sigma3 | restart_force_ratio |\n|---|---|---|---|\n";
    for (std::size_t k = 1; k < rows; ++k)
      md << "| " << k << " | " << fmt(100 * r.eps11[k], "%.4g") << " | "
         << fmt(r.q_over_sigma3[k], "%.4g") << " | " << fmt(r.restart_force_ratio[k]) << " |\n";
    md << "\n";
  }
  if (frozen) {
    // Each change of aeo_frozen: a freeze (the running maximum of q before
    // it is the level it froze at) or a refresh (q climbed past that level).
    md << "Frozen operator (`aeo_frozen`, `tangent.freeze`):\n\n"
       << "| row | e11 [%] | q/sigma3 | event | running max of q/sigma3 |\n|---|---|---|---|---|\n";
    double q_max = -INFINITY, level = NAN, after = -INFINITY;
    bool was = false;
    for (std::size_t k = 1; k < rows; ++k) {
      const bool now = r.aeo_frozen[k] == 1;
      q_max = std::max(q_max, r.q_over_sigma3[k]);
      if (now != was)
        md << "| " << k << " | " << fmt(100 * r.eps11[k], "%.4g") << " | "
           << fmt(r.q_over_sigma3[k], "%.4g") << " | " << (now ? "freeze" : "refresh") << " | "
           << fmt(q_max, "%.4g") << " |\n";
      if (now && !was) {
        level = q_max;
        after = -INFINITY;
      }
      if (now && was) after = std::max(after, r.q_over_sigma3[k]);
      was = now;
    }
    md << "\nSince the last freeze the largest q/sigma3 is " << fmt(after, "%.4g") << ", "
       << fmt(after / level, "%.4g") << " x the largest before it (" << fmt(level, "%.4g")
       << ").\n";
  }
  return md.str();
}

}  // namespace femxdem::cli
