#pragma once
// The mutable state of one Volume Element: a periodic cell of discs with its
// contacts and cemented bonds. Everything that influences the future of the
// simulation lives here (MuJoCo's mjData idea), so copying a VeState is a
// complete save point: the macro solver re-runs increments from a committed
// copy and gets bit-identical results.
//
// Layout: structure of arrays, one vector per field. Sizes: N discs, C
// neighbour-list pairs (candidates, touching or not), B bonds ever made.
#include <cstdint>
#include <vector>

#include "femxdem/linalg.hpp"

namespace femxdem::dem {

struct DiscArrays {
  std::vector<double> sx, sy;          // [N] reduced coordinates in the cell (x = h·s)
  std::vector<double> vx, vy;          // [N] velocity relative to the affine field [m/s]
  std::vector<double> omega;           // [N] spin relative to the affine spin [rad/s]
  std::vector<double> theta;           // [N] total rotation since the packing was made [rad]
  std::vector<double> dtheta;          // [N] total rotation during the last step [rad]
  std::vector<double> r;               // [N] radius [m]
  std::vector<double> inv_mass;        // [N] 1/m, m = ρ·π·r² per unit thickness [1/kg]
  std::vector<double> inv_inertia;     // [N] 1/I, I = m·r²/2 [1/(kg·m²)]
  std::vector<double> fx, fy, torque;  // [N] resultant of the last force evaluation
  std::vector<std::int32_t> cluster;   // [N] meso-grain id, −1 for a single disc

  std::size_t size() const { return r.size(); }
  void resize(std::size_t n);
};

// Every bond ever assigned; intact or broken. Sorted by (i, j), i < j.
struct BondArrays {
  std::vector<std::int32_t> i, j;         // [B] disc indices
  std::vector<double> pstar;              // [B] p*: strength |fn0| = p*·ā·σ3
  std::vector<std::uint8_t> strong;       // [B] 1 for a strong (meso-grain) bond, 0 for weak
  std::vector<std::uint8_t> broken;       // [B] 1 once ζ ≥ 0 was reached (irreversible)
  std::vector<std::int32_t> broken_step;  // [B] DEM step of breakage, −1 if intact

  std::size_t size() const { return i.size(); }
  void push(std::int32_t a, std::int32_t b, double p, bool is_strong);
};

// Neighbour-list pairs, sorted by (i, j) with i < j. A pair is a candidate
// within the skin; it is "active" while touching or bonded.
struct ContactArrays {
  std::vector<std::int32_t> i, j;      // [C] disc indices
  std::vector<std::int32_t> shx, shy;  // [C] periodic image of j: s_j + (shx, shy)
  std::vector<std::int32_t> bond;      // [C] index of an intact bond, or −1
  std::vector<std::uint8_t> active;    // [C] 1 if the pair interacted in the last step
  std::vector<double> ft, m;           // [C] history: tangential force, rolling moment
  std::vector<double> fn;              // [C] normal force of the last step (tension < 0)
  std::vector<double> bx, by;          // [C] branch vector at the last step [m]

  std::size_t size() const { return i.size(); }
  void resize(std::size_t n);
};

// Where the discs and the cell were when the neighbour list was built.
struct NeighborReference {
  std::vector<double> sx, sy;  // [N] reduced coordinates at build time
  Mat2 h = Mat2::Identity();   // cell at build time
  double skin = 0;             // skin used for that build [m]
};

struct VeState {
  Mat2 h = Mat2::Identity();         // cell: columns are the two edge vectors [m]
  Mat2 h_origin = Mat2::Identity();  // cell when loading began (strain reference)
  DiscArrays discs;
  BondArrays bonds;
  ContactArrays contacts;
  NeighborReference neighbor_ref;
  Mat2 stress = Mat2::Zero();  // Love–Weber Cauchy stress of the last step, tension > 0 [Pa]
  Mat2 affine_stiffness =
      Mat2::Zero();  // (1/A)Σ kn·n_a²·b_b²: (0,0), (1,1) normal, (0,1) shear; for the servo
  std::int64_t step = 0;      // DEM steps taken since the packing was made
  std::int64_t rebuilds = 0;  // neighbour-list rebuilds (a performance counter)

  double area() const { return std::abs(h.determinant()); }
};

}  // namespace femxdem::dem
