#include "femxdem/io/record_journal.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "femxdem/error.hpp"
#include "femxdem/io/atomic_file.hpp"
#include "femxdem/io/checkpoint_format.hpp"

namespace femxdem {
namespace {

constexpr char kRecordMagic[4] = {'R', 'E', 'C', 'D'};

std::string header_bytes(const std::string& kind, std::uint64_t fingerprint) {
  CheckpointWriter w;
  w.raw(kJournalMagic, sizeof kJournalMagic);
  w.u32(kJournalVersion);
  w.str(kind);
  w.u64(fingerprint);
  w.u64(fnv1a64(w.bytes().data(), w.bytes().size()));
  return w.bytes();
}

std::string framed(const std::string& payload) {
  CheckpointWriter w;
  w.raw(kRecordMagic, sizeof kRecordMagic);
  w.u64(payload.size());
  w.raw(payload.data(), payload.size());
  w.u64(fnv1a64(payload.data(), payload.size()));
  return w.bytes();
}

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open (" + std::strerror(errno) + ")");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::FILE* open_or_throw(const std::string& path, const char* mode) {
  std::FILE* f = std::fopen(path.c_str(), mode);
  if (!f) throw OutputError(path + ": cannot write (" + std::strerror(errno) + ")");
  return f;
}

void write_or_throw(std::FILE* f, const std::string& bytes, const std::string& path) {
  if (std::fwrite(bytes.data(), 1, bytes.size(), f) != bytes.size() || std::fflush(f) != 0)
    throw OutputError(path + ": write failed (" + std::strerror(errno) + ")");
}

}  // namespace

JournalContents read_journal(const std::string& path, const std::string& kind) {
  const std::string data = read_all(path);
  const std::string where = path + " (" + kind + " journal)";
  CheckpointReader r(data.data(), data.size(), where);
  char magic[8];
  if (data.size() < sizeof magic || std::memcmp(data.data(), kJournalMagic, sizeof magic) != 0)
    throw InputError(path + ": not a femxdem journal (no FXDMJRNL magic)");
  r.raw(magic, sizeof magic);
  const std::uint32_t version = r.u32();
  check_format_version(path, kJournalFormat, version);
  const std::string got_kind = r.str();
  if (got_kind != kind)
    throw InputError(path + ": a \"" + got_kind + "\" journal, not \"" + kind + "\"");
  JournalContents out;
  out.fingerprint = r.u64();
  const std::size_t header_size = data.size() - r.remaining();
  const std::uint64_t sum = r.u64();
  if (sum != fnv1a64(data.data(), header_size))
    throw InputError(path + ": journal header checksum mismatch (damaged file)");
  out.valid_bytes = data.size() - r.remaining();
  // Records until the first one that is not whole: that one and the rest are the torn tail.
  while (!r.at_end()) {
    if (r.remaining() < 4 + 8 || std::memcmp(data.data() + out.valid_bytes, kRecordMagic, 4) != 0)
      break;
    char tag[4];
    r.raw(tag, 4);
    const std::uint64_t n = r.u64();
    if (n > r.remaining() || r.remaining() - n < 8) break;
    std::string payload(data.data() + (data.size() - r.remaining()), n);
    r.raw(payload.data(), n);
    if (r.u64() != fnv1a64(payload.data(), payload.size())) break;
    out.records.push_back(std::move(payload));
    out.valid_bytes = data.size() - r.remaining();
  }
  out.torn_tail = out.valid_bytes != data.size();
  return out;
}

bool journal_may_be_torn(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  return fs::exists(fs::path(dir) / kRunIncompleteMarker, ec) ||
         fs::exists(fs::path(dir) / kRunFailedMarker, ec);
}

void refuse_damaged_journal(const JournalContents& j, const std::string& path, bool may_be_torn) {
  if (!j.torn_tail || may_be_torn) return;
  throw InputError(path + ": damaged: record " + std::to_string(j.records.size()) + " (from byte " +
                   std::to_string(j.valid_bytes) +
                   ") is not a whole record, and the run is finished (no " + kRunIncompleteMarker +
                   " marker), so this is damage, not the torn tail of a killed run; the file "
                   "cannot be used (run the scene again, or resume from a checkpoint)");
}

JournalWriter::JournalWriter(const std::string& path, const std::string& kind,
                             std::uint64_t fingerprint)
    : path_(path) {
  refuse_non_regular_output(path);  // "wb" would block on a FIFO, write through a symlink
  f_ = open_or_throw(path, "wb");
  write_or_throw(f_, header_bytes(kind, fingerprint), path_);
}

JournalWriter::JournalWriter(const std::string& path, const std::string& kind,
                             std::uint64_t fingerprint, std::size_t keep)
    : path_(path) {
  refuse_non_regular_output(path);
  const JournalContents j = read_journal(path, kind);
  if (j.fingerprint != fingerprint)
    throw InputError(path + ": a journal of another scene (fingerprint differs)");
  if (j.records.size() < keep)
    throw InputError(path + ": holds " + std::to_string(j.records.size()) +
                     " whole records, the run needs the first " + std::to_string(keep));
  std::uint64_t end = j.valid_bytes;
  for (std::size_t k = j.records.size(); k > keep; --k) end -= framed(j.records[k - 1]).size();
  std::error_code ec;
  std::filesystem::resize_file(path, end, ec);
  if (ec)
    throw OutputError(path + ": cannot cut to " + std::to_string(keep) + " records (" +
                      ec.message() + ")");
  f_ = open_or_throw(path, "ab");
  records_ = keep;
}

JournalWriter::~JournalWriter() {
  if (f_) std::fclose(f_);
}

void JournalWriter::append(const std::string& payload) {
  if (!f_) {  // after close(): the file may have been replaced since
    refuse_non_regular_output(path_);
    f_ = open_or_throw(path_, "ab");
  }
  write_or_throw(f_, framed(payload), path_);
  ++records_;
}

void JournalWriter::close() {
  if (f_) std::fclose(f_);
  f_ = nullptr;
}

}  // namespace femxdem
