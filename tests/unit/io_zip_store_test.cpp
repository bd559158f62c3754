// The ZIP store writer (io/zip_store.hpp) behind the browser's Export frames
// download: the CRC is the standard one, and an archive read back by its
// central directory, as unzip and Python's zipfile read it, gives every file
// stored (method 0) with its name, size, CRC and bytes.
#include <catch2/catch.hpp>
#include <cstdint>
#include <ctime>
#include <string>
#include <vector>

#include "femxdem/io/zip_store.hpp"

using femxdem::io::crc32;
using femxdem::io::ZipStore;

namespace {

std::uint32_t u16(const std::vector<std::uint8_t>& b, std::size_t at) {
  return b.at(at) | (static_cast<std::uint32_t>(b.at(at + 1)) << 8);
}
std::uint32_t u32(const std::vector<std::uint8_t>& b, std::size_t at) {
  return u16(b, at) | (u16(b, at + 2) << 16);
}

struct Read {
  std::string name;
  std::uint32_t method, crc;
  std::vector<std::uint8_t> data;
};

// The files of an archive as a reader finds them: the end record, then each
// central directory entry, then the local header it points to.
std::vector<Read> read_zip(const std::vector<std::uint8_t>& z) {
  REQUIRE(z.size() >= 22);
  const std::size_t end = z.size() - 22;
  REQUIRE(u32(z, end) == 0x06054b50);
  const std::uint32_t n = u16(z, end + 10);
  REQUIRE(u16(z, end + 8) == n);
  std::size_t at = u32(z, end + 16);
  REQUIRE(at + u32(z, end + 12) == end);  // the directory ends where its end record starts
  std::vector<Read> out;
  for (std::uint32_t k = 0; k < n; ++k) {
    REQUIRE(u32(z, at) == 0x02014b50);
    const std::uint32_t name_len = u16(z, at + 28), local = u32(z, at + 42);
    Read r{std::string(z.begin() + static_cast<long>(at + 46),
                       z.begin() + static_cast<long>(at + 46 + name_len)),
           u16(z, at + 10),
           u32(z, at + 16),
           {}};
    const std::uint32_t size = u32(z, at + 24);
    REQUIRE(u32(z, at + 20) == size);  // stored: compressed size = size
    REQUIRE(u32(z, local) == 0x04034b50);
    REQUIRE(u16(z, local + 26) == name_len);
    REQUIRE(u32(z, local + 14) == r.crc);
    const std::size_t data = local + 30 + name_len + u16(z, local + 28);
    r.data.assign(z.begin() + static_cast<long>(data), z.begin() + static_cast<long>(data + size));
    out.push_back(std::move(r));
    at += 46 + name_len + u16(z, at + 30) + u16(z, at + 32);
  }
  return out;
}

std::vector<std::uint8_t> bytes_of(const std::string& s) {
  return {s.begin(), s.end()};
}

}  // namespace

TEST_CASE("crc32 is the standard CRC-32", "[io][zip]") {
  const auto check = bytes_of("123456789");
  CHECK(crc32(check.data(), check.size()) == 0xcbf43926u);  // the catalogue's check value
  CHECK(crc32(nullptr, 0) == 0u);
}

TEST_CASE("ZipStore: files read back stored, in order, with their CRCs", "[io][zip]") {
  ZipStore zip;
  CHECK(zip.bytes().size() == 22);  // an empty archive is its end record
  const std::vector<std::uint8_t> a = bytes_of("first file\n"), b(70000, 0xab), c;
  REQUIRE(zip.add("frames/frame-00001.png", a));
  REQUIRE(zip.add("frames/frame-00002.png", b));
  REQUIRE(zip.add("frames/empty", c));
  CHECK_FALSE(zip.add("", a));  // no name: refused, the archive unchanged
  CHECK(zip.files() == 3);
  const auto files = read_zip(zip.bytes());
  REQUIRE(files.size() == 3);
  CHECK(files[0].name == "frames/frame-00001.png");
  CHECK(files[1].name == "frames/frame-00002.png");
  CHECK(files[2].name == "frames/empty");
  CHECK(files[0].data == a);
  CHECK(files[1].data == b);
  CHECK(files[2].data.empty());
  for (const auto& f : files) {
    CHECK(f.method == 0);
    CHECK(f.crc == crc32(f.data.data(), f.data.size()));
  }
  // An archive taken part way (a cancelled export) holds the files so far.
  ZipStore part;
  REQUIRE(part.add("one", a));
  const auto one = read_zip(part.bytes());
  REQUIRE(one.size() == 1);
  CHECK(one[0].data == a);
}

TEST_CASE("ZipStore: the modification time in DOS form", "[io][zip]") {
  const auto date_of = [](const ZipStore& z) { return u16(z.bytes(), 12); };  // the local header's
  ZipStore none;
  REQUIRE(none.add("x", bytes_of("x")));
  CHECK(date_of(none) == ((0u << 9) | (1u << 5) | 1u));  // 1980-01-01
  std::tm tm{};
  tm.tm_year = 2026 - 1900, tm.tm_mon = 11, tm.tm_mday = 25, tm.tm_hour = 12, tm.tm_isdst = -1;
  ZipStore dated(std::mktime(&tm));
  REQUIRE(dated.add("x", bytes_of("x")));
  CHECK(date_of(dated) == ((46u << 9) | (12u << 5) | 25u));
  CHECK(u16(dated.bytes(), 10) == (12u << 11));  // 12:00:00
}
