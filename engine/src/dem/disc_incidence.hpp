#pragma once
// Which neighbour-list pairs act on each disc, in pair order: the batched
// kernel's scatter turned into a gather (forces_batched.cpp). The reference
// kernel adds pair k's force to disc i and subtracts it from disc j while it
// walks the list, so a disc's resultant is a sum over its pairs in list
// order; summing each disc's own list in that order gives the same bits,
// with no store-to-load chain through memory and no branch per pair.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace femxdem::dem {

struct DiscIncidence {
  // Discs ordered by how many pairs act on them (stably), so that the
  // gather's inner loop runs the same trip count disc after disc and its
  // exit branch is predicted.
  std::vector<std::int32_t> disc;    // [N] the disc of each slot
  std::vector<std::int32_t> offset;  // [N+1] slot m's entries: [offset[m], offset[m+1])
  std::vector<std::int32_t> entry;   // [2C] k for the pair's i side, C + k for its j side
  // The list it was built from, to tell whether it still holds.
  std::vector<std::int32_t> built_i, built_j;
  std::size_t built_discs = 0;
};

// Brings `cache` up to date with the pairs (ci[k], cj[k]), k < nc, over n
// discs: rebuilt only when the list differs from the one it was built from
// (the list changes at a neighbour-list rebuild, a few times per thousand
// steps), so a thread may switch between VEs freely.
const DiscIncidence& update_disc_incidence(DiscIncidence& cache, const std::int32_t* ci,
                                           const std::int32_t* cj, std::size_t nc, std::size_t n);

}  // namespace femxdem::dem
