// Bit-identical results for any number of OpenMP threads: material batches
// write to their own slots, element kernels to per-element buffers, and all
// sums run serially in a fixed order.
#include <omp.h>

#include <catch2/catch.hpp>
#include <cstring>

#include "fem_test_helpers.hpp"
#include "femxdem/fem/biaxial.hpp"

using namespace femxdem;
using namespace femxdem::fem;

namespace {

struct Snapshot {
  Eigen::VectorXd u;
  std::vector<Mat2> sigma;
  std::vector<double> q;
};

Snapshot run_with_threads(int threads) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(threads);
  // 8 × 16 = 128 elements: large enough for the parallel element kernels
  // (≥ 64 elements) and the parallel material batches (≥ 64 requests).
  BiaxialConfig c = fem_test::tight_config(8, 16, 0.02, 0.01);
  c.sigma3 = 2.0;
  c.top_platen = TopPlaten::Rough;
  c.weak_element = 60;
  c.tangent.operator_ = TangentStrategy::CtoThenAeo;
  c.newton.tol_force = 1e-9;
  c.newton.tol_disp = 1e-9;
  NeoHookean mat(NeoHookeanParams{100.0, 0.3, 0.7});
  BiaxialRun run = biaxial_start(c, mat);
  while (!biaxial_finished(run)) biaxial_advance(run, mat);
  omp_set_num_threads(saved);
  Snapshot s{run.fem.u, run.fem.sigma, {}};
  for (const MacroRecord& r : run.history) s.q.push_back(r.q_over_sigma3);
  return s;
}

bool same_bits(const double* a, const double* b, std::size_t n) {
  return std::memcmp(a, b, n * sizeof(double)) == 0;
}

}  // namespace

TEST_CASE("biaxial results are bit-identical for 1, 2 and 4 threads", "[fem]") {
  const Snapshot one = run_with_threads(1);
  for (int threads : {2, 4}) {
    CAPTURE(threads);
    const Snapshot many = run_with_threads(threads);
    REQUIRE(many.u.size() == one.u.size());
    CHECK(same_bits(many.u.data(), one.u.data(), one.u.size()));
    CHECK(same_bits(many.sigma.front().data(), one.sigma.front().data(), 4 * one.sigma.size()));
    CHECK(many.q == one.q);
  }
  // The weak element makes the field non-uniform (so the test is not trivial).
  CHECK((one.sigma[4 * 59] - one.sigma[0]).norm() > 1e-3);
}
