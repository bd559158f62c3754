find_package(Catch2 2 REQUIRED)
include(Catch)
add_library(femxdem_catch_main STATIC catch_main.cpp)
femxdem_warnings(femxdem_catch_main)
target_link_libraries(femxdem_catch_main PUBLIC Catch2::Catch2)

# Test sources are globbed, unlike the libraries' (engine/CMakeLists.txt):
# every file in unit/ (cli/*.sh, mpi/*.sh, render/*_test.cpp, fuzz/) is a
# test, and a test left out of a list would silently not run.
file(GLOB FEMXDEM_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(femxdem_unit_tests ${FEMXDEM_UNIT_TESTS})
femxdem_warnings(femxdem_unit_tests)
target_link_libraries(femxdem_unit_tests PRIVATE femxdem_engine femxdem_engine_internal femxdem_catch_main)
target_compile_definitions(femxdem_unit_tests PRIVATE FEMXDEM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
# A test name with ";" is split by ctest into names that match nothing: such
# a test would pass without running. "No test cases matched" fails it.
# Labels (ctest -L NAME): unit, cli, mpi, gl (a GL context: frames, the
# explorer), arch (the module rules, the docs' links), fuzz, slow. The cases
# Catch tags [slow] (whole femxdem-tiny runs) are discovered apart and get
# the labels unit and slow, so that `ctest --preset quick` (-L unit -LE slow)
# is the edit-test loop and `ctest -L unit` still runs every case.
catch_discover_tests(femxdem_unit_tests TEST_SPEC "~[slow]" PROPERTIES TIMEOUT 600
                     FAIL_REGULAR_EXPRESSION "No test cases matched" LABELS unit)
catch_discover_tests(femxdem_unit_tests TEST_SPEC "[slow]" TEST_LIST femxdem_unit_slow_tests
                     PROPERTIES TIMEOUT 600 FAIL_REGULAR_EXPRESSION "No test cases matched")
# Catch's discovery splits a list-valued property ("unit;slow" would become
# LABELS unit and a property named slow), so the two labels are set by a
# script ctest reads after the discovered tests, on the list discovery made.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/femxdem_unit_slow_labels.cmake
     "if(DEFINED femxdem_unit_slow_tests)\n"
     "  set_tests_properties(\${femxdem_unit_slow_tests} PROPERTIES LABELS \"unit;slow\")\n"
     "endif()\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
             ${CMAKE_CURRENT_BINARY_DIR}/femxdem_unit_slow_labels.cmake)

# Command-line tests drive the real binary: exit codes, messages, files left behind.
file(GLOB FEMXDEM_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(script ${FEMXDEM_CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  # render_*.sh draw frames: they need the headless renderer (headless/CMakeLists.txt).
  if(name MATCHES "^render_" AND NOT TARGET femxdem_offscreen)
    continue()
  endif()
  add_test(NAME cli.${name} COMMAND bash ${script} $<TARGET_FILE:femxdem> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.${name} PROPERTIES TIMEOUT 600 LABELS cli)
endforeach()

# The engine threads with #pragma omp only (engine/CMakeLists.txt): an omp_*
# call or <omp.h> under engine/ fails this test. The second test runs the
# check on a fixture with such a call and passes only if the check names it,
# so that a check that sees nothing cannot pass unnoticed.
# The module layers of docs/architecture.md: no include goes up or sideways,
# no front end includes the engine's private headers.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME architecture.module_graph
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/arch/module_graph.py ${PROJECT_SOURCE_DIR})
add_test(NAME engine.no_omp_calls
  COMMAND ${CMAKE_COMMAND} -DDIR=${PROJECT_SOURCE_DIR}/engine
          -P ${PROJECT_SOURCE_DIR}/engine/check_no_omp_calls.cmake)
add_test(NAME engine.no_omp_calls_detected
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/data/omp_rule
          -P ${PROJECT_SOURCE_DIR}/engine/check_no_omp_calls.cmake)
# Every relative link to a docs page (and its #anchor) resolves, in the docs
# and in the settings tables' doc strings that become docs/scenes.md rows; the
# second test runs the check on a fixture with a broken link and a moved
# anchor and passes only if it names both.
add_test(NAME architecture.doc_links
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/arch/doc_links.py ${PROJECT_SOURCE_DIR})
add_test(NAME architecture.doc_links_detected
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/arch/doc_links.py
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/doc_links)
set_tests_properties(architecture.doc_links_detected PROPERTIES
  PASS_REGULAR_EXPRESSION "other\\.md#moved-away: no such heading.*missing\\.md: no such page")
set_tests_properties(architecture.module_graph engine.no_omp_calls engine.no_omp_calls_detected
                     architecture.doc_links architecture.doc_links_detected
                     PROPERTIES LABELS arch)
set_tests_properties(engine.no_omp_calls_detected PROPERTIES
  PASS_REGULAR_EXPRESSION "calls_omp\\.cpp:5: #include <omp\\.h>.*calls_omp\\.cpp:8: omp_set_num_threads")

add_subdirectory(render)
add_subdirectory(fuzz)

# MPI tests (tests/mpi/*.sh): femxdem under mpirun on loopback, only when it
# is built with MPI ranks (headless/CMakeLists.txt). Short: femxdem-tiny.
if(FEMXDEM_WITH_MPI)
  file(GLOB FEMXDEM_MPI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mpi/*.sh)
  foreach(script ${FEMXDEM_MPI_TESTS})
    get_filename_component(name ${script} NAME_WE)
    add_test(NAME mpi.${name} COMMAND bash ${script} $<TARGET_FILE:femxdem> ${PROJECT_SOURCE_DIR})
    # Root in CI containers: OpenMPI refuses it unless told.
    set(frames 0)
    if(TARGET femxdem_offscreen)
      set(frames 1)  # bit_identity.sh compares a frame too
    endif()
    set(mpi_env "FEMXDEM_MPIRUN=${MPIEXEC_EXECUTABLE};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;FEMXDEM_TEST_FRAMES=${frames}")
    set(mpi_timeout 300)
    if(FEMXDEM_SANITIZE)
      set(mpi_timeout 900)  # a debug, sanitized femxdem is several times slower
      # The debug-asan-mpi preset: OpenMPI's own unfreed allocations are not
      # femxdem's leaks (tests/mpi/lsan.supp). The slow unwinder gives their
      # stacks the MPI frames the suppressions match; the components stay
      # loaded so that those frames have module names.
      list(APPEND mpi_env "ASAN_OPTIONS=fast_unwind_on_malloc=0"
        "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/mpi/lsan.supp"
        "OMPI_MCA_mca_base_component_disable_dlclose=1")
    endif()
    set_tests_properties(mpi.${name} PROPERTIES TIMEOUT ${mpi_timeout} ENVIRONMENT "${mpi_env}"
                         LABELS mpi)
  endforeach()
endif()
