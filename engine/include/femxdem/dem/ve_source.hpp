#pragma once
// What holds one committed Volume Element per Gauss point — the DEM material
// of a macro run — as the views, recorders and checkpoint checks read it.
// They depend on this interface, not on the concrete coupling
// (coupling/dem_material.hpp), and reach it from any fem::Material through
// fem::Material::ve_source() without a cast.
#include <cstdint>

#include "femxdem/dem/model.hpp"
#include "femxdem/dem/state.hpp"

namespace femxdem::dem {

class VeSource {
 public:
  // The committed VE of Gauss point `point` (global index 4·e + g).
  virtual const VeState& committed(int point) const = 0;
  // The model shared by the points (the imperfection element may use another).
  virtual const VeModel& model() const = 0;
  // VE increments computed so far (trials, perturbations and commits alike):
  // the cost of a step in VE calls is the difference over it.
  virtual std::int64_t ve_calls() const = 0;

 protected:
  ~VeSource() = default;  // not owned through this interface
};

}  // namespace femxdem::dem
