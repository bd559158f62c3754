#pragma once
// What the DEM material's VE calls have cost so far: the counters a run
// prints, the benchmarks compare and a distribution's worker hands back per
// request.
#include <cstdint>

namespace femxdem {

struct DemMaterialStats {
  std::int64_t ve_calls = 0;      // VE increments computed (trials)
  std::int64_t dem_steps = 0;     // DEM steps in those calls
  std::int64_t capped_calls = 0;  // increments whose relaxation hit max_relax_steps
  std::int64_t skipped = 0;       // trials answered by the elastic operator (elastic skip)
};

}  // namespace femxdem
