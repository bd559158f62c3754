// Files a run writes keep a version in their header, and a reader is kept
// for every version a committed run holds (io/format_version.hpp): the
// committed docs/runs/cgm2 journals open as they are, and a file of a
// version newer than this build reads is refused with the file and the
// version named.

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "femxdem/error.hpp"
#include "femxdem/frame/step_journal.hpp"
#include "femxdem/io/checkpoint_format.hpp"
#include "femxdem/io/record_journal.hpp"
#include "femxdem/run/checkpoint.hpp"
#include "femxdem/run/ve_keyframes.hpp"
#include "femxdem/run/ve_paths.hpp"
#include "scratch_dir.hpp"

using namespace femxdem;
using Catch::Matchers::Contains;

namespace {

namespace fs = std::filesystem;

const std::string kCommittedRun = std::string(FEMXDEM_TEST_DATA) + "/../../docs/runs/cgm2";

std::string scratch(const std::string& name) {
  return femxdem_test::scratch_dir("femxdem_format_version", name);
}

// The last row of a CSV file, split at commas.
std::vector<std::string> last_csv_row(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  std::vector<std::string> cells;
  std::stringstream ss(last);
  for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
  return cells;
}

// A journal whose first record is a section tag and a u32 version (the head
// every versioned record layout starts with), and `more` records after it.
void write_versioned(const std::string& path, const char* kind, std::uint64_t fingerprint,
                     const char (&tag)[5], std::uint32_t version, int more = 0) {
  CheckpointWriter w;
  w.section(tag);
  w.u32(version);
  JournalWriter out(path, kind, fingerprint);
  out.append(w.bytes());
  for (int k = 0; k < more; ++k) out.append("a later record");
}

// What `f` throws, as text ("" if it does not throw an InputError).
template <class F>
std::string input_error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

}  // namespace

TEST_CASE("format versions: the committed cgm2 run's journals open as they are", "[io]") {
  // docs/runs/cgm2 was written before ve_start.bin had a layout (its record
  // is the VE alone: layout 1) and with steps.bin layout 3; the checks below
  // hold between the journals and the macro.csv written beside them.
  REQUIRE(fs::exists(kCommittedRun + "/steps.bin"));
  const std::uint64_t fingerprint =
      read_journal(kCommittedRun + "/steps.bin", frame::kStepsKind).fingerprint;

  const frame::RunSnapshot s = frame::read_step_journal(kCommittedRun, fingerprint);
  const std::vector<std::string> last = last_csv_row(kCommittedRun + "/macro.csv");
  REQUIRE(last.size() > 2);
  CHECK(s.scene == "cgm2");
  REQUIRE(s.history.size() == static_cast<std::size_t>(std::stoi(last[0])) + 1);
  CHECK(s.history.back()->step == std::stoi(last[0]));
  // macro.csv's ε11 is a fraction, the journal's in %.
  CHECK(s.history.back()->eps11 == Approx(100 * std::stod(last[1])).epsilon(1e-9));

  const VePathsLog log = read_ve_paths(kCommittedRun, fingerprint);
  CHECK(log.points() == s.history.back()->gauss_points.size());
  CHECK(log.nominal_steps == s.steps_total);
  CHECK(log.steps().back() == std::stoi(last[0]));
  CHECK_FALSE(log.torn_tail);

  dem::VeState prepared;
  REQUIRE(read_ve_start(kCommittedRun, fingerprint, prepared));
  CHECK(ve_start_hash(prepared) == log.header.start_hash);
}

TEST_CASE("format versions: a ve_start.bin written now carries its layout and reads back", "[io]") {
  const std::string dir = scratch("ve_start_now");
  dem::VeState prepared;
  REQUIRE(read_ve_start(kCommittedRun,
                        read_journal(kCommittedRun + "/ve_start.bin", kVeStartKind).fingerprint,
                        prepared));
  write_ve_start(dir, 7, prepared);
  const JournalContents j = read_journal(dir + "/ve_start.bin", kVeStartKind);
  REQUIRE(j.records.size() == 1);
  CHECK(j.records[0].substr(0, 4) == "VSHD");
  dem::VeState back;
  REQUIRE(read_ve_start(dir, 7, back));
  CHECK(ve_start_hash(back) == ve_start_hash(prepared));
}

TEST_CASE("format versions: a file of a newer version is refused, naming the file and version",
          "[io]") {
  const std::uint64_t fp = 0x1234;
  const auto refused_as_newer = [](const std::string& message, const std::string& path,
                                   const std::string& what, std::uint32_t version) {
    INFO(message);
    CHECK_THAT(message, Contains(path));
    CHECK_THAT(message, Contains(what + " version " + std::to_string(version)));
    CHECK_THAT(message, Contains("newer"));
  };

  SECTION("the journal container") {
    const std::string dir = scratch("container");
    const std::string path = dir + "/steps.bin";
    JournalWriter(path, frame::kStepsKind, fp).append("x");
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    const std::uint32_t v = kJournalFormat.newest + 1;
    f.seekp(8);  // after the magic (io/record_journal.hpp)
    f.write(reinterpret_cast<const char*>(&v), 4);
    f.close();
    refused_as_newer(input_error_of([&] { frame::read_step_journal(dir); }), path, "journal format",
                     v);
  }
  SECTION("steps.bin") {
    const std::string dir = scratch("steps");
    write_versioned(dir + "/steps.bin", frame::kStepsKind, fp, "STPH", 4, 1);
    refused_as_newer(input_error_of([&] { frame::read_step_journal(dir); }), dir + "/steps.bin",
                     "steps.bin record layout", 4);
  }
  SECTION("ve_paths.bin") {
    const std::string dir = scratch("ve_paths");
    write_versioned(dir + "/ve_paths.bin", kVePathsKind, fp, "VPHD", kVePathsLayouts.newest + 1);
    refused_as_newer(input_error_of([&] { read_ve_paths(dir, fp); }), dir + "/ve_paths.bin",
                     "ve_paths.bin record layout", kVePathsLayouts.newest + 1);
  }
  SECTION("ve_start.bin") {
    const std::string dir = scratch("ve_start");
    write_versioned(dir + "/ve_start.bin", kVeStartKind, fp, "VSHD", kVeStartLayouts.newest + 1);
    dem::VeState prepared;
    refused_as_newer(input_error_of([&] { read_ve_start(dir, fp, prepared); }),
                     dir + "/ve_start.bin", "ve_start.bin record layout",
                     kVeStartLayouts.newest + 1);
  }
  SECTION("a keyframe file: not used, and why says so") {
    const std::string dir = scratch("keyframes");
    fs::create_directories(fs::path(ve_keyframes_file(dir, 0)).parent_path());
    write_versioned(ve_keyframes_file(dir, 0), kVeKeyframesKind, fp, "VKHD",
                    kVeKeyframesLayouts.newest + 1);
    std::string why;
    CHECK_FALSE(find_ve_keyframe(dir, fp, VePathsLog{}, 0, 1, &why).has_value());
    refused_as_newer(why, ve_keyframes_file(dir, 0), "keyframe record layout",
                     kVeKeyframesLayouts.newest + 1);
  }
  SECTION("checkpoint.bin") {
    const std::string path = scratch("checkpoint") + "/checkpoint.bin";
    CheckpointWriter w;  // the header of io/checkpoint_format.hpp, an empty payload
    w.raw(kCheckpointMagic, sizeof kCheckpointMagic);
    w.u32(kCheckpointVersion + 1);
    w.u64(fp);
    w.u64(0);
    w.u64(fnv1a64(w.bytes().data(), w.bytes().size()));
    std::ofstream(path, std::ios::binary) << w.bytes();
    refused_as_newer(input_error_of([&] { read_checkpoint(path, fp, "x"); }), path,
                     "checkpoint format", kCheckpointVersion + 1);
  }
}

TEST_CASE("format versions: a version older than any reader kept says to rerun", "[io]") {
  const FormatVersions f{"test layout", 2, 3};
  CHECK(format_version_problem(f, 2).empty());
  CHECK(format_version_problem(f, 3).empty());
  CHECK_THAT(format_version_problem(f, 1), Contains("older") && Contains("rerun"));
  CHECK_THAT(format_version_problem(f, 4), Contains("versions 2 to 3"));
}
