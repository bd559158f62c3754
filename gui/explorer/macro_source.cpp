#include "macro_source.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "femxdem/error.hpp"
#include "femxdem/scene/kind.hpp"
#include "femxdem/scene/presets.hpp"

namespace femxdem::explorer {

MacroSource::MacroSource(const LoadedScene& scene)
    : loaded_(scene), current_(scene), scene_(parse_macro_scene(scene)) {}

void MacroSource::set_preset(const std::string& name) {
  LoadedScene s = loaded_;
  if (!name.empty()) apply_preset(s.json, name);
  MacroScene parsed = parse_macro_scene(s);  // a bad combination is refused here, not at reset
  preset_ = name;
  pending_.emplace(std::move(s), std::move(parsed));
  message_ =
      "preset " + (name.empty() ? std::string("(scene's own)") : name) + ": applies on Reset";
}

std::unique_ptr<MacroSource> MacroSource::from_name(const std::string& name_or_path) {
  const LoadedScene loaded = load_scene(name_or_path);
  const SceneKind kind = scene_kind(loaded.json, loaded.where);
  if (kind != SceneKind::FemBiaxial)
    throw InputError(loaded.where +
                     ": the explorer shows macro scenes (\"kind\": \"fem-biaxial\"), "
                     "this one is \"" +
                     scene_kind_name(kind) + "\"");
  return std::make_unique<MacroSource>(loaded);
}

void MacroSource::reset() {
  if (pending_) {
    current_ = std::move(pending_->first);
    scene_ = std::move(pending_->second);
    pending_.reset();
  }
  // A preset may change the mesh: points beyond it are no longer watched.
  std::erase_if(watched_, [&](std::int32_t gp) { return gp >= gauss_count(); });
  recorder_ = frame::RunRecorder();
  recorder_.watch(watched_);
  macro_.reset();
  MacroRunStart start;
  start.stop = stop_;
  macro_ = std::make_unique<MacroRun>(current_, scene_, start);
  recorder_.attach(macro_->run());  // the Newton attempts, for the solver view
  recorder_.record(macro_->run(), macro_->material());
  last_ms_ = 0;
  last_iterations_ = 0;
  message_.clear();
  failed_ = false;
}

void MacroSource::select(std::int32_t gp) {
  selected_ = gp;
  if (gp < 0 || gp >= gauss_count()) return;
  if (std::find(watched_.begin(), watched_.end(), gp) == watched_.end()) watched_.push_back(gp);
  if (macro_)
    recorder_.watch(gp, macro_->run(), macro_->material());  // else reset() watches it from step 0
}

bool MacroSource::step() {
  if (!macro_ || failed_ || macro_->finished() || macro_->stop_requested()) return false;
  const fem::BiaxialRun& run = macro_->run();
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t rows = run.history.size();
  try {
    macro_->advance();
  } catch (const SimulationError& e) {
    failed_ = true;
    message_ = std::string("step failed: ") + e.what();
    return true;  // the state changed (it says so); nothing more to do
  } catch (const RunStopped&) {
    message_ = "stopped";  // closing: the run is left mid-step, never shown again
    return false;
  }
  recorder_.record(run, macro_->material());
  last_iterations_ = 0;
  for (std::size_t k = rows; k < run.history.size(); ++k)
    last_iterations_ += run.history[k].newton_iterations;
  last_ms_ =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return true;
}

void MacroSource::snapshot(SimSnapshot& out) const {
  out.scene = scene_.name;
  if (!macro_) {
    out.message = "preparing " + scene_.name + "...";
    return;
  }
  recorder_.fill(macro_->run(), out);
  out.finished = out.finished || failed_;
  out.message = message_;
  out.selected_gp = selected_;
  out.step_ms = last_ms_;
  out.iterations = last_iterations_;
}

std::unique_ptr<MacroSource> open_for_shell(const std::string& scene, int select,
                                            const char* select_option) {
  std::unique_ptr<MacroSource> source;
  try {
    source = MacroSource::from_name(scene);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "femxdem-explorer: %s\n", e.what());
    return nullptr;
  }
  if (select >= source->gauss_count()) {
    std::fprintf(stderr, "femxdem-explorer: %s: the scene has %d elements\n", select_option,
                 source->gauss_count() / 4);
    return nullptr;
  }
  source->select(select);  // watched from step 0: its VE is there in the first snapshot
  return source;
}

}  // namespace femxdem::explorer
