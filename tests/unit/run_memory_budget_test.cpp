// A mesh or VE too large for the machine is refused before it is allocated
// (issue 16: 1000 × 1000 elements died of std::bad_alloc), saying how much
// it needs and how much there is.
#include <catch2/catch.hpp>

#include "femxdem/error.hpp"
#include "femxdem/run/memory_budget.hpp"
#include "femxdem/scene/macro_scene.hpp"
#include "femxdem/scene/reader.hpp"

using namespace femxdem;
using Catch::Contains;

namespace {

MacroScene tiny_with(const std::vector<std::string>& sets) {
  LoadedScene s = load_scene("femxdem-tiny");
  for (const auto& a : sets) apply_override(s.json, a);
  return parse_macro_scene(s);
}

}  // namespace

TEST_CASE("the memory estimate grows with the Gauss points and their discs", "[memory]") {
  auto bytes = [](const std::vector<std::string>& sets) {
    return static_cast<double>(macro_memory_estimate(tiny_with(sets)));
  };
  // Linear in the mesh: 4 × the elements, 4 × the growth.
  const double m1 = bytes({}), m2 = bytes({"macro.nx=4", "macro.ny=8"}),
               m3 = bytes({"macro.nx=8", "macro.ny=16"});
  CHECK(m2 > m1);
  CHECK(m3 - m2 == Approx(4 * (m2 - m1)).epsilon(1e-9));
  // Linear in the discs of each VE.
  const double d1 = bytes({"ve.discs=120"}), d2 = bytes({"ve.discs=180"});
  CHECK(d1 > m1);
  CHECK(d2 - d1 == Approx(d1 - m1).epsilon(1e-9));
  // The case, 1000 × 1000 elements of 60-disc VEs: beyond any machine here.
  CHECK(bytes({"macro.nx=1000", "macro.ny=1000"}) > 1e11);
  // A closed-form material needs no VE memory.
  CHECK(static_cast<double>(
            macro_memory_estimate(parse_macro_scene(load_scene("elastic-biaxial")))) < m1);
}

TEST_CASE("a need beyond the limit is refused naming it, the limit and its source", "[memory]") {
  const MemoryLimit limit = memory_limit();
  REQUIRE(limit.bytes > 0);
  REQUIRE_FALSE(limit.source.empty());  // RAM + swap at least
  CHECK_NOTHROW(check_memory(1000, "a small run", "never mind"));
  if (limit.bytes < UINT64_MAX / 2) {
    CHECK_THROWS_WITH(check_memory(2 * limit.bytes, "this mesh", "use a smaller one"),
                      Contains("this mesh needs about") && Contains(limit.source) &&
                          Contains("use a smaller one"));
  }
  CHECK_THROWS_WITH(check_macro_memory(tiny_with({"macro.nx=1000", "macro.ny=1000"})),
                    Contains("macro.nx × macro.ny = 1000 × 1000") && Contains("GB of memory"));
}
