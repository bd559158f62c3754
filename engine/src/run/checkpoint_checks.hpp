#pragma once
// What a restored checkpoint must satisfy beyond its checksum and array
// sizes (checkpoint.cpp calls these): a file can be forged, or written by a
// buggy build, with a valid checksum. Every number the solvers divide by or
// index with is checked — finite doubles, positive radii and volumes, disc
// and bond indices in range and sorted, consistent step counters, output
// file names of the form the run writes — so a bad file is refused with the
// reason (InputError, exit 2) instead of a crash or a silently wrong run.
namespace femxdem {

namespace dem {
struct VeState;
}
class CheckpointReader;
namespace fem {
struct BiaxialRun;
}

// r.fail(...) on the first violation; r names the file.
void check_ve_state(const dem::VeState& s, const CheckpointReader& r);
// The run after restore: FemState, TangentState, history, output log.
void check_restored_run(const fem::BiaxialRun& run, const CheckpointReader& r);

}  // namespace femxdem
