#pragma once
// The explorer's four windows — Controls, Macro (the mesh, click to select a
// Gauss point), Volume element (force chains), Plots — laid out over the
// whole framebuffer, drawn with the shared renderer. The same code serves
// the desktop explorer (main.cpp, GLFW) and the browser build
// (gui/web/main_web.cpp, Emscripten): only the shell around it differs.
// Needs a current GL context with render::load_gl() done and an ImGui
// context with the renderer's back end (render::imgui_gl3_init()).
#include <imgui.h>

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "analysis_overlay.hpp"
#include "branch_controls.hpp"
#include "color_range.hpp"
#include "event_log.hpp"
#include "femxdem/frame/macro.hpp"
#include "femxdem/frame/plot.hpp"
#include "femxdem/frame/ve.hpp"
#include "femxdem/render/renderer.hpp"
#include "frame_range.hpp"
#include "open_dialog.hpp"
#include "panel_export.hpp"
#include "sim_control.hpp"
#include "timeline.hpp"
#include "view_navigation.hpp"
#include "widget_rows.hpp"

namespace femxdem::explorer {

struct PanelOptions {
  // Screenshot, Export CSV, Export panel and Export frames: on the desktop
  // files in the working folder, in the browser downloads (the shell's
  // business; only the tooltips say which).
  bool downloads = false;
  std::string shell_note;   // a line under the controls (e.g. the web build's limits)
  std::string runs_folder;  // where File → Open looks for run folders ("" = working folder)
  double wheel_scale = 1;   // ImGui's wheel amount → zoom notches (view_navigation.hpp)
  bool can_video = false;   // ffmpeg found: Export frames offers a video (frame_range.hpp)
  NoVideo no_video;         // else why not
};

class ExplorerPanels {
 public:
  // `selected`: the Gauss point selected at start (−1 none); it is posted to
  // `sim` here. The log also gets the "ready", "snapshot step", "macro view"
  // / "gp", "select" and "ve panel" lines the end-to-end tests read.
  ExplorerPanels(SimControl& sim, EventLog& log, std::int32_t selected, PanelOptions opt = {});

  // Between ImGui::NewFrame() and ImGui::Render(): all four windows over a
  // width × height framebuffer; views are redrawn only when what they show
  // changed. `fps` is shown; `frame` counts the shell's frames.
  void draw(const SimSnapshot& snap, float width, float height, double fps, int frame);

  // A UI scale the buttons asked for since the last call: the shell applies
  // it between two frames (set_ui_scale, ui_font.hpp) and then logs it.
  std::optional<float> take_ui_scale_request();
  // The Screenshot button was pressed since the last call.
  bool take_screenshot_request();
  // The "Export CSV" button was pressed since the last call: the plots'
  // data then (frame::plots_csv), for the shell to write.
  std::optional<std::string> take_csv_request();
  // "Export PNG" was pressed since the last call: the panel drawn again at
  // the size asked for (panel_export.hpp), for the shell to write.
  struct PanelImage {
    std::string panel;  // "macro", "ve", "ve-compared", "plot1", ...
    render::Image image;
    // Export frames (frame_range.hpp): frame `frame` (from 1) of `frames`,
    // of load steps first..last; 0: a single panel.
    int frame = 0, frames = 0, first = 0, last = 0;
    bool video = false;  // the last frame written, make frames.mp4 of them
  };
  std::optional<PanelImage> take_panel_export();
  // Export frames is under way (false once its last frame is handed over,
  // or when it was cancelled or stopped before).
  bool frames_active() const { return frames_.active(); }
  void set_status(std::string s) { status_ = std::move(s); }

  render::Renderer& renderer() { return renderer_; }
  const render::Target& macro_target() const { return macro_t_; }
  // The snapshot version the macro target shows (0: none yet).
  std::uint64_t macro_version() const { return macro_k_.version; }
  std::int32_t selected() const { return selected_; }
  // The step the views showed in the last draw() (the timeline's choice).
  long long shown_step() const { return shown_step_; }
  int field() const { return field_; }

 private:
  // Views are re-drawn only when what they show changes.
  struct ViewKey {
    std::uint64_t version = 0;
    int a = 0, b = 0, w = 0, h = 0;
    int shown = -1;     // the timeline's step (−1: live)
    int range = 0;      // the colour-bar controls' generation (macro view)
    int compare = -1;   // the compared point marked on the mesh (macro view)
    double scale = 0;   // VEs side by side: their common px per m (0: each fitted)
    int zoom = 0;       // the view's zoom and pan (ViewNavigation::generation)
    float text_px = 0;  // the views' text height (--ui-scale, the UI-scale buttons)
    bool operator==(const ViewKey&) const = default;
  };
  void controls(const SimSnapshot& snap, float w, float h, double fps);
  void macro_view(const SimSnapshot& snap, float x, float w, float h, int frame);
  void ve_view(const SimSnapshot& snap, float x, float w, float h);
  // One VE of the panel (slot 0 the selected point, 1 the compared one) in
  // a `sz` box: the VE, or why it is not there (a replay asked for). False
  // when it cannot be had at this step (its replay failed).
  bool ve_slot(const SimSnapshot& snap, int slot, ImVec2 sz);
  // "ve selected|compared point P step K: STATE" when a slot's state changes
  // (shown live, shown, replaying, replay waiting, after the current step,
  // cannot replay: why), for the GUI tests.
  void log_ve_state(int slot, std::int32_t gp, std::int64_t step, const std::string& state);
  void plots_view(const SimSnapshot& snap, float x, float y, float w, float h);
  // The read-out of the disc and contact under the cursor in a VE drawn
  // w × h at `origin` (frame/ve_pick.hpp): a tooltip, and "hover ve point P
  // disc D ..." in the event log; "ve disc point P disc D at X Y" for a few
  // discs once per point and step, for the GUI tests.
  void ve_hover(const frame::VeFrame& f, const dem::VeState& s, std::int32_t gp, int w, int h,
                ImVec2 origin, std::int64_t step);
  // The VE view's zoom and pan (both VEs of a side-by-side pair share it),
  // after the slot's image and its read-out.
  void ve_navigate(const frame::VeFrame& f, bool hovered, int w, int h, ImVec2 origin, int slot);
  void log_snapshot(const SimSnapshot& snap);
  // Draws a view in the views' font; "view text NAME WxH: ..." in the event
  // log when the legibility of what it drew (render/text_check.hpp) changes.
  template <class Frame>
  void render_view(const Frame& f, render::Target& t, const std::string& name);
  // "view text NAME WxH: ..." when a view's (or the Controls panel's) check changes.
  void log_text_check(const std::string& name, int w, int h, const render::TextCheck& c);
  WidgetRows rows_;  // the Controls panel's rows of widgets, checked as the views' text
  void ui_scale_controls();
  std::map<std::string, std::string> text_logged_;  // render_view's last line per view
  // "View: macro ×Z, VE ×Z [Reset view]" (and key R): the views' zoom.
  void view_controls();
  // The panel `name` (PanelImage::panel) drawn off-screen at w × h from
  // the frame data shown; nullopt when it is not there now.
  std::optional<render::Image> render_panel(const std::string& name, int w, int h);
  // The read-out of plot k under the cursor (drawn w × h at `origin`).
  void plot_hover(std::size_t k, int w, int h, ImVec2 origin);
  // The keys the GUI tests press as ImGui saw them ("key Right pressed",
  // "key Right released"), and the mouse position once a frame saw it move
  // ("mouse at X Y"): a test waits on these lines, not on fixed sleeps that
  // a loaded machine's slow frames outlast.
  void log_input();
  // Another run was opened: selections and timeline start again on it.
  void on_new_source(const SimSnapshot& snap);

  SimControl& sim_;
  EventLog& log_;
  PanelOptions opt_;
  long long shown_step_ = 0;
  std::vector<std::array<int, 2>> field_logged_;  // where each field's button was logged
  int mode_logged_ = -1;                    // 1 live, 0 an opened run folder: the controls shown
  std::array<int, 2> shot_logged_{-1, -1};  // where the Screenshot button was logged
  std::array<int, 2> csv_logged_{-1, -1};   // where the Export CSV button was logged
  std::optional<std::string> csv_request_;
  std::array<std::array<std::int64_t, 2>, 2> ve_discs_logged_{{{-1, -1}, {-1, -1}}};
  std::string ve_hover_logged_;
  int mouse_logged_[2] = {-1, -1};                        // log_input()'s last "mouse at"
  std::array<std::int32_t, 3> hover_logged_{-1, -1, -1};  // the tooltip's point, field, index
  render::Renderer renderer_;
  render::Target macro_t_, ve_t_, ve2_t_;  // ve2_t_: the compared point's VE
  std::array<render::Target, 8> plot_t_;
  ViewKey macro_k_, ve_k_, ve2_k_, plot_k_;
  // Frame data, rebuilt only when the snapshot, field or selection changes.
  ViewKey macro_fk_, ve_fk_, plot_fk_;
  Timeline timeline_;              // the step the views show (timeline.hpp)
  BranchControls branch_;          // "continue from this step" (branch_controls.hpp)
  OpenDialog open_;                // File → Open (open_dialog.hpp)
  std::uint64_t source_seen_ = 0;  // the snapshots' source last drawn
  std::size_t overlays_logged_ = 0;
  ColorRangeControls color_range_;  // colour-bar lock, range, log (color_range.hpp)
  std::string colorbar_logged_;
  AnalysisOverlay analysis_;  // band outline, polar histogram (analysis_overlay.hpp)
  frame::MacroFrame mf_;
  std::optional<frame::VeFrame> vf_, vf2_;  // vf2_: the compared point's
  ViewKey ve2_fk_;
  double ve_scale_logged_ = -1;
  double ve_scale_ = 0;  // both VEs' px per m when side by side, else 0
  std::vector<frame::PlotFrame> plots_;
  std::vector<frame::PlotFrame> plots_drawn_;  // plots_ with the labels fitted, as drawn
  std::string plot_hover_logged_;
  std::vector<std::string> plot_at_logged_;
  std::array<std::array<int, 5>, 2> ve_area_logged_{};
  ViewNavigation macro_nav_, ve_nav_;  // zoom and pan (view_navigation.hpp); both VEs share one
  std::string zoom_logged_;
  PanelExportControls export_;
  FrameRangeControls frames_;
  // Export frames: moves the timeline and hands each step's frame over.
  void frames_step(const SimSnapshot& snap);
  int drawn_index_ = -1;                       // the load step the views drew last frame
  std::array<int, 2> ve_drawn_index_{-1, -1};  // the load step of each VE slot drawn, −1 none
  std::optional<PanelImage> export_request_;
  std::int32_t selected_ = -1;
  std::int32_t compare_ = -1;  // shown beside the selected point (right click), −1 none
  int field_ = 0;
  float run_to_ = 3.0f;
  bool shot_ = false, ready_logged_ = false, layout_logged_ = false;
  std::int32_t ve_logged_ = -2;
  std::array<std::int64_t, 3> ve_step_logged_{-1, -1, -1};  // point, step, DEM step last logged
  struct ReplayKey {  // a replay asked for: point, step, of which run
    std::int32_t gp = -1;
    std::int64_t step = -1;
    const void* run = nullptr;
    bool operator==(const ReplayKey&) const = default;
  };
  std::array<ReplayKey, 2> replay_posted_;  // each slot's last one, asked once, not every frame
  // The points whose replay the slots asked for this frame (posted as one
  // request, so that a run folder replays them side by side), and the step.
  std::vector<std::int32_t> replay_asked_;
  int replay_asked_step_ = -1;
  // Logs "NAME button at X Y" (the last item's centre, window pixels) when
  // it moves, per slot, for the GUI tests' clicks.
  void log_button_at(const char* name, int slot);
  std::map<std::string, std::array<int, 2>> button_logged_;
  std::array<std::string, 2> ve_state_logged_;
  std::int32_t compare_drawn_ = -1;  // compare_, or −1 when its VE cannot be had at the step shown
  std::string plots_logged_, plot_fit_logged_;
  std::optional<float> ui_scale_request_;
  std::array<int, 2> scale_logged_{-1, -1};  // where the UI scale + button was logged
  std::int64_t step_logged_ = -1;
  int frames_since_step_ = 0;  // frames drawn since the shown step changed
  std::string status_;
  std::string solver_logged_;  // the solver line last written to the log
};

}  // namespace femxdem::explorer
