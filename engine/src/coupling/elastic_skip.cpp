#include "femxdem/coupling/elastic_skip.hpp"

#include <Eigen/Core>
#include <utility>

#include "femxdem/io/checkpoint_format.hpp"

namespace femxdem {

void ElasticSkip::reset(std::size_t points) {
  pending_.assign(points, Mat2::Zero());
  pending_sigma_.assign(points, Mat2::Zero());
  has_pending_.assign(points, 0);
  skipped_commits_.assign(points, 0);
  elastic_.assign(settings_.enabled ? points : 0, VeElasticResponse{});
}

void ElasticSkip::rebuild(std::size_t point, const dem::VeModel& model,
                          const dem::VeState& committed) {
  elastic_[point] = relaxed_elastic_response(model, committed);
}

Mat2 ElasticSkip::whole_increment(std::size_t point, const Mat2& dF) const {
  // The same bits as before the skip existed when nothing is pending.
  if (!has_pending_[point]) return dF;
  return (Mat2::Identity() + dF) * (Mat2::Identity() + pending_[point]) - Mat2::Identity();
}

std::optional<ElasticAnswer> ElasticSkip::answer(std::size_t p, const Mat2& dF,
                                                 const dem::VeModel& model,
                                                 const dem::VeState& committed) const {
  if (!settings_.enabled || skipped_commits_[p] >= settings_.check_every) return std::nullopt;
  const Mat2 total = whole_increment(p, dF);
  const VeElasticResponse& e = elastic_[p];
  if (elastic_increment(model, committed, e, total, settings_.safety, settings_.tolerance) !=
      InelasticReason::None)
    return std::nullopt;
  const Eigen::Vector4d ds = e.C * flatten(total);
  Mat2 sigma = 0.5 * (committed.stress + committed.stress.transpose());
  sigma(0, 0) += ds(0);
  sigma(0, 1) += ds(1);
  sigma(1, 0) += ds(2);
  sigma(1, 1) += ds(3);
  return ElasticAnswer{total, sigma};
}

void ElasticSkip::commit_elastic(std::size_t p, const ElasticAnswer& a) {
  pending_[p] = a.total;
  pending_sigma_[p] = a.sigma;
  has_pending_[p] = 1;
  ++skipped_commits_[p];
}

void ElasticSkip::commit_dem(std::size_t p, const dem::VeModel& model,
                             const dem::VeState& committed) {
  has_pending_[p] = 0;
  pending_[p] = Mat2::Zero();
  skipped_commits_[p] = 0;
  if (settings_.enabled) rebuild(p, model, committed);
}

void ElasticSkip::save(CheckpointWriter& w) const {
  w.pod_vector(has_pending_);
  w.matrices(pending_);
  w.matrices(pending_sigma_);
  w.pod_vector(skipped_commits_);
}

void ElasticSkip::load(CheckpointReader& r, std::size_t points) {
  std::vector<std::uint8_t> has;
  std::vector<Mat2> pending, pending_sigma;
  std::vector<std::int32_t> count;
  r.pod_vector(has);
  r.matrices(pending);
  r.matrices(pending_sigma);
  r.pod_vector(count);
  if (has.size() != points || pending.size() != points || pending_sigma.size() != points ||
      count.size() != points)
    r.fail("holds an elastic-skip record of another number of Gauss points");
  has_pending_ = std::move(has);
  pending_ = std::move(pending);
  pending_sigma_ = std::move(pending_sigma);
  skipped_commits_ = std::move(count);
}

}  // namespace femxdem
