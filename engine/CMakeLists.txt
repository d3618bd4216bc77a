# In layer order: each directory uses only those above it (api types: all).
add_library(erosion_engine
  api/case_types.cpp
  api/material_data.cpp
  materials/material_model.cpp
  materials/material_path.cpp
  sph/particles.cpp
  sph/artificial_stress.cpp
  sph/fragments.cpp
  sph/lattice.cpp
  sph/neighbour_list.cpp
  sph/nonlocal_damage.cpp
  sph/pair_sums.cpp
  sph/sph_body.cpp
  fe/hex_mesh.cpp
  fe/nested_mesh.cpp
  fe/fe_body.cpp
  contact/sphere_contact.cpp
  coupling/tie.cpp
  integrate/explicit_loop.cpp
  models/finnie.cpp
  models/bitter.cpp
  models/ode_impact.cpp
  models/sundials_ode.cpp
  scene/impact_pattern.cpp
  scene/active_region.cpp
  scene/scene_plan.cpp
  scene/case_outputs.cpp
  scene/snapshot_builder.cpp
  scene/target_model.cpp
  scene/impact_run.cpp
  driver/run_case.cpp
)
# The AVX2 element block and SPH pair sums pass 32-byte vectors between helpers of internal
# linkage only, so GCC's note that their ABI differs without AVX is moot. No fused
# multiply-add contraction: the AVX-512 paths must give the portable path's bits. The pair
# sums' square roots need no errno (their arguments are squared distances).
set_source_files_properties(fe/fe_body.cpp PROPERTIES COMPILE_OPTIONS "-Wno-psabi;-ffp-contract=off")
set_source_files_properties(sph/pair_sums.cpp PROPERTIES COMPILE_OPTIONS "-Wno-psabi;-ffp-contract=off;-fno-math-errno")
target_include_directories(erosion_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(erosion_engine
  PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX
  PRIVATE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunnonlinsolfixedpoint_shared)
