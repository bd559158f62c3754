#pragma once
// Two kinds of failure the user must be told about, never silently absorbed:
// bad input (names the field and the allowed range) and numerical trouble
// during a simulation (names the disc, contact or step where it happened).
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

}  // namespace femxdem
