// femxdem-explorer: the live desktop GUI (Dear ImGui + GLFW). The coupled
// FEM×DEM run steps on its own thread (sim_thread.hpp, macro_source.hpp); each
// frame the GUI copies the latest snapshot and draws the panels (panels.hpp,
// shared with the browser build gui/web/), which build frame data with the
// same functions the headless frames use (femxdem/frame/run_view.hpp) and
// draw the views with the same renderer. This file is the desktop shell:
// options, the window, screenshots, the event log's file.
#define GLFW_INCLUDE_NONE  // GL comes from our loader (femxdem/render/gl.hpp)
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <imgui.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "event_log.hpp"
#include "export_names.hpp"
#include "femxdem/error.hpp"
#include "femxdem/io/atomic_file.hpp"
#include "femxdem/io/video.hpp"
#include "femxdem/render/gl.hpp"
#include "femxdem/render/image.hpp"
#include "femxdem/render/imgui_gl3.hpp"
#include "femxdem/scene/registry.hpp"
#include "key_presses.hpp"
#include "macro_source.hpp"
#include "open_source.hpp"
#include "panels.hpp"
#include "sim_thread.hpp"
#include "ui_font.hpp"
#include "window_pixels.hpp"

namespace {

using namespace femxdem;

struct Options {
  std::string scene = default_scene(FrontEnd::Explorer);
  std::string open;  // a run folder to explore instead (--open DIR)
  std::string event_log;
  int width = 1280, height = 800;
  double quit_after = 0;  // seconds, 0 = never (tests)
  bool play = false;
  std::string screenshot;     // window PNG written when the program ends
  std::int32_t select = -1;   // Gauss point selected at start (--select E:G)
  int shot_after_steps = -1;  // --screenshot-after-steps N: do N steps, then save
  std::string macro_shot;     // the macro view PNG saved then (--macro-screenshot)
  float ui_scale = 1;         // --ui-scale: text and widgets (ui_font.hpp)
};

std::atomic<bool> g_quit{false};
extern "C" void on_signal(int) {
  g_quit = true;
}

void usage() {
  std::printf(
      "usage: femxdem-explorer [--scene FILE|NAME | --open RUN_DIR] [--size WxH] [--select E:G]\n"
      "                        [--play] [--ui-scale S]\n"
      "                        [--event-log FILE] [--quit-after SECONDS] [--screenshot FILE]\n"
      "                        [--screenshot-after-steps N --macro-screenshot FILE]\n"
      "                        [--print-default-scene]\n"
      "Live explorer of a FEM×DEM biaxial run (default scene: %s), or (--open) of a run\n"
      "folder written by femxdem run, without recomputing it.\n"
      "--ui-scale S (0.5 to 4, default 1) scales text and widgets, e.g. 2 on a projector.\n"
      "Without a display use the headless mode:\n"
      "  femxdem run SCENE --frames 0.3,1.15,6.0 --out DIR\n",
      default_scene(FrontEnd::Explorer));
}

// Strict number parsing: the whole text a number within [lo, hi], else a
// message naming the option and the range (atoi/sscanf took "abc" for 0 and
// let 1073741825 overflow).
bool parse_long(const char* v, long lo, long hi, long& out) {
  char* end = nullptr;
  errno = 0;
  const long x = std::strtol(v, &end, 10);
  if (end == v || *end != '\0' || errno == ERANGE || x < lo || x > hi) return false;
  out = x;
  return true;
}
bool bad_value(const char* option, const char* v, const char* allowed) {
  std::fprintf(stderr, "femxdem-explorer: %s '%s': %s\n", option, v, allowed);
  return false;
}
// An output file's path: not a folder, FIFO, device or symlink, and its folder there.
bool check_output(const char* option, const std::string& path) {
  namespace fs = std::filesystem;
  const std::string kind = non_regular_kind(path);
  if (!kind.empty())
    return bad_value(option, path.c_str(),
                     ("exists and is " + kind + ", not a regular file: give a file name").c_str());
  fs::path parent = fs::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty() && !fs::is_directory(parent, ec))
    return bad_value(option, path.c_str(),
                     ("its folder " + parent.string() + " does not exist").c_str());
  return true;
}

bool parse(int argc, char** argv, Options& o) {
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    auto next = [&]() -> const char* { return k + 1 < argc ? argv[++k] : nullptr; };
    const char* v = nullptr;
    if (a == "--help" || a == "-h") {
      usage();
      std::exit(0);
    } else if (a == "--print-default-scene") {
      std::printf("%s\n", default_scene(FrontEnd::Explorer));
      std::exit(0);
    } else if (a == "--play") {
      o.play = true;
    } else if (!(v = next())) {
      std::fprintf(stderr, "femxdem-explorer: %s needs a value\n", a.c_str());
      return false;
    } else if (a == "--scene") {
      o.scene = v;
    } else if (a == "--open") {
      o.open = v;
    } else if (a == "--event-log") {
      o.event_log = v;
      if (!check_output("--event-log", v)) return false;
    } else if (a == "--size") {
      // The largest window X and GL take everywhere: 8192 (an X error beyond).
      const std::string s = v;
      const auto x = s.find('x');
      long w = 0, h = 0;
      if (x == std::string::npos || !parse_long(s.substr(0, x).c_str(), 320, 8192, w) ||
          !parse_long(s.substr(x + 1).c_str(), 240, 8192, h))
        return bad_value("--size", v,
                         "wants WIDTHxHEIGHT, width in [320, 8192], height in [240, 8192]");
      o.width = static_cast<int>(w);
      o.height = static_cast<int>(h);
    } else if (a == "--quit-after") {
      char* end = nullptr;
      o.quit_after = std::strtod(v, &end);
      if (end == v || *end != '\0' || !std::isfinite(o.quit_after) || o.quit_after < 0)
        return bad_value("--quit-after", v, "wants seconds, a number >= 0 (0 = never)");
    } else if (a == "--screenshot") {
      o.screenshot = v;
      if (!check_output("--screenshot", v)) return false;
    } else if (a == "--select") {
      // ELEMENT:GP, element 1 .. 2^29 (4 (e - 1) + gp - 1 must fit an int).
      const std::string s = v;
      const auto colon = s.find(':');
      long e = 0, g = 0;
      if (colon == std::string::npos || !parse_long(s.substr(0, colon).c_str(), 1, 1L << 29, e) ||
          !parse_long(s.substr(colon + 1).c_str(), 1, 4, g))
        return bad_value(
            "--select", v,
            "wants ELEMENT:GP, 1-based, element 1..536870912 (and the mesh's), gp 1..4");
      o.select = static_cast<std::int32_t>(4 * (e - 1) + (g - 1));
    } else if (a == "--screenshot-after-steps") {
      long n = 0;
      if (!parse_long(v, 0, 1000000, n))
        return bad_value("--screenshot-after-steps", v, "wants a step count in [0, 1000000]");
      o.shot_after_steps = static_cast<int>(n);
    } else if (a == "--ui-scale") {
      char* end = nullptr;
      const double s = std::strtod(v, &end);
      if (end == v || *end != '\0' || !std::isfinite(s) || s < explorer::kUiScaleMin ||
          s > explorer::kUiScaleMax)
        return bad_value("--ui-scale", v, "wants a number in [0.5, 4] (1: the default size)");
      o.ui_scale = static_cast<float>(s);
    } else if (a == "--macro-screenshot") {
      o.macro_shot = v;
      if (!check_output("--macro-screenshot", v)) return false;
    } else {
      std::fprintf(stderr, "femxdem-explorer: unknown option '%s'\n", a.c_str());
      return false;
    }
  }
  return true;
}

void no_display(const char* why) {
  std::fprintf(stderr,
               "femxdem-explorer: no display available (%s).\n"
               "The explorer needs a desktop session. Without one, render frames headless:\n"
               "  femxdem run SCENE --frames 0.3,1.15,6.0 --out DIR\n"
               "(frames at e11 = 0.3 %%, 1.15 %%, 6.0 %% are written as PNG files under DIR).\n",
               why);
}

const char* g_glfw_error = "unknown";
void on_glfw_error(int, const char* msg) {
  g_glfw_error = msg;
}

// Key events to the timeline's counter (key_presses.hpp); ImGui's GLFW back
// end, installed after it, calls it before its own handler.
void on_key(GLFWwindow*, int key, int, int action, int) {
  explorer::key_presses().on_key(key, action);
}

void* glfw_proc(const char* name) {
  return reinterpret_cast<void*>(glfwGetProcAddress(name));
}

bool save_window_png(int w, int h, const std::string& path) {
  return render::write_png(explorer::read_window(w, h), path);
}

// Export frames: the frames in `dir` as frames.mp4 (io/video.hpp: ffmpeg
// run without a shell, waited for, never over a file) when asked and
// `ffmpeg` was found; what became of it, for the panel.
std::string frames_video(const std::string& dir, bool asked, const std::string& ffmpeg) {
  const std::string pattern = (std::filesystem::path(dir) / "frame-%05d.png").string();
  const std::string video = (std::filesystem::path(dir) / "frames.mp4").string();
  if (ffmpeg.empty())
    return "ffmpeg is not installed, so no video (with it: " + io::video_command(pattern, video) +
           ")";
  if (!asked) return "no video (not ticked)";
  const std::string error = io::encode_video(ffmpeg, pattern, video);
  return error.empty() ? "video " + video : error + " (the frames are kept)";
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  if (!parse(argc, argv, opt)) {
    usage();
    return 2;
  }
  // The scene is read (and checked) before any window: a bad --scene is a
  // plain error message, with or without a display.
  std::unique_ptr<explorer::SimulationSource> source =
      explorer::open_for_shell(opt.scene, opt.open, opt.select, "--select");
  if (!source) return 2;
  explorer::EventLog log(opt.event_log);
  std::signal(SIGTERM, on_signal);
  std::signal(SIGINT, on_signal);
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!display || !*display) && (!wayland || !*wayland)) {
    no_display("DISPLAY is not set");
    log.write("no-display");
    return 3;
  }
  glfwSetErrorCallback(on_glfw_error);
  if (!glfwInit()) {
    no_display(g_glfw_error);
    log.write("no-display");
    return 3;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  GLFWwindow* win = glfwCreateWindow(opt.width, opt.height, "femxdem-explorer", nullptr, nullptr);
  if (!win) {
    no_display(g_glfw_error);
    glfwTerminate();
    return 3;
  }
  glfwMakeContextCurrent(win);
  glfwSwapInterval(1);
  const char* missing = nullptr;
  if (!render::load_gl(glfw_proc, &missing)) {
    std::fprintf(stderr, "femxdem-explorer: OpenGL 3.3 entry point %s missing\n", missing);
    return 4;
  }
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // fixed, reproducible layout
  // The fonts and the style (colours, sizes) for the scale asked for.
  const std::string font_note = explorer::set_ui_scale(opt.ui_scale);
  if (!font_note.empty()) std::fprintf(stderr, "femxdem-explorer: %s\n", font_note.c_str());
  log.write("ui scale %.2f font %s", static_cast<double>(explorer::ui_scale()),
            font_note.empty() ? explorer::kUiFontFile : "imgui-default");
  glfwSetKeyCallback(win, on_key);
  ImGui_ImplGlfw_InitForOpenGL(win, true);
  render::imgui_gl3_init();

  int exit_code = 0;
  // A frame the panels cannot build (data that no check refused) ends the
  // program with its message and exit 2, never with an abort.
  try {
    explorer::SimThread sim(std::move(source));
    // ffmpeg looked up once: Export frames offers a video only with it.
    const std::string ffmpeg = io::find_ffmpeg();
    explorer::PanelOptions panel_options;
    panel_options.can_video = !ffmpeg.empty();
    explorer::ExplorerPanels panels(sim, log, opt.select, panel_options);
    for (int k = 0; k < opt.shot_after_steps; ++k) sim.post({explorer::Request::Kind::StepOnce});
    if (opt.play) sim.post({explorer::Request::Kind::Play});
    explorer::SimSnapshot snap;
    bool macro_shot_done = false;
    std::string frames_dir;  // Export frames: the folder of the frames being written
    const auto start = std::chrono::steady_clock::now();
    int frames = 0;
    double fps_t0 = glfwGetTime(), fps = 0;
    auto seconds = [&] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };

    while (!glfwWindowShouldClose(win)) {
      glfwPollEvents();
      const bool last_frame = g_quit.load();  // signalled: draw once more, then leave
      if (opt.quit_after > 0 && seconds() > opt.quit_after) break;
      sim.latest(snap);  // a copy under the snapshot mutex; VEs and history are shared
      if (++frames % 30 == 0) {
        const double now = glfwGetTime();
        fps = 30 / (now - fps_t0);
        fps_t0 = now;
      }
      render::imgui_gl3_new_frame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      int fb_w = 0, fb_h = 0;
      glfwGetFramebufferSize(win, &fb_w, &fb_h);
      panels.draw(snap, static_cast<float>(fb_w), static_cast<float>(fb_h), fps, frames);
      ImGui::Render();
      glViewport(0, 0, fb_w, fb_h);
      glClearColor(0.94f, 0.94f, 0.94f, 1);
      glClear(GL_COLOR_BUFFER_BIT);
      render::imgui_gl3_render(ImGui::GetDrawData());
      // --screenshot-after-steps: once the snapshot of step N has been drawn.
      const bool have_run = !snap.gauss_points.empty();
      const render::Target& macro_t = panels.macro_target();
      if (opt.shot_after_steps >= 0 && !macro_shot_done && have_run &&
          snap.step >= opt.shot_after_steps && panels.macro_version() == snap.version &&
          frames > 3) {
        bool ok = true;
        if (!opt.macro_shot.empty())
          ok = render::write_png(panels.renderer().read(macro_t), opt.macro_shot);
        if (!opt.screenshot.empty()) ok = save_window_png(fb_w, fb_h, opt.screenshot) && ok;
        log.write("macro-screenshot %s %d %d step %lld eps11 %.4f selected %d field %d %s",
                  opt.macro_shot.c_str(), macro_t.width(), macro_t.height(),
                  static_cast<long long>(snap.step), snap.eps11, panels.selected(), panels.field(),
                  ok ? "ok" : "failed");
        macro_shot_done = true;
      }
      if (!opt.screenshot.empty() &&
          (last_frame || (opt.quit_after > 0 && seconds() > opt.quit_after - 0.05)))
        if (save_window_png(fb_w, fb_h, opt.screenshot)) {
          log.write("screenshot %s ok", opt.screenshot.c_str());
          opt.screenshot.clear();
        }
      if (panels.take_screenshot_request()) {
        // Named by the step the views show (the timeline's), never over a file.
        const std::string name = explorer::unused_shot_name("", panels.shown_step());
        const bool ok =
            save_window_png(fb_w, fb_h, std::string(name) + ".png") &&
            render::write_png(panels.renderer().read(macro_t), std::string(name) + "-macro.png");
        panels.set_status(ok ? std::string("saved ") + name + ".png and " + name + "-macro.png"
                             : "screenshot failed");
        log.write("screenshot %s %s", name.c_str(), ok ? "ok" : "failed");
      }
      if (const auto csv = panels.take_csv_request()) {
        // Created exclusively ("wx": never over a file or through a link
        // that appeared since the name was chosen).
        const std::string name = explorer::unused_csv_name("", panels.shown_step());
        std::FILE* out = std::fopen(name.c_str(), "wx");
        bool ok = out && std::fwrite(csv->data(), 1, csv->size(), out) == csv->size();
        if (out) ok = std::fclose(out) == 0 && ok;
        panels.set_status(ok ? "saved " + name : "could not write " + name);
        log.write("export csv %s %s", name.c_str(), ok ? "ok" : "failed");
      }
      if (auto panel = panels.take_panel_export()) {
        std::string name, err;
        if (panel->frame > 0) {  // Export frames: a folder of numbered frames
          if (panel->frame == 1) {
            frames_dir = explorer::unused_frames_dir("", panel->panel, panel->first, panel->last);
            std::error_code ec;
            std::filesystem::create_directories(frames_dir, ec);
          }
          name = (std::filesystem::path(frames_dir) / explorer::frame_file_name(panel->frame))
                     .string();
        } else {
          // Drawn off-screen at the size asked for; named by the step shown,
          // never over a file (export_names.hpp).
          name = explorer::unused_panel_png("", panels.shown_step(), panel->panel,
                                            panel->image.width, panel->image.height);
        }
        const bool ok = render::write_png(panel->image, name, &err);
        if (panel->frame > 0) {
          log.write("export frame %d/%d %s %s", panel->frame, panel->frames, name.c_str(),
                    ok ? "ok" : "failed");
          std::string note = std::to_string(panel->frame) + "/" + std::to_string(panel->frames) +
                             " frames in " + frames_dir;
          if (ok && panel->frame == panel->frames) {
            const std::string video = frames_video(frames_dir, panel->video, ffmpeg);
            note += "; " + video;
            log.write("frames done %s %d: %s", frames_dir.c_str(), panel->frames, video.c_str());
          }
          panels.set_status(ok ? note : "could not write " + name + ": " + err);
        } else {
          panels.set_status(ok ? "saved " + name : "could not write " + name + ": " + err);
          log.write("export panel %s %s %dx%d %s", panel->panel.c_str(), name.c_str(),
                    panel->image.width, panel->image.height, ok ? "ok" : "failed");
        }
      }
      glfwSwapBuffers(win);
      if (const auto scale = panels.take_ui_scale_request()) {  // between frames: new fonts
        const std::string note = explorer::set_ui_scale(*scale);
        render::imgui_gl3_fonts_changed();
        if (!note.empty()) panels.set_status(note);
        log.write("ui scale %.2f", static_cast<double>(explorer::ui_scale()));
      }
      if (last_frame) break;
    }
    log.write("quit");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "femxdem-explorer: error: %s\n", e.what());
    log.write("error %s", e.what());
    exit_code = dynamic_cast<const InputError*>(&e) ? 2 : 3;
  }
  render::imgui_gl3_shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(win);
  glfwTerminate();
  return exit_code;
}
