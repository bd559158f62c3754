# The speed-accuracy study (docs/speed-accuracy.md) as its own library and
# program, femxdem-tradeoff: a study, not part of the model. It runs study
# points side by side on its own threads, each pinned to one OpenMP thread
# with omp_set_num_threads, which the engine must not call
# (engine/CMakeLists.txt), and writes markdown and plots. Outside
# femxdem_engine and femxdem, so neither the runner nor the browser build
# (gui/web/), which compiles the engine, carries it.
find_package(Threads REQUIRED)
add_library(femxdem_tradeoff STATIC src/report.cpp src/results_io.cpp src/run.cpp src/study.cpp)
target_include_directories(femxdem_tradeoff PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(femxdem_tradeoff PUBLIC femxdem_engine PRIVATE OpenMP::OpenMP_CXX Threads::Threads)
femxdem_warnings(femxdem_tradeoff)

add_executable(femxdem-tradeoff main.cpp)
target_link_libraries(femxdem-tradeoff PRIVATE femxdem_tradeoff CLI11::CLI11 OpenMP::OpenMP_CXX)
# The Pareto plot is drawn headless by the shared renderer when it is built
# (headless/offscreen); without it the study writes its tables and says so.
if(TARGET femxdem_offscreen)
  target_link_libraries(femxdem-tradeoff PRIVATE femxdem_offscreen)
  target_compile_definitions(femxdem-tradeoff PRIVATE FEMXDEM_HAVE_OFFSCREEN=1)
endif()
femxdem_warnings(femxdem-tradeoff)

# Its unit tests (the closed-form pieces), run by ctest with the others as
# tradeoff.* (`ctest -R tradeoff`), and the program's smoke test.
if(FEMXDEM_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  include(Catch)
  add_executable(femxdem_tradeoff_tests tests/tradeoff_test.cpp)
  # femxdem_catch_main: tests/CMakeLists.txt.
  target_link_libraries(femxdem_tradeoff_tests PRIVATE femxdem_tradeoff femxdem_catch_main)
  femxdem_warnings(femxdem_tradeoff_tests)
  # Debian's Catch2 2 splits a test name at ";" into ctest tests that match no
  # test case and pass having run nothing: such a test fails here instead.
  catch_discover_tests(femxdem_tradeoff_tests TEST_PREFIX "tradeoff."
    PROPERTIES TIMEOUT 600 FAIL_REGULAR_EXPRESSION "No test cases matched" LABELS unit)
  add_test(NAME cli.tradeoff_smoke
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/smoke.sh $<TARGET_FILE:femxdem-tradeoff> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.tradeoff_smoke PROPERTIES TIMEOUT 600 LABELS cli)
endif()
