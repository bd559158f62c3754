// Zoom and pan of the explorer's views (frame/view_zoom.hpp), and the plot
// read-out under the cursor (frame/plot_pick.hpp). The expected pixels are
// the geometry of a zoom about a point, p' = c + f (p - c), and of a pan,
// p' = p + d, not the code's own transform.
#include <catch2/catch.hpp>
#include <cmath>

#include "femxdem/frame/macro.hpp"
#include "femxdem/frame/pick.hpp"
#include "femxdem/frame/plot_pick.hpp"
#include "frame_test_helpers.hpp"

using namespace femxdem;
using namespace femxdem::frame;

namespace {

ViewTransform sample_base() {  // 10 px per m, world y up
  ViewTransform b;
  b.sx = 10;
  b.tx = 3;
  b.sy = -10;
  b.ty = 95;
  return b;
}
const Rect kArea{0, 0, 100, 80};

}  // namespace

TEST_CASE("frame: the identity zoom leaves the fitted transform bit for bit", "[frame]") {
  const ViewTransform b = sample_base();
  const ViewTransform t = apply_zoom(b, kArea, ViewZoom{});
  CHECK(t.sx == b.sx);
  CHECK(t.tx == b.tx);
  CHECK(t.sy == b.sy);
  CHECK(t.ty == b.ty);
}

TEST_CASE("frame: a wheel zoom keeps the point under the cursor and scales about it", "[frame]") {
  const ViewTransform b = sample_base();
  const double cx = 27, cy = 41, f = 1.25 * 1.25;
  const ViewZoom z = zoom_about(ViewZoom{}, b, kArea, f, cx, cy);
  CHECK(z.zoom == Approx(f));
  const ViewTransform t = apply_zoom(b, kArea, z);
  CHECK(t.sx == Approx(f * b.sx));
  CHECK(t.sy == Approx(f * b.sy));
  // Every world point moves away from the cursor by the factor.
  for (V2 w : {V2{0, 0}, V2{2.5f, 7.5f}, V2{-3, 1}, V2{8, 9}}) {
    const V2 p = b.to_pixel(w), q = t.to_pixel(w);
    CAPTURE(w.x, w.y);
    CHECK(q.x == Approx(cx + f * (p.x - cx)).margin(1e-3));
    CHECK(q.y == Approx(cy + f * (p.y - cy)).margin(1e-3));
  }
  // Two notches one after the other = both at once (frames may group them).
  const ViewZoom one =
      zoom_about(zoom_about(ViewZoom{}, b, kArea, 1.25, cx, cy), b, kArea, 1.25, cx, cy);
  CHECK(one.zoom == Approx(z.zoom));
  CHECK(one.cx == Approx(z.cx));
  CHECK(one.cy == Approx(z.cy));
  // Zooming back out about the same point is the fitted view again.
  const ViewTransform back = apply_zoom(b, kArea, zoom_about(z, b, kArea, 1 / f, cx, cy));
  CHECK(back.tx == Approx(b.tx));
  CHECK(back.ty == Approx(b.ty));
  // The zoom is bounded.
  CHECK(zoom_about(ViewZoom{}, b, kArea, 1e9, cx, cy).zoom == kZoomMax);
  CHECK(zoom_about(ViewZoom{}, b, kArea, 1e-9, cx, cy).zoom == kZoomMin);
}

TEST_CASE("frame: a pan moves everything drawn by the drag, at any zoom", "[frame]") {
  const ViewTransform b = sample_base();
  for (double zoom : {1.0, 3.0}) {
    const ViewZoom z0 = zoom == 1 ? ViewZoom{} : zoom_about(ViewZoom{}, b, kArea, zoom, 60, 20);
    const ViewTransform t0 = apply_zoom(b, kArea, z0);
    const ViewTransform t1 = apply_zoom(b, kArea, pan_by(z0, b, kArea, 17, -9));
    for (V2 w : {V2{0, 0}, V2{4, 5}}) {
      CAPTURE(zoom, w.x, w.y);
      CHECK(t1.to_pixel(w).x == Approx(t0.to_pixel(w).x + 17).margin(1e-3));
      CHECK(t1.to_pixel(w).y == Approx(t0.to_pixel(w).y - 9).margin(1e-3));
    }
  }
}

TEST_CASE("frame: after zoom and pan a click on a Gauss point's pixel picks that point",
          "[frame]") {
  const auto m = frame_test::structured_mesh(4, 5, 0.04, 0.05);
  MacroInput in;
  in.nodes = m.nodes;
  in.elements = m.elements;
  in.gauss_points = m.gauss;
  in.field.location = FieldLocation::Gauss;
  in.field.values.assign(m.gauss.size(), 1.0);
  MacroFrame f = build_macro_frame(in);
  const MacroLayout fit = macro_layout(f, 400, 500);
  // Zoom 4x about the first point's pixel, then pan by (-30, 25).
  const V2 p0 = fit.xf.to_pixel(m.gauss[0].x(), m.gauss[0].y());
  f.zoom =
      pan_by(zoom_about(f.zoom, fit.base, fit.mesh, 4, p0.x, p0.y), fit.base, fit.mesh, -30, 25);
  const MacroLayout l = macro_layout(f, 400, 500);
  CHECK(l.base.sx == fit.xf.sx);  // the fit does not move
  int seen = 0;
  for (std::size_t g = 0; g < m.gauss.size(); ++g) {
    const V2 p = fit.xf.to_pixel(m.gauss[g].x(), m.gauss[g].y());
    // Where the geometry of the zoom and the pan puts it.
    const double qx = p0.x + 4 * (p.x - p0.x) - 30, qy = p0.y + 4 * (p.y - p0.y) + 25;
    if (!l.mesh.contains(static_cast<float>(qx), static_cast<float>(qy))) continue;
    double wx, wy;
    l.xf.to_world(qx, qy, wx, wy);
    const PickResult r = pick_gauss_point(m.nodes, m.elements, m.gauss, Vec2(wx, wy));
    CAPTURE(g, qx, qy);
    REQUIRE(r.hit);
    CHECK(r.gauss_point == static_cast<std::int32_t>(g));
    ++seen;
  }
  CHECK(seen >= 4);
  CHECK(seen < static_cast<int>(m.gauss.size()));  // zoomed in: some are out of the view
}

TEST_CASE("frame: the plot read-out is the data point drawn nearest the cursor", "[frame]") {
  PlotSeries a{"a", colors::ink, {0, 1, 2, 3}, {0, 10, 20, 30}};
  PlotSeries b{"b", colors::ink, {0, 1, 2, 3}, {30, 20, NAN, 0}};
  const PlotFrame f = make_plot("t", "x", "y", {a, b});
  const PlotLayout l = plot_layout(f, 300, 200);
  // On each point's pixel, that point (b's NaN is never read).
  for (int s = 0; s < 2; ++s)
    for (int k = 0; k < 4; ++k) {
      const PlotSeries& se = f.series[static_cast<std::size_t>(s)];
      if (std::isnan(se.y[static_cast<std::size_t>(k)])) continue;
      const V2 p =
          l.xf.to_pixel(se.x[static_cast<std::size_t>(k)], se.y[static_cast<std::size_t>(k)]);
      const PlotReadout r = plot_readout(f, l, p.x + 1, p.y - 1);
      CAPTURE(s, k);
      REQUIRE(r.hit);
      CHECK(r.series == s);
      CHECK(r.index == k);
      CHECK(r.x == se.x[static_cast<std::size_t>(k)]);
      CHECK(r.y == se.y[static_cast<std::size_t>(k)]);
    }
  // Where b's NaN would be, the nearest is a's (2, 20) ... or b's neighbours:
  // whichever is nearer on screen, never a NaN.
  const V2 q = l.xf.to_pixel(2, 10);
  const PlotReadout r = plot_readout(f, l, q.x, q.y);
  REQUIRE(r.hit);
  CHECK(std::isfinite(r.y));
  // Outside the axes: nothing.
  CHECK_FALSE(plot_readout(f, l, 1, 1).hit);
  // A log axis reads the data's value, not its log10.
  const PlotFrame g = make_log_plot(
      "t", "iteration", "ratio", {PlotSeries{"r", colors::ink, {1, 2}, {1e-2, 3e-5}}}, false, true);
  const PlotLayout gl = plot_layout(g, 300, 200);
  const V2 p = gl.xf.to_pixel(2, std::log10(3e-5));
  const PlotReadout rl = plot_readout(g, gl, p.x, p.y);
  REQUIRE(rl.hit);
  CHECK(rl.y == Approx(3e-5).epsilon(1e-12));
  CHECK(plot_readout_text(g, rl).find("y = 3e-05") != std::string::npos);
}
