// The determinism fingerprint, as Box2D's cross-platform determinism test: a
// short fixed run (femxdem-tiny's first load step: 32 Gauss points, each a
// 60-disc VE, about 0.5 s in Release) is hashed bit for bit and compared with
// a stored constant. Any change to the numbers a run computes — a reordered
// sum, another compiler flag, a changed default — changes the hash, so it
// cannot slip in unnoticed: whoever changes the numbers on purpose updates
// kExpectedFingerprint in the same commit and says why. docs/checkpoint.md
// ("Determinism fingerprint") says what is hashed.
#include <omp.h>

#include <catch2/catch.hpp>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <type_traits>

#include "femxdem/coupling/dem_material.hpp"
#include "femxdem/dem/state.hpp"
#include "femxdem/fem/biaxial.hpp"
#include "femxdem/io/checkpoint_format.hpp"
#include "femxdem/scene/macro_scene.hpp"
#include "femxdem/scene/registry.hpp"

using namespace femxdem;

namespace {

// femxdem-tiny after its first load step, computed on main at 60458e4 (the
// module restructure of issue 17, which changed no number) and, from the
// same run's checkpoint written by the binary before it, by a reading of
// the file's bytes alone (docs/checkpoint.md).
constexpr std::uint64_t kExpectedFingerprint = 0xc1fed673df6152fdull;

// FNV-1a 64 over the bytes of the state, in the checkpoint's encoding (so
// the same number can be computed from a checkpoint file): every field of
// every Gauss point's committed VeState in field-list order (an array as its
// u64 length and its elements, a matrix as its doubles, a scalar as itself),
// then the Gauss-point stresses σ (u64 count, then each 2×2 matrix) and the
// macro displacement vector u (u64 length, then its doubles).
class Fingerprint {
 public:
  void bytes(const void* p, std::size_t n) { h_ = fnv1a64(p, n, h_); }
  void count(std::size_t n) {
    const auto c = static_cast<std::uint64_t>(n);
    bytes(&c, sizeof c);
  }
  template <class T>
  void leaf(const T& v) {
    if constexpr (dem::is_array_field_v<T>) {
      count(v.size());
      bytes(v.data(), v.size() * sizeof(v[0]));
    } else if constexpr (std::is_same_v<T, Mat2>) {
      bytes(v.data(), sizeof(double) * 4);
    } else {
      static_assert(std::is_arithmetic_v<T>, "a VeState field type the fingerprint cannot hash");
      bytes(&v, sizeof v);
    }
  }
  void ve(const dem::VeState& s) {
    dem::for_each_leaf([this](dem::FieldName, const auto& v) { leaf(v); }, s);
  }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = fnv1a64(nullptr, 0);
};

std::uint64_t tiny_first_step_fingerprint(int threads) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(threads);
  const MacroScene scene = parse_macro_scene(load_scene("femxdem-tiny"));
  std::unique_ptr<fem::Material> material = make_macro_material(scene);
  fem::BiaxialRun run = fem::biaxial_start(scene.config, *material);
  fem::biaxial_advance(run, *material);
  omp_set_num_threads(saved);

  const auto& dem = dynamic_cast<const DemMaterial&>(*material);
  Fingerprint f;
  for (std::size_t p = 0; p < run.fem.sigma.size(); ++p) f.ve(dem.committed(static_cast<int>(p)));
  f.count(run.fem.sigma.size());
  for (const Mat2& s : run.fem.sigma) f.leaf(s);
  f.count(static_cast<std::size_t>(run.fem.u.size()));
  f.bytes(run.fem.u.data(), sizeof(double) * static_cast<std::size_t>(run.fem.u.size()));
  return f.value();
}

std::string hex(std::uint64_t v) {
  char s[24];
  std::snprintf(s, sizeof s, "0x%016llx", static_cast<unsigned long long>(v));
  return s;
}

}  // namespace

TEST_CASE("femxdem-tiny's first load step has the stored fingerprint, on 1 and 2 threads",
          "[fingerprint]") {
  std::uint64_t got[2];
  for (int threads : {1, 2}) {
    CAPTURE(threads);
    got[threads - 1] = tiny_first_step_fingerprint(threads);
    if (got[threads - 1] != kExpectedFingerprint)
      FAIL_CHECK("numeric results changed: if intended, update kExpectedFingerprint to "
                 << hex(got[threads - 1]) << " and say why in the commit (stored "
                 << hex(kExpectedFingerprint) << ")");
  }
  // Results must not depend on the thread count (fem_determinism_test.cpp).
  CHECK(hex(got[0]) == hex(got[1]));
}
