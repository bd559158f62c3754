#include "femxdem/fem/bifurcation.hpp"

#include <cstdint>

#include "femxdem/error.hpp"
#include "femxdem/fem/acoustic.hpp"

namespace femxdem::fem {

void committed_perturbation_tangent(Material& m, int points, double epsilon,
                                    std::vector<Tangent4>& C) {
  const auto n = static_cast<std::size_t>(points);
  constexpr std::size_t per = kBifurcationCallsPerPoint;
  // Point-major, as the CTO: 0, 11, 12, 21, 22.
  std::vector<TrialRequest> req(per * n);
  for (std::size_t p = 0; p < n; ++p) {
    req[per * p] = TrialRequest{static_cast<int>(p), Mat2::Zero()};
    for (int kl = 0; kl < 4; ++kl) {
      Mat2 d = Mat2::Zero();
      d(kl / 2, kl % 2) = epsilon;
      req[per * p + 1 + static_cast<std::size_t>(kl)] = TrialRequest{static_cast<int>(p), d};
    }
  }
  std::vector<Mat2> s(req.size());
  m.probe(req, s);
  C.assign(n, Tangent4::Zero());
  for (std::size_t p = 0; p < n; ++p)
    for (int kl = 0; kl < 4; ++kl) {
      const Mat2 d = (s[per * p + 1 + static_cast<std::size_t>(kl)] - s[per * p]) / epsilon;
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) C[p](pair_index(i, j), kl) = d(i, j);
    }
}

std::vector<BifurcationPoint> committed_bifurcation(Material& m, std::span<const Mat2> sigma,
                                                    double epsilon,
                                                    std::vector<double>& reference) {
  const std::size_t n = sigma.size();
  reference.resize(n, std::numeric_limits<double>::quiet_NaN());
  std::vector<BifurcationPoint> out(n);
  std::vector<Tangent4> C;
  try {
    committed_perturbation_tangent(m, static_cast<int>(n), epsilon, C);
  } catch (const SimulationError&) {
    return out;  // NaN this step; the run itself goes on unchanged
  }
  // Each point writes only its own slots: the same for any thread count.
#pragma omp parallel for schedule(static)
  for (std::int64_t q = 0; q < static_cast<std::int64_t>(n); ++q) {
    const auto p = static_cast<std::size_t>(q);
    const AcousticMinimum a = minimise_acoustic_det(nominal_tangent(C[p], sigma[p]));
    out[p].raw_det = a.det;
    out[p].critical_angle_deg = a.band_deg;
  }
  for (std::size_t p = 0; p < n; ++p) {
    if (std::isnan(reference[p]) && std::isfinite(out[p].raw_det)) reference[p] = out[p].raw_det;
    out[p].acoustic_det = out[p].raw_det / std::fabs(reference[p]);
  }
  return out;
}

void update_bifurcation(BiaxialRun& run, Material& m) {
  BiaxialOutputLog& log = run.output;
  if (log.acoustic_step == run.fem.step && !log.acoustic_det.empty()) return;
  const std::vector<BifurcationPoint> b =
      committed_bifurcation(m, run.fem.sigma, run.config.tangent.epsilon, log.acoustic_reference);
  log.acoustic_det.resize(b.size());
  log.critical_angle_deg.resize(b.size());
  for (std::size_t p = 0; p < b.size(); ++p) {
    log.acoustic_det[p] = b[p].acoustic_det;
    log.critical_angle_deg[p] = b[p].critical_angle_deg;
  }
  log.acoustic_step = run.fem.step;
}

}  // namespace femxdem::fem
