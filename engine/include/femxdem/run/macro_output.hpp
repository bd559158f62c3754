#pragma once
// Extra outputs of a FEM×DEM macro run for the multi-scale analysis
// (docs/analysis.md, keys in docs/scenes.md "macro.output"):
//
//  * DIR/fabric.csv: the contact-normal histogram (36 bins of 10°, paper
//    Fig. 13) of every Gauss point at every Gauss output step (the steps of
//    gauss.csv): step, eps11, element, gp, b0 … b35 (bin k covers
//    [10k°, 10k + 10°) from the x axis; each contact counts at n and −n).
//  * DIR/ve/: VE snapshots (dem/packing_io.hpp snapshot format, with contacts) of
//    chosen Gauss points at the first committed step reaching each chosen
//    ε11, and DIR/ve/index.csv listing them: target_eps11, step, eps11,
//    element, gp, in_band, file. in_band: the point's element is in the shear
//    band at that step (analysis/band.hpp criterion with k = band_k).
//    Only the chosen points are copied, so memory and disc use stay light.
//
// Every file is written atomically. fabric.csv is kept in memory and written
// at the end, at every checkpoint and when a step fails (flush()); a run
// resumed from a checkpoint keeps the rows of the steps before it, read from
// the checkpoint's folder, so it may continue in another folder.
#include <string>
#include <vector>

#include "femxdem/fem/biaxial.hpp"
#include "femxdem/fem/material.hpp"
#include "femxdem/scene/macro_output_settings.hpp"

namespace femxdem {

class MacroOutputRecorder {
 public:
  MacroOutputRecorder(MacroOutputSettings settings, std::string out_dir);
  // A resumed run: takes the fabric.csv and ve/index.csv rows of steps ≤
  // the run's step from `from_dir` (the checkpoint's folder) and marks the
  // strains already passed as done. Writes nothing: InputError if those
  // files do not hold every row the run wrote up to its checkpoint, or a
  // snapshot they list is missing.
  void resume(const fem::BiaxialRun& run, const fem::Material& material,
              const std::string& from_dir);
  // After resume(), when the run continues in another folder: copies the
  // earlier snapshot files there (OutputError if it cannot).
  void copy_earlier() const;
  // Call after biaxial_start (step 0, before biaxial_run) and after each
  // committed step (biaxial_run's after_step).
  void after_step(const fem::BiaxialRun& run, const fem::Material& material);
  // Writes fabric.csv and ve/index.csv (those with rows) atomically.
  void flush() const;
  // flush() and warnings about strains the run never reached.
  void finish() const;

 private:
  void write_snapshots(const fem::BiaxialRun& run, const fem::Material& material, double target);
  MacroOutputSettings s_;
  std::string dir_;
  std::string fabric_rows_, index_rows_;
  std::string from_dir_;                        // resume(): the checkpoint's folder
  std::vector<std::string> earlier_snapshots_;  // resume(): ve/… files listed before it
  int fabric_step_ = -1;                        // last step with fabric rows
  std::vector<bool> done_;                      // [eps11]
};

}  // namespace femxdem
