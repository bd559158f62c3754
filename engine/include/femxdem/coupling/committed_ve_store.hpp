#pragma once
// Every Gauss point's committed VE, wherever it lives. With a distribution
// over processes (coupling/ve_distribution.hpp) a point computed elsewhere
// keeps its committed VE there after a commit; here it is then "away", and
// what every step reads of it (stress, output scalars, contact-stiffness
// operator, contact normals) is its VeSummary, which the distribution sent
// back. Reading the VE itself fetches it first, bit-exact, so a reader
// here sees what a serial run holds. Its own class so that this cache and
// its one rule (an away VE is never read stale: it is fetched or reported
// lost) are in one place, apart from the trials (coupling/ve_attempt_store.hpp)
// and from what the material computes with them.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "femxdem/coupling/ve_distribution.hpp"
#include "femxdem/dem/model.hpp"
#include "femxdem/dem/state.hpp"
#include "femxdem/fem/material.hpp"
#include "femxdem/linalg.hpp"

namespace femxdem {

class CommittedVeStore {
 public:
  // Every point's committed VE here, none away.
  void assign(std::vector<dem::VeState> states);
  std::size_t size() const { return states_.size(); }

  // Point p's committed VE, fetched from `dist` first if it is away
  // (logic_error naming the point if there is no distribution to fetch it
  // from: the VE was lost with the process that held it).
  const dem::VeState& get(std::size_t point, VeDistribution* dist) const;
  // Fetches those of `points` that are away, in one exchange.
  void fetch(std::span<const int> points, VeDistribution* dist) const;
  void fetch_all(VeDistribution* dist) const;

  // Point p's committed VE as this process holds it, for a VE call or a
  // commit here; the caller has checked that it is not away.
  bool away(std::size_t point) const { return away_[point] != 0; }
  // logic_error naming the point if it is away (a VE call here must not
  // start from a VE that lives elsewhere).
  void require_here(std::size_t point) const;
  dem::VeState& local(std::size_t point) { return states_[point]; }
  const dem::VeState& local(std::size_t point) const { return states_[point]; }
  // Every committed VE as held here (an away one is empty).
  std::span<const dem::VeState> states() const { return states_; }

  // Replaces point p's committed VE (it is here from now on).
  void set(std::size_t point, dem::VeState state);
  // A worker holds only its own points: the others' VEs are dropped (not
  // away: the material elsewhere holds them).
  void drop(std::size_t point) { states_[point] = dem::VeState{}; }

  // After a distribution's commit: the points not `local` now keep their
  // committed VE where they were computed, and summaries() holds what the
  // distribution sent back of them.
  std::span<VeSummary> summaries() { return summaries_; }
  void move_away(std::span<const std::uint8_t> local);
  // The distribution's rebalance over these VEs (VeDistribution::rebalance).
  bool rebalance(VeDistribution& dist, std::span<const std::int64_t> dem_steps);

  // What every step reads of point p's committed VE: from the VE here, or
  // from its summary if it is away (the same bits: summary_of computes both).
  Mat2 stress(std::size_t point) const;
  std::array<double, 9> scalars(std::size_t point) const;
  std::array<int, 36> normals(std::size_t point) const;
  fem::Tangent4 elastic(std::size_t point, const dem::VeModel& model) const;

 private:
  // Mutable: reading an away VE fetches it into states_[p] (a cache fill:
  // the committed VE itself does not change).
  mutable std::vector<dem::VeState> states_;  // [points]
  mutable std::vector<std::uint8_t> away_;    // [points] kept where it was computed
  std::vector<VeSummary> summaries_;          // [points] of the away VEs
};

// The names of VeSummary::scalars (DemMaterial::scalar_names()), and their
// values and the whole summary of one VE, as the process that holds it
// computes them.
std::vector<std::string> committed_scalar_names();
std::array<double, 9> committed_scalars_of(const dem::VeState& state);
VeSummary summary_of(const dem::VeModel& model, const dem::VeState& state);

}  // namespace femxdem
