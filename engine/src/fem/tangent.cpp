#include "femxdem/fem/tangent.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "femxdem/error.hpp"

namespace femxdem::fem {

const char* operator_name(Operator op) {
  switch (op) {
    case Operator::Cto:
      return "cto";
    case Operator::Aeo:
      return "aeo";
    case Operator::Elastic:
      return "elastic";
    case Operator::Analytic:
      return "analytic";
  }
  return "?";
}

void validate(const TangentSettings& s) {
  FEMXDEM_CHECK_SETTINGS("macro.tangent", s, FEMXDEM_TANGENT_SETTINGS);
}

void check_material_supports(const TangentSettings& s, const Material& m) {
  if (s.operator_ == TangentStrategy::Analytic && !m.has_analytic_tangent())
    throw InputError("tangent.operator 'analytic' needs a material with an analytic tangent; '" +
                     m.name() + "' has none (use cto_aeo, cto, aeo or elastic)");
  if (s.operator_ == TangentStrategy::Elastic && !m.has_elastic_operator())
    throw InputError("tangent.operator 'elastic' needs a material with an elastic operator; '" +
                     m.name() + "' has none (use cto_aeo, cto, aeo or analytic)");
}

TangentState make_tangent_state(int points) {
  TangentState t;
  t.hardening_sum.assign(points, Tangent4::Zero());
  t.attempt_sum.assign(points, Tangent4::Zero());
  t.pending_sum.assign(points, Tangent4::Zero());
  return t;
}

Operator current_operator(const TangentSettings& s, const TangentState& t) {
  switch (s.operator_) {
    case TangentStrategy::CtoThenAeo:
      return t.frozen ? Operator::Aeo : Operator::Cto;
    case TangentStrategy::Cto:
      return Operator::Cto;
    case TangentStrategy::Aeo:
      return Operator::Aeo;
    case TangentStrategy::Elastic:
      return Operator::Elastic;
    case TangentStrategy::Analytic:
      return Operator::Analytic;
  }
  return Operator::Cto;
}

void perturbation_cto(Material& m, std::span<const Mat2> dF, std::span<const Mat2> base_sigma,
                      double epsilon, std::vector<Tangent4>& C) {
  const std::size_t n = dF.size();
  const bool need_base = base_sigma.empty();
  const std::size_t per = need_base ? 5 : 4;
  // One batch with every evaluation, point-major: [base,] 11, 12, 21, 22.
  std::vector<TrialRequest> req(per * n);
  for (std::size_t p = 0; p < n; ++p) {
    std::size_t r = per * p;
    if (need_base) req[r++] = TrialRequest{static_cast<int>(p), dF[p]};
    for (int kl = 0; kl < 4; ++kl) {
      Mat2 d = dF[p];
      d(kl / 2, kl % 2) += epsilon;
      req[r++] = TrialRequest{static_cast<int>(p), d};
    }
  }
  std::vector<Mat2> s(req.size());
  m.trial(req, s);
  C.resize(n);
  for (std::size_t p = 0; p < n; ++p) {
    const Mat2& s0 = need_base ? s[per * p] : base_sigma[p];
    const std::size_t first = per * p + (need_base ? 1 : 0);
    for (int kl = 0; kl < 4; ++kl) {
      const Mat2 d = (s[first + kl] - s0) / epsilon;
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) C[p](pair_index(i, j), kl) = d(i, j);
    }
  }
}

void compute_operator(const TangentSettings& s, TangentState& t, Material& m,
                      std::span<const Mat2> dF, std::span<const Mat2> base_sigma,
                      std::vector<Tangent4>& C) {
  const std::size_t n = dF.size();
  switch (current_operator(s, t)) {
    case Operator::Aeo:
      if (t.frozen) {
        C = t.aeo;
        return;
      }
      // strategy aeo, first call of the run: the first CTO becomes the AEO.
      perturbation_cto(m, dF, base_sigma, s.epsilon, C);
      t.aeo = C;
      t.frozen = true;
      return;
    case Operator::Cto:
      perturbation_cto(m, dF, base_sigma, s.epsilon, C);
      for (std::size_t p = 0; p < n; ++p) t.attempt_sum[p] += C[p];
      ++t.attempt_count;
      return;
    case Operator::Elastic:
      C.resize(n);
      m.elastic_operator(C);
      return;
    case Operator::Analytic: {
      C.resize(n);
      m.analytic_tangent(point_requests(dF), C);
      return;
    }
  }
}

void broyden_update(Tangent4& C, const Mat2& dF_old, const Mat2& sigma_old, const Mat2& dF_new,
                    const Mat2& sigma_new, double min_step) {
  Eigen::Vector4d s, y;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      s(pair_index(i, j)) = dF_new(i, j) - dF_old(i, j);
      y(pair_index(i, j)) = sigma_new(i, j) - sigma_old(i, j);
    }
  const double ss = s.squaredNorm();
  if (!(ss > 0) || !(std::sqrt(ss) >= min_step)) return;
  const Tangent4 updated = C + (y - C * s) * s.transpose() / ss;
  if (updated.allFinite()) C = updated;
}

bool below_peak(std::span<const double> q_before, double q, double peak_drop) {
  if (q_before.empty()) return false;
  const double q_max = *std::max_element(q_before.begin(), q_before.end());
  return q < q_max - peak_drop * std::fabs(q_max);
}

void begin_attempt(TangentState& t) {
  for (auto& c : t.attempt_sum) c.setZero();
  t.attempt_count = 0;
}

namespace {
void freeze_mean(TangentState& t, const std::vector<Tangent4>& sum, long count) {
  t.aeo.resize(sum.size());
  for (std::size_t p = 0; p < sum.size(); ++p) t.aeo[p] = sum[p] / static_cast<double>(count);
  t.frozen = true;
  t.frozen_level = t.q_max;
}

void add_into(std::vector<Tangent4>& sum, long& count, const std::vector<Tangent4>& add,
              long add_count) {
  for (std::size_t p = 0; p < sum.size(); ++p) sum[p] += add[p];
  count += add_count;
}
}  // namespace

void end_step(const TangentSettings& s, TangentState& t, bool peak_passed, bool converged) {
  if (s.operator_ != TangentStrategy::CtoThenAeo || t.frozen) return;
  if (!peak_passed) {
    if (!converged) return;
    for (std::size_t p = 0; p < t.attempt_sum.size(); ++p) t.hardening_sum[p] += t.attempt_sum[p];
    t.hardening_count += t.attempt_count;
    return;
  }
  // Peak: freeze the mean of the hardening CTOs. If no hardening step
  // converged there is none; the CTOs of this step stand in.
  if (t.hardening_count > 0)
    freeze_mean(t, t.hardening_sum, t.hardening_count);
  else if (t.attempt_count > 0)
    freeze_mean(t, t.attempt_sum, t.attempt_count);
}

void end_step_confirmed(const TangentSettings& s, TangentState& t, double q, bool converged) {
  if (s.operator_ != TangentStrategy::CtoThenAeo) return;
  const double floor = s.confirm_drop * std::fabs(t.q_max);
  if (t.frozen) {
    // Frozen: a climb past the level it froze at was no peak. Normally the
    // step was redone on the CTO (unfreeze_on_climb); where it could not be,
    // the CTO serves from the next step on, and this step's q is the new
    // running maximum (its own operator was the AEO: no CTO to add).
    if (unfreeze_on_climb(s, t, q)) t.q_max = q;
    return;
  }
  if (q >= t.q_max) {
    // A new running maximum: the dip before it was hardening after all.
    add_into(t.hardening_sum, t.hardening_count, t.pending_sum, t.pending_count);
    for (auto& c : t.pending_sum) c.setZero();
    t.pending_count = 0;
    if (converged) add_into(t.hardening_sum, t.hardening_count, t.attempt_sum, t.attempt_count);
    t.q_max = q;
    t.steps_below = 0;
    return;
  }
  if (converged) add_into(t.pending_sum, t.pending_count, t.attempt_sum, t.attempt_count);
  t.steps_below = q < t.q_max - floor ? t.steps_below + 1 : 0;
  if (t.steps_below < s.confirm_steps) return;
  // Confirmed: the mean of the CTOs up to the maximum (if none converged
  // there, those of the steps since stand in).
  if (t.hardening_count > 0)
    freeze_mean(t, t.hardening_sum, t.hardening_count);
  else if (t.pending_count > 0)
    freeze_mean(t, t.pending_sum, t.pending_count);
  t.steps_below = 0;
}

bool unfreeze_on_climb(const TangentSettings& s, TangentState& t, double q) {
  if (s.operator_ != TangentStrategy::CtoThenAeo || s.freeze != FreezeRule::Confirmed ||
      !t.frozen || !(q > t.frozen_level + s.confirm_drop * std::fabs(t.frozen_level)))
    return false;
  t.frozen = false;
  t.aeo.clear();
  // The dip before the climb was hardening after all (as a new running
  // maximum does unfrozen); q_max stays the level it froze at until a
  // committed step passes it.
  add_into(t.hardening_sum, t.hardening_count, t.pending_sum, t.pending_count);
  for (auto& c : t.pending_sum) c.setZero();
  t.pending_count = 0;
  t.steps_below = 0;
  return true;
}

bool freeze_aeo_after_cto_failure(const TangentSettings& s, TangentState& t) {
  if (s.operator_ != TangentStrategy::CtoThenAeo || !s.aeo_on_cto_failure || t.frozen ||
      t.hardening_count == 0)
    return false;
  freeze_mean(t, t.hardening_sum, t.hardening_count);
  return true;
}

}  // namespace femxdem::fem
