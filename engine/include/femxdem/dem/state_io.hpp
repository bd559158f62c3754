#pragma once
// A VE state written to and read from checkpoint files (the format:
// io/checkpoint_format.hpp): every array, bit-exact.
namespace femxdem {
class CheckpointWriter;
class CheckpointReader;
}  // namespace femxdem

namespace femxdem::dem {

struct VeState;

void save_ve_state(CheckpointWriter& w, const VeState& s);
void load_ve_state(CheckpointReader& r, VeState& s);

}  // namespace femxdem::dem
