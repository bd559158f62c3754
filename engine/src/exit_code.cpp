#include "femxdem/exit_code.hpp"

#include <cstdio>
#include <exception>
#include <new>

#include "femxdem/error.hpp"

namespace femxdem {

int run_with_exit_codes(const std::string& program, const std::function<int()>& body,
                        const std::string& out_of_memory_hint) {
  const char* p = program.c_str();
  try {
    return body();
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s: error: %s\n", p, e.what());
    return 2;
  } catch (const SimulationError& e) {
    std::fprintf(stderr, "%s: simulation failed: %s\n", p, e.what());
    return 3;
  } catch (const OutputError& e) {
    std::fprintf(stderr, "%s: run failed: %s\n", p, e.what());
    return 3;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "%s: run failed: out of memory%s\n", p,
                 out_of_memory_hint.empty() ? "" : (" (" + out_of_memory_hint + ")").c_str());
    return 3;
  } catch (const std::exception& e) {
    // Not an error the program knows: a bug, reported as such, but no abort.
    std::fprintf(stderr, "%s: internal error: %s\n", p, e.what());
    return 3;
  }
}

}  // namespace femxdem
