#include "femxdem/analysis/fragments.hpp"

#include <algorithm>
#include <set>

#include "femxdem/dem/measures.hpp"
#include "femxdem/error.hpp"

namespace femxdem::analysis {

std::vector<std::int32_t> fragment_identity(const dem::VeState& st) {
  const dem::Fragmentation f = dem::fragmentation(st);
  // fragmentation() numbers fragments in order of their lowest disc; map each
  // number to that lowest disc.
  std::vector<std::int32_t> lowest(static_cast<std::size_t>(f.fragments), -1);
  std::vector<std::int32_t> id(f.fragment_of_disc.size(), -1);
  for (std::size_t i = 0; i < id.size(); ++i) {
    const std::int32_t k = f.fragment_of_disc[i];
    if (k < 0) continue;
    auto& low = lowest[static_cast<std::size_t>(k)];
    if (low < 0) low = static_cast<std::int32_t>(i);
    id[i] = low;
  }
  return id;
}

FragmentCensus census(const std::vector<std::int32_t>& identity,
                      const std::vector<std::int32_t>& cluster) {
  if (identity.size() != cluster.size())
    throw InputError("fragment census: identities and clusters differ in size");
  FragmentCensus c;
  std::map<std::int32_t, int> size;
  std::set<std::pair<std::int32_t, std::int32_t>> grain_fragment;
  for (std::size_t i = 0; i < identity.size(); ++i) {
    if (identity[i] < 0) continue;
    ++size[identity[i]];
    grain_fragment.insert({cluster[i], identity[i]});
  }
  for (const auto& [grain, frag] : grain_fragment) ++c.fragments_of_grain[grain];
  c.fragments = static_cast<int>(size.size());
  for (const auto& [frag, n] : size) c.released += (n == 1);
  return c;
}

std::map<std::int32_t, std::int32_t> fragment_parents(const std::vector<std::int32_t>& earlier,
                                                      const std::vector<std::int32_t>& later) {
  if (earlier.size() != later.size())
    throw InputError("fragment lineage: the two observations have different discs");
  std::map<std::int32_t, std::int32_t> parent;
  for (std::size_t i = 0; i < later.size(); ++i) {
    if (later[i] < 0) continue;
    if (earlier[i] < 0)
      throw InputError("fragment lineage: disc " + std::to_string(i) +
                       " joined a meso-grain it was not part of");
    auto [it, fresh] = parent.emplace(later[i], earlier[i]);
    if (!fresh && it->second != earlier[i])
      throw InputError("fragment lineage: fragment " + std::to_string(later[i]) +
                       " holds discs of two earlier fragments");
  }
  return parent;
}

}  // namespace femxdem::analysis
