#include "panels.hpp"

#include <imgui.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <utility>

#include "analysis_controls.hpp"
#include "femxdem/frame/pick.hpp"
#include "femxdem/frame/plot_pick.hpp"
#include "femxdem/frame/point_history.hpp"
#include "femxdem/frame/run_view.hpp"
#include "femxdem/frame/ve_pick.hpp"
#include "femxdem/render/text_check.hpp"
#include "flow_row.hpp"
#include "plot_fit.hpp"
#include "plot_grid.hpp"
#include "preset_selector.hpp"
#include "ui_font.hpp"

namespace femxdem::explorer {

namespace {

using K = Request::Kind;

// Shows a target 1:1 (GL textures are bottom-up, hence the flipped v).
void show_target(const render::Target& t) {
  ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(t.texture())),
               ImVec2(static_cast<float>(t.width()), static_cast<float>(t.height())), ImVec2(0, 1),
               ImVec2(1, 0));
}

// The widgets' lengths in em: ImGui's default font is 13 px, so 250 px at scale 1
// with it, wider with a larger or proportional font (ui_font.hpp).
float em() {
  return ImGui::GetFontSize() / 13.0f;
}

// The height of the views' text, as the renderer draws it (ui_font.hpp):
// the frames' layouts leave room for it (frame::MacroFrame::text_px).
float view_text_px() {
  const ImFont* f = view_font();
  return f ? f->FontSize : frame::kTextPx;
}

ImVec2 view_size(ImVec2 avail) {
  return ImVec2(static_cast<float>(std::max(16, static_cast<int>(avail.x))),
                static_cast<float>(std::max(16, static_cast<int>(avail.y))));
}

// Why an opened run folder has no preset, Run to or Continue controls.
constexpr const char* kOpenedNote =
    "(a run folder opened: presets, Run to e11 and Continue from this step (B) need a live run)";

constexpr ImGuiWindowFlags kFixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                    ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings;
// The views: the mouse wheel zooms them, it never scrolls their window.
constexpr ImGuiWindowFlags kView =
    kFixed | ImGuiWindowFlags_NoScrollWithMouse | ImGuiWindowFlags_NoScrollbar;

}  // namespace

ExplorerPanels::ExplorerPanels(SimControl& sim, EventLog& log, std::int32_t selected,
                               PanelOptions opt)
    : sim_(sim), log_(log), opt_(std::move(opt)), open_(opt_.runs_folder), selected_(selected) {
  macro_nav_.set_wheel_scale(opt_.wheel_scale);
  ve_nav_.set_wheel_scale(opt_.wheel_scale);
  if (selected_ >= 0) sim_.post({K::Select, selected_});
}

void ExplorerPanels::log_text_check(const std::string& name, int w, int h,
                                    const render::TextCheck& c) {
  char line[160];
  std::snprintf(line, sizeof line,
                "view text %s %dx%d: %d strings, %d cut, %d outside, %d overlapping", name.c_str(),
                w, h, c.strings, c.cut, c.outside, c.overlapping);
  std::string s = line;
  if (!c.first.empty()) s += " (" + c.first + ")";
  if (s != text_logged_[name]) log_.write("%s", s.c_str());
  text_logged_[name] = s;
}

template <class Frame>
void ExplorerPanels::render_view(const Frame& f, render::Target& t, const std::string& name) {
  // The views' text in their own font (ui_font.hpp): at scale 1 the headless frames' pixels.
  ImFont* font = view_font();
  if (font) ImGui::PushFont(font);
  renderer_.render(f, t);
  if (font) ImGui::PopFont();
  // For the GUI tests: every string whole, inside its view, clear of the others.
  log_text_check(name, t.width(), t.height(),
                 render::check_text(renderer_.text_boxes(), t.width(), t.height()));
}

void ExplorerPanels::ui_scale_controls() {
  // Steps of a quarter; applied by the shell between two frames (the fonts are rebuilt).
  const float now = ui_scale();
  ImGui::Text("UI scale %.2f", static_cast<double>(now));
  flow::same_line_if_fits(flow::button_width(" - "));
  if (ImGui::Button(" - ") && now > kUiScaleMin)
    ui_scale_request_ = std::max(kUiScaleMin, now - 0.25f);
  flow::same_line_if_fits(flow::button_width(" + "));
  if (ImGui::Button(" + ") && now < kUiScaleMax)
    ui_scale_request_ = std::min(kUiScaleMax, now + 0.25f);
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  const std::array<int, 2> at{static_cast<int>(0.5f * (a.x + b.x)),
                              static_cast<int>(0.5f * (a.y + b.y))};
  if (at != scale_logged_)
    log_.write("ui scale button + at %d %d scale %.2f", at[0], at[1], static_cast<double>(now));
  scale_logged_ = at;
}

std::optional<float> ExplorerPanels::take_ui_scale_request() {
  const std::optional<float> r = ui_scale_request_;
  ui_scale_request_.reset();
  return r;
}

std::optional<std::string> ExplorerPanels::take_csv_request() {
  return std::exchange(csv_request_, std::nullopt);
}

std::optional<ExplorerPanels::PanelImage> ExplorerPanels::take_panel_export() {
  return std::exchange(export_request_, std::nullopt);
}

void ExplorerPanels::view_controls() {
  const double mz = macro_nav_.zoom().zoom, vz = ve_nav_.zoom().zoom;
  ImGui::TextWrapped("View: macro x%.3g, VE x%.3g", mz, vz);
  flow::same_line_if_fits(flow::button_width("Reset view"));
  const bool r_key = !ImGui::GetIO().WantTextInput && ImGui::IsKeyPressed('R', false);
  if (ImGui::Button("Reset view") || r_key) {
    macro_nav_.reset();
    ve_nav_.reset();
    log_.write("view reset");
  }
  log_button_at("reset view", 0);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "wheel: zoom about the cursor; middle drag or Shift + left drag: pan; R: reset");
}

void ExplorerPanels::frames_step(const SimSnapshot& snap) {
  const int last = static_cast<int>(snap.history.size()) - 1;
  std::string error;
  if (frames_.draw(last, opt_.can_video, opt_.no_video, opt_.downloads, log_, error)) {
    timeline_.go_to(frames_.step(), last);
    status_.clear();
  } else if (!error.empty()) {
    status_ = error;
  }
  if (!frames_.active() || export_request_) return;
  // The views drew the step last frame (a VE first replayed where the step
  // kept none): its panel now, then on to the next step.
  const std::string& panel = export_.panel();
  const int want = frames_.step();
  const bool ready = drawn_index_ == want && (panel == "ve"            ? ve_drawn_index_[0] == want
                                              : panel == "ve-compared" ? ve_drawn_index_[1] == want
                                                                       : true);
  if (ready) {
    auto img = render_panel(panel, export_.width(), export_.height());
    if (!img) {
      frames_.cancel();
      status_ = "Export frames: " + panel + " is not shown at step " + std::to_string(want);
      log_.write("frames stopped: %s", status_.c_str());
      return;
    }
    export_request_ =
        PanelImage{panel,           std::move(*img), frames_.done() + 1, frames_.total(),
                   frames_.first(), frames_.last(),  frames_.video()};
    frames_.advance();
  }
  if (frames_.active()) timeline_.go_to(frames_.step(), last);
}

std::optional<render::Image> ExplorerPanels::render_panel(const std::string& name, int w, int h) {
  render::Target t;
  if (name == "macro") {
    if (mf_.field.pos.empty()) return std::nullopt;
    t.ensure(w, h, 4);
    render_view(mf_, t, "export");
  } else if (name == "ve" || name == "ve-compared") {
    const std::optional<frame::VeFrame>& src = name == "ve" ? vf_ : vf2_;
    if (!src) return std::nullopt;
    frame::VeFrame f = *src;
    // Side by side, the common scale grows with the picture as the fit would.
    if (f.pixels_per_unit > 0) {
      frame::VeFrame fit = f;
      fit.pixels_per_unit = 0;
      fit.zoom = {};
      const double gui = frame::ve_layout(fit, ve_k_.w, ve_k_.h).base.sx;
      const double out = frame::ve_layout(fit, w, h).base.sx;
      if (gui > 0) f.pixels_per_unit *= out / gui;
    }
    t.ensure(w, h, 4);
    render_view(f, t, "export");
  } else if (name.rfind("plot", 0) == 0) {
    const std::size_t k = static_cast<std::size_t>(std::atoi(name.c_str() + 4)) - 1;
    if (k >= plots_.size()) return std::nullopt;
    frame::PlotFrame f = plots_[k];
    ImFont* font = view_font();
    if (font) ImGui::PushFont(font);
    fit_plot_labels(f, w, h);
    if (font) ImGui::PopFont();
    t.ensure(w, h, 4);
    render_view(f, t, "export");
  } else {
    return std::nullopt;
  }
  return renderer_.read(t);
}

bool ExplorerPanels::take_screenshot_request() {
  const bool s = shot_;
  shot_ = false;
  return s;
}

void ExplorerPanels::log_snapshot(const SimSnapshot& snap) {
  if (snap.gauss_points.empty()) return;
  if (!ready_logged_) {
    log_.write("ready scene=%s gauss=%zu", snap.scene.c_str(), snap.gauss_count());
    ready_logged_ = true;
  }
  if (snap.step != step_logged_) {
    log_.write("snapshot step %lld eps11 %.4f", static_cast<long long>(snap.step), snap.eps11);
    // How many frames the GUI drew while that step computed: many when the
    // engine has its own thread, none when a step blocks the GUI's loop
    // (the browser build's test tells the two apart by this line).
    if (step_logged_ >= 0 && snap.step > step_logged_)
      log_.write("frames drawn while step %lld computed: %d", static_cast<long long>(snap.step),
                 frames_since_step_);
    step_logged_ = snap.step;
    frames_since_step_ = 0;
  } else {
    ++frames_since_step_;
  }
}

void ExplorerPanels::on_new_source(const SimSnapshot& snap) {
  const bool first = source_seen_ == 0;
  source_seen_ = snap.source;
  if (first) return;  // the source the explorer started with
  log_.write("opened %s", snap.scene.c_str());
  compare_ = -1;
  replay_posted_ = {};
  ve_state_logged_ = {};
  overlays_logged_ = 0;
  ready_logged_ = layout_logged_ = false;  // the new mesh's points are logged again
  step_logged_ = -1;
  ve_logged_ = -2;
  ve_step_logged_ = {-1, -1, -1};
  timeline_.go_to(INT32_MAX, 0);
  // The selection carries over where the new mesh has the point.
  if (selected_ >= 0) sim_.post({K::Select, selected_});
}

void ExplorerPanels::log_input() {
  // Named as xdotool names them. 'B' is GLFW's and ImGui's index of the key B.
  static const std::pair<int, const char*> keys[] = {
      {ImGui::GetKeyIndex(ImGuiKey_Home), "Home"},
      {ImGui::GetKeyIndex(ImGuiKey_End), "End"},
      {ImGui::GetKeyIndex(ImGuiKey_LeftArrow), "Left"},
      {ImGui::GetKeyIndex(ImGuiKey_RightArrow), "Right"},
      {ImGui::GetKeyIndex(ImGuiKey_Space), "space"},
      {ImGui::GetKeyIndex(ImGuiKey_Enter), "Return"},
      {'B', "b"},
      {'R', "r"}};
  for (const auto& [key, name] : keys) {
    if (ImGui::IsKeyPressed(key, false)) log_.write("key %s pressed", name);
    if (ImGui::IsKeyReleased(key)) log_.write("key %s released", name);
  }
  // Where ImGui has the mouse, once a frame saw it move: a test clicks only
  // then (a click at a position no frame has seen lands where it was before).
  const ImVec2 m = ImGui::GetIO().MousePos;
  if (ImGui::IsMousePosValid(&m)) {
    const int x = static_cast<int>(m.x), y = static_cast<int>(m.y);
    if (x != mouse_logged_[0] || y != mouse_logged_[1]) log_.write("mouse at %d %d", x, y);
    mouse_logged_[0] = x;
    mouse_logged_[1] = y;
  }
}

void ExplorerPanels::draw(const SimSnapshot& snap, float W, float H, double fps, int frame) {
  if (snap.source != source_seen_) on_new_source(snap);
  log_snapshot(snap);
  log_input();
  if (field_ >= static_cast<int>(snap.fields.size())) field_ = 0;
  const float ctrl_w = std::min(250 * em(), 0.4f * W), macro_w = std::max(240.0f, 0.28f * W);
  const float right_x = ctrl_w + macro_w, right_w = W - right_x, ve_h = 0.55f * H;
  controls(snap, ctrl_w, H, fps);  // the live run, and the timeline's choice
  const SimSnapshot& view = timeline_.shown(snap);
  shown_step_ = static_cast<long long>(view.step);
  macro_view(view, ctrl_w, macro_w, H, frame);
  ve_drawn_index_ = {-1, -1};
  ve_view(view, right_x, right_w, ve_h);
  plots_view(view, right_x, ve_h, right_w, H - ve_h);
  drawn_index_ = view.gauss_points.empty() ? -1 : view.shown_index();
}

void ExplorerPanels::controls(const SimSnapshot& snap, float w, float h, double fps) {
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(w, h));
  ImGui::Begin("Controls", nullptr, kFixed);
  // Each row of widgets named, for the legibility check (widget_rows.hpp).
  rows_.start();
  rows_.begin("scene");
  ImGui::TextWrapped("scene: %s", snap.scene.c_str());
  // Near the top, so that it stays in view however long the panel grows (a
  // setting of the whole window, not of the run).
  rows_.begin("ui scale");
  ui_scale_controls();
  rows_.begin("open, play, step, reset");
  // The buttons wrap where the panel is narrow (flow_row.hpp), as every row below.
  open_.draw(sim_, log_);
  // Space plays and pauses too (not while a number is typed).
  const bool space = !ImGui::GetIO().WantTextInput &&
                     ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Space), false);
  const char* play = sim_.playing() ? "Pause" : "Play";
  flow::same_line_if_fits(flow::button_width(play));
  if (ImGui::Button(play) || space) sim_.post({sim_.playing() ? K::Pause : K::Play});
  flow::same_line_if_fits(flow::button_width("Step"));
  if (ImGui::Button("Step")) sim_.post({K::StepOnce});
  flow::same_line_if_fits(flow::button_width("Reset"));
  if (ImGui::Button("Reset")) sim_.post({K::Reset});
  // Presets and Run to compute: a run folder opened (--open, Open...) is
  // read, not computed, so they are not shown then, and a line says why.
  const int mode = snap.gauss_points.empty() ? -1 : (snap.live ? 1 : 0);
  rows_.begin(mode == 1 ? "preset, run to" : "opened run note");
  if (mode == 1) {
    preset_selector(sim_);  // used from the next Reset
    ImGui::SetNextItemWidth(flow::fitted_item_width(90 * em(), ""));
    ImGui::InputFloat("##runto", &run_to_, 0, 0, "%.2f");
    flow::same_line_if_fits(flow::button_width("Run to e11 %"));
    if (ImGui::Button("Run to e11 %")) sim_.post({K::RunTo, -1, run_to_});
  } else if (mode == 0) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
    ImGui::TextWrapped("%s", kOpenedNote);
    ImGui::PopStyleColor();
  }
  if (mode != mode_logged_ && mode >= 0)
    log_.write(mode == 1 ? "controls live: preset, run to e11, continue from this step"
                         : "controls opened run: preset, run to e11, continue hidden");
  mode_logged_ = mode;
  rows_.end();
  ImGui::Separator();
  rows_.begin("step, e11");
  // Load steps (the timeline's entries); fem.step counts a cut step's sub-steps too.
  const long long load_steps = static_cast<long long>(snap.history.size()) - 1;
  if (load_steps >= 0 && load_steps != snap.step)
    ImGui::TextWrapped("load step %lld / %lld (%lld committed)   e11 = %.3f %%", load_steps,
                       static_cast<long long>(snap.steps_total), static_cast<long long>(snap.step),
                       snap.eps11);
  else
    ImGui::TextWrapped("step %lld / %lld   e11 = %.3f %%", static_cast<long long>(snap.step),
                       static_cast<long long>(snap.steps_total), snap.eps11);
  rows_.begin("last step");
  ImGui::TextWrapped("last step %.0f ms, %d iterations", snap.step_ms, snap.iterations);
  rows_.begin("frames/s");
  ImGui::TextWrapped("GUI %.0f frames/s%s", fps, sim_.playing() ? ", running" : "");
  rows_.begin("run finished");
  if (snap.finished) ImGui::TextUnformatted("run finished");
  rows_.end();
  ImGui::Separator();
  rows_.begin("timeline");
  timeline_.controls(snap, log_);
  const SimSnapshot& shown = timeline_.shown(snap);
  rows_.begin("continue from this step");
  branch_.draw(sim_, snap, shown.shown_index(), log_);  // the load step shown
  rows_.end();
  // A branch (or a Reset) moves the run back: the timeline follows it.
  if (snap.overlays.size() != overlays_logged_) {
    log_.write("overlays %zu", snap.overlays.size());
    if (snap.overlays.size() > overlays_logged_) timeline_.go_to(INT32_MAX, 0);
    overlays_logged_ = snap.overlays.size();
  }
  const std::string solver = frame::run_solver_summary(shown);
  rows_.begin("solver");
  if (!solver.empty()) ImGui::TextWrapped("%s", solver.c_str());
  if (solver != solver_logged_) {
    log_.write("solver %s", solver.c_str());
    solver_logged_ = solver;
  }
  rows_.begin("message");
  if (!snap.message.empty()) ImGui::TextWrapped("%s", snap.message.c_str());
  rows_.end();
  ImGui::Separator();
  rows_.begin("fields");
  ImGui::TextUnformatted("Field");
  for (std::size_t k = 0; k < snap.fields.size(); ++k) {
    // A long name on two lines (flow_row.hpp), the whole of it the button.
    ImGui::RadioButton(flow::fitted_check_label(snap.fields[k].name.c_str()).c_str(), &field_,
                       static_cast<int>(k));
    // Where each field's button is (when it moves), for the GUI tests: the
    // circle's centre (of the first line of a wrapped name).
    const ImVec2 a = ImGui::GetItemRectMin();
    const float r = 0.5f * ImGui::GetFrameHeight();
    const std::array<int, 2> at{static_cast<int>(a.x + r), static_cast<int>(a.y + r)};
    if (k >= field_logged_.size()) field_logged_.resize(k + 1, {-1, -1});
    if (at != field_logged_[k])
      log_.write("field %zu at %d %d %s", k, at[0], at[1], snap.fields[k].name.c_str());
    field_logged_[k] = at;
  }
  rows_.begin("colour bar");
  color_range_.draw(field_, mf_.colorbar, log_);
  rows_.end();
  ImGui::Separator();
  rows_.begin("analysis");
  analysis_controls(analysis_, shown, log_);  // the band of the step shown
  rows_.end();
  ImGui::Separator();
  {
    rows_.begin("screenshot, export csv");
    if (ImGui::Button("Screenshot")) shot_ = true;
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    const std::array<int, 2> at{static_cast<int>(0.5f * (a.x + b.x)),
                                static_cast<int>(0.5f * (a.y + b.y))};
    if (at != shot_logged_) log_.write("screenshot button at %d %d", at[0], at[1]);
    shot_logged_ = at;
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(opt_.downloads ? "the page at the step shown, as a PNG download (the "
                                         "macro view alone: Export panel)"
                                       : "the window and the macro view at the step shown, in "
                                         "the working folder");
    // The data of the plots shown, as drawn (the history of the field on the
    // mesh at the selected and compared points among them).
    flow::same_line_if_fits(flow::button_width("Export CSV"));
    if (ImGui::Button("Export CSV")) csv_request_ = frame::plots_csv(plots_);
    const ImVec2 c = ImGui::GetItemRectMin(), d = ImGui::GetItemRectMax();
    const std::array<int, 2> csv_at{static_cast<int>(0.5f * (c.x + d.x)),
                                    static_cast<int>(0.5f * (c.y + d.y))};
    if (csv_at != csv_logged_) log_.write("export csv button at %d %d", csv_at[0], csv_at[1]);
    csv_logged_ = csv_at;
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(opt_.downloads ? "the data of the plots shown (every series, x and y), "
                                         "as a download"
                                       : "the data of the plots shown (every series, x and y), "
                                         "in the working folder");
  }
  {
    // What can be exported now: the views shown and every plot.
    std::vector<PanelExportControls::Choice> choices;
    if (!mf_.field.pos.empty()) choices.push_back({"macro", "macro view"});
    if (vf_ && selected_ >= 0) choices.push_back({"ve", "VE view"});
    if (vf2_ && compare_drawn_ >= 0) choices.push_back({"ve-compared", "VE view (compared)"});
    for (std::size_t k = 0; k < plots_.size() && k < plot_t_.size(); ++k)
      choices.push_back({"plot" + std::to_string(k + 1),
                         "plot " + std::to_string(k + 1) + ": " + plots_[k].title});
    std::string error;
    rows_.begin("export panel");
    const bool pressed = export_.draw(choices, log_, error);
    rows_.begin("export frames");
    frames_step(snap);
    rows_.end();
    if (pressed) {
      auto img = render_panel(export_.panel(), export_.width(), export_.height());
      if (img)
        export_request_ = PanelImage{export_.panel(), std::move(*img)};
      else
        status_ = "Export panel: " + export_.panel() + " is not shown now";
    } else if (!error.empty()) {
      status_ = error;
    }
  }
  rows_.begin("view");
  view_controls();
  rows_.begin("status");
  if (!status_.empty()) ImGui::TextWrapped("%s", status_.c_str());
  rows_.end();
  ImGui::Separator();
  rows_.begin("selection");
  if (selected_ >= 0)
    ImGui::TextWrapped("selected: %s", frame::gauss_point_label(selected_).c_str());
  else
    ImGui::TextWrapped("Click a Gauss point in the macro view to see its VE.");
  if (compare_ >= 0)
    ImGui::TextWrapped("compared with: %s (dashed; right-click it again to stop)",
                       frame::gauss_point_label(compare_).c_str());
  else
    ImGui::TextWrapped("Right-click another point to compare it side by side.");
  rows_.end();
  if (!opt_.shell_note.empty()) {
    ImGui::Separator();
    rows_.begin("shell note");
    ImGui::TextWrapped("%s", opt_.shell_note.c_str());
    rows_.end();
  }
  // For the GUI tests: no row of widgets clipped at the panel's edge.
  log_text_check("controls", rows_.width(), static_cast<int>(h), rows_.check());
  ImGui::End();
}

void ExplorerPanels::macro_view(const SimSnapshot& snap, float x, float w, float h, int frame) {
  ImGui::SetNextWindowPos(ImVec2(x, 0));
  ImGui::SetNextWindowSize(ImVec2(w, h));
  ImGui::Begin("Macro", nullptr, kView);
  if (snap.gauss_points.empty()) {
    ImGui::TextWrapped("%s", snap.message.c_str());
    ImGui::End();
    return;
  }
  const ImVec2 sz = view_size(ImGui::GetContentRegionAvail());
  const int vw = static_cast<int>(sz.x), vh = static_cast<int>(sz.y);
  const ViewKey fkey{
      snap.version, field_, selected_, analysis_.key(), 0, snap.shown, color_range_.generation(),
      compare_};
  if (!(fkey == macro_fk_)) {
    frame::MacroInput in = frame::run_macro_input(snap, field_, selected_);
    analysis_.decorate(snap, in);
    color_range_.apply(in.field);
    in.compared_gp = compare_;
    mf_ = frame::build_macro_frame(in);
    // The colour bar's labels, for the GUI tests (a locked bar keeps them).
    std::string ticks;
    for (const auto& t : mf_.colorbar.ticks) ticks += " " + t.label;
    if (ticks != colorbar_logged_)
      log_.write("colour bar step %lld ticks%s", static_cast<long long>(snap.step), ticks.c_str());
    colorbar_logged_ = ticks;
    macro_fk_ = fkey;
    macro_k_ = {};  // new frame data: draw again
  }
  ViewKey key{snap.version, field_, selected_, vw, vh, snap.shown, color_range_.generation(),
              compare_};
  key.zoom = macro_nav_.generation();
  mf_.zoom = macro_nav_.zoom();
  mf_.text_px = key.text_px = view_text_px();  // the layout's room for text
  if (!(key == macro_k_)) {
    macro_t_.ensure(vw, vh, 4);
    render_view(mf_, macro_t_, "macro");
    macro_k_ = key;
  }
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  show_target(macro_t_);
  const bool hovered = ImGui::IsItemHovered();
  const auto layout = frame::macro_layout(mf_, vw, vh);
  if (!layout_logged_ && frame > 3) {
    log_.write("macro view %d %d %d %d", static_cast<int>(origin.x), static_cast<int>(origin.y), vw,
               vh);
    for (std::size_t g = 0; g < snap.gauss_points.size(); ++g) {
      const frame::V2 p = layout.xf.to_pixel(snap.gauss_points[g].x(), snap.gauss_points[g].y());
      log_.write("gp %zu at %d %d", g, static_cast<int>(origin.x + p.x),
                 static_cast<int>(origin.y + p.y));
    }
    layout_logged_ = true;
  }
  if (ImGui::IsItemHovered() || ImGui::IsItemClicked()) {
    const ImVec2 m = ImGui::GetMousePos();
    double wx, wy;
    layout.xf.to_world(m.x - origin.x, m.y - origin.y, wx, wy);
    const frame::PickResult pr =
        frame::pick_gauss_point(snap.nodes, snap.elements, snap.gauss_points, Vec2(wx, wy));
    if (pr.hit && ImGui::IsItemHovered() && !snap.fields.empty()) {
      // A node field reads the node nearest the cursor, a Gauss field the point.
      const auto& f = snap.fields[static_cast<std::size_t>(field_)];
      const frame::FieldReadout r = frame::field_readout(f, snap.nodes, snap.elements, pr);
      const bool node = r.location == frame::FieldLocation::Node;
      char value[48];
      if (r.ok)
        std::snprintf(value, sizeof value, "%.4g", r.value);
      else
        std::snprintf(value, sizeof value, "n/a");
      char at[40] = "";
      if (node && r.ok) std::snprintf(at, sizeof at, " at node %d", r.index);
      ImGui::SetTooltip("%s (point %d)\n%s%s = %s",
                        frame::gauss_point_label(pr.gauss_point).c_str(), pr.gauss_point,
                        f.name.c_str(), at, value);
      const std::array<std::int32_t, 3> shown{pr.gauss_point, field_, r.index};
      if (shown != hover_logged_) {
        log_.write("hover point %d field %d %s %d value %s", pr.gauss_point, field_,
                   node ? "node" : "gauss", r.index, value);
        hover_logged_ = shown;
      }
    }
    if (pr.hit && ImGui::IsItemClicked(ImGuiMouseButton_Right)) {
      // The point compared with the selected one (its VE beside it, its
      // histories dashed on the same plots); again on it: no comparison.
      compare_ = compare_ == pr.gauss_point ? -1 : pr.gauss_point;
      if (compare_ >= 0) {
        sim_.post({K::Select, compare_});                       // watched from now on ...
        if (selected_ >= 0) sim_.post({K::Select, selected_});  // ... the selection unchanged
      }
      log_.write("compare point %d", compare_);
    }
    // Shift + left press: a pan (view_navigation.hpp), not a pick.
    if (pr.hit && ImGui::IsItemClicked(ImGuiMouseButton_Left) && !ViewNavigation::pan_modifier()) {
      selected_ = pr.gauss_point;
      sim_.post({K::Select, selected_});
      log_.write("select element %d gp %d point %d", selected_ / 4 + 1, selected_ % 4 + 1,
                 selected_);
    }
  }
  // After the picking: this frame picked on the picture it shows.
  const bool was_panning = macro_nav_.panning();
  if (macro_nav_.handle(hovered, layout.base, layout.mesh, origin)) {
    const frame::ViewZoom& z = macro_nav_.zoom();
    log_.write("macro zoom %.9g centre %.9g %.9g", z.zoom, z.cx, z.cy);
  }
  if (macro_nav_.panning() != was_panning)
    log_.write("macro pan %s", macro_nav_.panning() ? "on" : "off");
  ImGui::End();
}

// The selected point's committed VE from the snapshot, and beside it the
// compared point's (right click). Only watched points (those selected so
// far) have one: a point clicked while a step runs is watched when the step
// ends, and shown then. At a past step the VE of a point not watched then is
// replayed on request (SimulationSource::replay), for either point: the
// compared one was often right-clicked later than the step gone back to.
void ExplorerPanels::ve_view(const SimSnapshot& snap, float x, float w, float h) {
  ImGui::SetNextWindowPos(ImVec2(x, 0));
  ImGui::SetNextWindowSize(ImVec2(w, h));
  ImGui::Begin("Volume element", nullptr, kView);
  compare_drawn_ = compare_;
  if (snap.gauss_points.empty()) {
    ImGui::TextUnformatted("");
  } else if (!snap.has_ves()) {
    ImGui::TextWrapped("The material of %s has no Volume Element.", snap.scene.c_str());
  } else if (selected_ < 0 || static_cast<std::size_t>(selected_) >= snap.gauss_count()) {
    ImGui::TextUnformatted("Click a Gauss point in the macro view to see its VE.");
  } else {
    const bool two = compare_ >= 0 && compare_ != selected_ &&
                     static_cast<std::size_t>(compare_) < snap.gauss_count();
    ImVec2 sz = view_size(ImGui::GetContentRegionAvail());
    // Side by side: two halves, whether or not both VEs are there yet.
    if (two) sz.x = std::max(16.0f, 0.5f * (sz.x - ImGui::GetStyle().ItemSpacing.x));
    // Both VEs there: one scale, the smaller of their fits, so that sizes
    // (a dilated cell, a sheared one) compare by eye.
    ve_scale_ = 0;
    if (two && snap.has_ve(selected_) && snap.has_ve(compare_)) {
      const ViewKey fkey{snap.version, selected_, 0, 0, 0, snap.shown};
      if (!(fkey == ve_fk_)) vf_ = frame::run_ve_frame(snap, selected_), ve_fk_ = fkey;
      const ViewKey ckey{snap.version, compare_, 0, 0, 0, snap.shown};
      if (!(ckey == ve2_fk_)) vf2_ = frame::run_ve_frame(snap, compare_), ve2_fk_ = ckey;
      vf_->pixels_per_unit = vf2_->pixels_per_unit = 0;
      vf_->text_px = vf2_->text_px = view_text_px();
      const int sw = static_cast<int>(sz.x), sh = static_cast<int>(sz.y);
      ve_scale_ =
          std::min(frame::ve_layout(*vf_, sw, sh).base.sx, frame::ve_layout(*vf2_, sw, sh).base.sx);
      if (ve_scale_ != ve_scale_logged_)
        log_.write("ve side by side scale %.6g px per m", ve_scale_);
      ve_scale_logged_ = ve_scale_;
    }
    replay_asked_.clear();
    ve_slot(snap, 0, sz);
    if (two) {
      ImGui::SameLine();
      // A compared point whose VE cannot be had at this step is not drawn
      // on the plots either (the panel says why).
      if (!ve_slot(snap, 1, sz)) compare_drawn_ = -1;
    }
    if (!replay_asked_.empty()) {  // both slots' in one request: replayed side by side
      Request r{K::Replay, replay_asked_[0]};
      r.step = replay_asked_step_;
      if (replay_asked_.size() > 1) r.gp2 = replay_asked_[1];
      sim_.post(r);
    }
  }
  ImGui::End();
}

bool ExplorerPanels::ve_slot(const SimSnapshot& snap, int slot, ImVec2 sz) {
  const std::int32_t gp = slot == 0 ? selected_ : compare_;
  const int e = gp / 4 + 1, g = gp % 4 + 1;
  const auto k = static_cast<long long>(snap.step);
  const char* who = slot == 0 ? "selected" : "compared";
  if (snap.has_ve(gp)) {
    ViewKey key{snap.version, gp, 0, static_cast<int>(sz.x), static_cast<int>(sz.y), snap.shown};
    key.scale = ve_scale_;
    key.zoom = ve_nav_.generation();
    key.text_px = view_text_px();
    if (slot == 0) {
      const ViewKey fkey{snap.version, selected_, 0, 0, 0, snap.shown};
      if (!(fkey == ve_fk_)) {
        vf_ = frame::run_ve_frame(snap, selected_);
        ve_fk_ = fkey;
      }
      vf_->pixels_per_unit = ve_scale_;
      vf_->zoom = ve_nav_.zoom();
      vf_->text_px = key.text_px;
      if (!(key == ve_k_)) {
        ve_t_.ensure(key.w, key.h, 4);
        render_view(*vf_, ve_t_, "ve");
        ve_k_ = key;
      }
      const ImVec2 origin = ImGui::GetCursorScreenPos();
      show_target(ve_t_);
      const bool hovered = ImGui::IsItemHovered();
      ve_hover(*vf_, snap.ve_of(selected_), gp, key.w, key.h, origin, snap.step);
      ve_navigate(*vf_, hovered, key.w, key.h, origin, 0);
      if (ve_logged_ != selected_) {
        log_.write("ve panel point %d element %d gp %d discs %zu contacts %d", selected_, e, g,
                   snap.ve_of(selected_).discs.size(), vf_->counts.active);
        ve_logged_ = selected_;
      }
      // The timeline moved, or another point (a replayed one) is shown: another VE.
      const std::array<std::int64_t, 3> shown_ve{selected_, snap.step, snap.ve_of(selected_).step};
      if (ve_step_logged_ != shown_ve) {
        log_.write("ve panel step %lld point %d dem step %lld contacts %d", k, selected_,
                   static_cast<long long>(snap.ve_of(selected_).step), vf_->counts.active);
        ve_step_logged_ = shown_ve;
      }
    } else {
      if (!(key == ve2_k_)) {
        const ViewKey ckey{snap.version, compare_, 0, 0, 0, snap.shown};
        if (!(ckey == ve2_fk_) || !vf2_) vf2_ = frame::run_ve_frame(snap, compare_), ve2_fk_ = ckey;
        vf2_->pixels_per_unit = ve_scale_;
        vf2_->zoom = ve_nav_.zoom();
        vf2_->text_px = key.text_px;
        const frame::VeFrame& f2 = *vf2_;
        ve2_t_.ensure(key.w, key.h, 4);
        render_view(f2, ve2_t_, "ve-compared");
        ve2_k_ = key;
        log_.write("ve compare step %lld point %d dem step %lld contacts %d", k, compare_,
                   static_cast<long long>(snap.ve_of(compare_).step), f2.counts.active);
      }
      const ImVec2 origin = ImGui::GetCursorScreenPos();
      show_target(ve2_t_);
      const bool hovered = ImGui::IsItemHovered();
      if (vf2_) {
        ve_hover(*vf2_, snap.ve_of(compare_), gp, key.w, key.h, origin, snap.step);
        ve_navigate(*vf2_, hovered, key.w, key.h, origin, 1);
      }
    }
    log_ve_state(slot, gp, snap.step, snap.shown < 0 ? "shown live" : "shown");
    ve_drawn_index_[static_cast<std::size_t>(slot)] = snap.shown_index();
    return true;
  }
  // No VE here: a text of the slot's size says why (side by side keeps its halves).
  ImGui::BeginChild(slot == 0 ? "##ve_selected" : "##ve_compared", sz);
  bool drawable = true;
  // A run read from its folder keeps no VE: every step shown is replayed.
  if (snap.shown >= 0 || !snap.live) {
    // A past step that did not keep this point's VE (it was selected later,
    // or the timeline's memory budget dropped it): the simulation side
    // replays the point to that step, once per point and step; the
    // snapshot that carries the VE shows it above.
    // The run's step-0 record tells a run from the next one (a Reset).
    const ReplayKey want{gp, snap.step,
                         snap.history.empty() ? nullptr : snap.history.front().get()};
    if (!(replay_posted_[static_cast<std::size_t>(slot)] == want)) {
      replay_asked_.push_back(gp);
      replay_asked_step_ = snap.shown_index();  // the load step (history entry), not fem.step
      replay_posted_[static_cast<std::size_t>(slot)] = want;
      log_.write("replay point %d step %lld", gp, k);
    }
    // This point's replay: among those run side by side, or the one replay.
    frame::ReplayProgress rp = snap.replay;
    for (const frame::ReplayProgress& r : snap.replays)
      if (r.gp == gp && r.step == snap.step) rp = r;
    const std::string id = slot == 0 ? "##selected" : "##compared";
    if (rp.gp == gp && rp.step == snap.step && !rp.error.empty()) {
      ImGui::TextWrapped("VE of element %d gp %d (%s) at step %lld: cannot replay it: %s", e, g,
                         who, k, rp.error.c_str());
      if (slot == 1) ImGui::TextWrapped("(not drawn on the plots at this step)");
      log_ve_state(slot, gp, snap.step, "cannot replay: " + rp.error);
      if (rp.error == "cancelled") {
        if (ImGui::Button(("Replay again" + id).c_str())) {
          replay_posted_[static_cast<std::size_t>(slot)] = {};  // asked again next frame
          log_.write("replay again point %d step %lld", gp, k);
        }
        log_button_at("replay again", slot);
      }
      drawable = false;
    } else if (rp.gp == gp && rp.step == snap.step) {
      ImGui::TextWrapped("replaying element %d gp %d (%s) to step %lld: %d/%d sub-steps", e, g, who,
                         k, rp.done, rp.total);
      const float f = rp.total > 0 ? static_cast<float>(rp.done) / static_cast<float>(rp.total) : 0;
      ImGui::ProgressBar(f, ImVec2(std::min(sz.x, 240.0f), 0));
      if (ImGui::Button(("Cancel" + id).c_str())) {
        sim_.cancel_replay();
        log_.write("replay cancel point %d step %lld", gp, k);
      }
      log_button_at("replay cancel", slot);
      log_ve_state(slot, gp, snap.step,
                   "replaying " + std::to_string(rp.done) + "/" + std::to_string(rp.total));
    } else {  // not started yet: the simulation applies it once the step (or replay) it computes
              // ends
      ImGui::TextWrapped("replaying element %d gp %d (%s) to step %lld: waiting for the simulation",
                         e, g, who, k);
      log_ve_state(slot, gp, snap.step, "replay waiting");
    }
  } else {  // clicked mid-step: the simulation thread copies its VE when the step ends
    ImGui::TextWrapped("VE of element %d gp %d (%s): shown after the current step.", e, g, who);
    log_ve_state(slot, gp, snap.step, "after the current step");
  }
  ImGui::EndChild();
  return drawable;
}

void ExplorerPanels::ve_hover(const frame::VeFrame& f, const dem::VeState& s, std::int32_t gp,
                              int w, int h, ImVec2 origin, std::int64_t step) {
  const frame::VeLayout layout = frame::ve_layout(f, w, h);
  // Where a few discs are drawn, once per point and step shown: the GUI
  // tests hover them (as the macro view logs its Gauss points).
  const std::array<std::int64_t, 2> at{gp, step};
  if (ve_discs_logged_[static_cast<std::size_t>(gp == selected_ ? 0 : 1)] != at) {
    int n = 0;
    for (const frame::Disc& d : f.discs) {
      if (d.image || n >= 6) continue;
      const frame::V2 p = layout.xf.to_pixel(d.c);
      log_.write("ve disc point %d disc %d at %d %d", gp, d.index, static_cast<int>(origin.x + p.x),
                 static_cast<int>(origin.y + p.y));
      ++n;
    }
    ve_discs_logged_[static_cast<std::size_t>(gp == selected_ ? 0 : 1)] = at;
  }
  if (!ImGui::IsItemHovered()) return;
  const ImVec2 m = ImGui::GetMousePos();
  double wx, wy;
  layout.xf.to_world(m.x - origin.x, m.y - origin.y, wx, wy);
  const frame::VeReadout r =
      frame::ve_readout(f, s, frame::V2{static_cast<float>(wx), static_cast<float>(wy)});
  if (!r.hit) return;
  const std::string text = frame::ve_readout_text(r);
  ImGui::SetTooltip("%s (point %d)\n%s", frame::gauss_point_label(gp).c_str(), gp, text.c_str());
  const std::string line = "hover ve point " + std::to_string(gp) + " " + text;
  if (line != ve_hover_logged_) log_.write("%s", line.c_str());
  ve_hover_logged_ = line;
}

void ExplorerPanels::ve_navigate(const frame::VeFrame& f, bool hovered, int w, int h, ImVec2 origin,
                                 int slot) {
  const frame::VeLayout l = frame::ve_layout(f, w, h);
  const bool was_panning = ve_nav_.panning();
  if (ve_nav_.handle(hovered, l.base, l.area, origin, slot)) {
    const frame::ViewZoom& z = ve_nav_.zoom();
    log_.write("ve zoom %.9g centre %.9g %.9g", z.zoom, z.cx, z.cy);
  }
  if (ve_nav_.panning() != was_panning) log_.write("ve pan %s", ve_nav_.panning() ? "on" : "off");
  // Where the slot's image is, for the GUI tests (the area a zoom keeps to).
  const std::array<int, 5> at{slot, static_cast<int>(origin.x + l.area.x0),
                              static_cast<int>(origin.y + l.area.y0),
                              static_cast<int>(l.area.width()), static_cast<int>(l.area.height())};
  auto& last = ve_area_logged_[static_cast<std::size_t>(slot)];
  if (at != last)
    log_.write("ve area slot %d at %d %d size %d %d", at[0], at[1], at[2], at[3], at[4]);
  last = at;
}

void ExplorerPanels::log_button_at(const char* name, int slot) {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  const std::array<int, 2> at{static_cast<int>(0.5f * (a.x + b.x)),
                              static_cast<int>(0.5f * (a.y + b.y))};
  const std::string key = std::string(name) + (slot == 0 ? " selected" : " compared");
  auto& last = button_logged_[key];
  if (at != last) log_.write("%s button at %d %d", key.c_str(), at[0], at[1]);
  last = at;
}

void ExplorerPanels::log_ve_state(int slot, std::int32_t gp, std::int64_t step,
                                  const std::string& state) {
  std::string& last = ve_state_logged_[static_cast<std::size_t>(slot)];
  char head[96];
  std::snprintf(head, sizeof head,
                "ve %s point %d step %lld: ", slot == 0 ? "selected" : "compared", gp,
                static_cast<long long>(step));
  const std::string line = head + state;
  if (line == last) return;
  log_.write("%s", line.c_str());
  last = line;
}

void ExplorerPanels::plot_hover(std::size_t k, int w, int h, ImVec2 origin) {
  if (!ImGui::IsItemHovered() || k >= plots_drawn_.size()) return;
  const frame::PlotFrame& f = plots_drawn_[k];
  const ImVec2 m = ImGui::GetMousePos();
  const frame::PlotReadout r =
      frame::plot_readout(f, frame::plot_layout(f, w, h), m.x - origin.x, m.y - origin.y);
  if (!r.hit) return;
  // A ring on the point read (the window's draw list: over the plot's image).
  ImGui::GetWindowDrawList()->AddCircle(ImVec2(origin.x + r.px, origin.y + r.py), 5.0f * em(),
                                        IM_COL32(20, 20, 20, 255), 0, 1.5f);
  const std::string text = frame::plot_readout_text(f, r);
  ImGui::SetTooltip("%s\n%s", plots_[k].title.c_str(), text.c_str());
  // With the mouse position: a test that moves onto the point read sees a line.
  char line[192];
  std::snprintf(line, sizeof line,
                "hover plot %zu series %d index %d x %.9g y %.9g at %d %d mouse %d %d", k, r.series,
                r.index, r.x, r.y, static_cast<int>(origin.x + r.px),
                static_cast<int>(origin.y + r.py), static_cast<int>(m.x), static_cast<int>(m.y));
  if (line != plot_hover_logged_) log_.write("%s", line);
  plot_hover_logged_ = line;
}

// The global response, the selected point's history and polar histogram
// (2 or 3 columns).
void ExplorerPanels::plots_view(const SimSnapshot& snap, float x, float y, float w, float h) {
  ImGui::SetNextWindowPos(ImVec2(x, y));
  ImGui::SetNextWindowSize(ImVec2(w, h));
  ImGui::Begin("Plots", nullptr, kFixed);
  if (!snap.gauss_points.empty()) {
    ViewKey fkey{snap.version, selected_, analysis_.key(), compare_drawn_, 0, snap.shown};
    fkey.range = field_;  // the history plot draws the mesh's field
    if (!(fkey == plot_fk_)) {
      plots_.clear();
      plots_.push_back(frame::run_global_plot(snap));
      plots_.push_back(frame::run_solver_plot(snap));
      for (auto& p : frame::run_point_plots(snap, selected_, compare_drawn_))
        plots_.push_back(std::move(p));
      // The field the mesh shows, at the selected (and compared) point:
      // any recorded quantity, the localisation indicator included. A node
      // field (the out-of-balance force) has no value at a point: no plot.
      const bool gauss_field =
          field_ >= 0 && static_cast<std::size_t>(field_) < snap.fields.size() &&
          snap.fields[static_cast<std::size_t>(field_)].location == frame::FieldLocation::Gauss;
      std::string history = "none";
      if (selected_ >= 0 && gauss_field) {
        plots_.push_back(frame::run_field_history_plot(snap, field_, selected_, compare_drawn_));
        history = snap.fields[static_cast<std::size_t>(field_)].name;
      }
      const auto polar = analysis_.polar(snap, selected_);
      if (polar) plots_.push_back(*polar);
      plot_fk_ = fkey;
      // What the plots draw, for the GUI tests (a polar plot that vanished).
      char what[192];
      std::snprintf(what, sizeof what, "plots %zu point %d compared %d polar %s history %s",
                    plots_.size(), selected_, compare_drawn_, polar ? "yes" : "no",
                    history.c_str());
      if (what != plots_logged_) log_.write("%s", what);
      plots_logged_ = what;
      plot_k_ = {};
    }
    // The layouts' room for text at the views' text size (--ui-scale).
    const float text_px = view_text_px();
    for (auto& p : plots_) p.text_px = text_px;
    // As many columns as the labels allow at this text size, rows at least
    // a few text lines high (the window scrolls then; plot_grid.hpp).
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const float sp = ImGui::GetStyle().ItemSpacing.x;
    ImFont* vfont = view_font();
    if (vfont) ImGui::PushFont(vfont);
    const PlotGrid grid = plot_grid(static_cast<int>(plots_.size()), avail.x, avail.y, sp,
                                    min_plot_height(text_px), [&](int cw, int ch) {
                                      for (const auto& p : plots_) {
                                        frame::PlotFrame q = p;
                                        if (!fit_plot_labels(q, cw, ch)) return false;
                                      }
                                      return true;
                                    });
    if (vfont) ImGui::PopFont();
    const int cols = grid.cols;
    ViewKey key{snap.version, selected_,   static_cast<int>(plots_.size()),
                grid.cell_w,  grid.cell_h, snap.shown};
    key.text_px = text_px;
    const bool redraw = !(key == plot_k_);
    if (redraw) plots_drawn_.assign(std::min(plots_.size(), plot_t_.size()), {});
    int fitting = 0;  // plots whose title and y label are drawn uncut
    for (std::size_t k = 0; k < plots_.size() && k < plot_t_.size(); ++k) {
      if (redraw) {
        // Labels shortened to the cell, measured in the views' font (plot_fit.hpp).
        frame::PlotFrame shown = plots_[k];
        ImFont* font = view_font();
        if (font) ImGui::PushFont(font);
        fitting += fit_plot_labels(shown, key.w, key.h) ? 1 : 0;
        if (font) ImGui::PopFont();
        plot_t_[k].ensure(key.w, key.h, 4);
        render_view(shown, plot_t_[k], "plot" + std::to_string(k + 1));
        plots_drawn_[k] = std::move(shown);
      }
      if (k % static_cast<std::size_t>(cols) != 0) ImGui::SameLine();
      const ImVec2 origin = ImGui::GetCursorScreenPos();
      show_target(plot_t_[k]);
      plot_hover(k, key.w, key.h, origin);
      if (k < plots_drawn_.size()) {  // the axes' rectangle, for the GUI tests
        const frame::Rect a = frame::plot_layout(plots_drawn_[k], key.w, key.h).axes;
        char at[128];
        std::snprintf(at, sizeof at, "plot %zu axes at %d %d size %d %d %s", k,
                      static_cast<int>(origin.x + a.x0), static_cast<int>(origin.y + a.y0),
                      static_cast<int>(a.width()), static_cast<int>(a.height()),
                      plots_[k].title.c_str());
        if (k >= plot_at_logged_.size()) plot_at_logged_.resize(k + 1);
        if (at != plot_at_logged_[k]) log_.write("%s", at);
        plot_at_logged_[k] = at;
      }
    }
    if (redraw) {  // for the GUI tests: no title cut at this size
      char fit[120];
      std::snprintf(fit, sizeof fit, "plot labels fit %d/%zu at %dx%d cols %d rows %d%s", fitting,
                    std::min(plots_.size(), plot_t_.size()), key.w, key.h, grid.cols, grid.rows,
                    grid.scrolls ? " scrolls" : "");
      if (fit != plot_fit_logged_) log_.write("%s", fit);
      plot_fit_logged_ = fit;
    }
    plot_k_ = key;
  }
  ImGui::End();
}

}  // namespace femxdem::explorer
