// femxdem-explorer: the live desktop GUI (Dear ImGui + GLFW). The coupled
// FEM×DEM run steps on its own thread (sim_thread.hpp, macro_source.hpp); each
// frame the GUI copies the latest snapshot, builds frame data from it with the
// same functions the headless frames use (femxdem/frame/run_view.hpp) and draws
// the views with the same renderer.
#define GLFW_INCLUDE_NONE  // GL comes from our loader (femxdem/render/gl.hpp)
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <optional>
#include <string>

#include "analysis_controls.hpp"
#include "analysis_overlay.hpp"
#include "femxdem/error.hpp"
#include "femxdem/frame/macro.hpp"
#include "femxdem/frame/pick.hpp"
#include "femxdem/frame/run_view.hpp"
#include "femxdem/frame/ve.hpp"
#include "femxdem/render/gl.hpp"
#include "femxdem/render/imgui_gl3.hpp"
#include "femxdem/render/renderer.hpp"
#include "macro_source.hpp"
#include "sim_thread.hpp"

namespace {

using namespace femxdem;

struct Options {
  std::string scene = explorer::kDefaultScene;
  std::string event_log;
  int width = 1280, height = 800;
  double quit_after = 0;        // seconds, 0 = never (tests)
  bool play = false;
  std::string screenshot;       // window PNG written when the program ends
  std::int32_t select = -1;     // Gauss point selected at start (--select E:G)
  int shot_after_steps = -1;    // --screenshot-after-steps N: do N steps, then save
  std::string macro_shot;       // the macro view PNG saved then (--macro-screenshot)
};

std::atomic<bool> g_quit{false};
extern "C" void on_signal(int) { g_quit = true; }

void usage() {
  std::printf(
      "usage: femxdem-explorer [--scene FILE|NAME] [--size WxH] [--select E:G] [--play]\n"
      "                        [--event-log FILE] [--quit-after SECONDS] [--screenshot FILE]\n"
      "                        [--screenshot-after-steps N --macro-screenshot FILE]\n"
      "                        [--print-default-scene]\n"
      "Live explorer of a FEM×DEM biaxial run (default scene: %s).\n"
      "Without a display use the headless mode:\n"
      "  femxdem run SCENE --frames 0.3,1.15,6.0 --out DIR\n",
      explorer::kDefaultScene);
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
      std::printf("%s\n", explorer::kDefaultScene);
      std::exit(0);
    } else if (a == "--play") {
      o.play = true;
    } else if (!(v = next())) {
      std::fprintf(stderr, "femxdem-explorer: %s needs a value\n", a.c_str());
      return false;
    } else if (a == "--scene") {
      o.scene = v;
    } else if (a == "--event-log") {
      o.event_log = v;
    } else if (a == "--size") {
      if (std::sscanf(v, "%dx%d", &o.width, &o.height) != 2 || o.width < 320 || o.height < 240) return false;
    } else if (a == "--quit-after") {
      o.quit_after = std::atof(v);
    } else if (a == "--screenshot") {
      o.screenshot = v;
    } else if (a == "--select") {
      int e = 0, g = 0;
      if (std::sscanf(v, "%d:%d", &e, &g) != 2 || e < 1 || g < 1 || g > 4) {
        std::fprintf(stderr, "femxdem-explorer: --select wants ELEMENT:GP (1-based, gp 1..4), got '%s'\n", v);
        return false;
      }
      o.select = 4 * (e - 1) + (g - 1);
    } else if (a == "--screenshot-after-steps") {
      o.shot_after_steps = std::atoi(v);
      if (o.shot_after_steps < 0) return false;
    } else if (a == "--macro-screenshot") {
      o.macro_shot = v;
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

// Views are re-drawn only when what they show changes.
struct ViewKey {
  std::uint64_t version = ~0ull;
  int a = 0, b = 0, w = 0, h = 0;
  bool operator==(const ViewKey&) const = default;
};

ImVec2 view_size(ImVec2 avail) {
  return ImVec2(static_cast<float>(std::max(16, static_cast<int>(avail.x))),
                static_cast<float>(std::max(16, static_cast<int>(avail.y))));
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
  std::unique_ptr<explorer::MacroSource> source;
  try {
    source = explorer::MacroSource::from_name(opt.scene);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "femxdem-explorer: %s\n", e.what());
    return 2;
  }
  if (opt.select >= source->gauss_count()) {
    std::fprintf(stderr, "femxdem-explorer: --select: the scene has %d elements\n", source->gauss_count() / 4);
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
    render::Target macro_t, ve_t;
    std::array<render::Target, 6> plot_t;
    ViewKey macro_k, ve_k, plot_k;
    // Frame data, rebuilt only when the snapshot, field or selection changes.
    ViewKey macro_fk, ve_fk, plot_fk;
    frame::MacroFrame mf;
    std::optional<frame::VeFrame> vf;
    std::vector<frame::PlotFrame> plots;

    using K = explorer::Request::Kind;
    explorer::SimThread sim(std::move(source));
    std::int32_t selected = opt.select;
    if (selected >= 0) sim.post({K::Select, selected});
    for (int k = 0; k < opt.shot_after_steps; ++k) sim.post({K::StepOnce});
    if (opt.play) sim.post({K::Play});
    explorer::SimSnapshot snap;
    int field = 0;
    explorer::AnalysisOverlay analysis;  // band outline, polar histogram (analysis_overlay.hpp)
    float run_to = 3.0f;
    bool shot = false, ready_logged = false, layout_logged = false, macro_shot_done = false;
    std::int32_t ve_logged = -2;
    std::int64_t step_logged = -1;
    std::string status;
    const auto start = std::chrono::steady_clock::now();
    int frames = 0;
    double fps_t0 = glfwGetTime(), fps = 0;
    auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };

    while (!glfwWindowShouldClose(win)) {
      glfwPollEvents();
      const bool last_frame = g_quit.load();  // signalled: draw once more, then leave
      if (opt.quit_after > 0 && seconds() > opt.quit_after) break;
      sim.latest(snap);  // a copy under the snapshot mutex; VEs and history are shared
      analysis.observe(snap);
      const bool have_run = !snap.gauss_points.empty();
      if (have_run && !ready_logged) {
        log.write("ready scene=%s gauss=%zu", snap.scene.c_str(), snap.gauss_count());
        ready_logged = true;
      }
      if (have_run && snap.step != step_logged) {
        log.write("snapshot step %lld eps11 %.4f", static_cast<long long>(snap.step), snap.eps11);
        step_logged = snap.step;
      }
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
      if (field >= static_cast<int>(snap.fields.size())) field = 0;

      // Controls.
      ImGui::SetNextWindowPos(ImVec2(0, 0));
      ImGui::SetNextWindowSize(ImVec2(ctrl_w, H));
      ImGui::Begin("Controls", nullptr, fixed);
      ImGui::Text("scene: %s", snap.scene.c_str());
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
      ImGui::Text("step %lld / %lld   e11 = %.3f %%", static_cast<long long>(snap.step),
                  static_cast<long long>(snap.steps_total), snap.eps11);
      ImGui::Text("last step %.0f ms, %d iterations", snap.step_ms, snap.iterations);
      ImGui::Text("GUI %.0f frames/s%s", fps, sim.playing() ? ", running" : "");
      if (snap.finished) ImGui::TextUnformatted("run finished");
      if (!snap.message.empty()) ImGui::TextWrapped("%s", snap.message.c_str());
      ImGui::Separator();
      ImGui::TextUnformatted("Field");
      for (std::size_t k = 0; k < snap.fields.size(); ++k)
        ImGui::RadioButton(snap.fields[k].name.c_str(), &field, static_cast<int>(k));
      ImGui::Separator();
      explorer::analysis_controls(analysis, snap);
      ImGui::Separator();
      if (ImGui::Button("Screenshot")) shot = true;
      if (!status.empty()) ImGui::TextWrapped("%s", status.c_str());
      ImGui::Separator();
      if (selected >= 0)
        ImGui::Text("selected: %s", frame::gauss_point_label(selected).c_str());
      else
        ImGui::TextWrapped("Click a Gauss point in the macro view to see its VE.");
      ImGui::End();

      // Macro view.
      ImGui::SetNextWindowPos(ImVec2(ctrl_w, 0));
      ImGui::SetNextWindowSize(ImVec2(macro_w, H));
      ImGui::Begin("Macro", nullptr, fixed);
      if (have_run) {
        const ImVec2 sz = view_size(ImGui::GetContentRegionAvail());
        const int vw = static_cast<int>(sz.x), vh = static_cast<int>(sz.y);
        const ViewKey fkey{snap.version, field, selected, analysis.key(), 0};
        if (!(fkey == macro_fk)) {
          frame::MacroInput in = frame::run_macro_input(snap, field, selected);
          analysis.decorate(snap, in);
          mf = frame::build_macro_frame(in);
          macro_fk = fkey;
          macro_k = {};  // new frame data: draw again
        }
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
            ImGui::SetTooltip("%s (point %d)\n%s = %.4g", frame::gauss_point_label(pr.gauss_point).c_str(),
                              pr.gauss_point, snap.fields[static_cast<std::size_t>(field)].name.c_str(),
                              snap.fields[static_cast<std::size_t>(field)].values[static_cast<std::size_t>(pr.gauss_point)]);
          if (pr.hit && ImGui::IsItemClicked(ImGuiMouseButton_Left)) {
            selected = pr.gauss_point;
            sim.post({K::Select, selected});
            log.write("select element %d gp %d point %d", selected / 4 + 1, selected % 4 + 1, selected);
          }
        }
      } else {
        ImGui::TextWrapped("%s", snap.message.c_str());
      }
      ImGui::End();

      // VE view: the selected point's committed VE from the snapshot (every
      // point's VE is in it, so a click shows at once, even mid-step).
      const float right_x = ctrl_w + macro_w, right_w = W - right_x, ve_h = 0.55f * H;
      ImGui::SetNextWindowPos(ImVec2(right_x, 0));
      ImGui::SetNextWindowSize(ImVec2(right_w, ve_h));
      ImGui::Begin("Volume element", nullptr, fixed);
      if (snap.has_ve(selected)) {
        const ViewKey fkey{snap.version, selected, 0, 0, 0};
        if (!(fkey == ve_fk)) {
          vf = frame::run_ve_frame(snap, selected);
          ve_fk = fkey;
        }
        const ImVec2 sz = view_size(ImGui::GetContentRegionAvail());
        const ViewKey key{snap.version, selected, 0, static_cast<int>(sz.x), static_cast<int>(sz.y)};
        if (!(key == ve_k)) {
          ve_t.ensure(key.w, key.h, 4);
          renderer.render(*vf, ve_t);
          ve_k = key;
        }
        show_target(ve_t);
        if (ve_logged != selected) {
          log.write("ve panel point %d element %d gp %d discs %zu contacts %d", selected, selected / 4 + 1,
                    selected % 4 + 1, (*snap.ve)[static_cast<std::size_t>(selected)].discs.size(),
                    vf->counts.active);
          ve_logged = selected;
        }
      } else if (!have_run) {
        ImGui::TextUnformatted("");
      } else if (!snap.ve) {
        ImGui::TextWrapped("The material of %s has no Volume Element.", snap.scene.c_str());
      } else {
        ImGui::TextUnformatted("Click a Gauss point in the macro view to see its VE.");
      }
      ImGui::End();

      // Plots: the global response, and the selected point's history (2 × 2).
      ImGui::SetNextWindowPos(ImVec2(right_x, ve_h));
      ImGui::SetNextWindowSize(ImVec2(right_w, H - ve_h));
      ImGui::Begin("Plots", nullptr, fixed);
      if (have_run) {
        const ViewKey fkey{snap.version, selected, analysis.key(), 0, 0};
        if (!(fkey == plot_fk)) {
          plots.clear();
          plots.push_back(frame::run_global_plot(snap));
          for (auto& p : frame::run_point_plots(snap, selected)) plots.push_back(std::move(p));
          if (auto polar = analysis.polar(snap, selected)) plots.push_back(std::move(*polar));
          plot_fk = fkey;
          plot_k = {};
        }
        const ImVec2 avail = ImGui::GetContentRegionAvail();
        const float sp = ImGui::GetStyle().ItemSpacing.x;
        const int cols = plots.size() > 4 ? 3 : (plots.size() > 1 ? 2 : 1);
        const int rows = (static_cast<int>(plots.size()) + cols - 1) / cols;
        const ImVec2 cell = view_size(
            ImVec2((avail.x - (cols - 1) * sp) / cols, (avail.y - (rows - 1) * sp) / rows));
        const ViewKey key{snap.version, selected, static_cast<int>(plots.size()), static_cast<int>(cell.x),
                          static_cast<int>(cell.y)};
        const bool redraw = !(key == plot_k);
        for (std::size_t k = 0; k < plots.size() && k < plot_t.size(); ++k) {
          if (redraw) {
            plot_t[k].ensure(key.w, key.h, 4);
            renderer.render(plots[k], plot_t[k]);
          }
          if (k % static_cast<std::size_t>(cols) != 0) ImGui::SameLine();
          show_target(plot_t[k]);
        }
        plot_k = key;
      }
      ImGui::End();

      ImGui::Render();
      glViewport(0, 0, fb_w, fb_h);
      glClearColor(0.94f, 0.94f, 0.94f, 1);
      glClear(GL_COLOR_BUFFER_BIT);
      render::imgui_gl3_render(ImGui::GetDrawData());
      // --screenshot-after-steps: once the snapshot of step N has been drawn.
      if (opt.shot_after_steps >= 0 && !macro_shot_done && have_run && snap.step >= opt.shot_after_steps &&
          macro_k.version == snap.version && frames > 3) {
        bool ok = true;
        if (!opt.macro_shot.empty()) ok = render::write_png(renderer.read(macro_t), opt.macro_shot);
        if (!opt.screenshot.empty()) ok = save_window_png(fb_w, fb_h, opt.screenshot) && ok;
        log.write("macro-screenshot %s %d %d step %lld eps11 %.4f selected %d field %d %s",
                  opt.macro_shot.c_str(), macro_t.width(), macro_t.height(), static_cast<long long>(snap.step),
                  snap.eps11, selected, field, ok ? "ok" : "failed");
        macro_shot_done = true;
      }
      if (!opt.screenshot.empty() && (last_frame || (opt.quit_after > 0 && seconds() > opt.quit_after - 0.05)))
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
