#pragma once
// The VEs a Newton attempt leaves at each Gauss point between the DEM
// material's calls: the end states of the last batch of trials, the
// attempt's iterate (a material that continues trials from it,
// fem::Material::continues_trials) and the copy mark_iterate took of it,
// and which of them a commit takes. The committed VEs themselves are in a
// store of their own (coupling/committed_ve_store.hpp), as they also live
// where a distribution puts them; this store never holds a point's only copy.
#include <cstddef>
#include <span>
#include <vector>

#include "femxdem/coupling/ve_path.hpp"
#include "femxdem/dem/state.hpp"
#include "femxdem/fem/material.hpp"
#include "femxdem/linalg.hpp"

namespace femxdem {

// One request's end: the VE its ΔF led to from the committed one, or the
// elastic answer that stood for it.
struct VeTrial {
  Mat2 dF = Mat2::Zero();
  dem::VeState state;
  VePath path;  // the increments that took the committed VE to `state`
  // Answered by the elastic response (no state): `total` is the whole
  // increment from the committed VE (pending one included), `sigma` the
  // stress it was given.
  bool skipped = false;
  Mat2 total = Mat2::Zero();
  Mat2 sigma = Mat2::Zero();
};

class VeAttemptStore {
 public:
  // For `points` Gauss points, nothing kept.
  void reset(std::size_t points);
  // Drops the trials, the iterate and the mark (a new attempt, a commit, VEs
  // replaced from elsewhere).
  void forget();
  // A new attempt: its iterate and mark go, the last trials stay (nothing
  // runs between an attempt's end and the next's start that could use them).
  void begin_attempt();

  // The attempt's iterate at point p, if the attempt has one (after its
  // first kept advance).
  bool has_iterate() const { return !iterate_.empty(); }
  const VeTrial& iterate(std::size_t p) const { return iterate_[p]; }

  // Keeps a batch's ends, results[k] for requests[k]: as the attempt's
  // iterate (an advance of a continuing material) or as the trials the next
  // commit looks in; the trials before are dropped either way.
  void keep(std::span<const fem::TrialRequest> requests, std::vector<VeTrial>& results,
            bool as_iterate);

  // mark_iterate: a copy of the iterate (none before the first advance:
  // the committed VEs); return_to_mark puts it back and drops the trials
  // since (they were of the iterates taken back). logic_error without a
  // mark in this attempt.
  void mark();
  void return_to_mark();

  // What a commit of ΔF at point p takes: the iterate if its ΔF has the
  // same bits, else the first trial that has; null if none ran it.
  VeTrial* match(std::size_t p, const Mat2& dF);

 private:
  std::vector<std::vector<VeTrial>> trials_;  // [points] the last batch's ends
  std::vector<VeTrial> iterate_;              // [points] or empty
  std::vector<VeTrial> marked_;               // mark()'s copy of iterate_
  bool has_mark_ = false;                     // mark() was called in this attempt
  void drop_trials();
};

}  // namespace femxdem
