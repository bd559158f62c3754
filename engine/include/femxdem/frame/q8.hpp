#pragma once
// The 8-node serendipity quadrilateral as the explorer sees it: node order
// corner 0..3 counter-clockwise, then mid-side 4..7 with mid-side k+4 between
// corners k and k+1 (mod 4). Reference square ξ, η ∈ [−1, 1], corner 0 at (−1, −1).
#include <array>
#include <cstdint>

#include "femxdem/linalg.hpp"

namespace femxdem::frame {

using Q8Nodes = std::array<Vec2, 8>;
using Q8Connectivity = std::array<std::int32_t, 8>;

// Reference coordinates of the 8 nodes: fem::kQ8Nodes (fem/q8.hpp), as
// compile-time constants for the frame builders.
inline constexpr double kQ8Xi[8] = {-1, 1, 1, -1, 0, 1, 0, -1};
inline constexpr double kQ8Eta[8] = {-1, -1, 1, 1, -1, 0, 1, 0};

// Shape functions N[8]: fem::q8_shape, the solver's element.
void q8_shape(double xi, double eta, double n[8]);
// x(ξ, η) = Σ N_k x_k.
Vec2 q8_map(const Q8Nodes& x, double xi, double eta);
// Inverse isoparametric map by Newton's method from the element centre.
// Returns false if it did not converge; ξ, η may lie outside [−1, 1].
bool q8_inverse(const Q8Nodes& x, const Vec2& p, double& xi, double& eta);

// Fan of 8 triangles around the element centre (index 8) through the
// mid-side nodes: (8, 0, 4), (8, 4, 1), (8, 1, 5), ... (8, 7, 0).
// kQ8Fan[t] lists local node ids; triangles 2k−1 and 2k (mod 8) touch corner k.
inline constexpr int kQ8Fan[8][3] = {{8, 0, 4}, {8, 4, 1}, {8, 1, 5}, {8, 5, 2},
                                     {8, 2, 6}, {8, 6, 3}, {8, 3, 7}, {8, 7, 0}};
// Closed outline through the mid-side nodes.
inline constexpr int kQ8Outline[8] = {0, 4, 1, 5, 2, 6, 3, 7};

}  // namespace femxdem::frame
