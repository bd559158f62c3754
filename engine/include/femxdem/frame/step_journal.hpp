#pragma once
// DIR/steps.bin: what the explorer shows of every committed step of a macro
// run, written by `femxdem run` as the run goes, so that `femxdem-explorer
// --open DIR` explores a finished, stopped or still running run without
// recomputing it (docs/explorer.md, "Opening a run folder"). A record
// journal (io/record_journal.hpp) of kind "steps", with the scene's
// fingerprint:
//
//   record 0   the run: scene name, Q8 connectivity, field keys, σ3, the
//              Newton tolerances, the nominal step count, whether it has
//              VEs, each point's intact bonds, DEM step and contact-normal
//              rose at step 0 (RunRecorder::StepZero)
//   record k   committed nominal step k: its frame::StepRecord (every Gauss
//              point's scalars, node and point positions, the fields, the
//              solver's attempts, from layout 2 on with why each that did
//              not converge ended) and the history rows (ε11, q/σ3, εv,
//              converged) the step added, sub-steps included
//
// About 40 KB a step for cgm2 (200 points): 5 MB for a paper run. The VEs
// are not in it: any point's VE at any step is replayed from ve_paths.bin
// (run/ve_replay.hpp, docs/replay.md).
#include <cstdint>
#include <memory>
#include <string>

#include "femxdem/frame/run_view.hpp"

namespace femxdem {
class JournalWriter;
}

namespace femxdem::frame {

inline constexpr const char* kStepsFile = "steps.bin";
inline constexpr const char* kStepsKind = "steps";

// Appends the recorder's steps to DIR/steps.bin.
class StepJournalWriter {
 public:
  // A new journal in `dir` (replacing one there); nothing is written until start().
  StepJournalWriter(std::string dir, std::uint64_t fingerprint);
  ~StepJournalWriter();
  StepJournalWriter(const StepJournalWriter&) = delete;
  StepJournalWriter& operator=(const StepJournalWriter&) = delete;
  // Continues the journal of `from_dir` (a run resumed from a checkpoint
  // there): its header and the records of the first `steps` nominal steps,
  // under this journal's fingerprint (a branch's differs from its parent's).
  // InputError if that journal is missing (the note says so and nothing is
  // recorded: a run of an earlier femxdem), foreign, or too short.
  // Returns the run's step-0 references for the recorder (seed_step_zero;
  // empty when nothing is recorded).
  RunRecorder::StepZero resume(const std::string& from_dir, std::uint64_t from_fingerprint,
                               int steps);
  // After the recorder recorded step 0, or the resumed step; `history` is
  // the run's (BiaxialRun::history), whose rows the records carry.
  void start(const RunSnapshot& s, const RunRecorder& recorder,
             const std::vector<fem::MacroRecord>& history);
  // After the recorder recorded each later committed nominal step.
  void append(const RunSnapshot& s, const std::vector<fem::MacroRecord>& history);
  const std::string& note() const { return note_; }

 private:
  std::string dir_;
  std::uint64_t fingerprint_;
  std::unique_ptr<JournalWriter> journal_;
  std::vector<std::string> kept_;  // resume(): the records kept
  bool resumed_ = false, off_ = false;
  std::uint32_t layout_;  // of the records written: the newest, or a resumed journal's
  std::size_t rows_ = 0;  // history rows written so far
  std::string note_;
};

// The run in DIR as a snapshot of its last recorded step, with every step
// in its history (the timeline). InputError naming the file if steps.bin is
// missing, not a steps journal, or of another scene than `fingerprint`
// (0: any). A torn last record (a run killed while writing) is dropped.
RunSnapshot read_step_journal(const std::string& dir, std::uint64_t fingerprint = 0);

}  // namespace femxdem::frame
