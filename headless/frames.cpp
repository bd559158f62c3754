#include "frames.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "femxdem/error.hpp"
#ifdef FEMXDEM_HAVE_OFFSCREEN
#include "femxdem/offscreen/offscreen.hpp"
#endif

namespace femxdem::cli {

namespace {

std::string frame_name(double eps) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "frame_eps%.3f.png", eps);
  return buf;
}

// "E:G" → global Gauss-point index 4·(E−1) + (G−1); −1 if malformed.
std::int32_t parse_gauss(const std::string& s) {
  int e = 0, g = 0;
  char tail = 0;
  if (std::sscanf(s.c_str(), "%d:%d%c", &e, &g, &tail) != 2 || e < 1 || g < 1 || g > 4) return -1;
  return 4 * (e - 1) + (g - 1);
}

int field_of(const frame::RunSnapshot& s, const std::string& name) {
  const int field = frame::run_field_index(s, name);
  if (field < 0) {
    std::string keys;
    for (const auto& k : s.field_keys) keys += (keys.empty() ? "" : ", ") + k;
    throw InputError("--frame-field: '" + name + "' is not a field of this run (" + keys + ")");
  }
  return field;
}

}  // namespace

FrameLayout check_frame_options(const FramesOptions& o) {
  FrameLayout l;
  char tail = 0;
  if (std::sscanf(o.size.c_str(), "%dx%d%c", &l.width, &l.height, &tail) != 2 || l.width < 64 ||
      l.height < 64 || l.width > 8192 || l.height > 8192)
    throw InputError("--frame-size: expected WxH with 64 ≤ W, H ≤ 8192, got '" + o.size + "'");
  for (const auto& g : o.gauss)
    if (parse_gauss(g) < 0)
      throw InputError("--frame-gauss: expected ELEMENT:GP (element from 1, gp 1..4), got '" + g +
                       "'");
  std::string v = o.views + ",";
  for (std::size_t a = 0, b; (b = v.find(',', a)) != std::string::npos; a = b + 1) {
    const std::string w = v.substr(a, b - a);
    if (w == "macro")
      l.views.macro = true;
    else if (w == "ve")
      l.views.ve = true;
    else if (w == "plots")
      l.views.plots = true;
    else if (!w.empty())
      throw InputError("--frame-views: '" + w + "' is not one of macro, ve, plots");
  }
  if (!l.views.macro && !l.views.ve && !l.views.plots)
    throw InputError("--frame-views: no view chosen");
  if (!o.field_range.empty()) {
    // MIN:MAX, two finite numbers, MIN < MAX (strtod, so 1e-3 and -0.5 read as written).
    const std::string& r = o.field_range;
    const std::size_t colon = r.find(':');
    char* end = nullptr;
    const auto number = [&](const std::string& t, double& x) {
      if (t.empty()) return false;
      x = std::strtod(t.c_str(), &end);
      return end == t.c_str() + t.size() && std::isfinite(x);
    };
    double lo = 0, hi = 0;
    if (colon == std::string::npos || !number(r.substr(0, colon), lo) ||
        !number(r.substr(colon + 1), hi) || !(lo < hi))
      throw InputError("--field-range: expected MIN:MAX, two finite numbers with MIN < MAX, got '" +
                       r + "'");
    l.views.field_scale.fixed = true;
    l.views.field_scale.lo = lo;
    l.views.field_scale.hi = hi;
  }
  if (o.field_log) {
    if (l.views.field_scale.fixed && !(l.views.field_scale.lo > 0))
      throw InputError(
          "--field-log: the colours are log10 of the value, so --field-range needs "
          "MIN > 0, got '" +
          o.field_range + "'");
    l.views.field_scale.log = true;
  }
  if ((!o.field_range.empty() || o.field_log) && !l.views.macro)
    throw InputError(std::string(o.field_log ? "--field-log" : "--field-range") +
                     ": the frame has no macro view (--frame-views " + o.views + ")");
  // The run's own list is checked once it is read (field_of); a name no run
  // can have is refused before anything is read.
  const std::vector<std::string>& keys = frame::macro_field_keys();
  if (std::find(keys.begin(), keys.end(), o.field) == keys.end())
    throw InputError("--frame-field: '" + o.field + "' is not one of " + frame_field_list());
  return l;
}

std::vector<std::int32_t> frame_gauss_points(const FramesOptions& o, std::size_t gauss_count) {
  std::vector<std::int32_t> points;
  for (const auto& g : o.gauss) {
    const std::int32_t p = parse_gauss(g);
    if (p < 0 || static_cast<std::size_t>(p) >= gauss_count)
      throw InputError("--frame-gauss " + g + ": the mesh has " + std::to_string(gauss_count / 4) +
                       " elements");
    points.push_back(p);
  }
  return points;
}

frame::FrameSet recorded_frame_set(frame::RunRecorder& recorder, const fem::BiaxialRun& run,
                                   const fem::Material& material, const FramesOptions& o,
                                   const frame::RunViews& views, frame::RunSnapshot& s,
                                   std::vector<std::int32_t>& shown) {
  const std::string scene = s.scene;
  recorder.fill(run, s);
  s.scene = scene;
  const int field = field_of(s, o.field);
  shown = frame_gauss_points(o, s.gauss_count());
  if (shown.empty() && !s.fields.empty()) {  // the most strained point
    const auto& v = s.fields.front().values;
    const auto p = static_cast<std::int32_t>(std::max_element(v.begin(), v.end()) - v.begin());
    shown.push_back(p);
    if (views.ve && s.has_ves() && !s.has_ve(p)) {
      recorder.watch(p, run, material);
      recorder.fill(run, s);
      s.scene = scene;
      recorder.unwatch(p);
    }
  }
  return frame::run_frame_set(s, field, shown, views);
}

FrameWriter::FrameWriter(const FramesOptions& o, const std::string& out_dir,
                         const std::string& scene_name)
    : o_(o), dir_(out_dir), scene_(scene_name) {
  if (!o_.requested()) return;
  for (double e : o_.eps)
    if (!std::isfinite(e) || e < 0 || e > 50)
      throw InputError("--frames: e11 values are in percent, in [0, 50]; got " + std::to_string(e));
  std::sort(o_.eps.begin(), o_.eps.end());
  o_.eps.erase(std::unique(o_.eps.begin(), o_.eps.end()), o_.eps.end());
  done_.assign(o_.eps.size(), false);
  layout_ = check_frame_options(o_);
#ifdef FEMXDEM_HAVE_OFFSCREEN
  try {
    const std::string gl = offscreen::Context::shared().description();
    std::fprintf(stderr, "femxdem: frames rendered headless (%s)\n", gl.c_str());
  } catch (const std::exception& e) {
    throw InputError(std::string("--frames: ") + e.what());
  }
#else
  throw InputError(std::string("--frames: ") + kNoRenderer);
#endif
}

void FrameWriter::check(const fem::BiaxialRun& run, const fem::Material& material) const {
  if (!o_.requested()) return;
  // On a scratch recorder: the real one records from the first after_step.
  frame::RunRecorder probe;
  probe.watch(frame_gauss_points(o_, static_cast<std::size_t>(run.problem.mesh.gauss_count())));
  probe.record(run, material);
  frame::RunSnapshot s;
  probe.fill(run, s);
  field_of(s, o_.field);
}

void FrameWriter::resume(const fem::BiaxialRun& run) {
  // The frames of strains passed before the checkpoint were drawn by the
  // first run, at their own step; drawing them again now would be wrong.
  const double now = run.history.empty() ? 0.0 : 100 * run.history.back().eps11;
  for (std::size_t k = 0; k < o_.eps.size(); ++k)
    if (now >= o_.eps[k] - 1e-9) done_[k] = true;
}

void FrameWriter::after_step(const fem::BiaxialRun& run, const fem::Material& material) {
  if (!o_.requested()) return;
  const bool first = recorder_.steps_recorded() == 0;
  // Checked on the first call, before any step is computed; their VEs only are copied.
  if (first)
    recorder_.watch(
        frame_gauss_points(o_, static_cast<std::size_t>(run.problem.mesh.gauss_count())));
  recorder_.record(run, material);
  if (first) {  // a field this material lacks is refused before any step is computed
    frame::RunSnapshot s;
    recorder_.fill(run, s);
    field_of(s, o_.field);
  }
  const double now = run.history.empty() ? 0.0 : 100 * run.history.back().eps11;
  for (std::size_t k = 0; k < o_.eps.size(); ++k)
    if (!done_[k] && now >= o_.eps[k] - 1e-9) {
      write(run, material, o_.eps[k]);
      done_[k] = true;
    }
}

void FrameWriter::write(const fem::BiaxialRun& run, const fem::Material& material, double eps) {
  frame::RunSnapshot s;
  s.scene = scene_;
  std::vector<std::int32_t> gps;
  const frame::FrameSet set =
      recorded_frame_set(recorder_, run, material, o_, layout_.views, s, gps);
  const std::string path = (std::filesystem::path(dir_) / "frames" / frame_name(eps)).string();
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(dir_) / "frames", ec);
  if (ec) throw OutputError("--frames: cannot create " + dir_ + "/frames: " + ec.message());
#ifdef FEMXDEM_HAVE_OFFSCREEN
  std::string err;
  if (!offscreen::render_frame_png(set, layout_.width, layout_.height, path, &err))
    throw OutputError("--frames: cannot write " + path + ": " + err);
#endif
  ++written_;
  std::fprintf(stderr, "\nfemxdem: frame at e11 = %.3f %% (step %lld, e11 = %.3f %%, %s): %s\n",
               eps, static_cast<long long>(s.step), s.eps11,
               frame::gauss_point_label(gps.empty() ? 0 : gps[0]).c_str(), path.c_str());
}

int FrameWriter::finish() const {
  for (std::size_t k = 0; k < o_.eps.size(); ++k)
    if (!done_[k])
      std::fprintf(stderr, "femxdem: warning: no frame at e11 = %.3f %%: the run ended before it\n",
                   o_.eps[k]);
  if (written_ > 0)
    std::printf("frames: %s (%d files)\n",
                (std::filesystem::path(dir_) / "frames").string().c_str(), written_);
  return written_;
}

}  // namespace femxdem::cli
