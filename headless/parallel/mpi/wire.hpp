#pragma once
// The messages between rank 0 and the workers (ranks.hpp): byte strings in
// the checkpoint format's little-endian encoding (io/checkpoint_format.hpp),
// so VEs travel bit-exact with the code that checkpoints them. Every message
// is one MPI_BYTE send; rank 0 sends commands (kCommandTag), a worker answers
// some of them (kAnswerTag). Only MPI_COMM_WORLD, only rank 0 ↔ worker: a VE
// that changes rank goes through rank 0 (Fetch from its old rank, Own to its
// new one).
#include <mpi.h>

#include <cstdint>
#include <deque>
#include <exception>
#include <string>
#include <vector>

#include "femxdem/coupling/ve_distribution.hpp"
#include "femxdem/io/checkpoint_format.hpp"

namespace femxdem::cli::mpi {

enum class Command : std::uint8_t {
  Open = 1,      // a run: the resolved scene, the prepared VE, the thread count
  Push = 2,      // committed VEs of the worker's points (start, resume)
  Batch = 3,     // VE calls (trial or advance) → answer: stresses, failures
  Commit = 4,    // ΔF of the worker's points → answer: their VeSummary (and paths)
  Continue = 5,  // set_continue_trials
  Close = 6,     // the run is over
  Quit = 7,      // the job is over
  Own = 8,       // a new partition: the worker's points, the VEs it gains
  Fetch = 9,     // points of the worker → answer: their committed VEs
};

// What a Batch asks of the worker's points: trial() or advance() as the
// material runs them, or a re-run from the committed VEs that keeps nothing
// (newton.restart_check).
enum class BatchMode : std::uint8_t { Trial = 0, Advance = 1, FromCommitted = 2 };

// What every command carries first: the changes to the worker's Newton
// iterates since its last command (DemMaterial::begin_attempt, mark_iterate,
// return_to_mark), in the order rank 0 made them, to be applied before the
// command; they need no message of their own.
enum class IterateOp : std::uint8_t {
  BeginAttempt = 1,
  Mark = 2,
  ReturnToMark = 3,
};

inline constexpr int kCommandTag = 1;
inline constexpr int kAnswerTag = 2;

// What went over the wire from this process (both directions, counted by
// the sender and the receiver alike so rank 0 sees the whole traffic).
struct Traffic {
  std::int64_t messages = 0;
  std::int64_t bytes = 0;
};
Traffic& traffic();

void send_bytes(int dest, int tag, const std::string& bytes);
std::string receive_bytes(int source, int tag);
// The next message with `tag` from any rank, whichever is first; `source`
// is its sender (rank 0 reads answers as they come, not rank by rank).
std::string receive_any(int tag, int& source);

// Sends that return at once (MPI_Isend): rank 0 sends every rank its command
// without waiting for any (and starts its own share of a batch while a large
// request, past the eager limit, is still on its way); the bytes are kept
// until wait().
class PendingSends {
 public:
  void send(int dest, int tag, std::string bytes);
  void wait();
  ~PendingSends() { wait(); }

 private:
  std::deque<std::string> buffers_;  // a deque: pushing does not move the others
  std::vector<MPI_Request> requests_;
};

// A VE call's failure on the wire: a kind and the message. A SimulationError
// (an inadmissible ΔF: the solver cuts the step, as in a serial run) comes
// back as the same SimulationError, word for word, so the run goes on as a
// serial one would; any other failure ends the run, its message naming the
// rank and the Gauss point.
enum class Failure : std::uint8_t { None = 0, Simulation = 1, Input = 2, Memory = 3, Other = 4 };
Failure failure_of(const std::exception_ptr& e, std::string& what);
std::exception_ptr rethrowable(Failure kind, const std::string& what, int rank, int point);

// A VeSummary on the wire (376 bytes).
void write_summary(CheckpointWriter& w, const VeSummary& s);
void read_summary(CheckpointReader& r, VeSummary& s);

// The first owner of Gauss point p among `ranks` ranks: cyclic, so that
// neighbouring points (an element's four, a shear band's) go to different
// ranks (docs/performance.md, "Over MPI ranks": the load-balance policy).
inline int cyclic_owner(int point, int ranks) {
  return point % ranks;
}

}  // namespace femxdem::cli::mpi
