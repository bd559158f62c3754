#pragma once
// Memory a run would need, checked before it allocates: a mesh or VE too
// large for the machine is refused as bad input, saying how much it needs
// and how much there is, instead of dying of std::bad_alloc (or the OOM
// killer) after minutes of preparation.
#include <cstdint>
#include <string>

namespace femxdem {

struct MacroScene;

struct MemoryLimit {
  std::uint64_t bytes = UINT64_MAX;  // the smallest of the limits below
  std::string source;                // which one, for messages
};
// The memory this process may use: the address-space and data limits
// (ulimit -v, -d), the cgroup's memory.max and the machine's RAM + swap.
MemoryLimit memory_limit();

// Throws InputError "<what> needs about X GB of memory, more than the Y GB
// this process may use (source); <cure>" if need > the limit.
void check_memory(std::uint64_t need, const std::string& what, const std::string& cure);

// A macro scene's estimate: the FEM arrays and linear solver per element,
// the VE states of every Gauss point (committed, trial and iterate copies),
// the output rows held in memory. Calibrated on femxdem-tiny and a 40 × 80
// elastic mesh (docs/reliability.md); a lower bound rather than a promise.
std::uint64_t macro_memory_estimate(const MacroScene& scene);
// check_memory for a macro scene, naming macro.nx, macro.ny and ve.discs.
void check_macro_memory(const MacroScene& scene);

}  // namespace femxdem
