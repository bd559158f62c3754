// MPI start and end for the CLI (ranks.hpp). Only the main thread calls
// MPI (OpenMP threads compute VEs between the calls): MPI_THREAD_FUNNELED.
#include <mpi.h>

#include <cstdlib>

#include "../ranks.hpp"
#include "wire.hpp"

namespace femxdem::cli {
namespace {

// Started by mpirun (or srun, mpiexec): the launchers set one of these.
// Without one, femxdem is the one-process program and does not pay for
// MPI_Init (a singleton start costs time and may warn about networks).
bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}

}  // namespace

Ranks::Ranks(int& argc, char**& argv) {
  if (!launched_by_mpi()) return;
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

Ranks::~Ranks() {
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (!initialized) return;
  if (rank_ == 0) {
    for (int r = 1; r < size_; ++r) {
      // The command, then no iterate changes (wire.hpp): what every command carries.
      CheckpointWriter quit;
      quit.u8(static_cast<std::uint8_t>(mpi::Command::Quit));
      quit.u64(0);
      mpi::send_bytes(r, mpi::kCommandTag, quit.bytes());
    }
  }
  MPI_Finalize();
}

}  // namespace femxdem::cli
