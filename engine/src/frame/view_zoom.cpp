#include "femxdem/frame/view_zoom.hpp"

#include <algorithm>

namespace femxdem::frame {
namespace {

void area_centre(const Rect& a, double& x, double& y) {
  x = 0.5 * (static_cast<double>(a.x0) + a.x1);
  y = 0.5 * (static_cast<double>(a.y0) + a.y1);
}

}  // namespace

ViewTransform apply_zoom(const ViewTransform& base, const Rect& area, const ViewZoom& z) {
  if (z.identity()) return base;
  double ax, ay;
  area_centre(area, ax, ay);
  double cx = z.cx, cy = z.cy;
  if (!z.centred) base.to_world(ax, ay, cx, cy);
  ViewTransform t;
  t.sx = base.sx * z.zoom;
  t.sy = base.sy * z.zoom;
  t.tx = ax - t.sx * cx;
  t.ty = ay - t.sy * cy;
  return t;
}

ViewZoom zoom_about(const ViewZoom& z, const ViewTransform& base, const Rect& area, double factor,
                    double px, double py) {
  const ViewTransform now = apply_zoom(base, area, z);
  double wx, wy;  // the world point under the cursor: it stays there
  now.to_world(px, py, wx, wy);
  double ax, ay;
  area_centre(area, ax, ay);
  ViewZoom out;
  out.zoom = std::clamp(z.zoom * factor, kZoomMin, kZoomMax);
  out.centred = true;
  const double sx = base.sx * out.zoom, sy = base.sy * out.zoom;
  out.cx = wx - (px - ax) / sx;
  out.cy = wy - (py - ay) / sy;
  return out;
}

ViewZoom pan_by(const ViewZoom& z, const ViewTransform& base, const Rect& area, double dx,
                double dy) {
  const ViewTransform now = apply_zoom(base, area, z);
  double ax, ay, cx, cy;
  area_centre(area, ax, ay);
  now.to_world(ax, ay, cx, cy);  // the world point at the centre now
  ViewZoom out = z;
  out.centred = true;
  out.cx = cx - dx / now.sx;
  out.cy = cy - dy / now.sy;
  return out;
}

}  // namespace femxdem::frame
