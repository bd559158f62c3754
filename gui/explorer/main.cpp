// femxdem-explorer: the live desktop GUI (Dear ImGui + GLFW). The engine runs
// on its own thread (sim_thread.hpp); each frame the GUI copies the latest
// snapshot, builds frame data from it (femxdem::frame) and draws the views
// with the same renderer the headless frames use.
#define GLFW_INCLUDE_NONE  // GL comes from our loader (femxdem/render/gl.hpp)
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>

#include "demo_source.hpp"
#include "femxdem/frame/macro.hpp"
#include "femxdem/frame/pick.hpp"
#include "femxdem/frame/ve.hpp"
#include "femxdem/render/gl.hpp"
#include "femxdem/render/imgui_gl3.hpp"
#include "femxdem/render/renderer.hpp"
#include "sim_thread.hpp"

namespace {

using namespace femxdem;

struct Options {
  std::string scene;
  std::string event_log;
  int width = 1280, height = 800;
  double quit_after = 0;   // seconds, 0 = never (tests)
  int steps = 120;
  int step_ms = 30;
  bool play = false;
  std::string screenshot;  // window PNG written when the program ends
};

std::atomic<bool> g_quit{false};
extern "C" void on_signal(int) { g_quit = true; }

void usage() {
  std::printf(
      "usage: femxdem-explorer [--scene FILE] [--size WxH] [--event-log FILE]\n"
      "                        [--play] [--quit-after SECONDS] [--screenshot FILE]\n"
      "Live explorer of a FEM×DEM run. Without a display use the headless mode:\n"
      "  femxdem run SCENE --frames 0.3,1.15,6.0 --out DIR\n");
}

bool parse(int argc, char** argv, Options& o) {
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    auto next = [&]() -> const char* { return k + 1 < argc ? argv[++k] : nullptr; };
    if (a == "--help" || a == "-h") {
      usage();
      std::exit(0);
    } else if (a == "--scene") {
      const char* v = next();
      if (!v) return false;
      o.scene = v;
    } else if (a == "--event-log") {
      const char* v = next();
      if (!v) return false;
      o.event_log = v;
    } else if (a == "--size") {
      const char* v = next();
      if (!v || std::sscanf(v, "%dx%d", &o.width, &o.height) != 2) return false;
    } else if (a == "--quit-after") {
      const char* v = next();
      if (!v) return false;
      o.quit_after = std::atof(v);
    } else if (a == "--screenshot") {
      const char* v = next();
      if (!v) return false;
      o.screenshot = v;
    } else if (a == "--play") {
      o.play = true;
    } else {
      std::fprintf(stderr, "femxdem-explorer: unknown option '%s'\n", a.c_str());
      return false;
    }
  }
  return true;
}

// Append-only event log for tests and for users reporting problems.
class EventLog {
 public:
  explicit EventLog(const std::string& path) {
    if (!path.empty()) f_.open(path, std::ios::out | std::ios::trunc);
  }
  template <class... A>
  void write(const char* fmt, A... a) {
    if (!f_) return;
    char buf[512];
    std::snprintf(buf, sizeof buf, fmt, a...);
    f_ << buf << '\n';
    f_.flush();
  }

 private:
  std::ofstream f_;
};

void no_display(const char* why) {
  std::fprintf(stderr,
               "femxdem-explorer: no display available (%s).\n"
               "The explorer needs a desktop session. Without one, render frames headless:\n"
               "  femxdem run SCENE --frames 0.3,1.15,6.0 --out DIR\n"
               "(frames at e11 = 0.3 %%, 1.15 %%, 6.0 %% are written as PNG files under DIR).\n",
               why);
}

const char* g_glfw_error = "unknown";
void on_glfw_error(int, const char* msg) { g_glfw_error = msg; }

void* glfw_proc(const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); }

// Shows a target 1:1 (GL textures are bottom-up, hence the flipped v).
void show_target(const render::Target& t) {
  ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(t.texture())),
               ImVec2(static_cast<float>(t.width()), static_cast<float>(t.height())), ImVec2(0, 1),
               ImVec2(1, 0));
}

bool save_window_png(int w, int h, const std::string& path) {
  render::Image img(w, h);
  std::vector<std::uint8_t> raw(img.rgba.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, raw.data());
  const std::size_t row = static_cast<std::size_t>(w) * 4;
  for (int y = 0; y < h; ++y)
    std::memcpy(&img.rgba[row * static_cast<std::size_t>(h - 1 - y)], &raw[row * static_cast<std::size_t>(y)], row);
  for (std::size_t k = 3; k < img.rgba.size(); k += 4) img.rgba[k] = 255;
  return render::write_png(img, path);
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  if (!parse(argc, argv, opt)) {
    usage();
    return 2;
  }
  EventLog log(opt.event_log);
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
  ImGui::StyleColorsLight();
  ImGui_ImplGlfw_InitForOpenGL(win, true);
  render::imgui_gl3_init("#version 330 core");

  int exit_code = 0;
  {
    render::Renderer renderer;
    render::Target macro_t, ve_t, plot_t;
    // Views are re-drawn only when what they show changes (new snapshot,
    // field, selection or size); otherwise the GUI shows the cached texture.
    struct ViewKey {
      std::uint64_t version = 0;
      int a = 0, b = 0, w = 0, h = 0;
      bool operator==(const ViewKey&) const = default;
    };
    ViewKey macro_k{~0ull}, ve_k{~0ull}, plot_k{~0ull};
    if (!opt.scene.empty())
      std::fprintf(stderr,
                   "femxdem-explorer: --scene %s noted, but the coupled FEM×DEM source is not "
                   "wired yet; showing the demo source\n",
                   opt.scene.c_str());
    // TEMPORARY: the demo source until the coupled FEM×DEM stepping API exists.
    explorer::SimThread sim(std::make_unique<explorer::DemoSource>(3, 6, opt.steps, opt.step_ms));
    if (opt.play) sim.post({explorer::Request::Kind::Play});
    explorer::SimSnapshot snap;
    int field = 0;
    float run_to = 3.0f;
    bool shot = false;
    std::int32_t selected = -1;
    bool layout_logged = false;
    std::string status = "source: " + sim.source_name();
    log.write("ready source=%s", sim.source_name().c_str());
    const auto start = std::chrono::steady_clock::now();
    int frames = 0;
    double fps_t0 = glfwGetTime(), fps = 0;

    while (!glfwWindowShouldClose(win)) {
      glfwPollEvents();
      const bool last_frame = g_quit.load();  // signalled: draw once more, then leave
      if (opt.quit_after > 0 &&
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
              opt.quit_after)
        break;
      sim.latest(snap);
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
      const float W = static_cast<float>(fb_w), H = static_cast<float>(fb_h);
      const float ctrl_w = 250, macro_w = std::max(240.0f, 0.28f * W);
      const ImGuiWindowFlags fixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                     ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings;

      // Controls.
      ImGui::SetNextWindowPos(ImVec2(0, 0));
      ImGui::SetNextWindowSize(ImVec2(ctrl_w, H));
      ImGui::Begin("Controls", nullptr, fixed);
      using K = explorer::Request::Kind;
      if (ImGui::Button(sim.playing() ? "Pause" : "Play"))
        sim.post({sim.playing() ? K::Pause : K::Play});
      ImGui::SameLine();
      if (ImGui::Button("Step")) sim.post({K::StepOnce});
      ImGui::SameLine();
      if (ImGui::Button("Reset")) sim.post({K::Reset});
      ImGui::SetNextItemWidth(90);
      ImGui::InputFloat("##runto", &run_to, 0, 0, "%.2f");
      ImGui::SameLine();
      if (ImGui::Button("Run to e11 %")) sim.post({K::RunTo, -1, run_to});
      ImGui::Separator();
      ImGui::Text("step %lld   e11 = %.3f %%", static_cast<long long>(snap.step), snap.eps11);
      ImGui::Text("last step %.1f ms, %d iterations", snap.step_ms, snap.iterations);
      ImGui::Text("GUI %.0f frames/s", fps);
      if (snap.finished) ImGui::TextUnformatted("run finished");
      ImGui::Separator();
      ImGui::TextUnformatted("Field");
      for (std::size_t k = 0; k < snap.field_names.size(); ++k)
        ImGui::RadioButton(snap.field_names[k].c_str(), &field, static_cast<int>(k));
      ImGui::Separator();
      if (ImGui::Button("Screenshot")) shot = true;
      ImGui::TextWrapped("%s", status.c_str());
      ImGui::Separator();
      if (selected >= 0)
        ImGui::Text("selected: element %d, gp %d", selected / 4, selected);
      else
        ImGui::TextWrapped("Click a Gauss point in the macro view to see its VE.");
      ImGui::End();

      // Macro view.
      frame::MacroInput in;
      in.nodes = snap.nodes;
      in.elements = snap.elements;
      in.gauss_points = snap.gauss_points;
      if (field >= static_cast<int>(snap.fields.size())) field = 0;
      if (!snap.fields.empty()) {
        in.field.name = snap.field_names[static_cast<std::size_t>(field)];
        in.field.location = frame::FieldLocation::Gauss;
        in.field.values = snap.fields[static_cast<std::size_t>(field)];
        if (in.field.name.rfind("beta", 0) == 0) in.field.map = frame::ColorMap::CoolWarm;
      }
      in.arrows = snap.arrows;
      in.selected_gp = selected;
      const frame::MacroFrame mf = frame::build_macro_frame(in);
      ImGui::SetNextWindowPos(ImVec2(ctrl_w, 0));
      ImGui::SetNextWindowSize(ImVec2(macro_w, H));
      ImGui::Begin("Macro", nullptr, fixed);
      {
        const ImVec2 avail = ImGui::GetContentRegionAvail();
        const int vw = std::max(16, static_cast<int>(avail.x)), vh = std::max(16, static_cast<int>(avail.y));
        const ViewKey key{snap.version, field, selected, vw, vh};
        if (!(key == macro_k)) {
          macro_t.ensure(vw, vh, 4);
          renderer.render(mf, macro_t);
          macro_k = key;
        }
        const ImVec2 origin = ImGui::GetCursorScreenPos();
        show_target(macro_t);
        const auto layout = frame::macro_layout(mf, vw, vh);
        if (!layout_logged && frames > 3) {
          log.write("macro view %d %d %d %d", static_cast<int>(origin.x), static_cast<int>(origin.y), vw, vh);
          for (std::size_t g = 0; g < snap.gauss_points.size(); ++g) {
            const frame::V2 p = layout.xf.to_pixel(snap.gauss_points[g].x(), snap.gauss_points[g].y());
            log.write("gp %zu at %d %d", g, static_cast<int>(origin.x + p.x), static_cast<int>(origin.y + p.y));
          }
          layout_logged = true;
        }
        if (ImGui::IsItemHovered() || ImGui::IsItemClicked()) {
          const ImVec2 m = ImGui::GetMousePos();
          double wx, wy;
          layout.xf.to_world(m.x - origin.x, m.y - origin.y, wx, wy);
          const frame::PickResult pr =
              frame::pick_gauss_point(snap.nodes, snap.elements, snap.gauss_points, Vec2(wx, wy));
          if (pr.hit && ImGui::IsItemHovered() && !snap.fields.empty())
            ImGui::SetTooltip("element %d, gp %d\n%s = %.4g", pr.element, pr.gauss_point,
                              in.field.name.c_str(),
                              snap.fields[static_cast<std::size_t>(field)][static_cast<std::size_t>(pr.gauss_point)]);
          if (pr.hit && ImGui::IsItemClicked(ImGuiMouseButton_Left)) {
            selected = pr.gauss_point;
            sim.post({K::Select, selected});
            log.write("select element %d gp %d", pr.element, pr.gauss_point);
          }
        }
      }
      ImGui::End();

      // VE view and plots.
      const float right_x = ctrl_w + macro_w, right_w = W - right_x;
      ImGui::SetNextWindowPos(ImVec2(right_x, 0));
      ImGui::SetNextWindowSize(ImVec2(right_w, 0.62f * H));
      ImGui::Begin("Volume element", nullptr, fixed);
      if (snap.has_ve && snap.selected_gp == selected) {
        frame::VeFrameOptions vo;
        vo.fragment = snap.fragments;
        char title[96];
        std::snprintf(title, sizeof title, "VE of gp %d (element %d)", selected, selected / 4);
        vo.title = title;
        const frame::VeFrame vf = frame::build_ve_frame(snap.ve, vo);
        const ImVec2 avail = ImGui::GetContentRegionAvail();
        const ViewKey key{snap.version, selected, 0, std::max(16, static_cast<int>(avail.x)),
                          std::max(16, static_cast<int>(avail.y))};
        if (!(key == ve_k)) {
          ve_t.ensure(key.w, key.h, 4);
          renderer.render(vf, ve_t);
          ve_k = key;
        }
        show_target(ve_t);
        static std::int32_t shown = -2;
        if (shown != selected) {
          log.write("ve panel gp %d discs %zu contacts %d", selected, snap.ve.discs.size(), vf.counts.active);
          shown = selected;
        }
      } else {
        ImGui::TextUnformatted(selected >= 0 ? "loading the VE..." : "no Gauss point selected");
      }
      ImGui::End();
      ImGui::SetNextWindowPos(ImVec2(right_x, 0.62f * H));
      ImGui::SetNextWindowSize(ImVec2(right_w, 0.38f * H));
      ImGui::Begin("Plots", nullptr, fixed);
      if (!snap.plots.empty()) {
        const auto& pd = snap.plots.front();
        const frame::PlotFrame pf = frame::make_plot(pd.title, pd.xlabel, pd.ylabel, pd.series);
        const ImVec2 avail = ImGui::GetContentRegionAvail();
        const ViewKey key{snap.version, 0, 0, std::max(16, static_cast<int>(avail.x)),
                          std::max(16, static_cast<int>(avail.y))};
        if (!(key == plot_k)) {
          plot_t.ensure(key.w, key.h, 4);
          renderer.render(pf, plot_t);
          plot_k = key;
        }
        show_target(plot_t);
      }
      ImGui::End();

      ImGui::Render();
      glViewport(0, 0, fb_w, fb_h);
      glClearColor(0.94f, 0.94f, 0.94f, 1);
      glClear(GL_COLOR_BUFFER_BIT);
      render::imgui_gl3_render(ImGui::GetDrawData());
      if (!opt.screenshot.empty() && (last_frame || (opt.quit_after > 0 &&
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
              opt.quit_after - 0.05)))
        if (save_window_png(fb_w, fb_h, opt.screenshot)) {
          log.write("screenshot %s ok", opt.screenshot.c_str());
          opt.screenshot.clear();
        }
      if (shot) {
        shot = false;
        char name[64];
        std::snprintf(name, sizeof name, "explorer-step%05lld", static_cast<long long>(snap.step));
        const bool ok = save_window_png(fb_w, fb_h, std::string(name) + ".png") &&
                        render::write_png(renderer.read(macro_t), std::string(name) + "-macro.png");
        status = ok ? std::string("saved ") + name + ".png and " + name + "-macro.png"
                    : "screenshot failed";
        log.write("screenshot %s %s", name, ok ? "ok" : "failed");
      }
      glfwSwapBuffers(win);
      if (last_frame) break;
    }
    log.write("quit");
  }
  render::imgui_gl3_shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(win);
  glfwTerminate();
  return exit_code;
}
