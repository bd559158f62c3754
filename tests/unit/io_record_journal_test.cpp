// The append-only record journal (io/record_journal.hpp): records come back
// as written, a torn last record is dropped (a run killed mid-write), a
// resumed writer cuts to the records it keeps, and foreign files are refused.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "femxdem/error.hpp"
#include "femxdem/io/record_journal.hpp"

using namespace femxdem;

namespace {

std::string scratch(const char* name) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("femxdem_journal_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

// Records of different sizes, with bytes a text reader would stumble on.
std::string payload(int k) {
  std::string s(static_cast<std::size_t>(k * 37 % 101), '\0');
  for (std::size_t i = 0; i < s.size(); ++i) s[i] = static_cast<char>((k * 31 + i * 7) & 0xff);
  return s;
}

}  // namespace

TEST_CASE("journal: records read back in order, bit for bit", "[io]") {
  const std::string path = scratch("a.bin");
  {
    JournalWriter w(path, "test", 42);
    for (int k = 0; k < 20; ++k) w.append(payload(k));
    REQUIRE(w.records() == 20);
  }
  const JournalContents j = read_journal(path, "test");
  CHECK(j.fingerprint == 42);
  CHECK_FALSE(j.torn_tail);
  REQUIRE(j.records.size() == 20);
  for (int k = 0; k < 20; ++k) CHECK(j.records[static_cast<std::size_t>(k)] == payload(k));
  CHECK(j.valid_bytes == std::filesystem::file_size(path));
}

TEST_CASE("journal: a record cut at any byte is a torn tail, the ones before it stay", "[io]") {
  const std::string path = scratch("b.bin");
  {
    JournalWriter w(path, "test", 7);
    for (int k = 1; k <= 3; ++k) w.append(payload(k));
  }
  const auto full = std::filesystem::file_size(path);
  const JournalContents whole = read_journal(path, "test");
  const std::uint64_t before_last = whole.valid_bytes - (4 + 8 + payload(3).size() + 8);
  for (std::uint64_t cut = before_last + 1; cut < full; ++cut) {
    std::filesystem::copy_file(path, path + ".cut",
                               std::filesystem::copy_options::overwrite_existing);
    std::filesystem::resize_file(path + ".cut", cut);
    const JournalContents j = read_journal(path + ".cut", "test");
    CHECK(j.torn_tail);
    REQUIRE(j.records.size() == 2);
    CHECK(j.records[1] == payload(2));
    CHECK(j.valid_bytes == before_last);
  }
  // A flipped byte inside the last payload fails its checksum: torn too.
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  bytes[full - 10] ^= 0x5a;
  std::ofstream(path + ".flip", std::ios::binary) << bytes;
  const JournalContents j = read_journal(path + ".flip", "test");
  CHECK(j.torn_tail);
  CHECK(j.records.size() == 2);
}

TEST_CASE("journal: a resumed writer keeps its first records and cuts the rest", "[io]") {
  const std::string path = scratch("c.bin");
  {
    JournalWriter w(path, "test", 9);
    for (int k = 0; k < 5; ++k) w.append(payload(k));
  }
  {
    std::ofstream(path, std::ios::binary | std::ios::app) << "torn";
    JournalWriter w(path, "test", 9, 3);
    CHECK(w.records() == 3);
    w.append(payload(50));
  }
  const JournalContents j = read_journal(path, "test");
  CHECK_FALSE(j.torn_tail);
  REQUIRE(j.records.size() == 4);
  CHECK(j.records[2] == payload(2));
  CHECK(j.records[3] == payload(50));
  CHECK_THROWS_AS(JournalWriter(path, "test", 9, 5), InputError);   // fewer records than kept
  CHECK_THROWS_AS(JournalWriter(path, "test", 10, 1), InputError);  // another scene
}

TEST_CASE("journal: missing, foreign and other-kind files are refused by name", "[io]") {
  const std::string path = scratch("d.bin");
  { JournalWriter w(path, "ve_paths", 1); }
  CHECK_THROWS_AS(read_journal(path, "steps"), InputError);
  CHECK_THROWS_AS(read_journal(scratch("absent.bin"), "test"), InputError);
  std::ofstream(scratch("e.bin")) << "not a journal at all";
  try {
    read_journal(scratch("e.bin"), "test");
    FAIL("accepted a text file");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("e.bin") != std::string::npos);
  }
  // A damaged header (the fingerprint's bytes) is refused, not read as records.
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  bytes[bytes.size() - 12] ^= 1;
  std::ofstream(scratch("f.bin"), std::ios::binary) << bytes;
  CHECK_THROWS_AS(read_journal(scratch("f.bin"), "ve_paths"), InputError);
}
