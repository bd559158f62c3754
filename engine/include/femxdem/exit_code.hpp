#pragma once
// The programs' exit codes (docs/reliability.md), in one place: 0 success,
// 2 bad input (InputError), 3 a run that failed (SimulationError,
// OutputError, out of memory, and any other exception, reported as an
// internal error). Nothing aborts.
#include <functional>
#include <string>

namespace femxdem {

// Runs `body` and returns its exit code; an exception it throws is printed
// on stderr as "PROGRAM: error: ...", "PROGRAM: simulation failed: ...",
// "PROGRAM: run failed: ..." or "PROGRAM: internal error: ..." and turned
// into 2 or 3. `out_of_memory_hint` follows "out of memory" (e.g. what would
// need less).
int run_with_exit_codes(const std::string& program, const std::function<int()>& body,
                        const std::string& out_of_memory_hint = "");

}  // namespace femxdem
