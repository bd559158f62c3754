#pragma once
// The localisation indicator of a committed step (scene key
// macro.output.bifurcation, gauss.csv columns acoustic_det and
// critical_angle_deg; docs/analysis.md "Localisation indicator").
//
// At every Gauss point: the perturbation tangent of the committed state,
//   C_ijkl = [σ_ij(ε E_kl) − σ_ij(0)] / ε,
// each σ(ΔF) a trial from the committed state (Material::probe: 5 calls per
// point, the base ΔF = 0 included, so that the base has had the same
// relaxation as the perturbed calls; never the frozen AEO or any operator the
// solver holds), its nominal tangent and the minimum over directions of the
// determinant of its acoustic tensor (fem/acoustic.hpp). Nothing the solver
// uses changes: the probes are not kept or counted (macro.csv's ve_calls).
#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include "femxdem/fem/biaxial.hpp"
#include "femxdem/fem/material.hpp"

namespace femxdem::fem {

struct BifurcationPoint {
  double acoustic_det = std::numeric_limits<double>::quiet_NaN();        // normalised, see below
  double critical_angle_deg = std::numeric_limits<double>::quiet_NaN();  // band inclination
  double raw_det = std::numeric_limits<double>::quiet_NaN();             // min det A(n) [Pa²]
};

// Probe calls per point and committed step.
inline constexpr int kBifurcationCallsPerPoint = 5;

// The committed-state perturbation tangent of every point (one batch of
// 5·points probes, the material's parallelism over them).
void committed_perturbation_tangent(Material& m, int points, double epsilon,
                                    std::vector<Tangent4>& C);

// The indicator at every point: the minimum of det A(n) normalised by
// |its value at the first step this was computed for the point| (reference,
// [points]; a NaN entry is filled with the first finite value), and the
// band inclination of its minimiser. sigma: the committed Cauchy stress of
// each point (for the nominal tangent). If a probe fails (SimulationError: a
// VE cannot take the perturbation) every point gets NaN for this step.
std::vector<BifurcationPoint> committed_bifurcation(Material& m, std::span<const Mat2> sigma,
                                                    double epsilon, std::vector<double>& reference);

// The indicator of the run's committed step into run.output (acoustic_step,
// acoustic_det, critical_angle_deg, acoustic_reference), with the scene's
// tangent.epsilon; nothing if it is there already for this step. Called by
// biaxial_run at its Gauss output steps and by the explorer's live run
// (run/macro_run.hpp) at every step.
void update_bifurcation(BiaxialRun& run, Material& m);

}  // namespace femxdem::fem
