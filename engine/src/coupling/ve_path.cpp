#include "femxdem/coupling/ve_path.hpp"

#include "femxdem/error.hpp"

namespace femxdem {

dem::IncrementReport apply_ve_increment(const dem::VeModel& model, dem::VeState& state,
                                        const Mat2& dF, const dem::DriverSettings& driver) {
  dem::VeWorkspace ws;
  return dem::apply_increment(model, state, ws, dF, driver);
}

void apply_ve_path(const dem::VeModel& model, dem::VeState& state, std::span<const Mat2> path,
                   const dem::DriverSettings& driver, const std::atomic<bool>* stop) {
  for (const Mat2& dF : path) {
    if (stop && stop->load(std::memory_order_relaxed)) throw RunStopped();
    apply_ve_increment(model, state, dF, driver);
  }
}

dem::VeState point_start_state(const dem::VeState& prepared, bool weak, double weak_pstar_factor) {
  dem::VeState s = prepared;
  if (weak)
    for (double& ps : s.bonds.pstar) ps *= weak_pstar_factor;
  return s;
}

}  // namespace femxdem
