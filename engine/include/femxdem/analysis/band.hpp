#pragma once
// Shear band detection on the macro mesh (docs/analysis.md "Shear band").
//
// Criterion: an element is in the band when its strain invariant (the mean
// of its Gauss points' eps_invariant) exceeds mean + k·std of that value over
// all elements (k = 1 by default). A field with std ≤ 1e-12·|mean| (a
// homogeneous specimen) has no band.
//
// Segments: the band elements fall into connected parts (two elements are
// neighbours when their centroids are closer than 1.7 cell sizes, the cell
// size being √(specimen area / number of elements): side and corner
// neighbours of a structured mesh, even deformed, and never two cells
// apart). A band reflected at a platen shows as two parallel parts; one
// axis through both would point between them. The orientation, width and
// length are those of the main segment: the part with the largest area.
//
// Orientation: the principal (major) axis of the area-weighted second moment
// of the main segment's centroids; angle_deg is its inclination from the
// horizontal x axis in [0°, 180°) (45° rises to the right, 135° to the left).
//
// Width: the main segment's area divided by the length of its axis line
// inside the specimen (the chord through its centroid at that angle, clipped
// to the specimen's bounding box). For a straight band of width w that
// crosses the specimen, area = w·chord exactly.
#include <array>
#include <cstdint>
#include <vector>

#include "femxdem/linalg.hpp"

namespace femxdem::analysis {

struct Box {
  double xmin = 0, ymin = 0, xmax = 0, ymax = 0;
};

struct Band {
  std::vector<int> elements;   // 0-based, ascending: every element above the threshold
  double threshold = 0;        // mean + k·std of the element values
  std::vector<int> segment;    // the main segment's elements (0-based, ascending)
  int segments = 0;            // number of connected parts of `elements`
  double angle_deg = 0;        // main segment; NaN when it has fewer than 2 elements
  double width = 0;            // [m], main segment; NaN when it has fewer than 2 elements
  double length = 0;           // chord [m] of the main segment's axis
  double area = 0;             // Σ main segment element areas [m²]
  Vec2 centre = Vec2::Zero();  // area-weighted centroid of the main segment
  bool empty() const { return elements.empty(); }
};

// centroid, value, area: one per element. Throws InputError on size mismatch.
Band detect_band(const std::vector<Vec2>& centroid, const std::vector<double>& value,
                 const std::vector<double>& area, const Box& specimen, double k = 1.0);

// The band of a Q8 mesh from a Gauss-point field (4 points per element,
// element e owning [4e, 4e + 4)): element value = mean of its points, centroid
// = mean of their positions, area from the nodes (q8_polygon_area), specimen
// box = the nodes' bounding box. Without nodes, unit areas and the box of the
// centroids grown by half their spacing (a structured square mesh's box).
Band detect_band_on_mesh(const std::vector<Vec2>& nodes,
                         const std::vector<std::array<std::int32_t, 8>>& elements,
                         const std::vector<Vec2>& gauss, const std::vector<double>& gauss_value,
                         double k = 1.0);

// The smallest box holding every point (an inverted, empty box for none).
Box bounding_box(const std::vector<Vec2>& points);

// Length of the line through p at angle_deg inside the box (0 if p is outside).
double chord_length(const Box& box, const Vec2& p, double angle_deg);

// Outline of a set of Q8 elements: the element sides (corner, mid-side,
// corner node ids) that belong to exactly one element of the set, i.e. the
// band's boundary against the rest of the mesh and the specimen's edge.
// Node order of each element: q8.hpp (corners 0–3 counter-clockwise, mid-side k+4
// between corners k and k+1).
std::vector<std::array<std::int32_t, 3>> outline_sides(
    const std::vector<std::array<std::int32_t, 8>>& elements, const std::vector<int>& set);

// Area of a Q8 element from its 8 nodes, as the polygon through corners and
// mid-side nodes (exact for straight sides).
double q8_polygon_area(const std::array<Vec2, 8>& x);

}  // namespace femxdem::analysis
