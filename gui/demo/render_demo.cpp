// femxdem_render_demo: draws the demo frames headless into PNG files, for a
// look at the renderer without the GUI.
//   femxdem_render_demo [OUT_DIR] [T]   (T ∈ [0, 1], default 0.6)
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "femxdem/demo/demo_data.hpp"
#include "femxdem/offscreen/offscreen.hpp"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  using namespace femxdem;
  const fs::path out = argc > 1 ? argv[1] : "render_demo";
  const double t = argc > 2 ? std::atof(argv[2]) : 0.6;
  std::error_code ec;
  fs::create_directories(out, ec);
  try {
    const frame::FrameSet set = demo::demo_frame_set(t);
    struct Job {
      const char* name;
      render::Image img;
    };
    Job jobs[] = {{"macro.png", offscreen::render_view(*set.macro, 360, 560)},
                  {"ve.png", offscreen::render_view(set.ve[0], 560, 520)},
                  {"plot.png", offscreen::render_view(set.plots[0], 480, 320)},
                  {"frame.png", offscreen::render_frame(set, 1200, 500)}};
    for (auto& j : jobs) {
      std::string err;
      const std::string path = (out / j.name).string();
      if (!render::write_png(j.img, path, &err)) {
        std::fprintf(stderr, "femxdem_render_demo: %s\n", err.c_str());
        return 1;
      }
      std::printf("wrote %s (%dx%d)\n", path.c_str(), j.img.width, j.img.height);
    }
    std::printf("context: %s\n", offscreen::Context::shared().description().c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "femxdem_render_demo: %s\n", e.what());
    return 1;
  }
  return 0;
}
