#pragma once
// An append-only file of records, for what a run writes step by step and a
// reader (the explorer, `femxdem render`) opens while it is still being
// written: each committed step appends one record; a kill can tear only the
// last one, which a reader drops. Nothing already written is ever rewritten,
// so the cost per step is the record's bytes (a whole-file atomic rewrite,
// as io/atomic_file.hpp does for small files, would cost the file's size
// at every step).
//
// File layout (little-endian, as io/checkpoint_format.hpp):
//
//   header   8     magic "FXDMJRNL"
//            4     u32 journal format version (kJournalVersion)
//            8+n   kind: u64 length n and n bytes (e.g. "ve_paths"); a reader asks for its kind
//            8     u64 fingerprint (the scene's: records of another scene are refused)
//            8     u64 FNV-1a 64 of the header bytes before it
//   records  4     magic "RECD"
//            8     u64 payload size P
//            P     payload (CheckpointWriter bytes; what they mean is the kind's)
//            8     u64 FNV-1a 64 of the payload
//
// A record that is cut short or fails its checksum ends the journal: it and
// anything after it are reported as a torn tail, never read.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "femxdem/io/format_version.hpp"

namespace femxdem {

inline constexpr char kJournalMagic[8] = {'F', 'X', 'D', 'M', 'J', 'R', 'N', 'L'};
// The container's versions; what a record holds has a layout version of its
// kind's (its first record says which).
inline constexpr FormatVersions kJournalFormat{"journal format", 1, 1};
inline constexpr std::uint32_t kJournalVersion = kJournalFormat.newest;

struct JournalContents {
  std::uint64_t fingerprint = 0;
  std::vector<std::string> records;  // the whole records, in order
  std::uint64_t valid_bytes = 0;     // file size up to the end of the last whole record
  bool torn_tail = false;            // bytes after the last whole record (a run killed mid-write)
};

// Reads the journal at `path`. InputError (naming the file) if it is missing,
// not a journal, of another format version or kind, or its header is damaged.
JournalContents read_journal(const std::string& path, const std::string& kind);

// A torn tail is what a process killed while appending leaves, or a reader
// sees while the writer appends. `femxdem run` marks such folders: DIR/
// INCOMPLETE while it writes (and after a kill), DIR/failed/FAILED after a
// failure (headless/run_folder.hpp). A journal in a folder with neither
// belongs to a finished run and was closed whole, so bytes after its last
// whole record are damage (a flipped bit mid-file reads the same way).
inline constexpr const char* kRunIncompleteMarker = "INCOMPLETE";
inline constexpr const char* kRunFailedMarker = "FAILED";
// Whether the run folder `dir` may hold a journal with a torn tail. Call it
// before reading the journal: a run that ends meanwhile removes INCOMPLETE
// only after its last record is whole.
bool journal_may_be_torn(const std::string& dir);
// InputError naming `path` if `j` has a torn tail and `may_be_torn` is false.
void refuse_damaged_journal(const JournalContents& j, const std::string& path, bool may_be_torn);

// Appends records to a journal. Each append() is written and flushed to the
// operating system before it returns (a killed process loses nothing
// appended; a machine crash at most a torn tail).
class JournalWriter {
 public:
  // A new journal (replacing any file at `path`). OutputError if it cannot
  // be written.
  JournalWriter(const std::string& path, const std::string& kind, std::uint64_t fingerprint);
  // Continues the journal at `path` after its first `keep` records (a run
  // resumed from a checkpoint taken after record keep − 1): the records
  // after them, and a torn tail, are cut off. InputError if the file is not
  // this kind's journal of this fingerprint or holds fewer than `keep`
  // whole records.
  JournalWriter(const std::string& path, const std::string& kind, std::uint64_t fingerprint,
                std::size_t keep);
  ~JournalWriter();
  JournalWriter(const JournalWriter&) = delete;
  JournalWriter& operator=(const JournalWriter&) = delete;

  void append(const std::string& payload);
  // Closes the file until the next append() (which reopens it to append):
  // a run that keeps one journal per Gauss point (the run's keyframes,
  // run/ve_keyframes_output.hpp) holds no descriptor per point between steps.
  void close();
  std::size_t records() const { return records_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::FILE* f_ = nullptr;
  std::size_t records_ = 0;
};

}  // namespace femxdem
