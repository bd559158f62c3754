// Checkpoint and restart: the state round-trips bit-exactly, a restored run
// continues bit-identically, and bad files are refused (docs/checkpoint.md).
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>

#include "dem_test_helpers.hpp"
#include "fem_test_helpers.hpp"
#include "femxdem/coupling/dem_material.hpp"
#include "femxdem/dem/state.hpp"
#include "femxdem/dem/state_io.hpp"
#include "femxdem/error.hpp"
#include "femxdem/fem/biaxial.hpp"
#include "femxdem/fem/neo_hookean.hpp"
#include "femxdem/run/checkpoint.hpp"
#include "femxdem/scene/fingerprint.hpp"
#include "femxdem/scene/macro_scene.hpp"
#include "femxdem/scene/registry.hpp"
#include "run/checkpoint_checks.hpp"

using namespace femxdem;
using namespace femxdem::fem;

namespace {

std::string ve_bytes(const dem::VeState& s) {
  CheckpointWriter w;
  dem::save_ve_state(w, s);
  return w.bytes();
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

bool same_bits(const Mat2& a, const Mat2& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * 4) == 0;
}

bool same_bits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

// Every MacroRecord field but the measured wall time, bit for bit.
bool same_record(const MacroRecord& a, const MacroRecord& b) {
  auto eq = [](double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; };
  return a.step == b.step && eq(a.eps11, b.eps11) && eq(a.q_over_sigma3, b.q_over_sigma3) &&
         eq(a.eps_v, b.eps_v) && a.newton_iterations == b.newton_iterations && a.op == b.op &&
         a.converged == b.converged && eq(a.load_step, b.load_step) &&
         eq(a.force_ratio, b.force_ratio) && eq(a.disp_ratio, b.disp_ratio) && a.cuts == b.cuts &&
         eq(a.axial_force, b.axial_force) && eq(a.width_top, b.width_top);
}

struct TinyRun {
  MacroScene scene;
  std::unique_ptr<Material> material;
  BiaxialRun run;
};

TinyRun start_tiny() {
  TinyRun t{parse_macro_scene(load_scene("femxdem-tiny")), nullptr, {}};
  t.material = make_macro_material(t.scene);
  t.run = biaxial_start(t.scene.config, *t.material);
  return t;
}

std::string temp_dir() {
  const auto d =
      std::filesystem::temp_directory_path() / ("femxdem-ckpt-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d.string();
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void spit(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace

TEST_CASE("VeState save/load round-trips every array bit-exactly", "[checkpoint]") {
  TinyRun t = start_tiny();
  biaxial_advance(t.run, *t.material);  // a VE with contacts, forces and history
  const auto& dem = dynamic_cast<const DemMaterial&>(*t.material);
  dem::VeState s = dem.committed(5);
  REQUIRE(s.discs.size() == 60);
  REQUIRE(s.contacts.size() > 0);
  REQUIRE(s.bonds.size() > 0);
  // Values that a text round trip would lose: −0, a NaN payload, a denormal.
  s.discs.vx[0] = -0.0;
  std::uint64_t nan_bits = 0x7ff80000deadbeefull;
  std::memcpy(&s.discs.vy[0], &nan_bits, 8);
  s.discs.omega[1] = std::numeric_limits<double>::denorm_min();

  const std::string bytes = ve_bytes(s);
  CheckpointReader r(bytes.data(), bytes.size(), "test");
  dem::VeState back;
  dem::load_ve_state(r, back);
  CHECK(r.at_end());
  CHECK(ve_bytes(back) == bytes);
  // Every field of the lists (dem/state.hpp), bit for bit.
  CHECK(dem_test::state_differences(s, back) == "");

  // A payload cut anywhere is refused, never read past its end.
  for (std::size_t cut : {std::size_t{0}, std::size_t{3}, bytes.size() / 2, bytes.size() - 1}) {
    CheckpointReader rc(bytes.data(), cut, "test");
    dem::VeState tmp;
    CHECK_THROWS_AS(dem::load_ve_state(rc, tmp), InputError);
  }
}

TEST_CASE("a FEMxDEM run restored from a checkpoint continues bit-identically", "[checkpoint]") {
  TinyRun a = start_tiny();
  biaxial_advance(a.run, *a.material);
  const std::string payload = checkpoint_payload("femxdem-tiny", a.run, *a.material);

  TinyRun b = start_tiny();
  CheckpointFile file;
  file.path = "memory";
  file.payload = payload;
  restore_checkpoint(file, b.run, *b.material);
  // Everything saved comes back: saving again gives the same bytes.
  CHECK(checkpoint_payload("femxdem-tiny", b.run, *b.material) == payload);
  const auto& da = dynamic_cast<const DemMaterial&>(*a.material);
  const auto& db = dynamic_cast<const DemMaterial&>(*b.material);
  CHECK(db.stats().ve_calls == da.stats().ve_calls);
  CHECK(db.stats().dem_steps == da.stats().dem_steps);

  // One more step on both: bit-identical.
  biaxial_advance(a.run, *a.material);
  biaxial_advance(b.run, *b.material);
  REQUIRE(a.run.history.size() == b.run.history.size());
  for (std::size_t k = 0; k < a.run.history.size(); ++k)
    CHECK(same_record(a.run.history[k], b.run.history[k]));
  CHECK(same_bits(a.run.fem.u, b.run.fem.u));
  CHECK(same_bits(a.run.fem.residual, b.run.fem.residual));
  for (std::size_t p = 0; p < a.run.fem.sigma.size(); ++p) {
    CHECK(same_bits(a.run.fem.sigma[p], b.run.fem.sigma[p]));
    CHECK(ve_bytes(da.committed(static_cast<int>(p))) ==
          ve_bytes(db.committed(static_cast<int>(p))));
  }
}

TEST_CASE("closed-form materials checkpoint their committed state", "[checkpoint]") {
  BiaxialConfig c = fem_test::tight_config(2, 3, 0.02, 0.005);
  c.weak_element = 2;
  NeoHookean a(NeoHookeanParams{100.0, 0.3, 0.7});
  BiaxialRun ra = biaxial_start(c, a);
  biaxial_advance(ra, a);
  biaxial_advance(ra, a);
  const std::string payload = checkpoint_payload("neo", ra, a);
  NeoHookean b(NeoHookeanParams{100.0, 0.3, 0.7});
  BiaxialRun rb = biaxial_start(c, b);
  restore_checkpoint(CheckpointFile{"memory", 0, payload, "neo", 0}, rb, b);
  CHECK(checkpoint_payload("neo", rb, b) == payload);
  while (!biaxial_finished(ra)) biaxial_advance(ra, a);
  while (!biaxial_finished(rb)) biaxial_advance(rb, b);
  REQUIRE(ra.history.size() == rb.history.size());
  for (std::size_t k = 0; k < ra.history.size(); ++k)
    CHECK(same_record(ra.history[k], rb.history[k]));
  CHECK(same_bits(ra.fem.u, rb.fem.u));
}

TEST_CASE("bad checkpoint files are refused with the file and the reason", "[checkpoint]") {
  const LoadedScene loaded = load_scene("elastic-biaxial");
  const MacroScene scene = parse_macro_scene(loaded);
  auto mat = make_macro_material(scene);
  BiaxialRun run = biaxial_start(scene.config, *mat);
  biaxial_advance(run, *mat);
  const std::uint64_t fp = scene_fingerprint(loaded.json);
  const std::string dir = temp_dir();
  const std::string path = dir + "/checkpoint.bin";
  write_checkpoint(path, fp, scene.name, run, *mat);
  const std::string good = slurp(path);
  REQUIRE(good.size() > 36);
  CHECK(std::memcmp(good.data(), "FXDMCKPT", 8) == 0);

  const CheckpointFile ok = read_checkpoint(path, fp, scene.name);
  CHECK(ok.scene_name == "elastic-biaxial");
  CHECK(ok.step == 1);

  auto refused = [&](const std::string& bytes, const std::string& reason, std::uint64_t want_fp) {
    const std::string bad = dir + "/bad.bin";
    spit(bad, bytes);
    try {
      read_checkpoint(bad, want_fp, "this-scene");
      FAIL("accepted: " << reason);
    } catch (const InputError& e) {
      const std::string msg = e.what();
      INFO(msg);
      CHECK(msg.find(bad) != std::string::npos);
      CHECK(msg.find(reason) != std::string::npos);
    }
  };
  std::string flipped = good;
  flipped[flipped.size() / 2] ^= 0x01;
  refused(flipped, "checksum mismatch", fp);
  refused(good.substr(0, good.size() - 1), "truncated", fp);
  refused(good.substr(0, good.size() / 2), "truncated", fp);
  refused(good.substr(0, 10), "truncated", fp);
  refused(good + "x", "trailing bytes", fp);
  std::string version = good;
  version[8] = static_cast<char>(kCheckpointVersion + 1);
  refused(version, "format version " + std::to_string(kCheckpointVersion + 1), fp);
  refused("hello, world: not a checkpoint at all", "bad magic", fp);
  refused(good, "written for another scene ('elastic-biaxial'", fp ^ 1);
  CHECK_THROWS_WITH(read_checkpoint(dir + "/none.bin", fp, "x"), Catch::Contains("cannot open"));

  // A checkpoint restored into another material is refused.
  TinyRun tiny = start_tiny();
  CHECK_THROWS_WITH(restore_checkpoint(ok, tiny.run, *tiny.material), Catch::Contains("material"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("a folder, and a payload size that would wrap, are refused with the reason",
          "[checkpoint]") {
  const std::string dir = temp_dir();
  CHECK_THROWS_WITH(read_checkpoint(dir, 0, "x"), Catch::Contains("is a folder"));
  // A header whose payload size is 2^64 − 16: 28 + P + 8 wraps to 20.
  const LoadedScene loaded = load_scene("elastic-biaxial");
  const MacroScene scene = parse_macro_scene(loaded);
  auto mat = make_macro_material(scene);
  BiaxialRun run = biaxial_start(scene.config, *mat);
  const std::string path = dir + "/checkpoint.bin";
  write_checkpoint(path, scene_fingerprint(loaded.json), scene.name, run, *mat);
  std::string bytes = slurp(path);
  const std::uint64_t forged = ~std::uint64_t{0} - 15;
  std::memcpy(&bytes[20], &forged, 8);
  spit(path, bytes);
  CHECK_THROWS_WITH(read_checkpoint(path, scene_fingerprint(loaded.json), scene.name),
                    Catch::Contains("truncated") &&
                        Catch::Contains("a payload of " + std::to_string(forged) + " bytes"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("a checkpoint with a valid checksum but impossible values is refused", "[checkpoint]") {
  // Written through write_checkpoint, so size and checksum are right: only
  // the checks of what it holds can refuse it.
  const LoadedScene loaded = load_scene("elastic-biaxial");
  const MacroScene scene = parse_macro_scene(loaded);
  const std::uint64_t fp = scene_fingerprint(loaded.json);
  const std::string dir = temp_dir();
  const std::string path = dir + "/checkpoint.bin";
  auto refused = [&](const std::function<void(BiaxialRun&)>& forge, const std::string& reason) {
    auto mat = make_macro_material(scene);
    BiaxialRun run = biaxial_start(scene.config, *mat);
    biaxial_advance(run, *mat);
    run.output.mesh_series = {{0.0, "vtk/mesh_000000.vtu"}, {0.001, "vtk/mesh_000001.vtu"}};
    run.output.gauss_series = {{0.0, "vtk/gauss_000000.vtu"}, {0.001, "vtk/gauss_000001.vtu"}};
    forge(run);
    write_checkpoint(path, fp, scene.name, run, *mat);
    const CheckpointFile ck = read_checkpoint(path, fp, scene.name);
    auto fresh = make_macro_material(scene);
    BiaxialRun again = biaxial_start(scene.config, *fresh);
    CHECK_THROWS_WITH(restore_checkpoint(ck, again, *fresh), Catch::Contains(reason));
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  refused([&](BiaxialRun& r) { r.fem.x[3].x() = nan; }, "node coordinate is not finite");
  refused([&](BiaxialRun& r) { r.fem.sigma[0](1, 1) = nan; }, "Gauss-point value");
  refused([&](BiaxialRun& r) { r.history.back().op = "cto\n0,1,2"; }, "history row 1");
  refused([&](BiaxialRun& r) { r.history.pop_back(); }, "history rows do not match");
  refused([&](BiaxialRun& r) { r.fem.step = 99; }, "step counters");
  refused([&](BiaxialRun& r) { r.output.mesh_series[1].second = "../../../etc/passwd"; },
          "output series entry 1");
  refused([&](BiaxialRun& r) { r.output.gauss_series[1].second = "vtk/gauss_000007.vtu"; },
          "output series entry 1");
  refused([&](BiaxialRun& r) { r.output.gauss_rows = "1,2,3\n<script>\n"; }, "gauss.csv rows");
  std::filesystem::remove_all(dir);
}

TEST_CASE("a restored VE whose indices or values the DEM would trip on is refused",
          "[checkpoint]") {
  TinyRun t = start_tiny();
  biaxial_advance(t.run, *t.material);
  const dem::VeState good = dynamic_cast<const DemMaterial&>(*t.material).committed(5);
  const std::string bytes = "x";
  const CheckpointReader r(bytes.data(), bytes.size(), "forged.bin");
  CHECK_NOTHROW(check_ve_state(good, r));
  REQUIRE(good.bonds.size() > 1);
  REQUIRE(good.contacts.size() > 1);
  const auto n = static_cast<std::int32_t>(good.discs.size());
  auto refused = [&](const std::function<void(dem::VeState&)>& forge, const std::string& reason) {
    dem::VeState s = good;
    forge(s);
    CHECK_THROWS_WITH(check_ve_state(s, r),
                      Catch::Contains("forged.bin: corrupt VE state") && Catch::Contains(reason));
  };
  refused([&](dem::VeState& s) { s.bonds.j[0] = n; }, "bond disc indices");
  refused(
      [&](dem::VeState& s) {  // a pair listed twice: the merge with the bonds assumes order
        s.contacts.i[1] = s.contacts.i[0];
        s.contacts.j[1] = s.contacts.j[0];
      },
      "contact disc");
  refused([&](dem::VeState& s) { s.contacts.bond[0] = static_cast<std::int32_t>(s.bonds.size()); },
          "bond index does not match");
  refused([&](dem::VeState& s) { s.discs.r[4] = -1; }, "disc 4: radius");
  refused([&](dem::VeState& s) { s.discs.sx[2] = std::numeric_limits<double>::infinity(); },
          "not finite");
  refused([&](dem::VeState& s) { s.discs.cluster[1] = n; }, "meso-grain id");
  refused([&](dem::VeState& s) { s.neighbor_ref.sx.pop_back(); }, "neighbour-list reference");
  refused([&](dem::VeState& s) { s.h(1, 1) = 0; }, "cell");
  refused([&](dem::VeState& s) { s.contacts.shx[0] = 1000; }, "periodic image");
}

namespace {
class Opaque final : public Material {
 public:
  std::string name() const override { return "opaque"; }
  void allocate(const std::vector<PointInfo>&) override {}
  void trial(std::span<const TrialRequest>, std::span<Mat2>) override {}
  void commit(std::span<const Mat2>) override {}
  void committed_stress(std::span<Mat2>) const override {}
};
}  // namespace

TEST_CASE("a material without checkpoint support says so", "[checkpoint]") {
  Opaque m;
  CheckpointWriter w;
  CHECK_THROWS_WITH(m.save(w), "material opaque cannot be checkpointed");
}
