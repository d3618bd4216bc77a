add_library(erosion_engine
  io/material_json.cpp
  materials/material_data.cpp
  materials/material_model.cpp
  materials/material_path.cpp
  models/finnie.cpp
  models/bitter.cpp
  models/ode_impact.cpp
  models/sundials_ode.cpp
  api/run_case.cpp
  api/impact_pattern.cpp
  io/json_reader.cpp
  sph/particles.cpp
  sph/neighbour_list.cpp
  sph/nonlocal_damage.cpp
  sph/sph_solver.cpp
  sph/pair_sums.cpp
  sph/lattice.cpp
  scene/discrete_impacts.cpp
  scene/scene_plan.cpp
  scene/case_outputs.cpp
  scene/snapshot_builder.cpp
  fe/hex_mesh.cpp
  fe/fe_body.cpp
  coupling/tied_fe_body.cpp
)
# The AVX2 element block and SPH pair sums pass 32-byte vectors between helpers of internal
# linkage only, so GCC's note that their ABI differs without AVX is moot.
set_source_files_properties(fe/fe_body.cpp sph/pair_sums.cpp PROPERTIES COMPILE_OPTIONS -Wno-psabi)
target_include_directories(erosion_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(erosion_engine
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX
  PRIVATE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunnonlinsolfixedpoint_shared)
