find_package(Catch2 2 REQUIRED)
include(Catch)
add_library(femxdem_catch_main STATIC catch_main.cpp)
target_link_libraries(femxdem_catch_main PUBLIC Catch2::Catch2)

file(GLOB FEMXDEM_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(femxdem_unit_tests ${FEMXDEM_UNIT_TESTS})
target_link_libraries(femxdem_unit_tests PRIVATE femxdem_engine femxdem_engine_internal femxdem_catch_main)
target_compile_definitions(femxdem_unit_tests PRIVATE FEMXDEM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
catch_discover_tests(femxdem_unit_tests PROPERTIES TIMEOUT 600)

# Command-line tests drive the real binary: exit codes, messages, files left behind.
file(GLOB FEMXDEM_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(script ${FEMXDEM_CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  # render_*.sh draw frames: they need the headless renderer (headless/CMakeLists.txt).
  if(name MATCHES "^render_" AND NOT TARGET femxdem_offscreen)
    continue()
  endif()
  add_test(NAME cli.${name} COMMAND bash ${script} $<TARGET_FILE:femxdem> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.${name} PROPERTIES TIMEOUT 600)
endforeach()
add_subdirectory(render)
add_subdirectory(fuzz)
