#include "open_source.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "femxdem/frame/step_journal.hpp"
#include "femxdem/scene/kind.hpp"
#include "femxdem/scene/registry.hpp"
#include "macro_source.hpp"
#include "run_dir_source.hpp"

namespace femxdem::explorer {

namespace fs = std::filesystem;

std::unique_ptr<SimulationSource> open_source(const std::string& what) {
  std::error_code ec;
  if (fs::is_directory(what, ec)) return std::make_unique<RunDirSource>(what);
  return MacroSource::from_name(what);
}

std::unique_ptr<SimulationSource> open_for_shell(const std::string& scene,
                                                 const std::string& open_dir, int select,
                                                 const char* select_option) {
  if (open_dir.empty()) return open_for_shell(scene, select, select_option);
  try {
    auto dir = std::make_unique<RunDirSource>(open_dir);
    // The mesh is known once steps.bin is read (a run still writing may not
    // have it yet: then the point is checked against the mesh at start()).
    if (select >= 0 && dir->gauss_count() > 0 && select >= dir->gauss_count()) {
      std::fprintf(stderr, "femxdem-explorer: %s: the run has %d elements (1..%d)\n", select_option,
                   dir->gauss_count() / 4, dir->gauss_count() / 4);
      return nullptr;
    }
    if (select >= 0) dir->select(select);
    return dir;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "femxdem-explorer: %s\n", e.what());
    return nullptr;
  }
}

std::vector<OpenChoice> open_choices(const std::string& dir) {
  std::vector<OpenChoice> runs;
  const auto add_runs_in = [&](const fs::path& d, int depth, const auto& self) -> void {
    std::error_code ec;
    for (fs::directory_iterator it(d, ec), end; !ec && it != end; it.increment(ec)) {
      if (!it->is_directory(ec)) continue;
      const fs::path p = it->path();
      if (fs::exists(p / frame::kStepsFile, ec))
        runs.push_back({p.string(), "run folder " + p.string()});
      else if (depth > 0)
        self(p, depth - 1, self);
    }
  };
  add_runs_in(fs::path(dir.empty() ? "." : dir), 1, add_runs_in);
  std::sort(runs.begin(), runs.end(),
            [](const OpenChoice& a, const OpenChoice& b) { return a.path < b.path; });
  for (const std::string& name : embedded_scene_names()) {
    try {
      if (scene_kind(load_scene(name).json, name) == SceneKind::FemBiaxial)
        runs.push_back({name, "scene " + name});
    } catch (const std::exception&) {  // a scene that does not load is not offered
    }
  }
  return runs;
}

}  // namespace femxdem::explorer
