#include "femxdem/io/zip_store.hpp"

#include <array>
#include <limits>

namespace femxdem::io {

namespace {

constexpr std::uint16_t kVersion = 10;  // 1.0: stored files, no folders or ZIP64 needed
constexpr std::uint16_t kStored = 0;

void put16(std::vector<std::uint8_t>& out, std::uint32_t v) {
  out.push_back(static_cast<std::uint8_t>(v & 0xff));
  out.push_back(static_cast<std::uint8_t>((v >> 8) & 0xff));
}
void put32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  put16(out, v & 0xffff);
  put16(out, v >> 16);
}

const std::array<std::uint32_t, 256>& crc_table() {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xedb88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  return table;
}

}  // namespace

std::uint32_t crc32(const std::uint8_t* data, std::size_t n) {
  const auto& t = crc_table();
  std::uint32_t c = 0xffffffffu;
  for (std::size_t k = 0; k < n; ++k) c = t[(c ^ data[k]) & 0xff] ^ (c >> 8);
  return c ^ 0xffffffffu;
}

ZipStore::ZipStore(std::time_t mtime) {
  if (mtime == 0) return;
  std::tm tm{};
  if (!localtime_r(&mtime, &tm) || tm.tm_year < 80) return;  // DOS dates start in 1980
  dos_time_ = static_cast<std::uint16_t>((tm.tm_hour << 11) | (tm.tm_min << 5) | (tm.tm_sec / 2));
  dos_date_ =
      static_cast<std::uint16_t>(((tm.tm_year - 80) << 9) | ((tm.tm_mon + 1) << 5) | tm.tm_mday);
}

bool ZipStore::add(const std::string& name, const std::vector<std::uint8_t>& data) {
  constexpr std::size_t k32 = std::numeric_limits<std::uint32_t>::max();
  // The whole archive, this file and the central directory with its entry
  // and end record included, must keep to 32-bit sizes and offsets.
  const std::size_t room = data_.size() + central_size_ + (30 + 46) + 2 * name.size() + 22;
  if (name.empty() || name.size() > 0xffff || entries_.size() >= 0xffff || room > k32 ||
      data.size() > k32 - room)
    return false;
  const Entry e{name, crc32(data.data(), data.size()), static_cast<std::uint32_t>(data.size()),
                static_cast<std::uint32_t>(data_.size())};
  put32(data_, 0x04034b50);  // local file header
  put16(data_, kVersion);
  put16(data_, 0);  // flags
  put16(data_, kStored);
  put16(data_, dos_time_);
  put16(data_, dos_date_);
  put32(data_, e.crc);
  put32(data_, e.size);  // compressed size: stored, the same
  put32(data_, e.size);
  put16(data_, static_cast<std::uint32_t>(name.size()));
  put16(data_, 0);  // no extra field
  data_.insert(data_.end(), name.begin(), name.end());
  data_.insert(data_.end(), data.begin(), data.end());
  entries_.push_back(e);
  central_size_ += 46 + name.size();
  return true;
}

std::vector<std::uint8_t> ZipStore::bytes() const {
  std::vector<std::uint8_t> out = data_;
  const std::size_t central = out.size();
  for (const Entry& e : entries_) {
    put32(out, 0x02014b50);  // central directory header
    put16(out, kVersion);    // made by: MS-DOS attributes (none)
    put16(out, kVersion);    // needed to extract
    put16(out, 0);
    put16(out, kStored);
    put16(out, dos_time_);
    put16(out, dos_date_);
    put32(out, e.crc);
    put32(out, e.size);
    put32(out, e.size);
    put16(out, static_cast<std::uint32_t>(e.name.size()));
    put16(out, 0);  // extra field
    put16(out, 0);  // comment
    put16(out, 0);  // disk
    put16(out, 0);  // internal attributes
    put32(out, 0);  // external attributes
    put32(out, e.offset);
    out.insert(out.end(), e.name.begin(), e.name.end());
  }
  const std::size_t size = out.size() - central;
  put32(out, 0x06054b50);  // end of central directory
  put16(out, 0);           // this disk
  put16(out, 0);           // the central directory's disk
  put16(out, static_cast<std::uint32_t>(entries_.size()));
  put16(out, static_cast<std::uint32_t>(entries_.size()));
  put32(out, static_cast<std::uint32_t>(size));
  put32(out, static_cast<std::uint32_t>(central));
  put16(out, 0);  // comment
  return out;
}

}  // namespace femxdem::io
