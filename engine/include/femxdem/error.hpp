#pragma once
// The kinds of failure the user must be told about, never silently absorbed:
// bad input (names the field and the allowed range), numerical trouble
// during a simulation (names the disc, contact or step where it happened)
// and outputs that cannot be written. The CLI's exit codes follow them
// (docs/reliability.md): 2 for InputError, 3 for the other two.
#include <stdexcept>
#include <string>

namespace femxdem {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An output that could not be written once the run had started (disk full,
// file-size limit, folder removed): the run fails, like a numerical failure.
// An output folder that cannot be used at all is bad input, found before
// anything is computed (InputError).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A step abandoned because the run was asked to stop (fem::Material::
// set_stop_flag, MacroRun::request_stop): not a failure, so not a
// SimulationError — the solver must not answer it with a cut.
class RunStopped : public std::runtime_error {
 public:
  RunStopped() : std::runtime_error("the run was asked to stop") {}
};

}  // namespace femxdem
