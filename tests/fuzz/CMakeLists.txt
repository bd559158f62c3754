# The CLI fuzzer (fuzz.hpp): mutated scenes, packings, checkpoints, run-folder
# journals and CSV files, output paths that are FIFOs or symlinks, and
# explorer options, through the real femxdem and femxdem-explorer binaries. `ctest -R fuzz` runs a fixed-seed sample that
# fits in about a minute on two cores (fewer cases under the sanitizers,
# which make each run 3 to 5 times slower); bench/fuzz.sh runs more.
file(GLOB FEMXDEM_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(femxdem_fuzz ${FEMXDEM_FUZZ_SOURCES})
femxdem_warnings(femxdem_fuzz)
target_link_libraries(femxdem_fuzz PRIVATE femxdem_engine CLI11::CLI11)
if(FEMXDEM_SANITIZE)
  set(FEMXDEM_FUZZ_CASES 120)
else()
  set(FEMXDEM_FUZZ_CASES 400)
endif()
set(FEMXDEM_FUZZ_EXPLORER "")
if(TARGET femxdem-explorer)
  set(FEMXDEM_FUZZ_EXPLORER --explorer $<TARGET_FILE:femxdem-explorer>)
endif()
add_test(NAME fuzz.cli COMMAND femxdem_fuzz --bin $<TARGET_FILE:femxdem> ${FEMXDEM_FUZZ_EXPLORER}
                               --cases ${FEMXDEM_FUZZ_CASES} --seed 16 --jobs 2)
set_tests_properties(fuzz.cli PROPERTIES TIMEOUT 600 LABELS "fuzz;slow")
