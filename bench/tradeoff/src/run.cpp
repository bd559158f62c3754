// Running the study points: packings prepared once (reference DEM and driver
// settings), then every point's test on its own thread, timed.
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>
#include <map>
#include <mutex>
#include <thread>

#include "femxdem/analysis/band.hpp"
#include "femxdem/coupling/dem_run_view.hpp"
#include "femxdem/error.hpp"
#include "femxdem/run/macro_run.hpp"
#include "femxdem/scene/macro_scene.hpp"
#include "femxdem/scene/ve_scene.hpp"
#include "femxdem/tradeoff.hpp"

namespace femxdem::tradeoff {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// What makes a packing: the seed and the sections that the preparation
// reads for its geometry and bonds; DEM and driver come from the reference.
std::string packing_key(const nlohmann::json& scene) {
  nlohmann::json k;
  for (const char* key : {"seed", "sigma3", "ve", "bonds", "contact"})
    if (scene.contains(key)) k[key] = scene[key];
  return k.dump();
}

struct Parsed {
  Level level;
  LoadedScene scene;  // the point's scene (a macro point opens its MacroRun on it)
  VeScene ve;         // the VE (single-VE scene, or the macro scene's VE)
  MacroScene macro;   // macro points
  VeScene prep;       // the VE as prepared: the point's packing, the reference's DEM and driver
  std::string key;
};

Parsed parse_point(const Study& study, const Point& p) {
  Parsed out;
  out.level = p.level;
  out.scene = point_scene(study, p);
  const LoadedScene& scene = out.scene;
  LoadedScene reference = point_scene(study, Point{p.level, "", "", "", {}, "", true});
  LoadedScene prep = scene;
  for (const char* key : {"dem", "driver"}) {
    if (reference.json.contains(key))
      prep.json[key] = reference.json[key];
    else
      prep.json.erase(key);
  }
  out.key = std::string(p.level == Level::ve ? "ve:" : "macro:") + packing_key(scene.json);
  if (p.level == Level::ve) {
    out.ve = parse_ve_scene(scene);
    out.prep = parse_ve_scene(prep);
  } else {
    out.macro = parse_macro_scene(scene);
    if (!out.macro.uses_dem())
      throw InputError(scene.where + ": the macro study needs a dem_ve material");
    out.ve = out.macro.ve;
    out.prep = parse_macro_scene(prep).ve;
  }
  return out;
}

// Plateau: the last sixth of the target strain (5–6 % of a 6 % test).
constexpr double kPlateauShare = 1.0 / 6.0;

Metrics run_ve_point(const Parsed& p, dem::VeState state) {
  Metrics m;
  dem::assign_disc_masses(state.discs, p.ve.dem.density);
  const dem::VeModel model = dem::make_ve_model(p.ve.dem, state.discs);
  std::vector<dem::BiaxialRow> rows;
  dem::BiaxialCallbacks cb;
  cb.row = [&](const dem::BiaxialRow& r) { rows.push_back(r); };
  dem::BiaxialSettings test = p.ve.test;
  test.output_every = 1;
  test.snapshot_strains.clear();
  const std::int64_t step0 = state.step;
  const auto t0 = Clock::now();
  m.capped = dem::run_ve_biaxial(model, state, p.ve.driver, test, cb);
  m.wall_s = since(t0);
  m.dem_steps = state.step - step0;
  double sum = 0;
  int n = 0;
  for (const auto& r : rows) {
    if (!(r.q_over_sigma3 <= m.peak_q)) {  // also takes the first (NaN peak)
      m.peak_q = r.q_over_sigma3;
      m.eps_peak = r.eps_axial;
    }
    if (r.eps_axial >= test.axial_strain * (1 - kPlateauShare) - 1e-12) sum += r.q_over_sigma3, ++n;
  }
  if (n > 0) m.plateau_q = sum / n;
  if (!rows.empty()) m.eps_v_end = rows.back().eps_vol;
  return m;
}

Metrics run_macro_point(const Parsed& p, dem::VeState state) {
  Metrics m;
  // The packing was prepared with the reference's DEM settings: its masses
  // are this point's. Everything else — the weak element's friction, trials
  // continued from the last iterate, the memory check — is the scene's, as
  // `femxdem run` would open it (run/macro_run.hpp).
  dem::assign_disc_masses(state.discs, p.macro.ve.dem.density);
  MacroRunStart start;
  start.prepared = &state;
  MacroRun macro(p.scene, p.macro, start);
  const fem::BiaxialRun& run = macro.run();
  const auto t0 = Clock::now();
  try {
    while (!macro.finished()) macro.advance();
  } catch (const SimulationError& e) {
    m.failed = true;
    m.failure = e.what();
  }
  m.wall_s = since(t0);
  const DemMaterialStats st = macro.dem_view()->stats();
  m.capped = st.capped_calls;
  m.dem_steps = st.dem_steps;
  const double target = p.macro.config.axial_strain_target;
  double sum = 0;
  int n = 0;
  for (std::size_t k = 1; k < run.history.size(); ++k) {
    const fem::MacroRecord& r = run.history[k];
    m.newton_iterations += r.newton_iterations;
    m.flagged_steps += r.converged ? 0 : 1;
    m.cut_steps += r.cuts > 0 ? 1 : 0;
    if (!(r.q_over_sigma3 <= m.peak_q)) {
      m.peak_q = r.q_over_sigma3;
      m.eps_peak = r.eps11;
    }
    if (r.eps11 >= target * (1 - kPlateauShare) - 1e-12) sum += r.q_over_sigma3, ++n;
  }
  if (m.failed) return m;  // a run that stopped has no end state to compare
  if (n > 0) m.plateau_q = sum / n;
  m.eps_v_end = run.history.back().eps_v;
  std::vector<double> x, y, inv;
  for (const auto& g : fem::biaxial_gauss_records(run, macro.material())) {
    x.push_back(g.x);
    y.push_back(g.y);
    inv.push_back(g.eps_invariant);
  }
  m.band_angle_deg = band_angle_estimate(x, y, inv, analysis::bounding_box(run.fem.x));
  return m;
}

// Runs f(i) for i in [0, n) on `jobs` threads, each with one OpenMP thread.
template <class F>
void parallel_for(std::size_t n, int jobs, F&& f) {
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> workers;
  std::mutex error_mutex;
  std::exception_ptr error;
  for (int w = 0; w < std::max(1, jobs); ++w) {
    workers.emplace_back([&] {
      omp_set_num_threads(1);
      for (std::size_t i; (i = next++) < n;) {
        try {
          f(i);
        } catch (...) {
          std::lock_guard<std::mutex> lock(error_mutex);
          if (!error) error = std::current_exception();
        }
      }
    });
  }
  for (auto& t : workers) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace

double band_angle_estimate(const std::vector<double>& x, const std::vector<double>& y,
                           const std::vector<double>& invariant, const analysis::Box& specimen) {
  const std::size_t n = std::min({x.size(), y.size(), invariant.size()});
  std::vector<Vec2> c;
  for (std::size_t k = 0; k < n; ++k) c.emplace_back(x[k], y[k]);
  const std::vector<double> v(invariant.begin(), invariant.begin() + static_cast<long>(n));
  return analysis::detect_band(c, v, std::vector<double>(n, 1.0), specimen).angle_deg;
}

static std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::vector<Metrics> run_study(const Study& study, int jobs,
                               const std::function<void(std::size_t, std::size_t, std::size_t,
                                                        const Point&, const Metrics&)>& progress,
                               const std::vector<std::optional<Metrics>>& done_before) {
  if (!done_before.empty() && done_before.size() != study.points.size())
    throw InputError("tradeoff: earlier results do not match the study's points");
  auto reused = [&](std::size_t i) { return !done_before.empty() && done_before[i].has_value(); };
  // Everything is parsed (and checked) before anything runs.
  std::vector<Parsed> parsed;
  for (const auto& p : study.points) parsed.push_back(parse_point(study, p));
  std::vector<std::size_t> to_run;
  for (std::size_t i = 0; i < parsed.size(); ++i)
    if (!reused(i)) to_run.push_back(i);
  std::map<std::string, std::size_t> packing_of;  // key → index into packings
  std::vector<const Parsed*> to_prepare;
  for (std::size_t i : to_run)
    if (packing_of.emplace(parsed[i].key, to_prepare.size()).second)
      to_prepare.push_back(&parsed[i]);
  std::vector<dem::VeState> packings(to_prepare.size());
  std::vector<double> prep_s(to_prepare.size(), 0);
  parallel_for(to_prepare.size(), jobs, [&](std::size_t k) {
    const auto t0 = Clock::now();
    packings[k] = make_ve_state(to_prepare[k]->prep);
    prep_s[k] = since(t0);
  });

  std::vector<Metrics> results(parsed.size());
  for (std::size_t i = 0; i < parsed.size(); ++i)
    if (reused(i)) results[i] = *done_before[i];
  // Each preparation is listed with the first point run now that uses it.
  std::vector<bool> listed(to_prepare.size(), false);
  std::vector<double> prep_of(parsed.size(), 0);
  for (std::size_t i : to_run) {
    const std::size_t k = packing_of.at(parsed[i].key);
    if (!listed[k]) prep_of[i] = prep_s[k], listed[k] = true;
  }
  std::mutex progress_mutex;
  std::size_t done = 0;
  parallel_for(to_run.size(), jobs, [&](std::size_t j) {
    const std::size_t i = to_run[j];
    const std::size_t k = packing_of.at(parsed[i].key);
    Metrics m = parsed[i].level == Level::ve ? run_ve_point(parsed[i], packings[k])
                                             : run_macro_point(parsed[i], packings[k]);
    m.prep_s = prep_of[i];
    m.measured_at = utc_now();
    std::lock_guard<std::mutex> lock(progress_mutex);
    results[i] = std::move(m);
    ++done;
    if (progress) progress(i, done, to_run.size(), study.points[i], results[i]);
  });
  return results;
}

}  // namespace femxdem::tradeoff
