add_library(erosion_sweeps
  sweep_spec.cpp
  resolution_presets.cpp
  expand.cpp
  executor.cpp
  h5_util.cpp
  case_store.cpp
  stats.cpp
  reduce.cpp
  results_writer.cpp
  run_sweep.cpp
  progress.cpp
  snapshot_writer.cpp
  report.cpp
  checks.cpp
)
target_include_directories(erosion_sweeps PUBLIC ${CMAKE_SOURCE_DIR} ${HDF5_INCLUDE_DIRS})
target_link_libraries(erosion_sweeps PUBLIC erosion_engine ${HDF5_CXX_LIBRARIES} ${HDF5_LIBRARIES}
                      nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX Threads::Threads)
add_dependencies(erosion_sweeps erosion_git_version)
target_include_directories(erosion_sweeps PRIVATE ${CMAKE_BINARY_DIR}/generated)

add_executable(erosion main.cpp)
target_link_libraries(erosion PRIVATE erosion_sweeps CLI11::CLI11)
target_compile_definitions(erosion PRIVATE EROSION_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
