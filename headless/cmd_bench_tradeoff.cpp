// `femxdem bench tradeoff [--full] [--out DIR]`: the speed-accuracy study
// (femxdem/tradeoff.hpp) written as DIR/tradeoff.csv, DIR/tradeoff.md and
// the Pareto plot DIR/tradeoff.png, drawn headless by the explorer's renderer.
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "commands.hpp"
#include "femxdem/atomic_file.hpp"
#include "femxdem/error.hpp"
#include "femxdem/tradeoff.hpp"
#ifdef FEMXDEM_HAVE_OFFSCREEN
#include "femxdem/offscreen/offscreen.hpp"
#endif

namespace femxdem::cli {

int bench_tradeoff_command(const BenchTradeoffOptions& o) {
  namespace fs = std::filesystem;
  using tradeoff::Subset;
  const Subset subset = o.smoke ? Subset::smoke : o.full ? Subset::full : Subset::quick;
  const tradeoff::Study study = tradeoff::make_study(subset);
  const int jobs = o.jobs > 0 ? o.jobs : omp_get_max_threads();
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec) throw InputError("--out " + o.out + ": cannot create the folder: " + ec.message());
  std::fprintf(stderr, "bench tradeoff: %zu points (%s), %d at a time\n", study.points.size(),
               subset == Subset::full    ? "full"
               : subset == Subset::quick ? "quick"
                                         : "smoke",
               jobs);

  const auto t0 = std::chrono::steady_clock::now();
  const auto results = tradeoff::run_study(
      study, jobs,
      [](std::size_t done, std::size_t total, const tradeoff::Point& p,
         const tradeoff::Metrics& m) {
        std::fprintf(stderr, "bench tradeoff: [%zu/%zu] %s %s = %s: %.1f s%s\n", done, total,
                     p.level == tradeoff::Level::ve ? "ve" : "macro", p.knob.c_str(),
                     p.value.c_str(), m.wall_s, m.failed ? " (failed)" : "");
      });
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  tradeoff::Reference ve_ref, macro_ref;
  const auto rows = tradeoff::evaluate(study, results, ve_ref, macro_ref);
  std::string command = "femxdem bench tradeoff";
  if (o.full) command += " --full";
  if (o.smoke) command += " --smoke";
  const fs::path out(o.out);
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
    std::fprintf(stderr, "femxdem: warning: no Pareto plot (%s): %s\n", png.c_str(), e.what());
  }
#else
  std::fprintf(stderr, "femxdem: warning: built without the renderer: no %s\n", png.c_str());
#endif
  std::printf("bench tradeoff: %zu points in %.0f s\n", rows.size(), total);
  std::printf("output: %s, %s, %s\n", (out / "tradeoff.csv").string().c_str(),
              (out / "tradeoff.md").string().c_str(), png.c_str());
  return 0;
}

}  // namespace femxdem::cli
