# cmake -DDIR=<folder> -P check_no_omp_calls.cmake: fails, naming the file
# and line, if a C++ source under the folder calls the OpenMP runtime
# (omp_*(...)) or includes <omp.h>. The engine threads with #pragma omp only
# (engine/CMakeLists.txt): without OpenMP the pragmas vanish and the same code
# runs on one thread, which is how the browser build compiles it; a runtime
# call would not compile there, and setting the thread count is the caller's
# business (the CLI's --threads, the trade study). Line comments are ignored,
# so that a comment may name the functions it avoids.
if(NOT IS_DIRECTORY "${DIR}")
  message(FATAL_ERROR "usage: cmake -DDIR=<folder> -P check_no_omp_calls.cmake (DIR='${DIR}')")
endif()
file(GLOB_RECURSE files "${DIR}/*.cpp" "${DIR}/*.hpp" "${DIR}/*.h" "${DIR}/*.inc")
set(bad "")
foreach(f ${files})
  file(READ "${f}" text)
  if(NOT text MATCHES "omp_|omp\\.h")
    continue()
  endif()
  # Split into lines as a CMake list. Semicolons, brackets and backslashes
  # would split or join list items (an unbalanced "[" hides every ";" up to
  # the next "]"), so they are replaced first; none of them is in a match.
  string(REPLACE ";" "," text "${text}")
  string(REPLACE "[" "(" text "${text}")
  string(REPLACE "]" ")" text "${text}")
  string(REPLACE "\\" "/" text "${text}")
  string(REPLACE "\n" ";" lines "${text}")
  set(n 0)
  foreach(line IN LISTS lines)
    math(EXPR n "${n} + 1")
    string(REGEX REPLACE "//.*$" "" code "${line}")
    if(code MATCHES "(^|[^A-Za-z0-9_])omp_[A-Za-z0-9_]*[ \t]*\\(" OR code MATCHES "#[ \t]*include[ \t]*[<\"]omp\\.h[>\"]")
      string(STRIP "${line}" shown)
      string(APPEND bad "  ${f}:${n}: ${shown}\n")
    endif()
  endforeach()
endforeach()
list(LENGTH files count)
if(bad)
  message(FATAL_ERROR "OpenMP runtime calls where only #pragma omp is allowed:\n${bad}")
endif()
message(STATUS "check_no_omp_calls: ${count} files, no omp_* call, no <omp.h>")
