// femxdem-tradeoff [--full] [--out DIR] [--resume]: the
// speed-accuracy study (femxdem/tradeoff.hpp) written as DIR/tradeoff.csv,
// DIR/tradeoff.md and the Pareto plot DIR/tradeoff.png, drawn headless by the
// explorer's renderer. Each finished point is kept in DIR/points/ at once
// (atomically), so that `--resume` continues a stopped study: a point whose
// file holds the same fingerprint (its scene) is not run again.
// A program of its own, not a `femxdem` subcommand: a study of the model's
// knobs, not part of the model (it sets OpenMP thread counts per study point,
// which the engine and the runner must not).
// Exit codes as femxdem's (docs/reliability.md): 0, 2 bad input, 3 failed.
#include <omp.h>

#include <CLI/CLI.hpp>
#include <cctype>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "femxdem/error.hpp"
#include "femxdem/exit_code.hpp"
#include "femxdem/io/atomic_file.hpp"
#include "femxdem/run/checkpoint.hpp"
#include "femxdem/tradeoff.hpp"
#ifdef FEMXDEM_HAVE_OFFSCREEN
#include "femxdem/offscreen/offscreen.hpp"
#endif

namespace femxdem::tradeoff_cli {
namespace {

namespace fs = std::filesystem;

// DIR/points/<label>-<FNV-1a of the fingerprint>.json: named by what the
// point is, so that a study whose point list changed still finds its own.
fs::path point_file(const fs::path& out, const tradeoff::Study& study, const tradeoff::Point& p) {
  const std::string fingerprint = tradeoff::point_fingerprint(study, p);
  const std::uint64_t h = fnv1a64(fingerprint.data(), fingerprint.size());
  std::string name = (p.level == tradeoff::Level::ve ? "ve-" : "macro-") + p.label;
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '.' && ch != '-') ch = '_';
  char hex[20];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return out / "points" / (name + "-" + hex + ".json");
}

std::vector<std::optional<tradeoff::Metrics>> earlier_results(const fs::path& out,
                                                              const tradeoff::Study& study) {
  std::vector<std::optional<tradeoff::Metrics>> done(study.points.size());
  for (std::size_t i = 0; i < study.points.size(); ++i) {
    const fs::path f = point_file(out, study, study.points[i]);
    if (!fs::exists(f)) continue;
    std::ifstream in(f);
    nlohmann::json j;
    try {
      in >> j;
    } catch (const nlohmann::json::exception& e) {
      throw InputError(f.string() + ": not JSON (" + e.what() +
                       "); delete it to run the point again");
    }
    done[i] = tradeoff::point_result_from_json(study, study.points[i], j, f.string());
  }
  return done;
}

struct Options {
  std::string out = "out/tradeoff";
  bool full = false;    // the whole study (about an hour) instead of the quick subset
  bool smoke = false;   // testing (hidden): two cheap points in seconds
  int jobs = 0;         // study points run at once (0 = OpenMP's thread count)
  bool resume = false;  // reuse the points DIR/points/ holds from an earlier invocation
};

int run(const Options& o) {
  using tradeoff::Subset;
  const Subset subset = o.smoke ? Subset::smoke : o.full ? Subset::full : Subset::quick;
  const tradeoff::Study study = tradeoff::make_study(subset);
  const int jobs = o.jobs > 0 ? o.jobs : omp_get_max_threads();
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec) throw InputError("--out " + o.out + ": cannot create the folder: " + ec.message());
  const fs::path out(o.out);
  std::vector<std::optional<tradeoff::Metrics>> done;
  if (o.resume) {
    done = earlier_results(out, study);
  } else {
    fs::remove_all(out / "points", ec);  // a fresh study: no earlier point may leak in
    if (ec) throw InputError(o.out + "/points: cannot remove: " + ec.message());
  }
  fs::create_directories(out / "points", ec);
  if (ec) throw InputError(o.out + "/points: cannot create: " + ec.message());
  std::size_t reused = 0;
  for (const auto& d : done) reused += d.has_value() ? 1 : 0;
  std::fprintf(stderr, "femxdem-tradeoff: %zu points (%s), %d at a time", study.points.size(),
               subset == Subset::full    ? "full"
               : subset == Subset::quick ? "quick"
                                         : "smoke",
               jobs);
  if (o.resume) std::fprintf(stderr, "; %zu done by an earlier invocation", reused);
  std::fprintf(stderr, "\n");

  const auto t0 = std::chrono::steady_clock::now();
  const auto results = tradeoff::run_study(
      study, jobs,
      [&](std::size_t index, std::size_t n, std::size_t total, const tradeoff::Point& p,
          const tradeoff::Metrics& m) {
        AtomicFile f(point_file(out, study, study.points[index]).string());
        f.stream() << tradeoff::point_result_json(study, study.points[index], m).dump(1) << '\n';
        f.commit();
        std::fprintf(stderr, "femxdem-tradeoff: [%zu/%zu] %s %s = %s: %.1f s%s\n", n, total,
                     p.level == tradeoff::Level::ve ? "ve" : "macro", p.knob.c_str(),
                     p.value.c_str(), m.wall_s, m.failed ? " (failed)" : "");
      },
      done);
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  tradeoff::Reference ve_ref, macro_ref;
  const auto rows = tradeoff::evaluate(study, results, ve_ref, macro_ref);
  std::string command = "femxdem-tradeoff";
  if (o.full) command += " --full";
  if (o.smoke) command += " --smoke";
  {
    AtomicFile f((out / "tradeoff.csv").string());
    f.stream() << tradeoff::csv_table(rows);
    f.commit();
  }
  {
    AtomicFile f((out / "tradeoff.md").string());
    f.stream() << tradeoff::markdown_report(study, rows, ve_ref, macro_ref, command, total, jobs)
               << "\n![Pareto plot](tradeoff.png)\n";
    f.commit();
  }
  const std::string png = (out / "tradeoff.png").string();
#ifdef FEMXDEM_HAVE_OFFSCREEN
  std::string err;
  try {
    const render::Image img = offscreen::render_view(tradeoff::pareto_plot(rows), 1100, 750);
    if (!render::write_png(img, png, &err)) throw std::runtime_error(err);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "femxdem-tradeoff: warning: no Pareto plot (%s): %s\n", png.c_str(),
                 e.what());
  }
#else
  std::fprintf(stderr, "femxdem-tradeoff: warning: built without the renderer: no %s\n",
               png.c_str());
#endif
  std::printf("femxdem-tradeoff: %zu points in %.0f s\n", rows.size(), total);
  std::printf("output: %s, %s, %s\n", (out / "tradeoff.csv").string().c_str(),
              (out / "tradeoff.md").string().c_str(), png.c_str());
  return 0;
}

}  // namespace
}  // namespace femxdem::tradeoff_cli

int main(int argc, char** argv) {
  using namespace femxdem;
  tradeoff_cli::Options o;
  CLI::App app{
      "femxdem-tradeoff: speed against accuracy of every knob (docs/speed-accuracy.md): "
      "DIR/tradeoff.csv, .md and a Pareto plot .png"};
  app.add_option("--out", o.out, "Output folder (default out/tradeoff)");
  app.add_flag("--full", o.full, "The whole study (about an hour on 2 cores)");
  app.add_option("--jobs", o.jobs, "Study points run at once (default: threads)")
      ->check(CLI::Range(1, 1024));
  app.add_flag("--resume", o.resume,
               "Keep the points DIR/points/ holds from a stopped run of the same study");
  app.add_flag("--smoke", o.smoke, "")->group("");  // testing: 2 cheap points
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return run_with_exit_codes("femxdem-tradeoff", [&] { return tradeoff_cli::run(o); });
}
