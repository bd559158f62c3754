// Not compiled: the fixture of the test engine.no_omp_calls_detected
// (tests/CMakeLists.txt), a source that breaks engine/check_no_omp_calls.cmake's
// rule, to show that the check sees a violation. The comment names
// omp_get_max_threads() without calling it and must not count.
#include <omp.h>

void pin() {
  omp_set_num_threads(1);
}
