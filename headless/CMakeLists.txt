# femxdem: the batch runner (run, prepare, bench; later render and report).
file(GLOB FEMXDEM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(femxdem ${FEMXDEM_CLI_SOURCES})
target_link_libraries(femxdem PRIVATE femxdem_engine CLI11::CLI11)
