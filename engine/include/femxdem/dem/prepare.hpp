#pragma once
// Preparation of a VE as in paper §3.1: random placement, isotropic
// compression to σ3 without friction or cohesion, bonds on the contacts then
// present (meso-grains for CGM2), second isotropic compression with cohesion
// and the working friction. Seeded and reproducible.
#include <cstdint>
#include <string>

#include "femxdem/dem/driver.hpp"
#include "femxdem/dem/model.hpp"
#include "femxdem/rng.hpp"
#include "femxdem/settings_table.hpp"

namespace femxdem::dem {

// The scene keys ve.* of the packing, one table (femxdem/settings_table.hpp),
// but for ve.packing_file (a path) and the seed (the scene's top-level key):
//   X(type, name, default, lo, hi, lo_open, unit, doc)
// Fewer than 16 discs make a periodic cell narrower than twice the contact
// cut-off: 8 failed by 6 % strain in the shipped VE scenes, 10 passed by a
// margin of 10 %; 16 holds from radius ratio 1 to 10 and to 20 % strain.
#define FEMXDEM_PACKING_SETTINGS(X)                                                             \
  X(int, discs, 400, 16, 100000, false, "",                                                     \
    "number of discs. Below 16 the periodic cell is narrower than twice the contact cut-off "   \
    "(about two of the largest diameters) by the end of a test and the run stops (exit 3, "     \
    "\"periodic cell too thin\"); 16 holds for the whole `ve.radius_ratio` range and to 20 % "  \
    "axial strain. A larger strain, or a packing file of few large discs, may still need more") \
  X(double, radius_ratio, 5.0 / 3.0, 1, 10, false, "",                                          \
    "r_max/r_min (5/3 by default); radii uniform in between")                                   \
  X(double, mean_diameter, 1e-3, 0, 1e3, true, "",                                              \
    "ā [m] (nominal; the model uses the packing's actual 2·mean(r))")                           \
  X(double, initial_packing_fraction, 0.35, 0.01, 0.5, true, "",                                \
    "solid fraction of the random placement")                                                   \
  X(int, max_compression_steps, 400000, 1000, 100000000, false, "",                             \
    "cap per isotropic compression (hitting it is reported)")

struct PackingSettings {
#define FEMXDEM_SETTING_MEMBER(type, name, def, lo, hi, lo_open, unit, doc) type name = def;
  FEMXDEM_PACKING_SETTINGS(FEMXDEM_SETTING_MEMBER)
#undef FEMXDEM_SETTING_MEMBER
  std::uint64_t seed = 1;
};

enum class BondLayout { none, uniform_weak, uniform_strong, meso_grains };
FEMXDEM_SETTING_CHOICES(BondLayout, {BondLayout::none, "none"},
                        {BondLayout::uniform_weak, "uniform-weak"},
                        {BondLayout::uniform_strong, "uniform-strong"},
                        {BondLayout::meso_grains, "meso-grains"})

// The scene keys bonds.* (paper §3.1), one table (femxdem/settings_table.hpp):
//   X(type, name, default, lo, hi, lo_open, unit, doc)
#define FEMXDEM_BOND_SETTINGS(X)                                                                  \
  X(::femxdem::dem::BondLayout, layout, ::femxdem::dem::BondLayout::meso_grains, 0, 0, false, "", \
    "how bonds are assigned to the contacts present after the first compression: `uniform-weak` " \
    "is CGM1, `meso-grains` CGM2, `uniform-strong` CGM3")                                         \
  X(double, weak_pstar, 0.5, 0, 1e9, false, "", "p* of weak bonds")                               \
  X(double, strong_pstar, 2.0, 0, 1e9, false, "", "p* of strong bonds")                           \
  X(int, clusters, 12, 0, 100000, false, "",                                                      \
    "meso-grains grown from random seeds (CGM2); with `bonds.cluster_size` it sets the share of " \
    "discs in meso-grains, `clusters` × `cluster_size` / `ve.discs` "                            \
    "([meso-grain geometry](#meso-grain-geometry))")                                              \
  X(int, cluster_size, 15, 1, 100000, false, "", "target (and largest) discs per meso-grain")     \
  X(int, max_weak_in_cluster, 2, 0, 1000, false, "",                                              \
    "each meso-grain gets 0..this many random weak links (never one that splits it)")

struct BondSettings {
#define FEMXDEM_SETTING_MEMBER(type, name, def, lo, hi, lo_open, unit, doc) type name = def;
  FEMXDEM_BOND_SETTINGS(FEMXDEM_SETTING_MEMBER)
#undef FEMXDEM_SETTING_MEMBER
};

struct PreparationReport {
  std::int64_t first_compression_steps = 0;
  std::int64_t second_compression_steps = 0;
  int bonds = 0;
  bool capped = false;  // a compression stopped at max_compression_steps
};

// Random radii and positions (random sequential addition in a square cell).
VeState place_discs(const PackingSettings& packing, Rng& rng);

// Puts bonds on every force-carrying contact; grows meso-grains through the
// contact graph from random seeds when the layout asks for them.
void assign_bonds(VeState& state, const BondSettings& bonds, Rng& rng);

// The whole preparation. The returned state is at rest under σ3 with its
// bonds; h_origin is set to the final cell.
VeState prepare_ve(const PackingSettings& packing, const BondSettings& bonds,
                   const DemSettings& dem, const DriverSettings& driver,
                   PreparationReport* report = nullptr);

}  // namespace femxdem::dem
