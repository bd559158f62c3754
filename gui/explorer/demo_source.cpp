#include "demo_source.hpp"

#include <chrono>
#include <cmath>
#include <thread>

#include "femxdem/ve_measures.hpp"

namespace femxdem::explorer {

DemoSource::DemoSource(int nx, int ny, int steps, int step_ms)
    : nx_(nx), ny_(ny), steps_(steps), step_ms_(step_ms) {
  ve_base_ = demo::make_ve(12, 10, 1.0, 4, 3, 7);
  reset();
}

void DemoSource::reset() {
  k_ = 0;
  mesh_ = demo::make_mesh(nx_, ny_, 1.0, 2.0);
  hist_e_ = {0};
  hist_q_ = {0};
  hist_ev_ = {0};
}

bool DemoSource::step() {
  if (k_ >= steps_) return false;
  const auto t0 = std::chrono::steady_clock::now();
  ++k_;
  const double t = static_cast<double>(k_) / steps_;
  demo::deform_mesh(mesh_, t);
  std::this_thread::sleep_for(std::chrono::milliseconds(step_ms_));  // stands in for the solver
  const double e = demo::demo_strain(t);
  hist_e_.push_back(e);
  hist_q_.push_back(demo::demo_q_ratio(e));
  hist_ev_.push_back(demo::demo_eps_v(e));
  last_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return true;
}

void DemoSource::snapshot(SimSnapshot& out) const {
  const double t = static_cast<double>(k_) / steps_;
  out.step = k_;
  out.eps11 = demo::demo_strain(t);
  out.finished = k_ >= steps_;
  out.nodes = mesh_.nodes;
  out.elements = mesh_.elements;
  out.gauss_points = mesh_.gauss;
  const auto inv = demo::demo_gauss_field(mesh_, t);
  std::vector<double> vr(inv.size()), beta(inv.size());
  for (std::size_t g = 0; g < inv.size(); ++g) {
    vr[g] = 0.2 + 1.5 * inv[g];
    beta[g] = 20 * std::sin(37.0 * static_cast<double>(g)) * inv[g];
  }
  out.field_names = {"strain invariant (demo)", "void ratio (demo)", "beta [deg] (demo)"};
  out.fields = {inv, vr, beta};
  out.arrows = frame::biaxial_arrows(mesh_.nodes, 5);
  out.selected_gp = selected_;
  out.has_ve = selected_ >= 0 && static_cast<std::size_t>(selected_) < mesh_.gauss.size();
  if (out.has_ve) {
    // Every Gauss point shows the same demo VE, advanced faster inside the band.
    const double local = std::min(1.0, t * (0.6 + 8 * inv[static_cast<std::size_t>(selected_)]));
    demo::animate_ve(ve_base_, out.ve, local);
    const auto fr = fragmentation(out.ve).fragment_of_disc;
    out.fragments.assign(fr.begin(), fr.end());
  } else {
    out.fragments.clear();
  }
  out.plots.clear();
  PlotData global{"global response (demo)", "e11 [%]", "", {}};
  global.series.push_back({"q/s3", {30, 80, 200, 255}, hist_e_, hist_q_, k_});
  global.series.push_back({"ev [%]", {200, 120, 0, 255}, hist_e_, hist_ev_, k_});
  out.plots.push_back(std::move(global));
  out.step_ms = last_ms_;
  out.iterations = k_ > 0 ? 3 + k_ % 4 : 0;
}

}  // namespace femxdem::explorer
