#pragma once
// A ZIP archive of files stored as they are (method 0, no compression), in
// memory: the browser build's Export frames hands its numbered PNGs to the
// browser as one download (a page that starts many downloads at once gets
// Chromium's "download multiple files" prompt), and a PNG is compressed
// already. The whole format needed to write one (APPNOTE 6.3: local headers,
// the central directory, its end record; no ZIP64, so at most 65535 files
// and 4 GiB), small enough not to bring a library into the WebAssembly
// build: no zlib or minizip is in Debian's frozen emscripten cache.
#include <cstddef>
#include <cstdint>
#include <ctime>
#include <string>
#include <vector>

namespace femxdem::io {

// CRC-32 (ISO-HDLC, as ZIP, PNG and zlib use it) of `n` bytes.
std::uint32_t crc32(const std::uint8_t* data, std::size_t n);

class ZipStore {
 public:
  // `mtime`: every file's modification time (the local time of day and
  // date, at ZIP's two-second resolution; 0: 1980-01-01 00:00, ZIP's first).
  explicit ZipStore(std::time_t mtime = 0);
  // Appends a file named `name` (a relative path with '/' separators). False
  // when the archive would pass ZIP's limits without ZIP64 (then unchanged).
  bool add(const std::string& name, const std::vector<std::uint8_t>& data);
  std::size_t files() const { return entries_.size(); }
  // The archive of the files added so far: their headers and bytes, then
  // the central directory and its end record.
  std::vector<std::uint8_t> bytes() const;

 private:
  struct Entry {
    std::string name;
    std::uint32_t crc = 0, size = 0, offset = 0;
  };
  std::uint16_t dos_time_ = 0, dos_date_ = (1 << 5) | 1;  // 1980-01-01 00:00
  std::vector<std::uint8_t> data_;                        // the local headers and the files' bytes
  std::vector<Entry> entries_;
  std::size_t central_size_ = 0;  // the central directory's bytes, so far
};

}  // namespace femxdem::io
