#pragma once
// What the explorer needs from a simulation, whatever computes it: one step
// at a time, and a snapshot of plain frame inputs. The coupled FEM×DEM API
// will get an implementation of this interface; until then DemoSource
// (demo_source.hpp, temporary) animates constructed data.
#include <cstdint>
#include <string>
#include <vector>

#include "femxdem/frame/plot.hpp"
#include "femxdem/frame/q8.hpp"
#include "femxdem/frame/types.hpp"
#include "femxdem/ve_state.hpp"

namespace femxdem::explorer {

struct PlotData {
  std::string title, xlabel, ylabel;
  std::vector<frame::PlotSeries> series;
};

// A consistent copy of everything the views show, taken between two steps.
struct SimSnapshot {
  std::uint64_t version = 0;       // bumped by the simulation thread on each publish
  std::int64_t step = 0;           // increments done
  double eps11 = 0;                // axial strain [%]
  bool finished = false;
  // Macro mesh.
  std::vector<Vec2> nodes;                        // current positions
  std::vector<frame::Q8Connectivity> elements;
  std::vector<Vec2> gauss_points;                 // [ne·ngp]
  std::vector<std::string> field_names;
  std::vector<std::vector<double>> fields;        // [field][gauss point]
  std::vector<frame::Arrow> arrows;
  // The selected Gauss point and its VE.
  std::int32_t selected_gp = -1;
  bool has_ve = false;
  VeState ve;
  std::vector<std::int32_t> fragments;            // [N] or empty
  // Plots: global response and the selected point's history.
  std::vector<PlotData> plots;
  // Cost of the last step.
  double step_ms = 0;
  int iterations = 0;
};

class SimulationSource {
 public:
  virtual ~SimulationSource() = default;
  virtual std::string name() const = 0;
  virtual void reset() = 0;
  // One increment; returns false once the run is over (nothing done).
  virtual bool step() = 0;
  // The Gauss point whose VE the snapshots carry (−1: none).
  virtual void select(std::int32_t gp) = 0;
  virtual void snapshot(SimSnapshot& out) const = 0;
};

}  // namespace femxdem::explorer
