#pragma once
// Options of `femxdem run --frames` (frames.hpp), kept light for commands.hpp.
#include <string>
#include <vector>

namespace femxdem::cli {

struct FramesOptions {
  std::vector<double> eps;             // ε11 [%] at which to write a frame (empty: no frames)
  std::string size = "1600x500";       // WxH of each frame [pixels]
  std::vector<std::string> gauss;      // "E:G" (element 1-based, gp 1..4, as in gauss.csv);
                                       // empty: the point of largest strain invariant at each frame
  std::string field = "eps_invariant"; // eps_invariant, void_ratio, broken_fraction, s22, s11, s12
  std::string views = "macro,ve,plots";// any of macro, ve, plots
  bool requested() const { return !eps.empty(); }
};

}  // namespace femxdem::cli
