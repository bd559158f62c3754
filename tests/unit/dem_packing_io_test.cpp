// Plain-text packing files: exact round trip, and malformed files rejected
// with an InputError naming the line and the problem.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "dem_test_helpers.hpp"
#include "femxdem/dem/packing_io.hpp"
#include "femxdem/error.hpp"
#include "femxdem/rng.hpp"

using namespace femxdem;
using namespace dem_test;
using Catch::Matchers::Contains;

namespace {

// A scratch folder of this test process, removed at exit of each scope.
struct TempDir {
  std::filesystem::path path;
  TempDir() {
    path =
        std::filesystem::temp_directory_path() / ("femxdem_dem_io_" + std::to_string(::getpid()));
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::string file(const std::string& name) const { return (path / name).string(); }
};

std::string write(const TempDir& dir, const std::string& name, const std::string& text) {
  const std::string p = dir.file(name);
  std::ofstream(p) << text;
  return p;
}

// The message of the InputError thrown by load_packing, or a marker.
std::string load_error(const std::string& path) {
  try {
    dem::load_packing(path);
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("<not an InputError: ") + e.what() + ">";
  }
  return "<no error>";
}

const char* const kHeader = "# femxdem packing v1\n";
// Lines 2.. of a valid file (line numbers in comments).
const char* const kCell = "cell 0.004 0 0 0.004\n";  // 2
const char* const kDiscs =
    "discs 3\n"                // 3
    "0.001 0.001 0.0005 -1\n"  // 4
    "0.002 0.001 0.0005 0\n"   // 5
    "0.003 0.003 0.0005 0\n";  // 6
const char* const kBonds =
    "bonds 2\n"               // 7
    "0 1 0.5 weak intact\n"   // 8
    "1 2 2 strong broken\n";  // 9

}  // namespace

TEST_CASE("save_packing / load_packing round trip", "[dem][io]") {
  TempDir dir;
  // A sheared cell, random radii and positions (some stored outside [0, 1)),
  // meso-grains, and bonds of every class, state and an odd p*.
  const Mat2 h = mat(7.123456789e-3, 2.5e-3, -0.3e-3, 6.1e-3);
  Rng rng(5);
  dem::VeState st;
  st.h = h;
  const std::size_t n = 40;
  st.discs.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    st.discs.sx[i] = rng.uniform(-0.2, 1.2);
    st.discs.sy[i] = rng.uniform();
    st.discs.r[i] = rng.uniform(0.375e-3, 0.625e-3);
    st.discs.cluster[i] = static_cast<std::int32_t>(i % 5) - 1;
  }
  st.bonds.push(0, 1, 0.5, false);
  st.bonds.push(0, 7, 2.0, true);
  st.bonds.push(3, 4, 1.2345678901234567, true);
  st.bonds.push(3, 39, 0.0, false);
  st.bonds.push(12, 13, 0.5, false);
  st.bonds.broken[1] = 1;
  st.bonds.broken[4] = 1;
  const std::string path = dir.file("round.txt");
  dem::save_packing(st, path);
  const dem::VeState back = dem::load_packing(path);

  CHECK(same_bits(back.h, st.h));  // 17 significant digits: exact
  CHECK(same_bits(back.h_origin, st.h));
  CHECK(same_bits(back.discs.r, st.discs.r));
  CHECK(same_bits(back.discs.cluster, st.discs.cluster));
  CHECK(same_bits(back.bonds.i, st.bonds.i));
  CHECK(same_bits(back.bonds.j, st.bonds.j));
  CHECK(same_bits(back.bonds.pstar, st.bonds.pstar));
  CHECK(same_bits(back.bonds.strong, st.bonds.strong));
  CHECK(same_bits(back.bonds.broken, st.bonds.broken));
  REQUIRE(back.discs.size() == n);
  // Positions go through x = h·s (written exactly) and s = h⁻¹·x: a few
  // rounding errors of |s| ≤ 1.2, i.e. ~1e-16 each, amplified by the
  // condition number of h (~1.5 here). Bound: 1e-15 of the cell size.
  for (std::size_t i = 0; i < n; ++i) {
    INFO("disc " << i);
    CHECK(std::fabs(back.discs.sx[i] - st.discs.sx[i]) <= 1e-15);
    CHECK(std::fabs(back.discs.sy[i] - st.discs.sy[i]) <= 1e-15);
  }
  // Histories are not part of a packing, and the masses are not set.
  CHECK(back.contacts.size() == 0);
  CHECK(back.discs.inv_mass[0] == 0.0);
  // No temporary file left behind by the atomic write.
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path)) ++files;
  CHECK(files == 1);

  // The file is plain text in the documented layout.
  std::ifstream in(path);
  std::string first;
  std::getline(in, first);
  CHECK(first == "# femxdem packing v1");
}

TEST_CASE("a valid hand-written packing loads", "[dem][io]") {
  TempDir dir;
  const std::string p = write(dir, "ok.txt", std::string(kHeader) + kCell + kDiscs + kBonds);
  const dem::VeState st = dem::load_packing(p);
  REQUIRE(st.discs.size() == 3);
  CHECK(st.discs.sx[1] == Approx(0.5).epsilon(1e-15));
  CHECK(st.discs.sy[2] == Approx(0.75).epsilon(1e-15));
  CHECK(st.discs.cluster[0] == -1);
  CHECK(st.discs.cluster[2] == 0);
  REQUIRE(st.bonds.size() == 2);
  CHECK(st.bonds.strong[0] == 0);
  CHECK(st.bonds.broken[0] == 0);
  CHECK(st.bonds.pstar[1] == 2.0);
  CHECK(st.bonds.strong[1] == 1);
  CHECK(st.bonds.broken[1] == 1);
}

TEST_CASE("malformed packing files throw InputError naming the line and the problem", "[dem][io]") {
  TempDir dir;
  struct Case {
    const char* name;
    std::string text;
    const char* where;    // "file:line:"
    const char* problem;  // a phrase of the message
  };
  const std::string H = kHeader, C = kCell, D = kDiscs, B = kBonds;
  const std::vector<Case> cases = {
      {"missing bonds section", H + C + D, ":6:", "expecting 'bonds B'"},
      {"missing cell line", H + D + B, ":2:", "expected 'cell'"},
      {"bad number in the cell", H + "cell 0.004 0 zero 0.004\n" + D + B, ":2:", "four numbers"},
      {"inverted cell", H + "cell 0.004 0 0 -0.004\n" + D + B, ":2:", "positive determinant"},
      {"bad disc count", H + C + "discs many\n" + B, ":3:", "discs N"},
      {"bad number in a disc line",
       H + C + "discs 3\n0.001 0.001 0.0005 -1\n0.002 abc 0.0005 0\n0.003 0.003 0.0005 0\n" + B,
       ":5:", "x y r cluster"},
      {"negative radius",
       H + C + "discs 3\n0.001 0.001 0.0005 -1\n0.002 0.001 -0.0005 0\n0.003 0.003 0.0005 0\n" + B,
       ":5:", "radius"},
      {"too few disc lines", H + C + "discs 4\n" + (D.substr(D.find('\n') + 1)) + B,
       ":7:", "disc line"},
      {"i == j", H + C + D + "bonds 1\n1 1 0.5 weak intact\n", ":8:", "0 <= i < j < N"},
      {"i > j", H + C + D + "bonds 1\n2 1 0.5 weak intact\n", ":8:", "0 <= i < j < N"},
      {"j >= N", H + C + D + "bonds 1\n1 3 0.5 weak intact\n", ":8:", "0 <= i < j < N"},
      {"unsorted bonds", H + C + D + "bonds 2\n1 2 2 strong broken\n0 1 0.5 weak intact\n",
       ":9:", "sorted"},
      {"duplicate bond", H + C + D + "bonds 2\n0 1 0.5 weak intact\n0 1 0.5 weak intact\n",
       ":9:", "duplicates"},
      {"negative p*", H + C + D + "bonds 1\n0 1 -0.5 weak intact\n", ":8:", "pstar"},
      {"bad bond class", H + C + D + "bonds 1\n0 1 0.5 medium intact\n", ":8:", "class"},
      {"bad bond state", H + C + D + "bonds 1\n0 1 0.5 weak cracked\n", ":8:", "state"},
      {"missing bond lines", H + C + D + "bonds 3\n0 1 0.5 weak intact\n",
       ":8:", "expecting a bond line"},
      // Numbers that >> cannot read used to be "needs 'x y r cluster'".
      {"NaN radius",
       H + C + "discs 3\n0.001 0.001 nan -1\n0.002 0.001 0.0005 0\n0.003 0.003 0.0005 0\n" + B,
       ":4:", "disc radius r 'nan' is not a finite number"},
      {"radius beyond a double",
       H + C + "discs 3\n0.001 0.001 1e999 -1\n0.002 0.001 0.0005 0\n0.003 0.003 0.0005 0\n" + B,
       ":4:", "disc radius r '1e999' is not a finite number"},
      {"infinite cell", H + "cell inf 0 0 0.004\n" + D + B, ":2:", "h00 'inf' is not a finite"},
      // A binary file's bytes are shown escaped, not written to the terminal.
      {"binary bytes", H + "\x89PNG\x1a\x01 0 0 0\n" + D + B,
       ":2:", "expected 'cell', found '\\x89PNG\\x1a\\x01'"},
      // Radii beyond the cell were blamed on sigma3 and dem.density (issue 36).
      {"a radius wider than the cell",
       H + C + "discs 3\n0.001 0.001 1e300 -1\n0.002 0.001 0.0005 0\n0.003 0.003 0.0005 0\n" + B,
       ":4:", "disc radius r = 1e+300 m is out of range [4e-09, 0.002] m"},
      {"a radius a billion times smaller than the cell",
       H + C + "discs 3\n0.001 0.001 1e-200 -1\n0.002 0.001 0.0005 0\n0.003 0.003 0.0005 0\n" + B,
       ":4:", "disc radius r = 1e-200 m is out of range"},
      {"cluster id beyond the discs",
       H + C + "discs 3\n0.001 0.001 0.0005 -1\n0.002 0.001 0.0005 7\n0.003 0.003 0.0005 0\n" + B,
       ":5:", "cluster id must be -1 (single disc) or in [0, N = 3)"},
      {"a disc count beyond an int", H + C + "discs 99999999999\n" + B,
       ":3:", "'99999999999' is out of range"},
      {"more bonds than discs can hold", H + C + D + "bonds 1000000\n",
       ":7:", "B must be in [0, 10 N = 30]"},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    const std::string p = write(dir, "bad.txt", c.text);
    const std::string msg = load_error(p);
    CHECK_THAT(msg, Contains(p + c.where));
    CHECK_THAT(msg, Contains(c.problem));
  }
  SECTION("a folder or a device") {
    CHECK_THAT(load_error(dir.path.string()), Contains("is a folder, not a packing file"));
    CHECK_THAT(load_error("/dev/null"), Contains("not a regular file"));
  }
  SECTION("missing file") {
    const std::string p = dir.file("nowhere.txt");
    const std::string msg = load_error(p);
    CHECK_THAT(msg, Contains(p));
    CHECK_THAT(msg, Contains("cannot be opened"));
  }
}

TEST_CASE("a packing line with trailing garbage or a fractional count is rejected", "[dem][io]") {
  // "discs 3.5" is read today as 3 discs (and ".5" ignored); a disc or bond
  // line with an extra field is accepted silently. Such a file was not
  // written by save_packing and its meaning is ambiguous: reject it.
  TempDir dir;
  const std::string H = kHeader, C = kCell, D = kDiscs, B = kBonds;
  struct Case {
    const char* name;
    std::string text;
    const char* where;
  };
  const std::vector<Case> cases = {
      {"fractional disc count", H + C + "discs 3.5\n" + D.substr(D.find('\n') + 1) + B, ":3:"},
      {"extra field on a disc line",
       H + C + "discs 3\n0.001 0.001 0.0005 -1 7\n0.002 0.001 0.0005 0\n0.003 0.003 0.0005 0\n" + B,
       ":4:"},
      {"fractional cluster id",
       H + C + "discs 3\n0.001 0.001 0.0005 -1\n0.002 0.001 0.0005 0.5\n0.003 0.003 0.0005 0\n" + B,
       ":5:"},
      {"extra field on a bond line", H + C + D + "bonds 1\n0 1 0.5 weak intact yes\n", ":8:"},
      {"extra number on the cell line", H + "cell 0.004 0 0 0.004 1\n" + D + B, ":2:"},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    const std::string p = write(dir, "junk.txt", c.text);
    CHECK_THAT(load_error(p), Contains(p + c.where));
  }
}
