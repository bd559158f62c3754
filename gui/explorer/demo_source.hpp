#pragma once
// TEMPORARY: a simulation source that animates constructed data (demo mesh
// and VE of gui/demo) so the explorer can be built and tested before the
// coupled FEM×DEM stepping API exists. Replace by a source driving the real
// engine; nothing here is physics.
#include <memory>

#include "femxdem/demo/demo_data.hpp"
#include "sim_source.hpp"

namespace femxdem::explorer {

class DemoSource final : public SimulationSource {
 public:
  // nx × ny elements; `steps` increments to ε11 = 6 %; `step_ms` of fake work per step.
  DemoSource(int nx, int ny, int steps, int step_ms);
  std::string name() const override { return "demo (temporary, not physics)"; }
  void reset() override;
  bool step() override;
  void select(std::int32_t gp) override { selected_ = gp; }
  void snapshot(SimSnapshot& out) const override;

 private:
  int nx_, ny_, steps_, step_ms_;
  int k_ = 0;
  std::int32_t selected_ = -1;
  demo::DemoMesh mesh_;
  VeState ve_base_;
  double last_ms_ = 0;
  std::vector<double> hist_e_, hist_q_, hist_ev_;
};

}  // namespace femxdem::explorer
