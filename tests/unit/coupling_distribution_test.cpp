// The seam MPI ranks go through (coupling/ve_distribution.hpp), without MPI:
// a loopback distribution whose "remote" points (the odd ones) are computed
// by a second material in the same process, as a worker rank would. The
// distributed run must be the one-process run bit for bit — displacements,
// what every step reads of the VEs (stresses, scalars, operator, fabric),
// every committed VE (the material's checkpoint bytes), the paths — with
// trials that restart from the committed VE and with continuing ones; and
// the remote committed VEs stay in the worker until they are read.
#include <catch2/catch.hpp>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "femxdem/coupling/dem_material.hpp"
#include "femxdem/dem/state_io.hpp"
#include "femxdem/io/checkpoint_format.hpp"
#include "femxdem/run/macro_run.hpp"
#include "femxdem/scene/registry.hpp"

using namespace femxdem;

namespace {

bool same_bits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

std::string material_bytes(const DemMaterial& m) {
  CheckpointWriter w;
  m.save(w);
  return w.bytes();
}

std::string ve_bytes(const dem::VeState& v) {
  CheckpointWriter w;
  dem::save_ve_state(w, v);
  return w.bytes();
}

// What the solver and the per-step outputs read of the committed VEs.
void check_step_reads(const DemMaterial& got, const DemMaterial& want) {
  const auto n = static_cast<std::size_t>(want.point_count());
  std::vector<Mat2> sg(n), sw(n);
  got.committed_stress(sg);
  want.committed_stress(sw);
  std::vector<fem::Tangent4> cg(n), cw(n);
  got.elastic_operator(cg);
  want.elastic_operator(cw);
  for (std::size_t p = 0; p < n; ++p) {
    CHECK(std::memcmp(sg[p].data(), sw[p].data(), sizeof(double) * 4) == 0);
    CHECK(std::memcmp(cg[p].data(), cw[p].data(), sizeof(double) * 16) == 0);
    std::vector<double> ag(want.scalar_names().size()), aw(ag.size());
    got.committed_scalars(static_cast<int>(p), ag);
    want.committed_scalars(static_cast<int>(p), aw);
    CHECK(std::memcmp(ag.data(), aw.data(), sizeof(double) * ag.size()) == 0);
    CHECK(got.committed_normals(static_cast<int>(p)) ==
          want.committed_normals(static_cast<int>(p)));
  }
}

// The odd points live in `worker`, a material of the same scene.
class Loopback final : public VeDistribution {
 public:
  explicit Loopback(DemMaterial& worker) : worker_(worker) {
    std::vector<std::uint8_t> mine(static_cast<std::size_t>(worker.point_count()));
    for (std::size_t p = 0; p < mine.size(); ++p) mine[p] = p % 2;
    worker_.set_local_points(mine);
  }
  bool local(int point) const override { return point % 2 == 0; }
  void start(std::span<const fem::TrialRequest> requests, bool advance) override {
    for (const auto& q : requests) REQUIRE_FALSE(local(q.point));
    answers_.assign(requests.size(), RemoteAnswer{});
    std::vector<Mat2> sigma(requests.size());
    std::vector<DemMaterialStats> stats(requests.size());
    std::vector<std::exception_ptr> errors(requests.size());
    worker_.run_local(requests, advance, sigma, stats, errors);
    for (std::size_t i = 0; i < requests.size(); ++i)
      answers_[i] =
          RemoteAnswer{sigma[i], stats[i].dem_steps, stats[i].capped_calls != 0, errors[i]};
    ++batches;
  }
  void finish(std::span<RemoteAnswer> answers) override {
    REQUIRE(answers.size() == answers_.size());
    std::copy(answers_.begin(), answers_.end(), answers.begin());
  }
  void begin_attempt() override { worker_.begin_attempt(); }
  void mark_iterate() override { worker_.mark_iterate(); }
  void return_to_mark() override { worker_.return_to_mark(); }
  void commit(std::span<const Mat2> dF, std::span<VeSummary> summaries,
              std::span<VePath> paths) override {
    std::vector<VePath> mine = worker_.commit_local(dF);
    for (std::size_t p = 1; p < summaries.size(); p += 2) {
      summaries[p] = worker_.summary(static_cast<int>(p));
      if (!paths.empty()) paths[p] = std::move(mine[p]);
    }
  }
  void fetch(std::span<const int> points, std::span<dem::VeState> committed) override {
    for (const int p : points) {
      REQUIRE_FALSE(local(p));
      committed[static_cast<std::size_t>(p)] = worker_.committed(p);
      ++fetched;
    }
  }
  void push(std::span<const dem::VeState> committed) override {
    for (std::size_t p = 1; p < committed.size(); p += 2)
      worker_.set_committed(static_cast<int>(p), committed[p]);
  }
  void set_continue_trials(bool on) override { worker_.set_continue_trials(on); }
  bool rebalance(std::span<const std::int64_t> dem_steps, std::span<dem::VeState>,
                 std::span<std::uint8_t>) override {
    for (const std::int64_t s : dem_steps) CHECK(s >= 0);
    return false;
  }
  int batches = 0, fetched = 0;

 private:
  DemMaterial& worker_;
  std::vector<RemoteAnswer> answers_;
};

void check_distributed_run(const std::string& trial_start) {
  LoadedScene loaded = load_scene("femxdem-tiny");
  loaded.json["material"]["trial_start"] = trial_start;
  MacroRun serial(loaded);
  serial.dem_material()->committed_paths().record(true);
  MacroRunStart start;
  start.prepared = &serial.dem_material()->prepared();
  MacroRun spread(loaded, start), worker(loaded, start);
  Loopback loopback(*worker.dem_material());
  spread.dem_material()->set_distribution(&loopback);
  spread.dem_material()->committed_paths().record(true);
  for (int k = 0; k < 2; ++k) {
    serial.advance();
    spread.advance();
  }
  CHECK(loopback.batches > 0);
  CHECK(same_bits(spread.run().fem.u, serial.run().fem.u));
  // What every step reads, from the worker's summaries: no VE came back.
  check_step_reads(*spread.dem_material(), *serial.dem_material());
  CHECK(loopback.fetched == 0);
  // Read, a remote VE comes back (once), bit-exact; a checkpoint brings the rest.
  CHECK(ve_bytes(spread.dem_material()->committed(1)) ==
        ve_bytes(serial.dem_material()->committed(1)));
  CHECK(ve_bytes(spread.dem_material()->committed(1)) ==
        ve_bytes(serial.dem_material()->committed(1)));
  CHECK(loopback.fetched == 1);
  CHECK(material_bytes(*spread.dem_material()) == material_bytes(*serial.dem_material()));
  CHECK(loopback.fetched == spread.dem_material()->point_count() / 2);
  CHECK(spread.dem_material()->committed_paths().take() ==
        serial.dem_material()->committed_paths().take());
  // Unset, the material goes on alone from its copy of every committed VE.
  spread.dem_material()->set_distribution(nullptr);
  serial.advance();
  spread.advance();
  CHECK(material_bytes(*spread.dem_material()) == material_bytes(*serial.dem_material()));
}

}  // namespace

TEST_CASE("VeDistribution: a run with half its points elsewhere is the one-process run",
          "[coupling]") {
  SECTION("trials from the committed VE") {
    check_distributed_run("committed");
  }
  SECTION("continuing trials") {
    check_distributed_run("last_iterate");
  }
}

namespace {

// An attempt that advances to d1, marks, advances to d2 (and runs trials
// there, as a CTO does), returns to the mark and advances to d3 must be the
// attempt that went from d1 straight to d3: the same stresses, the same
// committed VEs, the same paths, bit for bit — here and with half the points
// in a loopback worker.
void check_return_to_mark(bool distributed) {
  LoadedScene loaded = load_scene("femxdem-tiny");
  loaded.json["material"]["trial_start"] = "last_iterate";
  MacroRun straight(loaded);
  MacroRunStart start;
  start.prepared = &straight.dem_material()->prepared();
  MacroRun detour(loaded, start), worker(loaded, start);
  Loopback loopback(*worker.dem_material());
  if (distributed) detour.dem_material()->set_distribution(&loopback);
  DemMaterial& a = *straight.dem_material();
  DemMaterial& b = *detour.dem_material();
  REQUIRE(a.continues_trials());
  a.committed_paths().record(true);
  b.committed_paths().record(true);
  const auto n = static_cast<std::size_t>(a.point_count());
  auto field = [n](double axial, double shear) {
    std::vector<Mat2> dF(n);
    for (std::size_t p = 0; p < n; ++p)
      dF[p] << 0.4 * axial, shear * static_cast<double>(p % 3), 0.0, -axial;
    return dF;
  };
  const std::vector<Mat2> d1 = field(1e-3, 1e-4), d2 = field(4e-3, -6e-4), d3 = field(1.2e-3, 2e-4);
  std::vector<Mat2> sa(n), sb(n), trials(n);
  auto same = [](const std::vector<Mat2>& x, const std::vector<Mat2>& y) {
    return std::memcmp(x.data(), y.data(), sizeof(Mat2) * x.size()) == 0;
  };
  a.begin_attempt();
  b.begin_attempt();
  // A mark before the first advance is the committed state.
  b.mark_iterate();
  b.advance(d2, sb);
  b.return_to_mark();
  a.advance(d1, sa);
  b.advance(d1, sb);
  CHECK(same(sa, sb));
  b.mark_iterate();
  b.advance(d2, sb);
  b.trial(fem::point_requests(d3), trials);
  b.return_to_mark();
  a.advance(d3, sa);
  b.advance(d3, sb);
  CHECK(same(sa, sb));
  a.commit(d3);
  b.commit(d3);
  // Every committed VE (the material's checkpoint bytes also hold its call
  // counters, which the detour raised).
  for (std::size_t p = 0; p < n; ++p) {
    CAPTURE(p);
    CHECK(ve_bytes(a.committed(static_cast<int>(p))) == ve_bytes(b.committed(static_cast<int>(p))));
  }
  CHECK(a.committed_paths().take() == b.committed_paths().take());
  // A mark belongs to its attempt: after the commit, and in the next attempt
  // before a mark, there is none to return to.
  CHECK_THROWS_AS(b.return_to_mark(), std::logic_error);
  b.begin_attempt();
  CHECK_THROWS_AS(b.return_to_mark(), std::logic_error);
  if (distributed) b.set_distribution(nullptr);
}

}  // namespace

TEST_CASE("DemMaterial: return_to_mark takes the iterates since the mark back, bit for bit",
          "[coupling]") {
  SECTION("one process") {
    check_return_to_mark(false);
  }
  SECTION("half the points in a loopback worker") {
    check_return_to_mark(true);
  }
}
