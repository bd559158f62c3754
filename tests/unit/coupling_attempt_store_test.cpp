// What a Newton attempt leaves at each Gauss point (coupling/ve_attempt_store.hpp):
// which kept end a commit takes, and what each of the attempt's commands
// keeps or drops. The VEs are tagged by their step counter so that the test
// can tell which one came back.
#include <catch2/catch.hpp>
#include <stdexcept>
#include <vector>

#include "femxdem/coupling/ve_attempt_store.hpp"

using namespace femxdem;

namespace {

Mat2 dF_of(double v) {
  Mat2 m = Mat2::Zero();
  m(1, 1) = v;
  return m;
}

// A batch of one request per point p (point p, ΔF dF_of(v)), each end tagged `tag`.
std::vector<fem::TrialRequest> requests(std::size_t points, double v) {
  std::vector<fem::TrialRequest> r;
  for (std::size_t p = 0; p < points; ++p) r.push_back({static_cast<int>(p), dF_of(v)});
  return r;
}
std::vector<VeTrial> ends(std::size_t points, double v, std::int64_t tag) {
  std::vector<VeTrial> e(points);
  for (auto& t : e) {
    t.dF = dF_of(v);
    t.state.step = tag;
  }
  return e;
}

}  // namespace

TEST_CASE("attempt store: a commit takes the iterate of its ΔF before a trial of the same",
          "[coupling]") {
  VeAttemptStore s;
  s.reset(2);
  CHECK_FALSE(s.has_iterate());
  CHECK(s.match(0, dF_of(-1e-3)) == nullptr);  // nothing ran it

  auto it = ends(2, -1e-3, 10);
  s.keep(requests(2, -1e-3), it, true);  // the attempt's iterate
  REQUIRE(s.has_iterate());
  auto tr = ends(2, -1e-3, 20);
  s.keep(requests(2, -1e-3), tr, false);  // a trial batch of the same ΔF
  REQUIRE(s.match(1, dF_of(-1e-3)) != nullptr);
  CHECK(s.match(1, dF_of(-1e-3))->state.step == 10);
  CHECK(s.match(1, dF_of(-2e-3)) == nullptr);  // another ΔF: no bits match

  // Of two trials of one point the first with the ΔF's bits is taken.
  VeAttemptStore t;
  t.reset(1);
  std::vector<fem::TrialRequest> two = {{0, dF_of(-1e-3)}, {0, dF_of(-1e-3)}};
  std::vector<VeTrial> both = {ends(1, -1e-3, 1)[0], ends(1, -1e-3, 2)[0]};
  t.keep(two, both, false);
  REQUIRE(t.match(0, dF_of(-1e-3)) != nullptr);
  CHECK(t.match(0, dF_of(-1e-3))->state.step == 1);
}

TEST_CASE("attempt store: each batch replaces the trials before it", "[coupling]") {
  VeAttemptStore s;
  s.reset(1);
  auto a = ends(1, -1e-3, 1);
  s.keep(requests(1, -1e-3), a, false);
  auto b = ends(1, -2e-3, 2);
  s.keep(requests(1, -2e-3), b, false);
  CHECK(s.match(0, dF_of(-1e-3)) == nullptr);
  REQUIRE(s.match(0, dF_of(-2e-3)) != nullptr);
  // An iterate batch drops them too.
  auto c = ends(1, -3e-3, 3);
  s.keep(requests(1, -3e-3), c, true);
  CHECK(s.match(0, dF_of(-2e-3)) == nullptr);
}

TEST_CASE("attempt store: return_to_mark brings back the marked iterate, drops the trials since",
          "[coupling]") {
  VeAttemptStore s;
  s.reset(1);
  CHECK_THROWS_AS(s.return_to_mark(), std::logic_error);  // no mark in this attempt
  auto first = ends(1, -1e-3, 1);
  s.keep(requests(1, -1e-3), first, true);
  s.mark();
  auto later = ends(1, -2e-3, 2);
  s.keep(requests(1, -2e-3), later, true);
  auto trial = ends(1, -2e-3, 3);
  s.keep(requests(1, -2e-3), trial, false);
  s.return_to_mark();
  REQUIRE(s.has_iterate());
  CHECK(s.iterate(0).state.step == 1);
  CHECK(s.match(0, dF_of(-2e-3)) == nullptr);  // neither the later iterate nor its trial

  // A mark taken before the attempt's first advance is "the committed VEs": no iterate.
  s.begin_attempt();
  CHECK_FALSE(s.has_iterate());
  CHECK_THROWS_AS(s.return_to_mark(), std::logic_error);  // the mark went with the attempt
  s.mark();
  auto again = ends(1, -1e-3, 4);
  s.keep(requests(1, -1e-3), again, true);
  s.return_to_mark();
  CHECK_FALSE(s.has_iterate());
}

TEST_CASE("attempt store: a new attempt keeps the trials, forget drops everything", "[coupling]") {
  VeAttemptStore s;
  s.reset(1);
  auto tr = ends(1, -1e-3, 1);
  s.keep(requests(1, -1e-3), tr, false);
  s.begin_attempt();
  CHECK(s.match(0, dF_of(-1e-3)) != nullptr);
  auto it = ends(1, -2e-3, 2);
  s.keep(requests(1, -2e-3), it, true);
  s.mark();
  s.forget();
  CHECK_FALSE(s.has_iterate());
  CHECK(s.match(0, dF_of(-2e-3)) == nullptr);
  CHECK_THROWS_AS(s.return_to_mark(), std::logic_error);
}
