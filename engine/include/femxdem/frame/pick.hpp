#pragma once
// Picking a Gauss point: a CPU query in world coordinates (Polyscope style),
// deterministic and testable without GL.
#include <limits>
#include <vector>

#include "femxdem/frame/macro.hpp"
#include "femxdem/frame/q8.hpp"
#include "femxdem/linalg.hpp"

namespace femxdem::frame {

struct PickResult {
  bool hit = false;
  std::int32_t element = -1;      // element containing the point
  std::int32_t gauss_point = -1;  // global Gauss-point index (element·ngp + local)
  std::int32_t local_gp = -1;     // index inside the element
  Vec2 world = Vec2::Zero();      // the queried point
  Vec2 gp_world = Vec2::Zero();   // position of the picked Gauss point
  double xi = 0, eta = 0;         // reference coordinates of the point in the element
};

// Element containing `p` (inverse isoparametric mapping; lowest element id
// wins on shared edges), then the nearest of its Gauss points. gauss_points
// holds ne·ngp positions, element e owning [e·ngp, (e+1)·ngp).
PickResult pick_gauss_point(const std::vector<Vec2>& nodes,
                            const std::vector<Q8Connectivity>& elements,
                            const std::vector<Vec2>& gauss_points, const Vec2& p);

// A field's value where the cursor is (the hover read-out): a Gauss field's
// at the picked Gauss point; a node field's at the node of the picked
// element nearest the queried point (never by Gauss-point index: node and
// Gauss arrays differ in length). ok is false on a miss, or when the index
// lies outside the field's values.
struct FieldReadout {
  bool ok = false;
  double value = std::numeric_limits<double>::quiet_NaN();
  FieldLocation location = FieldLocation::Gauss;
  std::int32_t index = -1;  // the Gauss point or the node read
};
FieldReadout field_readout(const MacroField& field, const std::vector<Vec2>& nodes,
                           const std::vector<Q8Connectivity>& elements, const PickResult& pick);

}  // namespace femxdem::frame
