#include "femxdem/coupling/committed_ve_store.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "femxdem/coupling/ve_elastic.hpp"
#include "femxdem/dem/measures.hpp"

namespace femxdem {
namespace {

std::string lost_message(std::size_t point) {
  return "the committed VE of Gauss point " + std::to_string(point) +
         " was lost with the process that held it";
}

}  // namespace

std::vector<std::string> committed_scalar_names() {
  return {"void_ratio",   "contacts",     "strong_bonds", "weak_bonds", "unbonded",
          "broken_inter", "broken_intra", "fragments",    "released"};
}

std::array<double, 9> committed_scalars_of(const dem::VeState& st) {
  const dem::ContactCounts n = dem::count_contacts(st);
  const dem::Fragmentation f = dem::fragmentation(st);
  return {void_ratio(st),         double(n.contacts),  double(n.strong_bonds),
          double(n.weak_bonds),   double(n.unbonded),  double(n.broken_inter),
          double(n.broken_intra), double(f.fragments), double(f.released)};
}

VeSummary summary_of(const dem::VeModel& model, const dem::VeState& st) {
  return VeSummary{st.stress, committed_scalars_of(st), contact_stiffness_operator(model, st),
                   dem::contact_normal_histogram(st)};
}

void CommittedVeStore::assign(std::vector<dem::VeState> states) {
  states_ = std::move(states);
  away_.assign(states_.size(), 0);
  summaries_.assign(states_.size(), VeSummary{});
}

const dem::VeState& CommittedVeStore::get(std::size_t point, VeDistribution* dist) const {
  if (away_[point]) {
    const int p = static_cast<int>(point);
    fetch(std::span<const int>(&p, 1), dist);
  }
  return states_[point];
}

void CommittedVeStore::fetch(std::span<const int> points, VeDistribution* dist) const {
  std::vector<int> missing;
  for (const int p : points)
    if (away_[static_cast<std::size_t>(p)]) missing.push_back(p);
  if (missing.empty()) return;
  std::sort(missing.begin(), missing.end());
  missing.erase(std::unique(missing.begin(), missing.end()), missing.end());
  if (!dist) throw std::logic_error(lost_message(static_cast<std::size_t>(missing[0])));
  dist->fetch(missing, states_);
  for (const int p : missing) away_[static_cast<std::size_t>(p)] = 0;
}

void CommittedVeStore::fetch_all(VeDistribution* dist) const {
  std::vector<int> all;
  for (std::size_t p = 0; p < away_.size(); ++p)
    if (away_[p]) all.push_back(static_cast<int>(p));
  fetch(all, dist);
}

void CommittedVeStore::require_here(std::size_t point) const {
  if (away_[point]) throw std::logic_error(lost_message(point));
}

void CommittedVeStore::set(std::size_t point, dem::VeState state) {
  states_[point] = std::move(state);
  away_[point] = 0;
}

void CommittedVeStore::move_away(std::span<const std::uint8_t> local) {
  for (std::size_t p = 0; p < states_.size(); ++p) {
    if (local[p]) continue;
    states_[p] = dem::VeState{};
    away_[p] = 1;
  }
}

bool CommittedVeStore::rebalance(VeDistribution& dist, std::span<const std::int64_t> dem_steps) {
  return dist.rebalance(dem_steps, states_, away_);
}

Mat2 CommittedVeStore::stress(std::size_t p) const {
  return away_[p] ? summaries_[p].stress : states_[p].stress;
}

std::array<double, 9> CommittedVeStore::scalars(std::size_t p) const {
  return away_[p] ? summaries_[p].scalars : committed_scalars_of(states_[p]);
}

std::array<int, 36> CommittedVeStore::normals(std::size_t p) const {
  return away_[p] ? summaries_[p].normals : dem::contact_normal_histogram(states_[p]);
}

fem::Tangent4 CommittedVeStore::elastic(std::size_t p, const dem::VeModel& model) const {
  return away_[p] ? summaries_[p].elastic : contact_stiffness_operator(model, states_[p]);
}

}  // namespace femxdem
