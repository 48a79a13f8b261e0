# libmthrl_core: the SDK every plugin links, and the host binary `mthrl`.

set(core_sources
    src/config/key_spec.cpp
    src/config/settings.cpp
    src/config/error.cpp
    src/config/source.cpp
    src/config/yaml_tree.cpp
    src/config/composer.cpp
    src/config/resolved.cpp
    src/config/scalar.cpp
    src/config/schema.cpp
    src/config/suggest.cpp
    src/bounds.cpp
    src/interfaces.cpp
    src/param_layout.cpp
    src/plugin.cpp
    src/io/atomic_file.cpp
    src/io/json.cpp
    src/io/csv_columns.cpp
    src/io/read_file.cpp
    src/handshake_check.cpp
    src/registry.cpp
    src/scene.cpp)

# Sub-areas of the core list their own sources.
set(MTHRL_NN_SOURCES "")
set(MTHRL_DRIVING_SOURCES "")
set(MTHRL_GUIDANCE_SOURCES "")
set(MTHRL_RL_SOURCES "")
set(MTHRL_RUNNER_SOURCES "")
set(MTHRL_METRICS_SOURCES "")
set(MTHRL_TRACE_SOURCES "")
set(MTHRL_HIGHD_SOURCES "")
include(src/nn/sources.cmake OPTIONAL)
include(src/driving/sources.cmake OPTIONAL)
include(src/guidance/sources.cmake OPTIONAL)
include(src/rl/sources.cmake OPTIONAL)
include(src/runner/sources.cmake OPTIONAL)
include(src/metrics/sources.cmake OPTIONAL)
include(src/trace/sources.cmake OPTIONAL)
include(src/highd/sources.cmake OPTIONAL)

add_library(mthrl_core SHARED ${core_sources} ${MTHRL_NN_SOURCES} ${MTHRL_DRIVING_SOURCES}
                              ${MTHRL_GUIDANCE_SOURCES} ${MTHRL_RL_SOURCES} ${MTHRL_RUNNER_SOURCES}
                              ${MTHRL_METRICS_SOURCES} ${MTHRL_TRACE_SOURCES} ${MTHRL_HIGHD_SOURCES})
add_library(mthrl::core ALIAS mthrl_core)
target_include_directories(mthrl_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mthrl_core PUBLIC mthrl_flags Eigen3::Eigen Boost::headers fmt::fmt
                                 PRIVATE yaml-cpp ${CMAKE_DL_LIBS})
set_target_properties(mthrl_core PROPERTIES OUTPUT_NAME mthrl_core)

# The commit the host is built from, recorded by `mthrl sweep` in every run directory: regenerated
# at every build (the script rewrites the source only when the commit changes).
set(mthrl_build_commit_source ${PROJECT_BINARY_DIR}/generated/build_commit.cpp)
add_custom_target(mthrl_build_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${mthrl_build_commit_source}
          -P ${PROJECT_SOURCE_DIR}/cmake/build_commit.cmake
  BYPRODUCTS ${mthrl_build_commit_source}
  COMMENT "Recording the build's commit")

# The replay page of `mthrl view`, compiled in from its HTML (reconfigured when it changes).
set(mthrl_viewer_page_source ${PROJECT_BINARY_DIR}/generated/viewer_page.cpp)
file(READ host/viewer/replay.html MTHRL_VIEWER_PAGE)
configure_file(host/viewer/viewer_page.cpp.in ${mthrl_viewer_page_source} @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS host/viewer/replay.html)

add_executable(mthrl host/main.cpp host/cli_eval.cpp host/cli_plugins.cpp host/cli_train.cpp
                     host/cli_validate.cpp host/cli_sweep.cpp host/host_context.cpp
                     host/run_setup.cpp host/child_process.cpp host/sweep_file.cpp
                     host/sweep_plan.cpp host/sweep_run.cpp host/sweep_progress.cpp
                     host/sweep_workers.cpp host/sweep_aggregate.cpp host/cli_view.cpp
                     host/cli_plot.cpp host/plot_data.cpp host/cli_tensorboard.cpp
                     host/tfevents.cpp host/stop_request.cpp host/run_lock.cpp
                     ${mthrl_viewer_page_source} ${mthrl_build_commit_source})
add_dependencies(mthrl mthrl_build_commit)
target_link_libraries(mthrl PRIVATE mthrl::core CLI11::CLI11)
target_include_directories(mthrl PRIVATE host)  # the generated page includes viewer/...
# The Open MPI backend of `mthrl sweep`, when MPI was found.
if(MPI_CXX_FOUND)
  target_sources(mthrl PRIVATE host/sweep_mpi.cpp)
  target_link_libraries(mthrl PRIVATE MPI::MPI_CXX)
  target_compile_definitions(mthrl PRIVATE MTHRL_WITH_MPI=1)
endif()
target_compile_definitions(mthrl PRIVATE MTHRL_VERSION="${PROJECT_VERSION}")
set_target_properties(mthrl PROPERTIES BUILD_RPATH "$ORIGIN/../lib" INSTALL_RPATH "$ORIGIN/../lib")
add_dependencies(mthrl mthrl_plugins)
