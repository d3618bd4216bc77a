# The spec's schemas, compiled in (sweeps/embedded_schemas.hpp): one
# generated source per schema file, rebuilt when the file changes.
set(EROSION_SCHEMA_SOURCES)
foreach(pair "sweep_spec_schema_text:sweep-spec" "material_schema_text:material")
  string(REPLACE ":" ";" pair ${pair})
  list(GET pair 0 function)
  list(GET pair 1 schema)
  set(source ${CMAKE_BINARY_DIR}/generated/${function}.cpp)
  set(file ${CMAKE_SOURCE_DIR}/results-schema/${schema}.schema.json)
  add_custom_command(
    OUTPUT ${source}
    COMMAND ${CMAKE_COMMAND} -DOUT=${source} -DNAME=${function} -DFILE=${file}
            -P ${CMAKE_SOURCE_DIR}/cmake/embed_json.cmake
    DEPENDS ${file} ${CMAKE_SOURCE_DIR}/cmake/embed_json.cmake
    COMMENT "embedding results-schema/${schema}.schema.json")
  list(APPEND EROSION_SCHEMA_SOURCES ${source})
endforeach()

add_library(erosion_sweeps
  json_reader.cpp
  material_json.cpp
  ${EROSION_SCHEMA_SOURCES}
  schema_validator.cpp
  schema_explain.cpp
  closest_key.cpp
  spec_schema.cpp
  spec_rules.cpp
  material_search.cpp
  sweep_spec.cpp
  resolution_presets.cpp
  expand.cpp
  case_observer.cpp
  executor.cpp
  h5_util.cpp
  case_store.cpp
  durable_file.cpp
  cfd_export.cpp
  multi_fidelity.cpp
  checkpoint_store.cpp
  stats.cpp
  steady_state.cpp
  reduce.cpp
  results_writer.cpp
  run_sweep.cpp
  mpi_launch.cpp
  progress.cpp
  snapshot_writer.cpp
  report.cpp
  checks.cpp
)
target_include_directories(erosion_sweeps PUBLIC ${CMAKE_SOURCE_DIR} ${HDF5_INCLUDE_DIRS})
target_link_libraries(erosion_sweeps PUBLIC erosion_engine ${HDF5_CXX_LIBRARIES} ${HDF5_LIBRARIES}
                      nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX Threads::Threads)
add_dependencies(erosion_sweeps erosion_git_version)

# MPI case scheduling (mpi_sweep.hpp) when CMake finds an MPI (Debian:
# libopenmpi-dev); without one the same binary runs one process, and refuses
# to run under an MPI launcher. -DEROSION_MPI=OFF builds without it.
option(EROSION_MPI "schedule a sweep's cases across MPI ranks when an MPI is found" ON)
if(EROSION_MPI)
  find_package(MPI COMPONENTS C)
endif()
if(EROSION_MPI AND MPI_C_FOUND)
  target_sources(erosion_sweeps PRIVATE mpi_sweep.cpp)
  target_link_libraries(erosion_sweeps PUBLIC MPI::MPI_C)
  message(STATUS "erosion: MPI case scheduling on (MPI ${MPI_C_VERSION})")
else()
  target_sources(erosion_sweeps PRIVATE mpi_sweep_none.cpp)
  message(STATUS "erosion: no MPI; one process per run")
endif()
set(EROSION_HAVE_MPI ${MPI_C_FOUND} PARENT_SCOPE)
target_include_directories(erosion_sweeps PRIVATE ${CMAKE_BINARY_DIR}/generated ${VALIJSON_INCLUDE_DIR})

# The `erosion` command: main.cpp dispatches to one cli/cmd_*.cpp per subcommand.
add_executable(erosion
  main.cpp
  cli/spec_input.cpp
  cli/cmd_validate.cpp
  cli/cmd_expand.cpp
  cli/cmd_plan.cpp
  cli/cmd_run.cpp
  cli/cmd_reduce.cpp
  cli/cmd_export.cpp
  cli/cmd_table.cpp
  cli/cmd_fit.cpp
  cli/cmd_plot.cpp
  cli/cmd_material_path.cpp
)
target_link_libraries(erosion PRIVATE erosion_sweeps CLI11::CLI11)
target_compile_definitions(erosion PRIVATE EROSION_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
