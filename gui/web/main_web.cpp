// femxdem-explorer in a browser (Emscripten, WebAssembly + WebGL2): the same
// panels (gui/explorer/panels.hpp), renderer and engine as the desktop
// explorer; this file is only the browser shell. Differences, and why:
// - The engine steps on its own thread (SimThread, a Web Worker sharing the
//   module's memory), as on the desktop: the page keeps drawing and answering
//   while a load step computes. That needs SharedArrayBuffer, i.e. a
//   cross-origin-isolated page (scripts/web_server.py sends the headers).
//   Built with FEMXDEM_WEB_THREADS=OFF it steps cooperatively in the page's
//   main loop instead (SimStepper): any static server will do, but the page
//   does not respond while a load step computes.
// - Default scene femxdem-tiny (a load step takes about a second here; the
//   desktop default cgm2-teaching takes tens of seconds per load step in
//   one thread): default_scene(FrontEnd::Browser), femxdem/scene/registry.hpp.
//   Any embedded scene can be asked for, and a small run folder bundled
//   with the page (/runs/femxdem-tiny: ?open=/runs/femxdem-tiny, or Open...)
//   is explored as femxdem-explorer --open explores one.
// - Options come from the page's URL (shell.html turns ?scene=NAME&select=E:G
//   &play&steps=N&ui-scale=S into --scene NAME --select E:G --play --steps N
//   --ui-scale S); the
//   event log goes to standard output, i.e. the browser console.
// - Screenshot, Export CSV, Export panel and Export frames are downloads,
//   named as the desktop names its files (export_names.hpp), of the same
//   pixels, PNG encoder and CSV text; Export frames' numbered PNGs come as
//   one .zip of them (one download; no ffmpeg, so no video).
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <emscripten.h>
#include <emscripten/html5.h>
#include <imgui.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

#include "event_log.hpp"
#include "export_names.hpp"
#include "femxdem/render/gl.hpp"
#include "femxdem/render/image.hpp"
#include "femxdem/render/imgui_gl3.hpp"
#include "femxdem/scene/registry.hpp"
#include "frames_archive.hpp"
#include "key_presses.hpp"
#include "macro_source.hpp"
#include "open_source.hpp"
#include "panels.hpp"
#include "sim_stepper.hpp"
#include "ui_font.hpp"
#include "window_pixels.hpp"
#ifdef FEMXDEM_WEB_THREADS
#include "sim_thread.hpp"
#endif

namespace {

using namespace femxdem;

// Where the build bundles its small run folders (gui/web/CMakeLists.txt:
// femxdem-tiny run by the native femxdem, scripts/build-web.sh).
constexpr const char* kBundledRuns = "/runs";

// Simulation time per frame beyond the first step (a step is indivisible).
constexpr double kStepBudgetMs = 10;

struct Options {
  std::string scene = default_scene(FrontEnd::Browser);
  std::string open;  // a run folder in the page's file system (?open=/runs/femxdem-tiny)
  std::int32_t select = -1;
  bool play = false;
  int steps = 0;
  float ui_scale = 1;  // ?ui-scale=S (ui_font.hpp)
};

bool parse(int argc, char** argv, Options& o) {
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    const char* v = k + 1 < argc ? argv[k + 1] : nullptr;
    if (a == "--play") {
      o.play = true;
      continue;
    }
    if (!v) {
      std::fprintf(stderr, "femxdem-explorer: %s needs a value\n", a.c_str());
      return false;
    }
    ++k;
    if (a == "--scene") {
      o.scene = v;
    } else if (a == "--open") {
      o.open = v;
    } else if (a == "--select") {
      int e = 0, g = 0;
      if (std::sscanf(v, "%d:%d", &e, &g) != 2 || e < 1 || g < 1 || g > 4) {
        std::fprintf(stderr,
                     "femxdem-explorer: select wants ELEMENT:GP (1-based, gp 1..4), got '%s'\n", v);
        return false;
      }
      o.select = 4 * (e - 1) + (g - 1);
    } else if (a == "--steps") {
      o.steps = std::atoi(v);
      if (o.steps < 0 || o.steps > 1000) {
        std::fprintf(stderr, "femxdem-explorer: steps wants 0..1000, got '%s'\n", v);
        return false;
      }
    } else if (a == "--ui-scale") {
      char* end = nullptr;
      const double s = std::strtod(v, &end);
      if (end == v || *end != '\0' || !(s >= explorer::kUiScaleMin && s <= explorer::kUiScaleMax)) {
        std::fprintf(stderr, "femxdem-explorer: ui-scale wants a number in [0.5, 4], got '%s'\n",
                     v);
        return false;
      }
      o.ui_scale = static_cast<float>(s);
    } else {
      std::fprintf(stderr,
                   "femxdem-explorer: unknown option '%s' (scene, open, select, play, steps, "
                   "ui-scale)\n",
                   a.c_str());
      return false;
    }
  }
  return true;
}

struct App {
  GLFWwindow* win = nullptr;
  explorer::EventLog log{"-"};
  std::unique_ptr<explorer::SimControl> sim;
  explorer::SimStepper* stepper = nullptr;  // the main-loop stepper, without threads
  std::unique_ptr<explorer::ExplorerPanels> panels;
  explorer::SimSnapshot snap;
  int frames = 0;
  double fps_t0 = 0, fps = 0;
  explorer::FramesArchive frames_zip;  // Export frames under way: its .zip so far
};
App* g_app = nullptr;  // lives as long as the page

// The canvas follows the browser window.
EM_BOOL on_resize(int, const EmscriptenUiEvent* e, void*) {
  if (g_app && e) glfwSetWindowSize(g_app->win, e->windowInnerWidth, e->windowInnerHeight);
  return EM_FALSE;
}

// Key events to the timeline's counter (key_presses.hpp); ImGui's GLFW back
// end, installed after it, calls it before its own handler.
void on_key(GLFWwindow*, int key, int, int action, int) {
  explorer::key_presses().on_key(key, action);
}

// A file handed to the browser as a download: copied out of the wasm heap
// first (a Blob may not be made from the shared memory of the threaded
// build), the browser names it `name` (or keeps repeated names apart).
void download(const std::uint8_t* data, std::size_t size, const std::string& name,
              const char* mime) {
  // JavaScript inside: kept as written (clang-format would split "=>" and the object),
  // its $0..$3 the arguments (not C++ identifiers: -Wpedantic's warning does not apply).
  // clang-format off
#pragma clang diagnostic push
#pragma clang diagnostic ignored "-Wdollar-in-identifier-extension"
  EM_ASM({
    const copy = new Uint8Array($1);
    copy.set(HEAPU8.subarray($0, $0 + $1));
    const a = document.createElement('a');
    a.href = URL.createObjectURL(new Blob([copy], {type: UTF8ToString($3)}));
    a.download = UTF8ToString($2);
    document.body.appendChild(a);
    a.click();
    a.remove();
    setTimeout(function() { URL.revokeObjectURL(a.href); }, 10000);
  }, data, static_cast<int>(size), name.c_str(), mime);
#pragma clang diagnostic pop
  // clang-format on
}

bool download_png(const render::Image& img, const std::string& name, std::string& error) {
  const std::vector<std::uint8_t> bytes = render::encode_png(img, &error);  // write_png's bytes
  if (bytes.empty()) return false;
  download(bytes.data(), bytes.size(), name, "image/png");
  return true;
}

// The last part of a path the shared naming gave in the page's (empty) /tmp.
std::string file_part(const std::string& path) {
  return path.substr(path.rfind('/') + 1);
}

// Export frames in a browser: each frame into one .zip (frames_archive.hpp).
void frames_to_zip(App& a, const explorer::ExplorerPanels::PanelImage& panel) {
  std::string name, error;
  const bool ok = a.frames_zip.add(panel.panel, panel.image, panel.frame, panel.frames, panel.first,
                                   panel.last, std::time(nullptr), name, error);
  a.log.write("export frame %d/%d %s %s", panel.frame, panel.frames, name.c_str(),
              ok ? "ok" : "failed");
  a.panels->set_status(ok ? std::to_string(panel.frame) + "/" + std::to_string(panel.frames) +
                                " frames for " + a.frames_zip.dir() + ".zip"
                          : "could not add " + name + ": " + error);
}

// The frames so far as DIR.zip: all of them, or those handed over before a
// Cancel (as the desktop keeps the frames written before it).
void download_frames(App& a) {
  const std::string dir = a.frames_zip.dir(), file = dir + ".zip";
  const std::size_t n = a.frames_zip.files();
  const int total = a.frames_zip.total();
  const std::vector<std::uint8_t> zip = a.frames_zip.take();
  download(zip.data(), zip.size(), file, "application/zip");
  const bool all = static_cast<int>(n) == total;
  const std::string of = all ? "" : " of " + std::to_string(total);
  a.panels->set_status("downloaded " + file + " (" + std::to_string(n) + " frames" + of + ")");
  a.log.write("frames done %s %zu: archive %s%s (download)", dir.c_str(), n, file.c_str(),
              of.c_str());
}

void on_frame(void*) {
  App& a = *g_app;
  glfwPollEvents();
  // The first frame shows "preparing ..."; the source starts on the second.
  if (a.stepper && a.frames > 0) a.stepper->pump(kStepBudgetMs);
  a.sim->latest(a.snap);
  if (++a.frames % 30 == 0) {
    const double now = emscripten_get_now();
    a.fps = 30e3 / (now - a.fps_t0);
    a.fps_t0 = now;
  }
  render::imgui_gl3_new_frame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  int fb_w = 0, fb_h = 0;
  glfwGetFramebufferSize(a.win, &fb_w, &fb_h);
  a.panels->draw(a.snap, static_cast<float>(fb_w), static_cast<float>(fb_h), a.fps, a.frames);
  ImGui::Render();
  glViewport(0, 0, fb_w, fb_h);
  glClearColor(0.94f, 0.94f, 0.94f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  render::imgui_gl3_render(ImGui::GetDrawData());
  // The exports as downloads, named as on the desktop (export_names.hpp:
  // by the step shown; the browser keeps its own copies apart).
  if (a.panels->take_screenshot_request()) {
    // The page's canvas as drawn this frame (before the callback returns).
    const std::string file =
        file_part(explorer::unused_shot_name("/tmp", a.panels->shown_step())) + ".png";
    std::string error;
    const bool ok = download_png(explorer::read_window(fb_w, fb_h), file, error);
    a.panels->set_status(ok ? "downloaded " + file : "screenshot failed: " + error);
    a.log.write("screenshot %s %s", file.c_str(), ok ? "ok (download)" : "failed");
  }
  if (const auto csv = a.panels->take_csv_request()) {
    const std::string file = file_part(explorer::unused_csv_name("/tmp", a.panels->shown_step()));
    download(reinterpret_cast<const std::uint8_t*>(csv->data()), csv->size(), file, "text/csv");
    a.panels->set_status("downloaded " + file);
    a.log.write("export csv %s ok (download)", file.c_str());
  }
  auto panel = a.panels->take_panel_export();
  if (panel && panel->frame > 0) {
    frames_to_zip(a, *panel);
  } else if (panel) {
    const std::string file = file_part(explorer::unused_panel_png(
        "/tmp", a.panels->shown_step(), panel->panel, panel->image.width, panel->image.height));
    std::string error;
    const bool ok = download_png(panel->image, file, error);
    a.panels->set_status(ok ? "downloaded " + file : "could not export " + file + ": " + error);
    a.log.write("export panel %s %s %dx%d %s", panel->panel.c_str(), file.c_str(),
                panel->image.width, panel->image.height, ok ? "ok (download)" : "failed");
  }
  if (a.frames_zip.open() && !a.panels->frames_active())
    download_frames(a);                                        // the last frame, or cancelled
  if (const auto scale = a.panels->take_ui_scale_request()) {  // between frames: new fonts
    const std::string note = explorer::set_ui_scale(*scale);
    render::imgui_gl3_fonts_changed();
    if (!note.empty()) a.panels->set_status(note);
    a.log.write("ui scale %.2f", static_cast<double>(explorer::ui_scale()));
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  if (!parse(argc, argv, opt)) return 2;
  std::unique_ptr<explorer::SimulationSource> source =
      explorer::open_for_shell(opt.scene, opt.open, opt.select, "select");
  if (!source) return 2;
  if (!glfwInit()) {
    std::fprintf(stderr, "femxdem-explorer: glfwInit failed\n");
    return 3;
  }
  glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_ES_API);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
  int w = 1280, h = 800;
  w = EM_ASM_INT({ return window.innerWidth; });
  h = EM_ASM_INT({ return window.innerHeight; });
  g_app = new App;
  App& a = *g_app;
  a.win = glfwCreateWindow(w, h, "femxdem-explorer", nullptr, nullptr);
  if (!a.win) {
    std::fprintf(stderr,
                 "femxdem-explorer: no WebGL2 context (is WebGL2 enabled in this browser?)\n");
    return 3;
  }
  glfwMakeContextCurrent(a.win);
  render::load_gl(nullptr);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // fixed, reproducible layout
  // The font file is embedded at its Debian path (gui/web/CMakeLists.txt), if the build had it.
  const std::string font_note = explorer::set_ui_scale(opt.ui_scale);  // style too
  if (!font_note.empty()) std::fprintf(stderr, "femxdem-explorer: %s\n", font_note.c_str());
  a.log.write("ui scale %.2f font %s", static_cast<double>(explorer::ui_scale()),
              font_note.empty() ? explorer::kUiFontFile : "imgui-default");
  glfwSetKeyCallback(a.win, on_key);
  ImGui_ImplGlfw_InitForOpenGL(a.win, true);
  render::imgui_gl3_init();
  explorer::PanelOptions po;
  po.downloads = true;
  po.no_video = {"a browser has no ffmpeg", "the frames come as one .zip of PNGs"};
  // Emscripten's GLFW hands ImGui the wheel's DOM deltaY in pixels, sign
  // reversed (Chromium: 100 a notch): one notch is one zoom step, the
  // wheel turned away zooms in, as on the desktop.
  po.wheel_scale = -0.01;
  po.runs_folder = kBundledRuns;  // what Open... lists
#ifdef FEMXDEM_WEB_THREADS
  a.sim = std::make_unique<explorer::SimThread>(std::move(source));
  po.shell_note =
      "Browser build: the engine computes on its own thread; the view shows the last finished "
      "load step. Other scenes: add ?scene=NAME to the address.";
#else
  auto stepper = std::make_unique<explorer::SimStepper>(std::move(source));
  a.stepper = stepper.get();
  a.sim = std::move(stepper);
  po.shell_note =
      "Browser build without threads: the engine runs in this page's only thread, so the page "
      "does not respond while a load step computes. Other scenes: add ?scene=NAME to the "
      "address.";
#endif
  a.panels = std::make_unique<explorer::ExplorerPanels>(*a.sim, a.log, opt.select, po);
  for (int k = 0; k < opt.steps; ++k) a.sim->post({explorer::Request::Kind::StepOnce});
  if (opt.play) a.sim->post({explorer::Request::Kind::Play});
  a.fps_t0 = emscripten_get_now();
  emscripten_set_resize_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, nullptr, EM_FALSE, on_resize);
  a.log.write("page %dx%d", w, h);
  emscripten_set_main_loop_arg(on_frame, nullptr, 0, false);  // returns; the page keeps running
  return 0;
}
