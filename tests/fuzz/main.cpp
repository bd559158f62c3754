// femxdem_fuzz --bin FEMXDEM [--cases N] [--seed S] [--jobs J]: the CLI
// fuzzer (fuzz.hpp). The cases depend on the seed alone, not on timing or
// on the jobs, so a failure is reproduced by its seed and case number.
#include <sys/stat.h>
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

// A case on a copy of the finished run folder `base`, or on an output path:
//  10, 11: a journal mutated, `femxdem render` of the folder (damage: exit 2);
//  12:     a CSV cell mutated, `femxdem report` (a non-finite number: exit 2);
//  13:     an output path that is a FIFO or a symlink: exit 2, and it stays one.
void run_folder_case(Case& c, std::size_t family, Rng& rng, const fs::path& work,
                     const fs::path& base) {
  const fs::path dir = work / "cases" / (std::to_string(c.id) + "-run");
  if (family <= 12) fs::copy(base, dir, fs::copy_options::recursive);
  if (family <= 11) {
    const char* file = pick(rng, 2) ? "steps.bin" : "ve_paths.bin";
    bool damage = false;
    write_file(dir / file, mutate_journal(read_file(dir / file), rng, c.mutation, damage));
    c.mutation = std::string(file) + ": " + c.mutation;
    c.family = "journal";
    c.args = {"render", dir.string(), "--frame-gauss", "1:1", "--out", c.out.string()};
    c.expects = "";
    if (damage) c.must_exit = 2;
    return;
  }
  if (family == 12) {
    const char* file = pick(rng, 2) ? "macro.csv" : "gauss.csv";
    bool non_finite = false;
    write_file(dir / file, mutate_csv(read_file(dir / file), rng, c.mutation, non_finite));
    c.mutation = std::string(file) + ": " + c.mutation;
    c.family = "csv";
    c.args = {"report", dir.string(), "--out", c.out.string()};
    c.expects = "report.md";
    if (non_finite) c.must_exit = 2;
    return;
  }
  // The output path: the file of `prepare --out`, `--newton-log`, or one a run writes.
  static const char* run_files[] = {"macro.csv",    "gauss.csv",    "checkpoint.bin", "steps.bin",
                                    "ve_paths.bin", "ve_start.bin", "scene.json",     "INCOMPLETE"};
  fs::create_directories(c.out);
  c.out_preexists = true;
  c.must_exit = 2;
  c.family = "output path";
  const std::size_t where = pick(rng, 3);
  const fs::path path = where == 0   ? c.out / "packing.txt"
                        : where == 1 ? c.out / "newton.csv"
                                     : c.out / run_files[pick(rng, std::size(run_files))];
  const fs::path tiny = work / "scenes" / "femxdem-tiny.json";
  if (where == 0)
    c.args = {"prepare", (work / "scenes" / "cgm2-ve-small.json").string(), "--out", path.string()};
  else if (where == 1)
    c.args = {"run",          tiny.string(), "--out", (c.out / "run").string(),
              "--newton-log", path.string()};
  else
    c.args = {"run", tiny.string(), "--out", c.out.string()};
  c.must_stay = path;
  if (pick(rng, 2)) {
    if (::mkfifo(path.c_str(), 0644) != 0)
      throw std::runtime_error("cannot mkfifo " + path.string());
    c.must_stay_type = fs::file_type::fifo;
    c.mutation = path.filename().string() + " is a FIFO";
  } else {
    const fs::path target = work / "cases" / (std::to_string(c.id) + ".target");
    write_file(target, "keep\n");
    fs::create_symlink(target, path);
    c.must_stay_type = fs::file_type::symlink;
    c.mutation = path.filename().string() + " is a symlink";
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"femxdem_fuzz: mutated scenes, packings and checkpoints through femxdem"};
  std::string bin, work_arg, explorer;
  std::size_t cases = 200;
  std::uint64_t seed = 16;
  int jobs = 2;
  double timeout = 60;
  bool keep = false;
  app.add_option("--bin", bin, "The femxdem binary")->required();
  app.add_option("--explorer", explorer,
                 "The femxdem-explorer binary: its option cases join the others");
  app.add_option("--cases", cases, "Cases to run (default 200)");
  app.add_option("--seed", seed, "Seed of the mutations (default 16)");
  app.add_option("--jobs", jobs, "Cases run at once (default 2)")->check(CLI::Range(1, 64));
  app.add_option("--timeout", timeout, "Seconds a case may take before it counts as hung");
  app.add_option("--work", work_arg, "Work folder (default: a new one in the temp folder)");
  app.add_flag("--keep", keep, "Keep the work folder");
  CLI11_PARSE(app, argc, argv);
  bin = fs::absolute(bin).string();
  if (!explorer.empty()) explorer = fs::absolute(explorer).string();
  // No case may open a window: an explorer option wrongly taken must end in
  // "no display", which its cases do not accept.
  unsetenv("DISPLAY");
  unsetenv("WAYLAND_DISPLAY");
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

  // A finished run folder, whose journals and CSV files the run-folder cases mutate.
  const fs::path base_run = work / "base" / "run-tiny";
  if (run(bin, "run '" + (work / "scenes" / "femxdem-tiny.json").string() + "' --out '" +
                   base_run.string() + "'") != 0) {
    std::printf("fuzz: cannot write the base run folder\n");
    return 1;
  }

  // The cases, from the seed alone.
  Rng rng(seed);
  std::vector<Case> all;
  for (std::size_t i = 0; i < cases; ++i) {
    Case c;
    c.id = i;
    c.out = work / "out" / std::to_string(i);
    const std::size_t family = pick(rng, explorer.empty() ? 14 : 15);
    if (family == 14) {
      explorer_option_case(c, rng, explorer, base_run, work);
    } else if (family < 6) {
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
    } else if (family >= 10) {
      run_folder_case(c, family, rng, work, base_run);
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
