# The speed-accuracy study (`femxdem bench tradeoff`, docs/speed-accuracy.md)
# as its own library: a study, not part of the model. It runs study points
# side by side on its own threads, each pinned to one OpenMP thread with
# omp_set_num_threads, which the engine must not call (engine/CMakeLists.txt),
# and writes markdown and plots. Outside femxdem_engine, so the browser build
# (gui/web/), which compiles the engine, never compiles it.
find_package(Threads REQUIRED)
add_library(femxdem_tradeoff STATIC src/report.cpp src/results_io.cpp src/run.cpp src/study.cpp)
target_include_directories(femxdem_tradeoff PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(femxdem_tradeoff PUBLIC femxdem_engine PRIVATE OpenMP::OpenMP_CXX Threads::Threads)

# Its unit tests (the closed-form pieces), run by ctest with the others as
# tradeoff.* (`ctest -R tradeoff`).
if(FEMXDEM_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  include(Catch)
  add_executable(femxdem_tradeoff_tests tests/tradeoff_test.cpp)
  # femxdem_catch_main: tests/CMakeLists.txt.
  target_link_libraries(femxdem_tradeoff_tests PRIVATE femxdem_tradeoff femxdem_catch_main)
  # Debian's Catch2 2 splits a test name at ";" into ctest tests that match no
  # test case and pass having run nothing: such a test fails here instead.
  catch_discover_tests(femxdem_tradeoff_tests TEST_PREFIX "tradeoff."
    PROPERTIES TIMEOUT 600 FAIL_REGULAR_EXPRESSION "No test cases matched" LABELS unit)
endif()
