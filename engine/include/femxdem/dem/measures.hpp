#pragma once
// What a VE reports: stress, void ratio, coordination, contact status counts,
// cracking split into inter- and intra-granular, meso-grain fragments and the
// contact-normal histogram. Pure functions of a VeState.
#include <array>
#include <vector>

#include "femxdem/dem/state.hpp"

namespace femxdem::dem {

struct ContactCounts {
  int contacts = 0;      // pairs carrying force (touching, or bonded)
  int strong_bonds = 0;  // intact strong bonds
  int weak_bonds = 0;    // intact weak bonds
  int unbonded = 0;      // touching pairs without an intact bond
  int broken_inter = 0;  // broken bonds outside meso-grains (inter-granular cracking)
  int broken_intra = 0;  // broken bonds inside one meso-grain (intra-granular cracking)
};

struct Fragmentation {
  int meso_grains = 0;  // clusters in the packing
  int fragments = 0;    // connected pieces of meso-grains through intact strong bonds
  int released = 0;     // fragments of a single disc
  std::vector<int>
      fragment_of_disc;  // [N] fragment id (stable ordering by lowest disc), −1 outside
};

ContactCounts count_contacts(const VeState& state);

// A bond is intra-granular when both its discs belong to the same meso-grain.
bool bond_is_intra(const VeState& state, std::size_t bond);

Fragmentation fragmentation(const VeState& state);

// (A − Σπr²)/Σπr².
double void_ratio(const VeState& state);

// Mean number of force-carrying contacts per disc, 2C/N.
double coordination(const VeState& state);

// Histogram of contact normal directions in 36 bins of 10° over [0°, 360°);
// each contact counts in the bins of n and −n.
std::array<int, 36> contact_normal_histogram(const VeState& state);

// Principal stresses (compression positive) and q = σ1 − σ3 of a 2D Cauchy
// stress given tension positive; uses the symmetric part.
struct PrincipalStress {
  double major = 0;  // most compressive, as a positive number
  double minor = 0;
  double q = 0;  // major − minor ≥ 0
};
PrincipalStress principal_stress(const Mat2& sigma);

}  // namespace femxdem::dem
