// The parts the DEM material is composed of (coupling/committed_ve_store.hpp,
// elastic_skip.hpp, ve_work_ledger.hpp, ve_placement.hpp), each on its own:
// what a committed VE kept in another process reads as, what the skip lets
// wait, which calls the ledger counts, and which share of a batch goes to
// another process and where its answers land. The whole material is tested
// in coupling_distribution_test.cpp and coupling_elastic_skip_test.cpp.
#include <catch2/catch.hpp>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "femxdem/coupling/committed_ve_store.hpp"
#include "femxdem/coupling/elastic_skip.hpp"
#include "femxdem/coupling/ve_placement.hpp"
#include "femxdem/coupling/ve_work_ledger.hpp"
#include "femxdem/io/checkpoint_format.hpp"

using namespace femxdem;

namespace {

bool same_bits(const Mat2& a, const Mat2& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * 4) == 0;
}

// A distribution that holds every away VE as tagged by its step counter and
// counts its fetches (one per exchange). Its local points are those below
// `split` (all by default); it records the requests sent to it and answers
// each with the point's number in sigma(0, 0) and ten times it in DEM steps,
// capped for point 3 and failed for point 5. A rebalance moves `split`.
class FakeDistribution final : public VeDistribution {
 public:
  int fetches = 0;
  std::vector<int> last;
  int split = 1 << 20;
  int moved_split = -1;  // rebalance: the new split (none if negative)
  std::vector<fem::TrialRequest> sent;
  bool sent_advance = false;
  bool sent_from_committed = false;
  int commits = 0;
  bool local(int point) const override { return point < split; }
  void start(std::span<const fem::TrialRequest> requests, bool advance) override {
    sent.assign(requests.begin(), requests.end());
    sent_advance = advance;
    sent_from_committed = false;
  }
  void start_from_committed(std::span<const fem::TrialRequest> requests) override {
    sent.assign(requests.begin(), requests.end());
    sent_from_committed = true;
  }
  void finish(std::span<RemoteAnswer> answers) override {
    REQUIRE(answers.size() == sent.size());
    for (std::size_t i = 0; i < sent.size(); ++i) {
      const int p = sent[i].point;
      answers[i].sigma = Mat2::Zero();
      answers[i].sigma(0, 0) = p;
      answers[i].dem_steps = 10 * p;
      answers[i].capped = p == 3;
      if (p == 5) answers[i].error = std::make_exception_ptr(std::runtime_error("remote"));
    }
  }
  void begin_attempt() override {}
  void mark_iterate() override {}
  void return_to_mark() override {}
  void commit(std::span<const Mat2>, std::span<VeSummary> summaries, std::span<VePath>) override {
    ++commits;
    for (std::size_t p = 0; p < summaries.size(); ++p)
      if (!local(static_cast<int>(p))) summaries[p].stress(1, 1) = static_cast<double>(p);
  }
  void fetch(std::span<const int> points, std::span<dem::VeState> committed) override {
    ++fetches;
    last.assign(points.begin(), points.end());
    for (const int p : points) committed[static_cast<std::size_t>(p)].step = 100 + p;
  }
  void push(std::span<const dem::VeState>) override {}
  void set_continue_trials(bool) override {}
  bool rebalance(std::span<const std::int64_t>, std::span<dem::VeState>,
                 std::span<std::uint8_t>) override {
    if (moved_split < 0) return false;
    split = moved_split;
    return true;
  }
  std::exception_ptr local_failure(int point, std::exception_ptr) const override {
    return std::make_exception_ptr(std::runtime_error("local " + std::to_string(point)));
  }
};

std::string what(const std::exception_ptr& e) {
  try {
    std::rethrow_exception(e);
  } catch (const std::exception& x) {
    return x.what();
  }
}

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

TEST_CASE("VE placement: without a distribution every point is here and nothing goes out",
          "[coupling]") {
  VePlacement place;
  place.reset(3);
  CHECK(place.distribution() == nullptr);
  for (std::size_t p = 0; p < 3; ++p) CHECK(place.here(p));
  const std::vector<fem::TrialRequest> req = {{2, Mat2::Zero()}, {0, Mat2::Zero()}};
  const VePlacement::RemoteShare share = place.start(req, false, false);
  CHECK(share.requests.empty());
  std::vector<Mat2> sigma(2, Mat2::Identity());
  std::vector<DemMaterialStats> stats(2);
  std::vector<std::exception_ptr> errors(2);
  const auto local_error = std::make_exception_ptr(std::runtime_error("as computed"));
  errors[1] = local_error;
  place.finish(share, req, sigma, stats, errors);
  CHECK(errors[1] == local_error);  // reported as it was thrown
  CHECK(sigma[0] == Mat2::Identity());
}

TEST_CASE(
    "VE placement: a batch's remote share goes out in request order and comes back into its "
    "slots",
    "[coupling]") {
  FakeDistribution d;
  d.split = 2;  // points 0 and 1 here
  VePlacement place;
  place.reset(6);
  place.set_distribution(&d);
  CHECK(place.here(1));
  CHECK_FALSE(place.here(2));

  const std::vector<fem::TrialRequest> req = {{3, Mat2::Zero()},
                                              {0, Mat2::Zero()},
                                              {5, Mat2::Zero()},
                                              {1, Mat2::Zero()},
                                              {3, Mat2::Zero()}};
  const VePlacement::RemoteShare share = place.start(req, true, false);
  CHECK(share.slots == std::vector<std::size_t>{0, 2, 4});
  REQUIRE(d.sent.size() == 3);
  CHECK(d.sent[0].point == 3);
  CHECK(d.sent[1].point == 5);
  CHECK(d.sent[2].point == 3);
  CHECK(d.sent_advance);
  CHECK_FALSE(d.sent_from_committed);

  // The local share as the material computed it: point 1 failed here.
  std::vector<Mat2> sigma(req.size(), Mat2::Identity());
  std::vector<DemMaterialStats> stats(req.size());
  std::vector<std::exception_ptr> errors(req.size());
  errors[3] = std::make_exception_ptr(std::runtime_error("as computed"));
  place.finish(share, req, sigma, stats, errors);
  CHECK(sigma[0](0, 0) == 3.0);
  CHECK(sigma[4](0, 0) == 3.0);
  CHECK(sigma[1] == Mat2::Identity());  // a local slot is left as computed
  CHECK(stats[0].ve_calls == 1);
  CHECK(stats[0].dem_steps == 30);
  CHECK(stats[0].capped_calls == 1);
  CHECK(stats[2].capped_calls == 0);
  CHECK(stats[1].ve_calls == 0);
  CHECK(what(errors[2]) == "remote");
  CHECK(what(errors[3]) == "local 1");  // as the distribution reports a local failure
  CHECK_FALSE(errors[0]);
  CHECK_FALSE(errors[1]);

  // A re-run from the committed VEs goes its own way.
  place.start(req, false, true);
  CHECK(d.sent_from_committed);
  CHECK(d.sent.size() == 3);
}

TEST_CASE("VE placement: a commit moves the remote VEs away, a rebalance moves what is here",
          "[coupling]") {
  FakeDistribution d;
  d.split = 2;
  VePlacement place;
  place.reset(4);
  place.set_distribution(&d);
  CommittedVeStore store;
  store.assign(std::vector<dem::VeState>(4));
  const std::vector<Mat2> dF(4, Mat2::Zero());
  place.commit(dF, store, {});
  CHECK(d.commits == 1);
  CHECK_FALSE(store.away(1));
  CHECK(store.away(2));
  CHECK(store.stress(3)(1, 1) == 3.0);  // the summary the distribution sent

  const std::vector<std::int64_t> cost(4, 1);
  place.rebalance(store, cost);  // the distribution keeps its partition
  CHECK_FALSE(place.here(2));
  d.moved_split = 3;
  place.rebalance(store, cost);
  CHECK(place.here(2));
  CHECK_FALSE(place.here(3));

  // Unset, every point is here again and nothing goes to the distribution.
  place.set_distribution(nullptr);
  CHECK(place.here(3));
  place.commit(dF, store, {});
  CHECK(d.commits == 1);
}

TEST_CASE("VE placement: a worker computes exactly its flagged points", "[coupling]") {
  VePlacement place;
  place.reset(3);
  CHECK_THROWS_AS(place.set_worker_points({1, 0}), std::invalid_argument);
  place.set_worker_points({0, 1, 0});
  CHECK_FALSE(place.here(0));
  CHECK(place.here(1));
  CHECK(place.distribution() == nullptr);
  // Nothing goes out from a worker: its other points are the Newton's.
  const std::vector<fem::TrialRequest> req = {{0, Mat2::Zero()}};
  CHECK(place.start(req, false, false).requests.empty());
}
