// Fragment identities on a constructed bond graph as its bonds break: the
// identity of a fragment never changes, splits keep the parent's identity on
// the piece holding its smallest disc (analysis/fragments.hpp).
#include <catch2/catch.hpp>

#include "femxdem/analysis/fragments.hpp"
#include "femxdem/error.hpp"

using namespace femxdem;
using namespace femxdem::analysis;

namespace {

// Meso-grain 0: discs 0-1-2-3-4 in a chain plus 1-3 (a loop 1-2-3); meso-grain
// 1: discs 6-7; disc 5 alone. Strong bonds inside grains, a weak bond 4-5.
dem::VeState graph() {
  dem::VeState st;
  st.discs.resize(8);
  st.discs.cluster = {0, 0, 0, 0, 0, -1, 1, 1};
  auto strong = [&](int i, int j) { st.bonds.push(i, j, 2.0, true); };
  strong(0, 1);
  strong(1, 2);
  strong(1, 3);
  strong(2, 3);
  strong(3, 4);
  st.bonds.push(4, 5, 0.5, false);
  strong(6, 7);
  return st;
}

void break_bond(dem::VeState& st, int i, int j) {
  for (std::size_t k = 0; k < st.bonds.size(); ++k)
    if (st.bonds.i[k] == i && st.bonds.j[k] == j) st.bonds.broken[k] = 1;
}

}  // namespace

TEST_CASE("fragment identities stay stable while bonds break", "[analysis][fragments]") {
  dem::VeState st = graph();
  const auto id0 = fragment_identity(st);
  CHECK(id0 == std::vector<std::int32_t>{0, 0, 0, 0, 0, -1, 6, 6});
  FragmentCensus c = census(id0, st.discs.cluster);
  CHECK(c.fragments == 2);
  CHECK(c.released == 0);

  // Breaking 1-2 leaves the loop connected through 1-3-2: nothing splits.
  break_bond(st, 1, 2);
  CHECK(fragment_identity(st) == id0);
  // A weak (inter-granular) bond breaking changes no fragment.
  break_bond(st, 4, 5);
  CHECK(fragment_identity(st) == id0);

  // 1-3 breaks: {0, 1} keeps identity 0, {2, 3, 4} becomes 2.
  break_bond(st, 1, 3);
  const auto id1 = fragment_identity(st);
  CHECK(id1 == std::vector<std::int32_t>{0, 0, 2, 2, 2, -1, 6, 6});
  auto parents = fragment_parents(id0, id1);
  CHECK(parents.at(0) == 0);
  CHECK(parents.at(2) == 0);
  CHECK(parents.at(6) == 6);

  // 0-1 breaks: two released grains 0 and 1; fragment 2 keeps its identity.
  break_bond(st, 0, 1);
  const auto id2 = fragment_identity(st);
  CHECK(id2 == std::vector<std::int32_t>{0, 1, 2, 2, 2, -1, 6, 6});
  c = census(id2, st.discs.cluster);
  CHECK(c.fragments == 4);
  CHECK(c.released == 2);
  CHECK(c.fragments_of_grain.at(0) == 3);
  CHECK(c.fragments_of_grain.at(1) == 1);
  parents = fragment_parents(id1, id2);
  CHECK(parents.at(1) == 0);
  CHECK(parents.at(2) == 2);

  // Every identity seen at a later time was a member of that fragment before.
  for (std::size_t i = 0; i < id2.size(); ++i)
    if (id2[i] >= 0) CHECK(id1[static_cast<std::size_t>(id2[i])] == id1[i]);
}

TEST_CASE("fragment lineage refuses observations out of order", "[analysis][fragments]") {
  // Going backwards in time merges fragments: not the same VE in order.
  const std::vector<std::int32_t> later{0, 1, 2, 2, 2, -1, 6, 6}, earlier{0, 0, 2, 2, 2, -1, 6, 6};
  CHECK_THROWS_AS(fragment_parents(later, earlier), InputError);
}
