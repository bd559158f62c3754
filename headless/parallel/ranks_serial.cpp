// The build without MPI: one process, nothing to spread.
#include "ranks.hpp"

namespace femxdem::cli {

Ranks::Ranks(int&, char**&) {}
Ranks::~Ranks() = default;
int Ranks::serve() {
  return 0;
}
int rank_count() {
  return 1;
}
std::unique_ptr<Distribution> distribute(MacroRun&, Balance) {
  return nullptr;
}

}  // namespace femxdem::cli
