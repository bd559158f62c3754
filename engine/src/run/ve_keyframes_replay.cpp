// Writing one point's keyframes by replaying it (run/ve_keyframes.hpp).
#include "femxdem/error.hpp"
#include "femxdem/run/ve_keyframes.hpp"
#include "femxdem/run/ve_replay.hpp"

namespace femxdem {

std::uint64_t write_ve_keyframes(const VeReplay& replay, const std::string& dir, std::size_t point,
                                 int every, const std::atomic<bool>* stop) {
  const VePathsLog& log = replay.log();
  const std::vector<std::size_t> at = ve_keyframe_substeps(log, every);
  if (at.empty())
    throw InputError("keyframes every " + std::to_string(every) + " load steps: the run holds " +
                     std::to_string(log.nominal_steps) + " load steps, no keyframe to write");
  VeKeyframeWriter w(dir, replay.fingerprint(), point, log.header.start_hash, every);
  // The keyframes being written are not read: from step 0, always.
  VeReplay::From from;
  std::size_t applied = 0, k = 0;  // sub-steps applied; the next keyframe (index into `at`)
  bool started = false;
  replay.replay(
      static_cast<int>(point), log.substeps[at.back() - 1].step,
      [&](int step, const dem::VeState& ve) {
        if (!started) {  // the start state (step 0)
          started = true;
          return;
        }
        ++applied;
        if (k < at.size() && applied == at[k]) {
          w.add(step, ve_path_hash(log, point, applied), ve);
          ++k;
        }
      },
      {}, stop, &from, /*keyframes=*/false);
  w.commit();
  return w.bytes();
}

}  // namespace femxdem
