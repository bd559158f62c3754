// The batched DEM kernel (dem/forces_batched.cpp, dem/integrate_batched.cpp)
// against the one-pass scalar reference: the same state after the same steps,
// bit for bit, on the four law variants, the three exponents the batched pass
// covers, a VE whose bonds break while it is sheared, a VE in tension (bonds
// pulled apart) and a runaway overlap. An exponent the batched pass does not
// cover runs the reference, so it is identical by construction; it is run too.
#include <algorithm>
#include <catch2/catch.hpp>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>
#include <utility>
#include <vector>

#include "dem/disc_incidence.hpp"
#include "dem_test_helpers.hpp"
#include "femxdem/dem/driver.hpp"
#include "femxdem/dem/kernel.hpp"
#include "femxdem/dem/prepare.hpp"
#include "femxdem/error.hpp"

using namespace femxdem;
using namespace dem_test;

namespace {

// Restores the process-wide kernel whatever a test does.
struct KernelGuard {
  dem::ForceKernel saved = dem::force_kernel();
  ~KernelGuard() { dem::set_force_kernel(saved); }
};

struct Prepared {
  dem::DemSettings dem;
  dem::DriverSettings driver;
  dem::VeState state;
};

const Prepared& prepared_ve() {
  static const Prepared p = [] {
    Prepared out;
    dem::PackingSettings packing;
    packing.discs = 150;
    packing.seed = 11;
    dem::BondSettings bonds;
    bonds.clusters = 5;
    bonds.cluster_size = 10;
    out.state = dem::prepare_ve(packing, bonds, out.dem, out.driver);
    return out;
  }();
  return p;
}

// n steps of a motion with one kernel; the broken-bond count is returned so
// that a test can check its premise (bonds did break).
dem::VeState run_steps(dem::ForceKernel kernel, const dem::VeModel& model, dem::VeState st,
                       const dem::CellMotion& motion, int steps) {
  dem::set_force_kernel(kernel);
  dem::VeWorkspace ws;
  for (int k = 0; k < steps; ++k) dem::ve_step(model, st, ws, motion);
  return st;
}

std::size_t broken_bonds(const dem::VeState& st) {
  std::size_t n = 0;
  for (auto b : st.bonds.broken) n += b;
  return n;
}

dem::CellMotion shear(double rate) {
  dem::CellMotion m;
  m.E(0, 0) = 1.0 + rate;
  m.E(1, 1) = 1.0 - rate;
  m.E(0, 1) = 0.5 * rate;
  m.spin = -0.25 * rate;
  return m;
}

// Every field of two states bit for bit, the stress and affine stiffness too.
void check_same_state(const dem::VeState& a, const dem::VeState& b) {
  const std::string diff = state_differences(a, b);
  INFO("differing fields: " << diff);
  CHECK(diff.empty());
  CHECK(same_bits(a.stress, b.stress));
  CHECK(same_bits(a.affine_stiffness, b.affine_stiffness));
}

}  // namespace

TEST_CASE("batched and scalar DEM kernels give bit-identical states", "[dem][kernel]") {
  KernelGuard guard;
  const Prepared& p = prepared_ve();
  struct Variant {
    bool rolling, bonds;
    double lambda;
  };
  const Variant variant =
      GENERATE(Variant{false, false, 2}, Variant{false, true, 2}, Variant{true, false, 2},
               Variant{true, true, 2}, Variant{true, true, 1}, Variant{true, true, 3},
               Variant{false, true, 1}, Variant{true, true, 2.5});
  dem::DemSettings settings = p.dem;
  settings.rolling = variant.rolling;
  settings.bonds = variant.bonds;
  settings.lambda = variant.lambda;
  const dem::VeModel model = dem::make_ve_model(settings, p.state.discs);
  INFO("rolling " << variant.rolling << ", bonds " << variant.bonds << ", lambda " << variant.lambda
                  << ", batched ISA " << dem::batched_kernel_isa());

  SECTION("sheared until bonds break") {
    // Fast enough that contacts open, slide and (with bonds) break within the
    // run, so every branch of the law is taken by some pair.
    const dem::CellMotion m = shear(2e-5);
    const dem::VeState a = run_steps(dem::ForceKernel::Scalar, model, p.state, m, 1500);
    const dem::VeState b = run_steps(dem::ForceKernel::Batched, model, p.state, m, 1500);
    if (variant.bonds) CHECK(broken_bonds(a) > broken_bonds(p.state));
    const std::string diff = state_differences(a, b);
    INFO("differing fields: " << diff);
    CHECK(diff.empty());
    CHECK(same_bits(a.stress, b.stress));
    CHECK(same_bits(a.affine_stiffness, b.affine_stiffness));
  }
  SECTION("pulled apart: bonds in tension, then broken and open") {
    dem::CellMotion m;
    m.E(0, 0) = 1.0 + 4e-5;
    m.E(1, 1) = 1.0 + 4e-5;
    const dem::VeState a = run_steps(dem::ForceKernel::Scalar, model, p.state, m, 800);
    const dem::VeState b = run_steps(dem::ForceKernel::Batched, model, p.state, m, 800);
    const std::string diff = state_differences(a, b);
    INFO("differing fields: " << diff);
    CHECK(diff.empty());
  }
}

TEST_CASE("a step that skips the stress sums changes nothing but the stress it leaves",
          "[dem][kernel]") {
  // StressSums::Skip (dem/step.hpp): the forces, histories and bonds of every
  // step are those of steps that sum the stress, bit for bit, in both
  // kernels; the stress and affine stiffness are the last summing step's.
  KernelGuard guard;
  const Prepared& p = prepared_ve();
  const dem::VeModel model = dem::make_ve_model(p.dem, p.state.discs);
  const dem::CellMotion m = shear(2e-5);
  const dem::ForceKernel kernel = GENERATE(dem::ForceKernel::Scalar, dem::ForceKernel::Batched);
  INFO("kernel " << dem::force_kernel_name(kernel));
  dem::set_force_kernel(kernel);
  dem::VeState every = p.state, checks = p.state;
  dem::VeWorkspace ws_every, ws_checks;
  for (int k = 0; k < 1500; ++k) {
    dem::ve_step(model, every, ws_every, m);
    const bool sum = (k + 1) % 50 == 0;
    const Mat2 before = checks.stress, before_k = checks.affine_stiffness;
    dem::ve_step(model, checks, ws_checks, m,
                 sum ? dem::StressSums::Compute : dem::StressSums::Skip);
    if (!sum) {  // left as the last summing step left them
      REQUIRE(same_bits(checks.stress, before));
      REQUIRE(same_bits(checks.affine_stiffness, before_k));
    }
  }
  CHECK(broken_bonds(every) > broken_bonds(p.state));  // the law's branches were taken
  // The last step summed: the whole state, stress included, is the same.
  check_same_state(every, checks);
  // And the skipped steps did skip: one more step without the sums leaves
  // the stress of a state that has moved since.
  dem::ve_step(model, checks, ws_checks, m, dem::StressSums::Skip);
  dem::ve_step(model, every, ws_every, m);
  CHECK_FALSE(same_bits(every.stress, checks.stress));
}

TEST_CASE("a driver's VE call is the same with the stress summed on every step", "[dem][kernel]") {
  // The driver sums the stress only where it reads it (dem/driver.cpp): at
  // the end of the ramp, at each equilibrium check and in an averaging
  // window. Its VE call against the same ramp and relaxation stepped here
  // with the stress summed on every step, fixed length and to rest.
  KernelGuard guard;
  const Prepared& p = prepared_ve();
  const dem::VeModel model = dem::make_ve_model(p.dem, p.state.discs);
  dem::DriverSettings s = p.driver;
  s.check_every = 50;
  s.fixed_relax_steps = GENERATE(0, 200);
  s.average_last_steps = s.fixed_relax_steps > 0 ? 30 : 0;
  s.max_relax_steps = 3000;
  INFO("fixed_relax_steps " << s.fixed_relax_steps);
  Mat2 dF = Mat2::Zero();
  dF(0, 0) = 2e-4;
  dF(1, 1) = -2e-4;
  dem::VeState called = p.state;
  dem::VeWorkspace ws;
  const dem::IncrementReport rep = dem::apply_increment(model, called, ws, dF, s);
  // The same call by hand: the ramp (the driver's motion), then blocks of
  // check_every steps until the driver's own count, averaging as it does.
  dem::VeState by_hand = p.state;
  dem::VeWorkspace ws2;
  const Mat2 h_start = by_hand.h;
  const auto n = rep.ramp_steps;
  const Mat2 log_step = (Mat2::Identity() + dF).log() / static_cast<double>(n);
  dem::CellMotion ramp;
  ramp.E = log_step.exp();
  ramp.spin = 0.5 * (log_step(1, 0) - log_step(0, 1));
  for (std::int64_t k = 0; k < n; ++k) dem::ve_step(model, by_hand, ws2, ramp);
  by_hand.h = (Mat2::Identity() + dF) * h_start;
  Mat2 sum = Mat2::Zero();
  int averaged = 0;
  for (std::int64_t k = 0; k < rep.relax_steps; ++k) {
    dem::ve_step(model, by_hand, ws2, dem::CellMotion{});
    if (s.average_last_steps > 0 && k >= rep.relax_steps - s.average_last_steps) {
      sum += by_hand.stress;
      ++averaged;
    }
  }
  if (averaged > 0) by_hand.stress = sum / static_cast<double>(averaged);
  check_same_state(called, by_hand);
}

TEST_CASE("batched and scalar kernels agree with fewer pairs than discs, or none",
          "[dem][kernel]") {
  // The batched kernel gathers each disc's resultant over its own pairs
  // (forces_batched.cpp): a cell dilated until most discs touch nothing has
  // fewer listed pairs than discs, so that many discs have no pair to sum,
  // and one dilated further no pair at all; the pairs that do touch fly
  // apart, so that most terms are the zeros of dead pairs.
  KernelGuard guard;
  const Prepared& p = prepared_ve();
  dem::DemSettings settings = p.dem;
  settings.bonds = false;
  const dem::VeModel model = dem::make_ve_model(settings, p.state.discs);
  const double dilation = GENERATE(1.16, 3.0);
  dem::VeState dilated = p.state;
  dilated.h *= dilation;
  // No bonds (intact ones stay listed however far apart) and a list for the
  // dilated cell made at the first step.
  dilated.bonds = dem::BondArrays{};
  dilated.contacts = dem::ContactArrays{};
  dilated.neighbor_ref.sx.clear();
  const dem::CellMotion m = shear(2e-5);
  const dem::VeState a = run_steps(dem::ForceKernel::Scalar, model, dilated, m, 300);
  const dem::VeState b = run_steps(dem::ForceKernel::Batched, model, dilated, m, 300);
  INFO("dilation " << dilation << ": " << a.contacts.size() << " pairs, " << a.discs.size()
                   << " discs");
  if (dilation > 2.0)
    CHECK(a.contacts.size() == 0);
  else
    CHECK(a.contacts.size() < a.discs.size());
  const std::string diff = state_differences(a, b);
  INFO("differing fields: " << diff);
  CHECK(diff.empty());
  CHECK(same_bits(a.stress, b.stress));
  CHECK(same_bits(a.affine_stiffness, b.affine_stiffness));
}

TEST_CASE("the batched kernel observes forces as the scalar one does", "[dem][kernel]") {
  KernelGuard guard;
  const Prepared& p = prepared_ve();
  const dem::VeModel model = dem::make_ve_model(p.dem, p.state.discs);
  dem::VeState a = run_steps(dem::ForceKernel::Scalar, model, p.state, shear(1e-5), 300);
  dem::VeState b = a;
  dem::set_force_kernel(dem::ForceKernel::Scalar);
  dem::compute_forces(model, a, false);
  dem::set_force_kernel(dem::ForceKernel::Batched);
  dem::compute_forces(model, b, false);
  const std::string diff = state_differences(a, b);
  INFO("differing fields: " << diff);
  CHECK(diff.empty());
  CHECK(same_bits(a.stress, b.stress));
}

TEST_CASE("the batched kernel reports a runaway overlap like the scalar one", "[dem][kernel]") {
  KernelGuard guard;
  const Prepared& p = prepared_ve();
  const dem::VeModel model = dem::make_ve_model(p.dem, p.state.discs);
  // Squeeze the cell by 30 % at once: overlaps far past the limit.
  dem::VeState squeezed = p.state;
  squeezed.h *= 0.7;
  std::string messages[2];
  const dem::ForceKernel kernels[2] = {dem::ForceKernel::Scalar, dem::ForceKernel::Batched};
  for (int k = 0; k < 2; ++k) {
    dem::set_force_kernel(kernels[k]);
    dem::VeState st = squeezed;
    try {
      dem::compute_forces(model, st, false);
    } catch (const SimulationError& e) {
      messages[k] = e.what();
    }
  }
  CHECK(messages[0].find("runaway overlap") != std::string::npos);
  CHECK(messages[0] == messages[1]);
}

TEST_CASE("the batched kernel follows VEs that alternate on one thread", "[dem][kernel]") {
  // The batched scatter keeps each thread's per-disc pair lists between
  // steps and rebuilds them when the neighbour list differs; two VEs with
  // different lists stepped in turn on one thread must each get the states
  // they get alone from the scalar kernel.
  KernelGuard guard;
  const Prepared& p = prepared_ve();
  const dem::VeModel model = dem::make_ve_model(p.dem, p.state.discs);
  const dem::CellMotion m = shear(2e-5);
  // The second VE: the first sheared on until its list was rebuilt.
  const dem::VeState other = run_steps(dem::ForceKernel::Scalar, model, p.state, m, 1500);
  REQUIRE(other.rebuilds > p.state.rebuilds);
  REQUIRE((other.contacts.i != p.state.contacts.i || other.contacts.j != p.state.contacts.j));
  const int steps = 400;
  const dem::VeState alone_a = run_steps(dem::ForceKernel::Scalar, model, p.state, m, steps);
  const dem::VeState alone_b = run_steps(dem::ForceKernel::Scalar, model, other, m, steps);
  dem::set_force_kernel(dem::ForceKernel::Batched);
  dem::VeState a = p.state, b = other;
  dem::VeWorkspace wa, wb;
  for (int k = 0; k < steps; ++k) {
    dem::ve_step(model, a, wa, m);
    dem::ve_step(model, b, wb, m);
  }
  const std::string diff_a = state_differences(alone_a, a);
  const std::string diff_b = state_differences(alone_b, b);
  INFO("differing fields: " << diff_a << "| " << diff_b);
  CHECK(diff_a.empty());
  CHECK(diff_b.empty());
}

namespace {

// The per-disc lists against a brute-force walk of the list, the order in
// which the reference kernel adds forces to a disc: pair k's i side before
// its j side; every disc in one slot; slots by non-decreasing count.
void check_incidence(const dem::DiscIncidence& inc, const std::vector<std::int32_t>& ci,
                     const std::vector<std::int32_t>& cj, std::size_t n) {
  const std::size_t nc = ci.size();
  REQUIRE(inc.disc.size() == n);
  REQUIRE(inc.offset.size() == n + 1);
  std::vector<int> seen(n, 0);
  for (std::size_t m = 0; m < n; ++m) {
    const auto d = static_cast<std::size_t>(inc.disc[m]);
    ++seen[d];
    std::vector<std::int32_t> expected;
    for (std::size_t k = 0; k < nc; ++k) {
      if (static_cast<std::size_t>(ci[k]) == d) expected.push_back(static_cast<std::int32_t>(k));
      if (static_cast<std::size_t>(cj[k]) == d)
        expected.push_back(static_cast<std::int32_t>(nc + k));
    }
    const std::vector<std::int32_t> got(inc.entry.begin() + inc.offset[m],
                                        inc.entry.begin() + inc.offset[m + 1]);
    INFO("disc " << d);
    CHECK(got == expected);
    if (m > 0) CHECK(inc.offset[m] - inc.offset[m - 1] <= inc.offset[m + 1] - inc.offset[m]);
  }
  CHECK(std::all_of(seen.begin(), seen.end(), [](int s) { return s == 1; }));
}

}  // namespace

TEST_CASE("per-disc pair lists hold each disc's pairs in pair order", "[dem][kernel]") {
  const std::vector<std::int32_t> ci = {0, 0, 1, 1, 1, 3, 4, 4, 5, 2};
  const std::vector<std::int32_t> cj = {1, 4, 2, 3, 5, 4, 5, 6, 6, 2};  // last: a disc with itself
  const std::size_t n = 8;                                              // disc 7 has no pair
  dem::DiscIncidence cache;
  check_incidence(dem::update_disc_incidence(cache, ci.data(), cj.data(), ci.size(), n), ci, cj, n);
  // A different list of the same size is noticed and rebuilt from.
  std::vector<std::int32_t> cj2 = cj;
  std::swap(cj2[0], cj2[1]);
  check_incidence(dem::update_disc_incidence(cache, ci.data(), cj2.data(), ci.size(), n), ci, cj2,
                  n);
}
