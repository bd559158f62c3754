# The engine: DEM volume element, FEM, coupling, analysis and frame data.
# No GL, no GUI: everything here is testable headless.
file(GLOB_RECURSE FEMXDEM_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(femxdem_engine STATIC ${FEMXDEM_ENGINE_SOURCES})
target_include_directories(femxdem_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# The batched DEM kernels must compute the reference kernels' bits
# (femxdem/dem/kernel.hpp): no fused multiply-add in their AVX clones, and no
# errno from sqrt and no trapping division, which would keep them out of the
# vector loop (none of these changes a value).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" OR CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set_source_files_properties(
    ${CMAKE_CURRENT_SOURCE_DIR}/src/dem/forces_batched.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/src/dem/integrate_batched.cpp
    PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-fno-math-errno;-fno-trapping-math")
endif()
# Internal headers (engine/src/<module>/*.hpp) are private to the library:
# its tests reach them through femxdem_engine_internal, as Box2D's tests do.
target_include_directories(femxdem_engine PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
add_library(femxdem_engine_internal INTERFACE)
target_include_directories(femxdem_engine_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(femxdem_engine PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
# OpenMP threads the loops over elements and Gauss points (#pragma omp only,
# no omp_* calls, so without it the engine is the same code on one thread:
# the browser build, gui/web/). The test engine.no_omp_calls
# (check_no_omp_calls.cmake) holds the engine to it; what sets thread counts
# lives with its caller (headless/, bench/tradeoff/).
if(TARGET OpenMP::OpenMP_CXX)
  target_link_libraries(femxdem_engine PUBLIC OpenMP::OpenMP_CXX)
endif()
# Scenes and presets embedded at build time so the program runs with no file:
# assets/<DIR>/*.json become generated/embedded_<DIR>.inc.
set(FEMXDEM_EMBED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${FEMXDEM_EMBED_DIR})
function(femxdem_embed_json_dir dir)
  file(GLOB files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assets/${dir}/*.json)
  add_custom_command(
    OUTPUT ${FEMXDEM_EMBED_DIR}/embedded_${dir}.inc
    COMMAND ${CMAKE_COMMAND} -DOUT=${FEMXDEM_EMBED_DIR}/embedded_${dir}.inc
            -DSCENE_DIR=${PROJECT_SOURCE_DIR}/assets/${dir}
            -P ${PROJECT_SOURCE_DIR}/engine/embed_scenes.cmake
    DEPENDS ${files} ${PROJECT_SOURCE_DIR}/engine/embed_scenes.cmake
    COMMENT "Embedding ${dir}")
endfunction()
femxdem_embed_json_dir(scenes)
femxdem_embed_json_dir(presets)
add_custom_target(femxdem_embedded_scenes DEPENDS ${FEMXDEM_EMBED_DIR}/embedded_scenes.inc
                                                  ${FEMXDEM_EMBED_DIR}/embedded_presets.inc)
add_dependencies(femxdem_engine femxdem_embedded_scenes)
target_include_directories(femxdem_engine PRIVATE ${FEMXDEM_EMBED_DIR})
# Eigen must not thread on its own: results must not depend on the threads.
target_compile_definitions(femxdem_engine PUBLIC EIGEN_DONT_PARALLELIZE)
