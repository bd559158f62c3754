# The engine: DEM volume element, FEM, coupling, analysis, frame data and the
# report's figures.
# No GL, no GUI: everything here is testable headless.
# Sources listed by module, so that what the library is made of is read here
# and a stray file in src/ is not compiled in (a new file is added here, in
# its module's block).
add_library(femxdem_engine STATIC
  src/analysis/band.cpp
  src/analysis/band_width.cpp
  src/analysis/element_series.cpp
  src/analysis/ensemble.cpp
  src/analysis/fragments.cpp
  src/analysis/localisation.cpp
  src/analysis/observables.cpp
  src/analysis/run_data.cpp
  src/analysis/series.cpp
  src/coupling/committed_ve_store.cpp
  src/coupling/dem_material.cpp
  src/coupling/elastic_skip.cpp
  src/coupling/point_models.cpp
  src/coupling/ve_attempt_store.cpp
  src/coupling/ve_elastic.cpp
  src/coupling/ve_path.cpp
  src/coupling/ve_placement.cpp
  src/coupling/ve_work_ledger.cpp
  src/dem/biaxial.cpp
  src/dem/disc_incidence.cpp
  src/dem/driver.cpp
  src/dem/forces.cpp
  src/dem/forces_batched.cpp
  src/dem/integrate_batched.cpp
  src/dem/kernel.cpp
  src/dem/measures.cpp
  src/dem/model.cpp
  src/dem/neighbors.cpp
  src/dem/packing_io.cpp
  src/dem/prepare.cpp
  src/dem/state.cpp
  src/dem/state_io.cpp
  src/dem/step.cpp
  src/fem/acoustic.cpp
  src/fem/assembly.cpp
  src/fem/biaxial.cpp
  src/fem/biaxial_run.cpp
  src/fem/bifurcation.cpp
  src/fem/kinematics.cpp
  src/fem/linear_elastic.cpp
  src/fem/material.cpp
  src/fem/mesh.cpp
  src/fem/neo_hookean.cpp
  src/fem/newton.cpp
  src/fem/newton_attempt.cpp
  src/fem/newton_correction.cpp
  src/fem/newton_criteria.cpp
  src/fem/newton_refresh.cpp
  src/fem/non_coaxiality.cpp
  src/fem/output_csv.cpp
  src/fem/output_vtk.cpp
  src/fem/problem.cpp
  src/fem/q8.cpp
  src/fem/second_gradient.cpp
  src/fem/second_gradient_solver.cpp
  src/fem/step_control.cpp
  src/fem/tangent.cpp
  src/frame/analysis_views.cpp
  src/frame/frame_set.cpp
  src/frame/macro.cpp
  src/frame/pick.cpp
  src/frame/plot.cpp
  src/frame/plot_legend.cpp
  src/frame/plot_log.cpp
  src/frame/plot_pick.cpp
  src/frame/point_history.cpp
  src/frame/q8.cpp
  src/frame/run_view.cpp
  src/frame/step_journal.cpp
  src/frame/types.cpp
  src/frame/ve.cpp
  src/frame/ve_legend.cpp
  src/frame/ve_pick.cpp
  src/frame/view_zoom.cpp
  src/io/atomic_file.cpp
  src/io/checkpoint_format.cpp
  src/io/format_version.cpp
  src/io/json_text.cpp
  src/io/record_journal.cpp
  src/io/video.cpp
  src/io/zip_store.cpp
  src/report/figures.cpp
  src/run/checkpoint.cpp
  src/run/checkpoint_checks.cpp
  src/run/macro_memory.cpp
  src/run/macro_output.cpp
  src/run/macro_run.cpp
  src/run/memory_budget.cpp
  src/run/ve_keyframes.cpp
  src/run/ve_keyframes_replay.cpp
  src/run/ve_keyframes_output.cpp
  src/run/ve_paths.cpp
  src/run/ve_paths_output.cpp
  src/run/ve_replay.cpp
  src/scene/branch.cpp
  src/scene/fem_config.cpp
  src/scene/fingerprint.cpp
  src/scene/kind.cpp
  src/scene/macro_output_settings.cpp
  src/scene/macro_scene.cpp
  src/scene/presets.cpp
  src/scene/reader.cpp
  src/scene/registry.cpp
  src/scene/ve_scene.cpp
  src/exit_code.cpp
  src/settings_table.cpp)
femxdem_warnings(femxdem_engine)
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
