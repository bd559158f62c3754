#pragma once
// Frame data of the VE view (paper Fig. 4, 7, 17): discs, force chains,
// bond status, broken bonds, meso-grain fragments and the deformed cell.
#include <string>
#include <vector>

#include "femxdem/dem/state.hpp"
#include "femxdem/frame/types.hpp"
#include "femxdem/frame/view_zoom.hpp"

namespace femxdem::frame {

struct VeFrameOptions {
  // [N] fragment id per disc (connected pieces of meso-grains), −1 for a disc
  // outside any meso-grain. Empty: discs.cluster is used as the id.
  std::vector<std::int32_t> fragment;
  float max_width_factor = 0.4f;        // contact width at the largest |fn|, × mean radius
  bool periodic_images = true;          // draw discs crossing the cell edge at their images too
  std::int64_t broken_since_step = -1;  // mark bonds with broken_step ≥ this (−1: all broken)
  std::string title;
};

struct Disc {
  V2 c;         // world centre (wrapped into the cell, or an image)
  float r = 0;  // world radius
  Rgba fill = colors::single_disc;
  Rgba outline = colors::disc_outline;
  std::int32_t index = -1;  // disc index in the VeState
  bool image = false;       // a periodic image, not the wrapped disc itself
};

struct VeCounts {
  int active = 0, strong = 0, weak = 0, cohesionless = 0;  // force-carrying contacts by status
  int broken = 0;                                          // marked broken bonds
  int fragments = 0, released = 0;
};

struct VeFrame {
  Bounds bounds;
  std::vector<Disc> discs;
  std::vector<Segment> contacts;  // force chains (both ends' images where they cross the edge)
  std::vector<Marker> broken;     // cross at the midpoint of each broken bond
  LineStrip cell;                 // closed parallelogram
  VeCounts counts;
  double fn_max = 0;  // largest |fn| among active contacts [N]
  // > 0: drawn at this scale [px per m], centred, instead of fitted to the
  // view; two VEs side by side share one so their sizes compare.
  double pixels_per_unit = 0;
  std::string title;
  // The explorer's zoom and pan (view_zoom.hpp), after pixels_per_unit.
  ViewZoom zoom;
  float text_px = kTextPx;  // the renderer's text height (MacroFrame::text_px)
};

// Throws femxdem::InputError on inconsistent array sizes.
VeFrame build_ve_frame(const dem::VeState& s, const VeFrameOptions& opt = {});

struct VeLayout {
  Rect title;
  Rect area;
  ViewTransform xf;    // world → pixel, zoomed (VeFrame::zoom)
  ViewTransform base;  // fitted (or at pixels_per_unit), before the zoom
};
VeLayout ve_layout(const VeFrame& f, int width, int height);

}  // namespace femxdem::frame
