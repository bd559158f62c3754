// The parts the DEM material is composed of (coupling/committed_ve_store.hpp,
// elastic_skip.hpp, ve_work_ledger.hpp), each on its own: what a committed
// VE kept in another process reads as, what the skip lets wait, and which
// calls the ledger counts. The whole material is tested in
// coupling_distribution_test.cpp and coupling_elastic_skip_test.cpp.
#include <catch2/catch.hpp>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "femxdem/coupling/committed_ve_store.hpp"
#include "femxdem/coupling/elastic_skip.hpp"
#include "femxdem/coupling/ve_work_ledger.hpp"
#include "femxdem/io/checkpoint_format.hpp"

using namespace femxdem;

namespace {

bool same_bits(const Mat2& a, const Mat2& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * 4) == 0;
}

// A distribution that holds every away VE as tagged by its step counter and
// counts its fetches (one per exchange).
class FakeDistribution final : public VeDistribution {
 public:
  int fetches = 0;
  std::vector<int> last;
  bool local(int) const override { return true; }
  void start(std::span<const fem::TrialRequest>, bool) override {}
  void finish(std::span<RemoteAnswer>) override {}
  void begin_attempt() override {}
  void mark_iterate() override {}
  void return_to_mark() override {}
  void commit(std::span<const Mat2>, std::span<VeSummary>, std::span<VePath>) override {}
  void fetch(std::span<const int> points, std::span<dem::VeState> committed) override {
    ++fetches;
    last.assign(points.begin(), points.end());
    for (const int p : points) committed[static_cast<std::size_t>(p)].step = 100 + p;
  }
  void push(std::span<const dem::VeState>) override {}
  void set_continue_trials(bool) override {}
  bool rebalance(std::span<const std::int64_t>, std::span<dem::VeState>,
                 std::span<std::uint8_t>) override {
    return false;
  }
};

}  // namespace

TEST_CASE("committed VE store: an away VE reads as its summary and is fetched once, in order",
          "[coupling]") {
  CommittedVeStore s;
  std::vector<dem::VeState> states(3);
  for (std::size_t p = 0; p < 3; ++p) states[p].step = static_cast<std::int64_t>(p);
  s.assign(std::move(states));
  CHECK_FALSE(s.away(1));

  // Points 0 and 2 now live elsewhere; the distribution sent their summaries.
  s.summaries()[2].stress(0, 1) = 7.0;
  const std::vector<std::uint8_t> local = {0, 1, 0};
  s.move_away(local);
  CHECK(s.away(0));
  CHECK_FALSE(s.away(1));
  CHECK(s.stress(2)(0, 1) == 7.0);  // from the summary
  CHECK_THROWS_AS(s.require_here(2), std::logic_error);
  CHECK_THROWS_AS(s.get(0, nullptr), std::logic_error);  // nowhere to fetch it from

  FakeDistribution d;
  const std::vector<int> ask = {2, 1, 2, 0};
  s.fetch(ask, &d);
  CHECK(d.fetches == 1);
  CHECK(d.last == std::vector<int>{0, 2});  // the away ones, sorted, each once
  CHECK(s.get(2, &d).step == 102);
  CHECK(s.get(1, &d).step == 1);  // never away
  s.fetch_all(&d);
  CHECK(d.fetches == 1);  // nothing away any more
}

TEST_CASE("elastic skip: nothing pending leaves ΔF as it is, and a wait composes and is saved",
          "[coupling]") {
  ElasticSkip off;
  off.reset(2);
  Mat2 dF = Mat2::Zero();
  dF(0, 0) = -1e-3 / 3.0;
  CHECK(same_bits(off.whole_increment(1, dF), dF));
  CHECK_FALSE(off.answer(1, dF, dem::VeModel{}, dem::VeState{}).has_value());  // off: never answers

  ElasticSkip s;
  ElasticSkipSettings on;
  on.enabled = true;
  s.configure(on);
  s.reset(2);
  Mat2 waiting = Mat2::Zero();
  waiting(1, 1) = 2e-4;
  s.commit_elastic(1, ElasticAnswer{waiting, Mat2::Identity()});
  REQUIRE(s.has_pending(1));
  CHECK_FALSE(s.has_pending(0));
  const Mat2 expect = (Mat2::Identity() + dF) * (Mat2::Identity() + waiting) - Mat2::Identity();
  CHECK(same_bits(s.whole_increment(1, dF), expect));

  CheckpointWriter w;
  s.save(w);
  ElasticSkip back;
  back.configure(on);
  back.reset(2);
  CheckpointReader r(w.bytes().data(), w.bytes().size(), "test");
  back.load(r, 2);
  CHECK(back.has_pending(1));
  CHECK(same_bits(back.pending(1), waiting));
  CHECK(same_bits(back.pending_sigma(1), Mat2::Identity()));
  CheckpointReader wrong(w.bytes().data(), w.bytes().size(), "test");
  CHECK_THROWS(back.load(wrong, 3));  // a record of another number of points
}

TEST_CASE("VE work ledger: a step's per-point costs close at the commit, the totals stay",
          "[coupling]") {
  VeWorkLedger l;
  l.reset(2);
  const std::vector<fem::TrialRequest> req = {
      {1, Mat2::Zero()}, {0, Mat2::Zero()}, {1, Mat2::Zero()}};
  const std::vector<DemMaterialStats> cost = {{1, 10, 0, 0}, {1, 5, 1, 0}, {0, 0, 0, 1}};
  l.count(req, cost);
  CHECK(l.last_step()[0] == 0);  // nothing committed yet
  l.close_step();
  CHECK(l.last_step()[0] == 5);
  CHECK(l.last_step()[1] == 10);
  l.close_step();  // a step with no calls
  CHECK(l.last_step()[1] == 0);
  CHECK(l.total().ve_calls == 2);
  CHECK(l.total().dem_steps == 15);
  CHECK(l.total().capped_calls == 1);
  CHECK(l.total().skipped == 1);
}
