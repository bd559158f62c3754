#pragma once
// Headless frames of a macro run: `femxdem run SCENE --frames 0.3,1.15,6.0
// --out DIR` writes DIR/frames/frame_eps0.300.png … — the views the explorer
// shows (macro field, VE of chosen Gauss points, plots), built by the same
// code (femxdem/frame/run_view.hpp) and drawn by the same renderer through an
// offscreen context (femxdem/offscreen/offscreen.hpp).
#include <string>

#include "femxdem/error.hpp"
#include "femxdem/fem/biaxial.hpp"
#include "femxdem/frame/run_view.hpp"
#include "frames_options.hpp"

namespace femxdem::cli {

// Shared by `run --frames` and `render`: the option checks, and the frame of
// the recorded state (the chosen field, the VEs of the chosen Gauss points or
// else of the most strained one, the plots).
struct FrameLayout {
  int width = 0, height = 0;
  frame::RunViews views{false, false, false, {}};
};
FrameLayout check_frame_options(const FramesOptions& o);  // InputError naming the option
// build() (a frame set), with the error of a log scale over a range that
// reaches 0 or below (the data's, without --field-range) named as --field-log.
template <class Build>
frame::FrameSet frame_set_for_scale(Build&& build, const FramesOptions& o) {
  try {
    return build();
  } catch (const InputError& e) {
    if (!o.field_log) throw;
    throw InputError(std::string("--field-log: ") + e.what() +
                     "; give --field-range MIN:MAX with MIN > 0");
  }
}
// The --frame-gauss points (global indices), checked against the mesh's
// Gauss points (InputError): the points the recorder watches, so it copies
// no other VE.
std::vector<std::int32_t> frame_gauss_points(const FramesOptions& o, std::size_t gauss_count);
// Fills `s` from `recorder` (record() called for the run's current step;
// s.scene is kept) and builds its FrameSet; `shown` receives the Gauss points whose VEs it shows.
// Without --frame-gauss the most strained point is shown: watched for this
// frame only (its committed VE copied now, not kept for later steps).
frame::FrameSet recorded_frame_set(frame::RunRecorder& recorder, const fem::BiaxialRun& run,
                                   const fem::Material& material, const FramesOptions& o,
                                   const frame::RunViews& views, frame::RunSnapshot& s,
                                   std::vector<std::int32_t>& shown);

// Records the run and writes each requested frame at the first committed step
// whose ε11 reaches it (within 1e-9 %). The per-point history plots need every
// step: call after_step() after biaxial_start (step 0) and after each step.
class FrameWriter {
 public:
  // Checks the options and that headless rendering works (InputError if not),
  // so a run never computes for nothing. Does nothing if !o.requested().
  // Writes nothing (frames/ is created with the first frame).
  FrameWriter(const FramesOptions& o, const std::string& out_dir, const std::string& scene_name);
  // The options that need the run (--frame-gauss against the mesh,
  // --frame-field against the material), checked before anything is written.
  void check(const fem::BiaxialRun& run, const fem::Material& material) const;
  // A resumed run: the strains it has passed got their frames in the first run.
  void resume(const fem::BiaxialRun& run);
  void after_step(const fem::BiaxialRun& run, const fem::Material& material);
  // Warns about requested frames the run never reached; returns frames written.
  int finish() const;

 private:
  void write(const fem::BiaxialRun& run, const fem::Material& material, double eps);
  FramesOptions o_;
  std::string dir_, scene_;
  FrameLayout layout_;
  std::vector<bool> done_;  // [eps]
  frame::RunRecorder recorder_;
  int written_ = 0;
};

}  // namespace femxdem::cli
