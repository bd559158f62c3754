#pragma once
// The read-out of the VE view under the cursor: which disc (of the frame's
// drawn discs, periodic images included) and which of its force-carrying
// contacts, with the forces and the bond state a DEM viewer shows. No GL.
#include <cstdint>
#include <string>

#include "femxdem/dem/state.hpp"
#include "femxdem/frame/ve.hpp"

namespace femxdem::frame {

struct VeReadout {
  bool hit = false;             // the cursor is on a disc
  std::int32_t disc = -1;       // its index in the VeState
  double radius = 0;            // [m]
  int contacts = 0;             // its force-carrying contacts
  int broken_bonds = 0;         // broken bonds of the disc
  std::int32_t contact = -1;    // the contact read out (index into VeState::contacts), −1 none
  std::int32_t i = -1, j = -1;  // its discs (as stored: i < j or the image order)
  double fn = 0;                // normal force [N], compression > 0, tension < 0 in a bond
  double ft = 0;                // tangential force on i [N]
  // "strong bond", "weak bond" (intact), "broken bond" (the pair's bond has
  // broken) or "no bond".
  std::string bond;
};

// `f` is build_ve_frame(s, …) and `world` a point in its world coordinates
// (ve_layout(f, …).xf.to_world of the cursor). The disc drawn there (the
// nearest centre if images overlap); of its contacts the one towards the
// cursor (the branch direction nearest the cursor's from the disc centre),
// or, within 0.3 radius of the centre, the one with the largest |fn|.
VeReadout ve_readout(const VeFrame& f, const dem::VeState& s, V2 world);

// One line of text for a tooltip and the event log.
std::string ve_readout_text(const VeReadout& r);

}  // namespace femxdem::frame
