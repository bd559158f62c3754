#pragma once
// Structured mesh of 8-node serendipity quadrilaterals (Q8) on a W × H
// rectangle [0, W] × [0, H] (x horizontal = lateral, y vertical = axial).
//
// Node numbering (0-based, row by row from the bottom-left, left to right):
// node rows r = 0 … 2·ny alternate between
//   even rows r = 2j, y = j·dy:      2·nx + 1 nodes at x = i·dx/2 (corners and
//                                    midsides of horizontal edges);
//   odd rows  r = 2j + 1, y = (j+½)·dy: nx + 1 nodes at x = i·dx (midsides of
//                                    vertical edges).
// Total (ny + 1)(2nx + 1) + ny(nx + 1) nodes; DOF 2·n is ux, 2·n + 1 is uy.
//
// Element numbering: row by row from the bottom-left; element (column i, row
// j) has index e = j·nx + i (0-based, used in arrays) and id e + 1 (1-based,
// used in files, as in the paper's figure: a 5 × 10 mesh has ids 1 … 50).
//
// Local node order in an element (the VTK_QUADRATIC_QUAD order):
//   0 (−1,−1)  1 (+1,−1)  2 (+1,+1)  3 (−1,+1)   corners, counter-clockwise
//   4 (0,−1)   5 (+1,0)   6 (0,+1)   7 (−1,0)    midsides of edges 0-1, 1-2, 2-3, 3-0
//
// Gauss points: 4 per element, global index p = 4·e + g, see q8.hpp for g.
#include <array>
#include <vector>

#include "femxdem/linalg.hpp"

namespace femxdem::fem {

using Element = std::array<int, 8>;  // node indices in the local order above
using Edge3 = std::array<int, 3>;    // end, midside, end: boundary order (see below)

struct Mesh {
  int nx = 0, ny = 0;          // elements along x and y
  double width = 0;            // W [m]
  double height = 0;           // H [m]
  std::vector<Vec2> x0;        // [nodes] initial coordinates [m]
  std::vector<Element> elements;  // [elements]
  // Node sets, each sorted along its side (base/top left to right, left/right
  // bottom to top). Corner nodes belong to two sets.
  std::vector<int> base, top, left, right;
  // Lateral boundary edges, nodes ordered so that the boundary is run
  // counter-clockwise (right side upwards, left side downwards): the outward
  // normal is then n·ds = (dy, −dx).
  std::vector<Edge3> left_edges, right_edges;

  int node_count() const { return static_cast<int>(x0.size()); }
  int element_count() const { return static_cast<int>(elements.size()); }
  int dof_count() const { return 2 * node_count(); }
  int gauss_count() const { return 4 * element_count(); }
};

// Builds the structured mesh. Throws InputError unless width, height > 0 and
// 1 ≤ nx, ny ≤ 1000.
Mesh make_structured_mesh(double width, double height, int nx, int ny);

// Index of the node of even row r (0 … 2·ny) and position i (0 … 2·nx), or of
// odd row r and position i (0 … nx).
int mesh_node_index(const Mesh& mesh, int row, int i);

// 0-based element index of element (column i, row j).
inline int mesh_element_index(const Mesh& mesh, int i, int j) { return j * mesh.nx + i; }

// The base node that carries ux = 0 for the biaxial test: the middle of the
// base, x = W/2 (it exists because a base row has 2·nx + 1 nodes, an odd
// number), so a homogeneous solution stays symmetric about x = W/2.
int mesh_base_anchor(const Mesh& mesh);

// Coordinates of the element's nodes from a node-coordinate array.
Eigen::Matrix<double, 8, 2> element_coordinates(const std::vector<Vec2>& x, const Element& el);

}  // namespace femxdem::fem
