#pragma once
// The CLI's processes: one, or the ranks of an MPI job (built with MPI, run
// under mpirun; docs/performance.md "Over MPI ranks"). Rank 0 is the program
// as on one machine: it reads the scene, solves, writes every output. Every
// other rank is a worker: it computes the Volume Elements of the Gauss points
// it owns for rank 0's runs, and writes nothing. Without MPI (or under one
// rank) there are no workers and distribute() does nothing.
#include <memory>
#include <string>

namespace femxdem {
class MacroRun;
}

namespace femxdem::cli {

class Ranks {
 public:
  // MPI_Init (when built with MPI). Ranks must outlive every Distribution.
  Ranks(int& argc, char**& argv);
  // Rank 0 tells the workers to end; then MPI_Finalize.
  ~Ranks();
  Ranks(const Ranks&) = delete;
  Ranks& operator=(const Ranks&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  // A worker's whole life: computes VEs for rank 0's runs until rank 0 ends;
  // returns the worker's exit code.
  int serve();

 private:
  int rank_ = 0;
  int size_ = 1;
};

// A macro run's VEs spread over the ranks while it lives.
class Distribution {
 public:
  virtual ~Distribution() = default;
  // What the distribution cost, for the end of a run (one line per fact).
  virtual std::string summary() const = 0;
};

// The ranks of the job (1 without MPI or mpirun).
int rank_count();

// Which rank computes which Gauss point (docs/performance.md, "Over MPI
// ranks"): cyclic (point p on rank p mod N) for good, or cyclic at first and
// then, between steps, re-partitioned by each point's cost in the step just
// committed (its DEM steps: deterministic) when that shortens the slowest
// rank's share by more than a tenth, the VEs that change rank sent along.
// Neither changes a result, only the time.
enum class Balance { Cyclic, Cost };

// Spreads `run`'s VEs over the ranks: null under one rank or for a scene
// without VEs (nothing to spread). Call on rank 0 after opening the run and
// before stepping it; the run must outlive the handle.
std::unique_ptr<Distribution> distribute(MacroRun& run, Balance balance = Balance::Cost);

}  // namespace femxdem::cli
