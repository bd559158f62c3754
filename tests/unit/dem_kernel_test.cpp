// The batched DEM kernel (dem/forces_batched.cpp, dem/integrate_batched.cpp)
// against the one-pass scalar reference: the same state after the same steps,
// bit for bit, on the four law variants, the three exponents the batched pass
// covers, a VE whose bonds break while it is sheared, a VE in tension (bonds
// pulled apart) and a runaway overlap. An exponent the batched pass does not
// cover runs the reference, so it is identical by construction; it is run too.
#include <catch2/catch.hpp>
#include <string>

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
