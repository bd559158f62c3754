#pragma once
// The state of the elastic skip (coupling/elastic_skip_settings.hpp,
// docs/performance.md "Elastic skip") at every Gauss point: the relaxed
// elastic response of its committed VE (coupling/ve_elastic.hpp), the
// increment its committed VE has not been given yet (the composition of the
// ΔF of the commits answered elastically since its last DEM call) with the
// stress the point was committed at meanwhile, and how many commits in a
// row were answered so. Its own class because this is the one part of the
// DEM material whose state outlives a commit besides the committed VEs (a
// checkpoint saves it), and because with the skip off it must change no
// bit: whole_increment() is then ΔF itself.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "femxdem/coupling/elastic_skip_settings.hpp"
#include "femxdem/coupling/ve_elastic.hpp"
#include "femxdem/dem/model.hpp"
#include "femxdem/dem/state.hpp"
#include "femxdem/linalg.hpp"

namespace femxdem {

class CheckpointWriter;
class CheckpointReader;

// The elastic answer to one request: the whole increment from the committed
// VE (the pending one included) and the stress it gives.
struct ElasticAnswer {
  Mat2 total = Mat2::Zero();
  Mat2 sigma = Mat2::Zero();
};

class ElasticSkip {
 public:
  void configure(const ElasticSkipSettings& s) { settings_ = s; }
  const ElasticSkipSettings& settings() const { return settings_; }
  bool enabled() const { return settings_.enabled; }

  // For `points` points, nothing pending; with the skip on, the responses
  // are built next, one rebuild() per point.
  void reset(std::size_t points);
  // Point p's response from its committed VE (with the skip on only).
  void rebuild(std::size_t point, const dem::VeModel& model, const dem::VeState& committed);

  // The whole increment from point p's committed VE for a request's ΔF.
  Mat2 whole_increment(std::size_t point, const Mat2& dF) const;
  // The elastic answer to ΔF at point p, if the skip may give one.
  std::optional<ElasticAnswer> answer(std::size_t point, const Mat2& dF, const dem::VeModel& model,
                                      const dem::VeState& committed) const;

  // A commit at point p took an elastic answer: its increment waits.
  void commit_elastic(std::size_t point, const ElasticAnswer& a);
  // Point p's committed VE is new (a DEM commit, or one set from elsewhere):
  // nothing waits, and its response is rebuilt.
  void commit_dem(std::size_t point, const dem::VeModel& model, const dem::VeState& committed);

  // What waits at point p, and the stress it was committed at meanwhile.
  bool has_pending(std::size_t point) const { return has_pending_[point] != 0; }
  const Mat2& pending(std::size_t point) const { return pending_[point]; }
  const Mat2& pending_sigma(std::size_t point) const { return pending_sigma_[point]; }

  // Checkpoint: what waits at every point (the responses are functions of
  // the committed VEs: rebuilt after load(), the same bits). load() checks
  // that the record has `points` points.
  void save(CheckpointWriter& w) const;
  void load(CheckpointReader& r, std::size_t points);

 private:
  ElasticSkipSettings settings_;
  std::vector<VeElasticResponse> elastic_;     // [points] with the skip on, else empty
  std::vector<Mat2> pending_;                  // [points] the increment not yet applied
  std::vector<Mat2> pending_sigma_;            // [points] the stress committed meanwhile
  std::vector<std::uint8_t> has_pending_;      // [points]
  std::vector<std::int32_t> skipped_commits_;  // [points] elastic commits in a row
};

}  // namespace femxdem
