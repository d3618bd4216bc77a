include(Catch)

add_executable(erosion_tests
  test_main.cpp
  unit/test_closed_form.cpp
  unit/test_ode_impact.cpp
  unit/test_stats_fit.cpp
  unit/test_steady_state.cpp
  unit/test_impact_pattern.cpp
  unit/test_checkpoint.cpp
  unit/test_active_region.cpp
  unit/test_cfd_export.cpp
  unit/test_multi_fidelity.cpp
  unit/test_spec_expand.cpp
  unit/test_spec_schema.cpp
  unit/test_case_store.cpp
  unit/test_report.cpp
  unit/test_case_warnings.cpp
  unit/test_material_model.cpp
  unit/test_sph.cpp
  unit/test_artificial_stress.cpp
  unit/test_nonlocal_damage.cpp
  unit/test_fe.cpp
  unit/test_fe_oblique_dampers.cpp
  unit/test_nested_mesh.cpp
  unit/test_subcycle.cpp
  unit/test_hourglass_case.cpp
  unit/test_coupling.cpp
  unit/test_case_outputs.cpp
  unit/test_impact_run.cpp
  unit/test_crack_band.cpp
  unit/test_crack_band_bar.cpp
)
target_link_libraries(erosion_tests PRIVATE erosion_sweeps Catch2::Catch2)
target_compile_definitions(erosion_tests PRIVATE EROSION_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# Tests run side by side (ctest -j): one core each, and OpenMP threads that
# sleep rather than spin while they wait. (Two spinning two-thread tests on
# two cores ran up to 20x slower: the fe case at 500 m/s took 865 s instead of 40 s.)
set(EROSION_TEST_ENV "EROSION_CORES=1;OMP_NUM_THREADS=1;OMP_WAIT_POLICY=PASSIVE")
# (Catch2's test discovery passes one value only; scripts/test exports all three.)
catch_discover_tests(erosion_tests PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1")

# Command-line and whole-sweep tests: exit codes, bad specs, resume after kill -9.
set(EROSION_BIN $<TARGET_FILE:erosion>)
add_test(NAME cli.validate_and_bad_specs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/cli_test.sh ${EROSION_BIN} ${CMAKE_SOURCE_DIR})
add_test(NAME sweep.resume_after_kill
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/resume_test.sh ${EROSION_BIN} ${CMAKE_SOURCE_DIR})
# The schemas on their own (fast): valid draft 2020-12, every spec under cases/
# valid, every bad spec rejected by the schema or, if semantic-*, accepted.
add_test(NAME schema.specs_and_bad_specs
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/schema/check_schemas.py ${CMAKE_SOURCE_DIR})
# docs/spec-reference.md is generated from the schema; fails when it is stale.
add_test(NAME spec.reference_up_to_date
         COMMAND bash -c "t=$(mktemp) && /usr/bin/python3 \"$0/scripts/spec-reference\" -o $t && diff -u \"$0/docs/spec-reference.md\" $t; rc=$?; rm -f $t; exit $rc" ${CMAKE_SOURCE_DIR})
add_test(NAME sweep.schemas_and_summary
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/schema_test.sh ${EROSION_BIN} ${CMAKE_SOURCE_DIR})

# Verification specs: each carries its own checks; `erosion run` exits non-zero if one fails.
foreach(spec sph-hertz sph-ti64-75 fe-hertz fe-ti64-75 sph-fe-ti64-75 crack-band-ti64-105 fe-hertz-subcycled
             sph-fe-hertz-nested-subcycled)
  add_test(NAME verify.${spec}
           COMMAND bash -c "d=$(mktemp -d) && $<TARGET_FILE:erosion> run ${CMAKE_SOURCE_DIR}/cases/verify/${spec}.json -o $d -j 1 -q --no-plots; rc=$?; rm -rf $d; exit $rc")
endforeach()

# Hertz on sph-fe at two resolutions: each passes its checks, and the error falls.
add_test(NAME verify.sph_fe_hertz_converges
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/hertz_convergence_test.sh ${EROSION_BIN} ${CMAKE_SOURCE_DIR})

# Where methods fail: the fe tier's border at 500 m/s, the sph tier past it.
add_test(NAME stability.fe_fails_sph_completes_500
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/stability_test.sh ${EROSION_BIN} ${CMAKE_SOURCE_DIR})

# The borders of the stability map: one point inside and one outside per tier.
add_test(NAME stability.map_borders
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/stability_map_border_test.sh ${EROSION_BIN} ${CMAKE_SOURCE_DIR})

# A coarse five-impact erosion case end to end: rate, energy, slope, determinism, ParaView file.
add_test(NAME erosion.five_impacts_coarse
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/erosion_case_test.sh ${EROSION_BIN} ${CMAKE_SOURCE_DIR})

# The steady-state measure end to end on a small sph patch study with two replicates.
add_test(NAME erosion.patch_steady_state
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/patch_steady_test.sh ${EROSION_BIN} ${CMAKE_SOURCE_DIR})

# Per-impact checkpoints: kill -9 mid-case, rerun, the same summary; a finished case extended.
# Cases across MPI ranks (skipped, code 77, in a build without MPI or on a machine without mpirun).
add_test(NAME sweep.mpi_ranks
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/mpi_test.sh ${EROSION_BIN} ${CMAKE_SOURCE_DIR})
set_tests_properties(sweep.mpi_ranks PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME sweep.checkpoint_resume_after_kill
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/checkpoint_resume_test.sh ${EROSION_BIN} ${CMAKE_SOURCE_DIR})

# The economy table's verdict rule (scripts/economy.py), on hand-made measures.
add_test(NAME scripts.economy_verdicts
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_economy_verdicts.py)

# The study plots (scripts/plot_study.py) on a hand-made sph study: --case ID writes its own file and a bad id
# writes nothing, the mass-loss subtitle only on mass/rate plots, ug axes, the residual-stress zoom and mean.
add_test(NAME scripts.plot_study_case_and_axes
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_plot_study.py)

# scripts/convergence-report on hand-made runs: observed order 2 and Richardson value 10 of f = 10 + h^2,
# no order for non-monotone differences, no rows from a point of one run only, the figure beside the report.
add_test(NAME scripts.convergence_report
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_convergence_report.py)

# The include structure: engine/ in layers without a cycle, sweeps/ through the api only.
add_test(NAME structure.layers COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/check-layers ${CMAKE_SOURCE_DIR})

get_property(erosion_script_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${erosion_script_tests} PROPERTIES ENVIRONMENT "${EROSION_TEST_ENV}")
