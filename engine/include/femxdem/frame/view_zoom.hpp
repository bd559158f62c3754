#pragma once
// Zoom and pan of a view (the macro mesh, the VE) on top of its fitted
// transform: a factor times the fitted scale and the world point put at the
// centre of the view's area. Kept in world units, not pixels, so that the
// same zoom drawn at another size (a panel exported at W×H) frames the same
// part of the world. The identity (zoom 1, no centre) leaves the fitted
// transform bit for bit: headless frames never set it.
#include "femxdem/frame/types.hpp"

namespace femxdem::frame {

struct ViewZoom {
  double zoom = 1;        // × the fitted scale
  bool centred = false;   // false: the fitted transform's centre
  double cx = 0, cy = 0;  // world point at the centre of the area (when centred)
  bool identity() const { return zoom == 1 && !centred; }
  bool operator==(const ViewZoom&) const = default;
};

// The zoom's bounds: far enough in to read one contact of a 400-disc VE,
// far enough out to find a view panned away.
inline constexpr double kZoomMin = 0.25, kZoomMax = 256;

// `base` (the fitted transform of `area`) zoomed: uniform factor, the centre
// point at the area's centre.
ViewTransform apply_zoom(const ViewTransform& base, const Rect& area, const ViewZoom& z);

// `z` zoomed by `factor` about pixel (px, py): the world point drawn there
// stays there (mouse-wheel zoom about the cursor). The zoom is clamped to
// [kZoomMin, kZoomMax].
ViewZoom zoom_about(const ViewZoom& z, const ViewTransform& base, const Rect& area, double factor,
                    double px, double py);

// `z` panned by (dx, dy) pixels: everything drawn moves by that much.
ViewZoom pan_by(const ViewZoom& z, const ViewTransform& base, const Rect& area, double dx,
                double dy);

}  // namespace femxdem::frame
