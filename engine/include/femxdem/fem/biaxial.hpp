#pragma once
// The biaxial test of paper §3.1 on the macro mesh, generic over the material.
//
// Axes: x (index 1 of tensor components in files) is horizontal/lateral, y
// (index 2) is vertical. The paper's axial direction "1" is y: eps11 in
// macro.csv is the axial strain along y, while s11/e11 in gauss.csv are xx
// Cartesian components and s22/e22 are yy.
//
// Boundary conditions:
//  * base: uy = 0 on all base nodes (smooth), ux = 0 at the middle base node
//    (x = W/2, mesh_base_anchor) to remove the rigid translation while
//    keeping a homogeneous solution symmetric;
//  * top platen: uy = −ε11·H0 on all top nodes (displacement control,
//    compression positive); top_platen "smooth": ux free; "rough": ux = 0 on
//    all top nodes (a platen that neither slides nor lets the top move
//    sideways);
//  * left and right sides: pressure σ3 on the current configuration
//    (follower load, constant).
// Axial force F_top = −Σ_top (f_int − f_ext)_y, the reaction of the top
// nodes (compression positive); width_current = x(top-right) − x(top-left),
// the current width of the top edge; q/σ3 = (F_top/width_current − σ3)/σ3.
// Volumetric strain εv = −(A − A0)/A0, A the current area of the mesh
// (exact for its quadratic edges): contraction positive.
//
// Imperfection: weak_element = id (1-based) marks its 4 Gauss points weak
// (PointInfo::weak); the material applies its own weakening.
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "femxdem/fem/step_control.hpp"

namespace femxdem::fem {

enum class TopPlaten { Smooth, Rough };
FEMXDEM_SETTING_CHOICES(TopPlaten, {TopPlaten::Smooth, "smooth"}, {TopPlaten::Rough, "rough"})

// macro.regularisation: none (the classical first-gradient model) or the
// local second-gradient model on top of it (docs/second-gradient.md).
enum class Regularisation { None, SecondGradient };
FEMXDEM_SETTING_CHOICES(Regularisation, {Regularisation::None, "none"},
                        {Regularisation::SecondGradient, "second_gradient"})

// The scene keys macro.second_gradient.* (femxdem/settings_table.hpp).
#define FEMXDEM_SECOND_GRADIENT_SETTINGS(X)                                                        \
  X(double, modulus, 1e3, 0, 1e12, true, "N",                                                      \
    "D, the second-gradient modulus (read with `macro.regularisation` `second_gradient` only). "   \
    "It sets the length ℓ = √(D/M) for a first-gradient modulus M [Pa]: the elastic boundary " \
    "layer √(D/G) and, for a material softening with modulus H < 0, a band width of about "      \
    "2π√(D/\\|H\\|), so D ≈ \\|H\\| (w/2π)²; the mesh must resolve the band with several "  \
    "elements "                                                                                    \
    "across w ([second-gradient.md §3](second-gradient.md#3-the-length-scale))")

struct SecondGradientSettings {
#define FEMXDEM_SETTING_MEMBER(type, name, def, lo, hi, lo_open, unit, doc) type name = def;
  FEMXDEM_SECOND_GRADIENT_SETTINGS(FEMXDEM_SETTING_MEMBER)
#undef FEMXDEM_SETTING_MEMBER
};

// At most this many nominal load steps (axial_strain_target / load_step):
// counted in an int, and each keeps a macro.csv row in memory.
inline constexpr int kMaxLoadSteps = 1000000;

// The scene keys macro.* of the problem, one table (femxdem/settings_table.hpp):
//   X(type, name, default, lo, hi, lo_open, unit, doc)
// The ranges are each key's own; validate() adds the rules between keys
// (load_step ≤ axial_strain_target and at most kMaxLoadSteps steps,
// weak_element ≤ nx·ny).
#define FEMXDEM_BIAXIAL_SETTINGS(X)                                                            \
  X(double, width, 1.0, 0, 1e6, true, "m", "W (paper H = 2W)")                                 \
  X(double, height, 2.0, 0, 1e6, true, "m", "H (paper H = 2W)")                                \
  X(int, nx, 5, 1, 1000, false, "",                                                            \
    "elements across (paper 5; element ids 1.. row by row from the bottom left); a mesh "      \
    "whose estimated memory exceeds what the process may use is refused before it is "         \
    "allocated ([reliability](reliability.md))")                                               \
  X(int, ny, 10, 1, 1000, false, "", "elements up (paper 10), as `macro.nx`")                  \
  X(double, axial_strain_target, 0.1, 0, 0.5, true, "",                                        \
    "final ε11 (fraction, compression positive)")                                              \
  X(double, load_step, 1e-3, 0, 0.5, true, "",                                                 \
    "ε11 per nominal step (cut by halving when Newton fails); at most "                       \
    "`macro.axial_strain_target` and at least it / 10^6 (at most a million steps)")            \
  X(TopPlaten, top_platen, TopPlaten::Smooth, 0, 0, false, "",                                 \
    "rough: ux = 0 on the top nodes; the base is always smooth (uy = 0, ux = 0 at the middle " \
    "base node)")                                                                              \
  X(int, weak_element, 0, 0, 1000000, false, "",                                               \
    "imperfection element id (0 = none), at most nx·ny")                                       \
  X(int, output_every, 1, 1, 1000000, false, "",                                               \
    "steps between gauss.csv / VTK outputs (macro.csv has every step)")                        \
  X(Regularisation, regularisation, Regularisation::None, 0, 0, false, "",                     \
    "`second_gradient`: the local second-gradient model "                                      \
    "([second-gradient.md](second-gradient.md)) on top of the material's first-gradient "      \
    "stress: a gradient field v (4 components at the corner nodes) tied to ∇u by Lagrange "  \
    "multipliers (4 per element), so a band's width becomes a material length instead of an "  \
    "element. With `macro.newton.refresh_on_stall` (the presets' 5) and "                    \
    "`macro.newton.accept_unconverged` as in a classical run. Checkpoints hold v and λ "      \
    "(an optional section). `none`: the classical model, outputs unchanged")

struct BiaxialConfig {
#define FEMXDEM_SETTING_MEMBER(type, name, def, lo, hi, lo_open, unit, doc) type name = def;
  FEMXDEM_BIAXIAL_SETTINGS(FEMXDEM_SETTING_MEMBER)
#undef FEMXDEM_SETTING_MEMBER
  // Confining pressure [Pa], compression positive: a scene's top-level
  // sigma3 (fem_config.hpp's range), not a macro key.
  double sigma3 = 1.0;
  // macro.second_gradient.*, read with macro.regularisation "second_gradient".
  SecondGradientSettings second_gradient;
  NewtonSettings newton;
  TangentSettings tangent;
  // macro.load_schedule: pairs [eps11_until, load_step], eps11_until
  // increasing: the nominal steps up to the first eps11_until are of its
  // load_step (the last one ending on it), then up to the next of the
  // next's, …; after the last, macro.load_step up to axial_strain_target.
  // Empty (the default): macro.load_step all the way.
  struct ScheduleSegment {
    double until = 0;
    double load_step = 0;
  };
  std::vector<ScheduleSegment> load_schedule;
};

// Every key's range (the tables of this file, newton.hpp and tangent.hpp) and
// the rules between keys, as InputError naming the key and what is allowed.
// The scene reader runs it once the keys are read (the error then comes
// before any VE is prepared), make_biaxial_problem for configs made in code.
void validate(const BiaxialConfig& c);

// One row of macro.csv (one committed step or sub-step). Its fields in one
// table, MuJoCo's mjxmacro.h way: X(type, name, CSV column, initial value,
// unit, meaning), in column order. The struct, the CSV header and row (output_csv.cpp), the
// checkpoint (run/checkpoint.cpp) and its checks all come from this list, so
// a field added here reaches every one of them (and changes the checkpoint
// layout: raise kCheckpointVersion with it).
#define FEMXDEM_MACRO_RECORD_FIELDS(X)                                                             \
  X(int, step, "step", 0, "-", "committed steps so far (0 = initial state)")                       \
  X(double, eps11, "eps11", 0, "-", "axial strain, compression positive (fraction)")               \
  X(double, q_over_sigma3, "q_over_sigma3", 0, "-",                                                \
    "(sigma1 - sigma3)/sigma3 from the top reaction")                                              \
  X(double, eps_v, "eps_v", 0, "-", "volumetric strain, contraction positive")                     \
  X(int, newton_iterations, "newton_iterations", 0, "-",                                           \
    "Newton iterations of the committed attempt")                                                  \
  X(std::string, op, "operator", "none", "-",                                                      \
    "operator (cto/aeo/elastic/analytic), none at step 0")                                         \
  X(bool, converged, "converged", true, "-",                                                       \
    "1 if the step met its tolerances (0: accepted unconverged)")                                  \
  X(double, load_step, "load_step", 0, "-", "eps11 increment of this step")                        \
  X(double, wall_s, "wall_s", 0, "s", "wall time of this step, failed attempts included")          \
  X(double, force_ratio, "force_ratio", 0, "-", "final FNORM/RNORM")                               \
  X(double, disp_ratio, "disp_ratio", 0, "-", "final UNORM/DNORM")                                 \
  X(int, cuts, "cuts", 0, "-", "load-step halvings in effect")                                     \
  X(double, axial_force, "axial_force", 0, "N/m", "F_top per unit thickness")                      \
  X(double, width_top, "width_top", 0, "m", "current top width")                                   \
  X(std::int64_t, ve_calls, "ve_calls", 0, "-", "VE calls of this step, failed attempts included") \
  X(std::int64_t, dem_steps, "dem_steps", 0, "-", "DEM steps of those calls")                      \
  X(std::int64_t, relax_capped, "relax_capped", 0, "-",                                            \
    "calls whose VE was not at rest when relaxation ended")                                        \
  X(std::int64_t, ve_skipped, "ve_skipped", 0, "-",                                                \
    "point evaluations answered without a DEM run")                                                \
  X(double, restart_force_ratio, "restart_force_ratio", std::numeric_limits<double>::quiet_NaN(),  \
    "-",                                                                                           \
    "FNORM/RNORM of the converged increment re-run in one ramp from the committed state "          \
    "(newton.restart_check; empty when off)")                                                      \
  X(std::int64_t, restart_ve_calls, "restart_ve_calls", 0, "-",                                    \
    "VE calls of that re-run (not in ve_calls)")                                                   \
  X(std::int64_t, restart_dem_steps, "restart_dem_steps", 0, "-",                                  \
    "DEM steps of that re-run (not in dem_steps)")                                                 \
  X(bool, aeo_frozen, "aeo_frozen", false, "-",                                                    \
    "1 if the AEO is frozen after this step (cto_aeo; tangent.freeze)")

struct MacroRecord {
#define FEMXDEM_MACRO_FIELD(type, name, column, init, unit, doc) type name = init;
  FEMXDEM_MACRO_RECORD_FIELDS(FEMXDEM_MACRO_FIELD)
#undef FEMXDEM_MACRO_FIELD
};

// One row of gauss.csv.
struct GaussRecord {
  int step = 0, element = 0, gp = 0;  // element 1-based, gp 1 … 4
  double x = 0, y = 0;                // current position [m]
  double e11 = 0, e22 = 0, e12 = 0;  // total strain ½(H + Hᵀ), H = ∂u/∂X0 (strain_measures.hpp)
  double eps_invariant = 0;          // √(⅔ e:e), deviatoric, plane strain
  double s11 = 0, s22 = 0, s12 = 0;     // Cauchy stress, tension positive [Pa]
  double de11 = 0, de22 = 0, de12 = 0;  // strain increment of the last step: ½(ΔF + ΔFᵀ)
  double ds11 = 0, ds22 = 0, ds12 = 0;  // Cauchy stress change over the last step [Pa]
  std::vector<double> scalars;          // Material::scalar_names() values
  // macro.output.bifurcation (fem/bifurcation.hpp); NaN when not computed.
  double acoustic_det = std::numeric_limits<double>::quiet_NaN();
  double critical_angle_deg = std::numeric_limits<double>::quiet_NaN();
};

// What biaxial_run has put in its output files so far, kept with the run so
// that a run resumed from a checkpoint rewrites exactly the same files:
// macro.csv is written from `history`, gauss.csv from `gauss_rows`, the .pvd
// files from the two series (the .vtu files of earlier steps are on disk).
struct BiaxialOutputLog {
  std::string gauss_rows;  // gauss.csv without its header, as written
  std::vector<std::pair<double, std::string>> mesh_series, gauss_series;  // (ε11, vtk/… file)
  int last_output = -1;  // step of the last Gauss/VTK output, −1 = none yet
  // BiaxialRun::bifurcation (fem/bifurcation.hpp): each point's min det A(n)
  // at the first step it was computed for (what acoustic_det is normalised
  // by; checkpointed), empty when off; and the indicator of acoustic_step
  // (−1 = none yet), [points] each (not checkpointed: recomputed).
  std::vector<double> acoustic_reference;
  int acoustic_step = -1;
  std::vector<double> acoustic_det, critical_angle_deg;
};

// Everything that changes during a run (the config is copied in).
struct BiaxialRun {
  BiaxialConfig config;
  Problem problem;
  DofMap dofs;
  FemState fem;
  TangentState tangent;
  PointGeometrySet initial_geometry;  // on x0, for total strains
  double area0 = 0;                   // initial mesh area [m²]
  int nominal_steps_done = 0;
  int nominal_steps_total = 0;
  int peak_step = 0;                 // step at which q first dropped, 0 = not yet
  std::vector<MacroRecord> history;  // step 0 first
  BiaxialOutputLog output;           // filled by biaxial_run when it writes files
  // macro.output.bifurcation (set by the caller after biaxial_start): the
  // localisation indicator of the committed state (fem/bifurcation.hpp) at
  // every Gauss output step, as two more gauss.csv columns (after the
  // material's) and VTK point fields.
  bool bifurcation = false;
  // Observer of every Newton attempt (not part of the state: never checkpointed).
  AttemptCallback on_attempt;
};

// The nominal load steps of `c` (macro.load_step, macro.load_schedule).
int nominal_step_count(const BiaxialConfig& c);
// Where nominal step `n` (0 = the first) starts (ε11) and the ε11 it adds.
struct NominalStep {
  double start = 0;
  double size = 0;
};
NominalStep nominal_step(const BiaxialConfig& c, int n);

// Problem of the biaxial test (mesh, fixed DOFs, loads, weak points).
Problem make_biaxial_problem(const BiaxialConfig& c);

// Validates, allocates the material and records step 0.
BiaxialRun biaxial_start(const BiaxialConfig& c, Material& material);
bool biaxial_finished(const BiaxialRun& run);
// One nominal load step (one or more history rows if it was cut). Throws
// SimulationError if it cannot converge (see step_control.hpp).
void biaxial_advance(BiaxialRun& run, Material& material);
// Observables of the committed state (used for every history row).
MacroRecord biaxial_observe(const BiaxialRun& run);

// q/σ3 of a solved, not yet committed sub-step (the reaction in its
// residual over the top's width at its displacement), as biaxial_observe
// will record it once committed.
double biaxial_trial_q(const BiaxialRun& run, const StepSolution& sol);
std::vector<GaussRecord> biaxial_gauss_records(const BiaxialRun& run, const Material& material);

struct BiaxialRunOptions {
  // Every this many committed nominal steps (0 = never): macro.csv and
  // gauss.csv are rewritten whole (atomically) for the steps so far, and then
  // `checkpoint` is called (it writes the checkpoint file). The files on disk
  // then match the checkpoint: a run resumed from it rewrites them the same.
  int checkpoint_every = 0;
  std::function<void(const BiaxialRun&)> checkpoint;
  // The Gauss points (global indices 4·e + g) gauss.csv has rows for; empty =
  // all. The VTK files always have every point.
  std::vector<int> gauss_csv_points;
};

// Runs to the target, writing into output_dir (created if needed; empty =
// no files): macro.csv, gauss.csv, vtk/mesh_NNNNNN.vtu, vtk/gauss_NNNNNN.vtu,
// mesh.pvd and gauss_points.pvd (see output_csv.hpp, output_vtk.hpp). The CSV
// files appear (atomically) at the end, when the run fails, and at every
// checkpoint. `run` may be a fresh biaxial_start or a run restored from a
// checkpoint (then it continues, and the files come out as if it had never
// stopped). `after_step`, if set, is called after every committed nominal
// step (progress, frames), before that step's checkpoint.
void biaxial_run(BiaxialRun& run, Material& material, const std::string& output_dir,
                 const std::function<void(const BiaxialRun&)>& after_step = {},
                 const BiaxialRunOptions& options = {});

}  // namespace femxdem::fem
