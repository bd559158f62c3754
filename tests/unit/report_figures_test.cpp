// The report's figures and numbers (femxdem/report/figures.hpp) from runs made
// by hand: the numbers against their definitions, the figures' order and what
// a run without Gauss-point data can and cannot show.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <variant>
#include <vector>

#include "femxdem/report/figures.hpp"

using namespace femxdem;

namespace {

// A macro.csv-only run: q/sigma3 rises linearly to 3 at e11 = 1 %, then falls
// linearly to 1 at 2 % and stays there to 5 %; every row converged but row 3.
analysis::RunData hand_run(const std::string& dir) {
  analysis::RunData r;
  r.dir = dir;
  for (int k = 0; k <= 50; ++k) {
    const double e = 0.001 * k;
    const double q = e <= 0.01 ? 300 * e : e <= 0.02 ? 3 - 200 * (e - 0.01) : 1.0;
    r.eps11.push_back(e);
    r.q_over_sigma3.push_back(q);
    r.eps_v.push_back(-0.1 * e);
    r.converged.push_back(k == 3 ? 0.0 : 1.0);
  }
  return r;
}

}  // namespace

TEST_CASE("report: the numbers of a run made by hand", "[report]") {
  const analysis::RunData r = hand_run("a");
  const report::RunNumbers n = report::compute_numbers(r);
  CHECK(n.peak.q_over_sigma3 == Approx(3.0));
  CHECK(n.peak.index == 10);
  CHECK(n.peak.eps11 == Approx(0.01));
  CHECK(n.rows == 50);              // the rows after step 0
  CHECK(n.flagged_rows == 1);       // row 3
  CHECK(n.plateau == Approx(1.0));  // the last 20 % of the loading: q/sigma3 = 1 there
  CHECK_FALSE(n.has_gauss);
}

TEST_CASE("report: the figures in the paper's order, those without data skipped", "[report]") {
  const std::vector<analysis::RunData> runs{hand_run("a"), hand_run("b")};
  const report::RunNumbers n = report::compute_numbers(runs[0]);
  const std::vector<report::Figure> figs =
      report::build_figures(runs, {"run a", "run b"}, n, {0.3, 6.0});
  REQUIRE(figs.size() == 11);
  for (std::size_t k = 1; k < figs.size(); ++k) CHECK(figs[k - 1].file < figs[k].file);
  // Fig. 5 needs macro.csv only: q/sigma3 and e_v, one series per run.
  const report::Figure& f5 = figs.front();
  CHECK(f5.file == "fig05_response.png");
  CHECK(f5.skipped.empty());
  REQUIRE(f5.panels.size() == 2);
  const auto& q = std::get<frame::PlotFrame>(f5.panels[0]);
  REQUIRE(q.series.size() == 2);
  CHECK(q.series[1].label == "run b");
  CHECK(q.series[0].y == runs[0].q_over_sigma3);
  // The maps, the VE pictures and the Gauss-point histories need gauss.csv:
  // skipped, each saying why.
  int skipped = 0;
  for (const report::Figure& f : figs) {
    if (f.file == "fig05_response.png") continue;
    if (!f.skipped.empty()) ++skipped;
  }
  CHECK(skipped == 10);
}
