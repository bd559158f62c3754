#pragma once
// `femxdem run --newton-log FILE`: every Newton iteration of every attempt
// (committed, cut or failed) as CSV, for judging convergence. macro.csv has
// only each committed sub-step's last norms; this shows how they got there.
// A diagnostic written as the run goes, not an output: a resumed run
// continues it from its checkpoint.
#include <cstdio>
#include <memory>
#include <string>

#include "femxdem/fem/biaxial.hpp"

namespace femxdem::cli {

class NewtonLog {
 public:
  // Empty path: no log. Throws OutputError if the file cannot be opened (the
  // run has started: check_output_file has checked the path before).
  // append (a resumed run, `substeps` sub-steps committed at its checkpoint):
  // the rows of later sub-steps, left by the run that was killed after the
  // checkpoint, are dropped, and attempts are numbered on from the last
  // kept, so that the log reads as the uninterrupted run's.
  NewtonLog(const std::string& path, bool append, int substeps);
  // Throws OutputError if path holds a log another layout of columns (an
  // older femxdem's) that a resumed run would append to: checked before the
  // run touches its folder.
  static void check_append(const std::string& path);
  // Installs the observer on the run (it must outlive the run's stepping).
  void attach(fem::BiaxialRun& run);

 private:
  struct Close {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  std::unique_ptr<std::FILE, Close> file_;
  int attempt_ = 0;
};

}  // namespace femxdem::cli
