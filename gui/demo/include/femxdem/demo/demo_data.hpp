#pragma once
// TEST DATA for the renderer, not physics: a constructed Q8 mesh that deforms
// into a 45° band and a constructed VE (triangular packing of discs with
// meso-grains and bonds) whose cell shears and whose bonds break as a
// parameter t goes from 0 to 1. It exercises every feature of the views with
// fixed, GL-independent input. Used by the pixel tests (whose reference images
// depend on it: change it and regenerate tests/data/ref) and
// femxdem_render_demo. The explorer and `femxdem run --frames` show the real
// coupled run (femxdem/frame/run_view.hpp), never this.
#include <vector>

#include "femxdem/dem/state.hpp"
#include "femxdem/frame/frame_set.hpp"
#include "femxdem/frame/q8.hpp"

namespace femxdem::demo {

struct DemoMesh {
  std::vector<Vec2> reference;  // undeformed nodes
  std::vector<Vec2> nodes;      // current nodes
  std::vector<frame::Q8Connectivity> elements;
  std::vector<Vec2> gauss_ref;  // [ne·4] tensor order (−,−) (+,−) (−,+) (+,+)
  std::vector<Vec2> gauss;      // current positions
  int nx = 0, ny = 0;
  double width = 0, height = 0;
};

// Structured nx × ny mesh of Q8 elements on [0, width] × [0, height] with
// 2×2 Gauss points per element.
DemoMesh make_mesh(int nx, int ny, double width, double height);
// Deformed shape at t ∈ [0, 1]: vertical shortening, lateral bulging and a
// slip along a 45° band through the centre.
void deform_mesh(DemoMesh& m, double t);
// A made-up "second strain invariant" per Gauss point: grows in the band.
std::vector<double> demo_gauss_field(const DemoMesh& m, double t);

// Periodic triangular packing of nx × ny discs (ny even), radius ≈ r, with
// meso-grains of block_x × block_y discs bonded strongly inside and weakly
// between, and every touching pair a contact.
dem::VeState make_ve(int nx, int ny, double r, int block_x, int block_y, std::uint64_t seed);
// Cell shear/compression, normal forces and bond breakage at t ∈ [0, 1],
// from the t = 0 state `base` (same arrays, values rewritten).
void animate_ve(const dem::VeState& base, dem::VeState& s, double t);

// Axial strain [%] of the demo at t (0 … 6 %) and made-up macro curves.
double demo_strain(double t);
double demo_q_ratio(double eps11);  // q/σ3: peak near 1.15 %, softening, plateau
double demo_eps_v(double eps11);    // εv [%], dilatant

// A complete small frame set (macro + VE + plot) at t, as the render demo
// and the reference-image tests draw it.
frame::FrameSet demo_frame_set(double t, int selected_gp = 5);

}  // namespace femxdem::demo
