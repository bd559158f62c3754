#pragma once
// Plain-text packing files (docs/packing-format.md), so that packings can be
// exchanged with other tools:
//
//   # femxdem packing v1
//   cell h00 h01 h10 h11        (columns of h are the cell edge vectors, m)
//   discs N
//   x y r cluster               (N lines; real coordinates, m; cluster −1 = single disc)
//   bonds B
//   i j pstar weak|strong intact|broken   (B lines; 0-based disc indices)
//
// Contact histories are not part of a packing: a loaded packing starts from
// the overlaps it has, with zero tangential force and moment.
#include <string>

#include "femxdem/dem/state.hpp"

namespace femxdem::dem {

// Writes atomically (temporary file + rename). Throws InputError on I/O failure.
void save_packing(const VeState& state, const std::string& path);

// A packing followed by a "contacts C" section, one line per force-carrying
// pair: i j shx shy fn ft m bond (bond = index of an intact bond or −1).
// Readers of packings ignore the extra section, so a snapshot is a packing too.
void save_snapshot(const VeState& state, const std::string& path);

// Reads and validates; throws InputError naming the line and the problem
// (a folder or device is refused by name). Masses are not set (they depend
// on the scene's density).
VeState load_packing(const std::string& path);

// The "discs N" of a packing file, read without the rest (memory estimates).
long packing_disc_count(const std::string& path);

// A snapshot (save_snapshot) with its contacts section: the force-carrying
// pairs become active contacts (fn, ft, m, bond as written; branch vectors
// from the positions), enough to draw force chains and count contacts.
VeState load_snapshot(const std::string& path);

}  // namespace femxdem::dem
