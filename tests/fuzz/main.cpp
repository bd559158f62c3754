// femxdem_fuzz --bin FEMXDEM [--cases N] [--seed S] [--jobs J]: the CLI
// fuzzer (fuzz.hpp). The cases depend on the seed alone, not on timing or
// on the jobs, so a failure is reproduced by its seed and case number.
#include <sys/wait.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "femxdem/scene/registry.hpp"
#include "fuzz.hpp"

namespace fs = std::filesystem;
using namespace femxdem;
using namespace femxdem::fuzz;

namespace {

void write_file(const fs::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + p.string());
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Runs femxdem once for the bases of the mutations; its exit code.
int run(const std::string& bin, const std::string& args) {
  const int status = std::system(("'" + bin + "' " + args + " >/dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string kind_of(const nlohmann::json& s) {
  return s.value("kind", std::string("ve-biaxial"));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"femxdem_fuzz: mutated scenes, packings and checkpoints through femxdem"};
  std::string bin, work_arg;
  std::size_t cases = 200;
  std::uint64_t seed = 16;
  int jobs = 2;
  double timeout = 60;
  bool keep = false;
  app.add_option("--bin", bin, "The femxdem binary")->required();
  app.add_option("--cases", cases, "Cases to run (default 200)");
  app.add_option("--seed", seed, "Seed of the mutations (default 16)");
  app.add_option("--jobs", jobs, "Cases run at once (default 2)")->check(CLI::Range(1, 64));
  app.add_option("--timeout", timeout, "Seconds a case may take before it counts as hung");
  app.add_option("--work", work_arg, "Work folder (default: a new one in the temp folder)");
  app.add_flag("--keep", keep, "Keep the work folder");
  CLI11_PARSE(app, argc, argv);
  bin = fs::absolute(bin).string();
  setenv("OMP_NUM_THREADS", "1", 1);  // jobs processes of one thread each

  const auto t0 = std::chrono::steady_clock::now();
  fs::path work = work_arg.empty()
                      ? fs::temp_directory_path() / ("femxdem-fuzz-" + std::to_string(::getpid()))
                      : fs::path(work_arg);
  work = fs::absolute(work);
  fs::remove_all(work);
  for (const char* d : {"scenes", "cases", "out", "base"}) fs::create_directories(work / d);

  // The cheap form of every shipped scene, mutated by the scene cases.
  std::vector<std::pair<std::string, nlohmann::json>> scenes;
  for (const auto& name : embedded_scene_names()) {
    nlohmann::json cheap = cheap_scene(load_scene(name).json);
    write_file(work / "scenes" / (name + ".json"), cheap.dump(2));
    scenes.emplace_back(name, cheap);
  }
  // A packing, and checkpoints after the first of two load steps.
  const fs::path packing = work / "base" / "packing.txt";
  if (run(bin, "prepare '" + (work / "scenes" / "cgm2-ve-small.json").string() + "' --out '" +
                   packing.string() + "'") != 0) {
    std::printf("fuzz: cannot prepare the base packing\n");
    return 1;
  }
  const std::string packing_text = read_file(packing);
  std::vector<std::pair<std::string, std::string>> checkpoints;  // scene name, bytes
  for (const std::string name : {"femxdem-tiny", "elastic-biaxial"}) {
    nlohmann::json s = cheap_scene(load_scene(name).json);
    s["macro"]["axial_strain_target"] = 2 * s["macro"]["load_step"].get<double>();
    const fs::path scene = work / "scenes" / ("ck-" + name + ".json");
    write_file(scene, s.dump(2));
    const fs::path dir = work / "base" / ("ck-" + name);
    if (run(bin, "run '" + scene.string() + "' --out '" + dir.string() +
                     "' --checkpoint-every 1 --stop-after-steps 1") != 137) {
      std::printf("fuzz: cannot write the base checkpoint of %s\n", name.c_str());
      return 1;
    }
    checkpoints.emplace_back(name, read_file(dir / "checkpoint.bin"));
  }

  // The cases, from the seed alone.
  Rng rng(seed);
  std::vector<Case> all;
  for (std::size_t i = 0; i < cases; ++i) {
    Case c;
    c.id = i;
    c.out = work / "out" / std::to_string(i);
    const std::size_t family = pick(rng, 10);
    if (family < 6) {
      const auto& [name, scene] = scenes[pick(rng, scenes.size())];
      const fs::path file = work / "cases" / (std::to_string(i) + ".json");
      write_file(file, mutate_scene(scene, rng, c.mutation));
      c.family = "scene " + name;
      c.args = {"run", file.string(), "--out", c.out.string()};
      c.expects = kind_of(scene) == "ve-biaxial" ? "ve.csv" : "macro.csv";
    } else if (family < 8) {
      const fs::path file = work / "cases" / (std::to_string(i) + ".txt");
      write_file(file, mutate_packing(packing_text, rng, c.mutation));
      c.family = "packing";
      c.args = {"run",   (work / "scenes" / "cgm2-ve-small.json").string(),
                "--set", "ve.packing_file=" + file.string(),
                "--out", c.out.string()};
      c.expects = "ve.csv";
    } else {
      const auto& [name, bytes] = checkpoints[pick(rng, checkpoints.size())];
      // Beside the base checkpoint: a resume copies the earlier files from there.
      const fs::path file = work / "base" / ("ck-" + name) / ("case-" + std::to_string(i) + ".bin");
      write_file(file, mutate_checkpoint(bytes, rng, c.mutation));
      c.family = "checkpoint " + name;
      c.args = {"run",      (work / "scenes" / ("ck-" + name + ".json")).string(),
                "--resume", file.string(),
                "--out",    c.out.string()};
      c.expects = "macro.csv";
    }
    all.push_back(std::move(c));
  }

  const RunSummary s = run_cases(bin, all, jobs, timeout, work);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "fuzz: %zu cases (seed %llu) in %.1f s: %zu exit 0, %zu exit 2, %zu exit 3; %zu broke the "
      "contract\n",
      s.cases, static_cast<unsigned long long>(seed), wall, s.by_code[0], s.by_code[2],
      s.by_code[3], s.failures);
  if (s.failures > 0 || keep)
    std::printf("fuzz: work folder kept: %s (failures/ holds each failing case)\n", work.c_str());
  else
    fs::remove_all(work);
  return s.failures == 0 ? 0 : 1;
}
