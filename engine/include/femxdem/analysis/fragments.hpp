#pragma once
// Meso-grain fragmentation with stable identities (paper Fig. 16–17).
//
// A fragment is a connected piece of a meso-grain through intact strong
// intra-granular bonds (as femxdem::fragmentation()). Its identity is the
// smallest disc index among its members. Bonds only ever break, so fragments
// only split; the piece that keeps the parent's smallest disc keeps the
// parent's identity and every other piece takes its own smallest disc, which
// it keeps from then on: an identity never changes or moves to other discs,
// and the same fragment has the same colour in every figure of a run.
#include <cstdint>
#include <map>
#include <vector>

#include "femxdem/dem/state.hpp"

namespace femxdem::analysis {

// [N] identity of each disc's fragment, −1 for a disc outside any meso-grain.
std::vector<std::int32_t> fragment_identity(const dem::VeState& state);

// Fragments per meso-grain and released grains (fragments of one disc).
struct FragmentCensus {
  std::map<std::int32_t, int> fragments_of_grain;  // meso-grain id → fragments
  int fragments = 0;
  int released = 0;
};
FragmentCensus census(const std::vector<std::int32_t>& identity,
                      const std::vector<std::int32_t>& cluster);

// Lineage between two observations of the same VE (earlier, later): for each
// later identity, the earlier identity its discs belonged to. Throws
// InputError if a later fragment draws discs from two earlier fragments
// (impossible when bonds only break: the inputs are not the same VE in order).
std::map<std::int32_t, std::int32_t> fragment_parents(const std::vector<std::int32_t>& earlier,
                                                      const std::vector<std::int32_t>& later);

}  // namespace femxdem::analysis
