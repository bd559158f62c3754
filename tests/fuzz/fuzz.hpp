#pragma once
// The CLI fuzzer (tests/fuzz, `ctest -R fuzz`, bench/fuzz.sh): deterministic
// mutations of the shipped scenes, of a packing file, of checkpoints, of a
// finished run folder's journals and CSV files, and output paths that are
// FIFOs or symlinks,
// each run through the real femxdem binary and judged by the contract of
// docs/reliability.md — exit 0, 2 or 3; a message on failure; nothing left
// in the output folder after exit 2, only failed/ after exit 3; a complete
// folder after exit 0; no abort, no sanitizer report.
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

namespace femxdem::fuzz {

using Rng = std::mt19937_64;

// One femxdem invocation to judge.
struct Case {
  std::size_t id = 0;
  std::string family;             // "scene cgm2", "packing", "checkpoint femxdem-tiny"
  std::string mutation;           // what was changed, for the report
  std::vector<std::string> args;  // femxdem's arguments, --out OUT included
  std::filesystem::path out;      // the output folder the contract is checked on
  std::string expects;            // the file an exit-0 run must leave: ve.csv or macro.csv
                                  // ("": none is checked)
  bool out_preexists = false;     // the case made `out` itself (an output-path case)
  int must_exit = -1;             // if >= 0: the one exit code allowed (damage is exit 2)
  // If not empty: a path that must still be of `must_stay_type` afterwards
  // (a FIFO or symlink given as an output, which must not be replaced).
  std::filesystem::path must_stay;
  std::filesystem::file_type must_stay_type = std::filesystem::file_type::none;
  // Another program than femxdem (the explorer's option cases), and the
  // message its failure must print (a regex; empty: femxdem's "femxdem: error: ...").
  std::string program;
  std::string message;
};

// --- explorer_options.cpp
// A case of femxdem-explorer on the run folder `run` with one option given an
// invalid value (overflowing, out of range, malformed, a folder as an output
// file, an element the mesh does not have): it must exit 2 before any window,
// naming the option.
void explorer_option_case(Case& c, Rng& rng, const std::string& explorer,
                          const std::filesystem::path& run, const std::filesystem::path& work);

// Picks uniformly in [0, n).
inline std::size_t pick(Rng& rng, std::size_t n) {
  return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng);
}

// --- scene_mutations.cpp
// The scene made cheap to run (a few VEs of 60 discs, one load step or a
// few increments), keys and sections unchanged otherwise.
nlohmann::json cheap_scene(const nlohmann::json& scene);
// JSON text of `scene` with one random key mutated (wrong type, null,
// NaN/Inf/1e400 literals, huge, tiny, negative, zero, out of range,
// duplicated, unknown, removed, nudged); `what` describes it.
std::string mutate_scene(const nlohmann::json& scene, Rng& rng, std::string& what);

// --- byte_mutations.cpp
// A packing file's text truncated, with flipped bytes, NaN/Inf/huge fields,
// overlapping discs, changed counts, lines deleted or doubled.
std::string mutate_packing(const std::string& text, Rng& rng, std::string& what);
// A checkpoint's bytes with flipped bytes, truncated, with changed header
// fields, or with payload bytes, doubles or counts changed and the checksum
// recomputed (so that the checks of what it holds are reached).
std::string mutate_checkpoint(const std::string& bytes, Rng& rng, std::string& what);

// --- run_folder_mutations.cpp
// A record journal's bytes (steps.bin, ve_paths.bin) with one record
// damaged (bits flipped without the checksum, the file cut inside it: `damage`
// is set, and a finished run's folder must refuse it) or forged with its
// checksum recomputed (bits, a u64 count, an i32 index, a double).
std::string mutate_journal(const std::string& bytes, Rng& rng, std::string& what, bool& damage);
// A CSV output's text with one cell replaced by a non-finite number (`non_finite`
// set: report must refuse it) or by text or nothing.
std::string mutate_csv(const std::string& text, Rng& rng, std::string& what, bool& non_finite);

// --- case_runner.cpp
struct Verdict {
  bool ok = true;
  int code = 0;
  std::string why;  // the broken rule, if !ok
};
struct RunSummary {
  std::size_t cases = 0, failures = 0;
  std::size_t by_code[4] = {0, 0, 0, 0};  // exit 0, 1 (never), 2, 3
};
// Runs the cases, `jobs` at a time, each with a time limit; prints every
// broken rule with the case and keeps its inputs and output under
// work/failures/. Returns the summary.
RunSummary run_cases(const std::string& bin, const std::vector<Case>& cases, int jobs,
                     double timeout_s, const std::filesystem::path& work);

}  // namespace femxdem::fuzz
