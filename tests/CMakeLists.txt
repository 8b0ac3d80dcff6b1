find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(dustsim_tests
  unit/test_material.cpp
  unit/test_contact_terms.cpp
  unit/test_jkr.cpp
  unit/test_cube_root.cpp
  unit/test_dt_springs.cpp
  unit/test_grain_radii.cpp
  unit/test_contact_model.cpp
  unit/test_contact_kernel.cpp
  unit/test_thread_schedule.cpp
  unit/test_spatial_order.cpp
  unit/test_neighbor.cpp
  unit/test_config.cpp
  unit/test_render.cpp
  unit/test_random.cpp
  unit/test_analysis.cpp
  unit/test_cluster_growth.cpp
  unit/test_aggregates.cpp
  unit/test_compaction.cpp
  unit/test_cluster_kinds.cpp
  unit/test_grain_file.cpp
  unit/test_snapshot_writers.cpp
  unit/test_lammps_dump.cpp
  unit/test_checkpoint_guards.cpp
  unit/test_study.cpp
  unit/test_report.cpp
  unit/test_outcome_table.cpp
  unit/test_settle.cpp
  physics/test_two_grain.cpp
  physics/test_conservation.cpp
  physics/test_invariance.cpp
  physics/test_collision.cpp
  physics/test_energy_by_mechanism.cpp
  physics/test_jkr_dt_pair.cpp
  physics/test_one_engine.cpp
)
target_include_directories(dustsim_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# Where the tests find the example files of the repository.
target_compile_definitions(dustsim_tests PRIVATE DUSTSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(dustsim_tests PRIVATE dustsim_library GTest::gtest_main dustsim_warnings)
gtest_discover_tests(dustsim_tests DISCOVERY_TIMEOUT 60)

# The command line itself: exit codes and JSON keys.
add_test(NAME cli COMMAND ${CMAKE_COMMAND} -DDUSTSIM=$<TARGET_FILE:dustsim>
         -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli-work -DSOURCE=${PROJECT_SOURCE_DIR}
         -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.cmake)

# Sweeps end to end: report, kill and resume, array tasks, MPI ranks.
add_test(NAME sweep COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep/sweep_test.sh $<TARGET_FILE:dustsim>
         ${CMAKE_CURRENT_BINARY_DIR}/sweep-work ${PROJECT_SOURCE_DIR})
# The figure scripts on synthetic tables.
find_program(DEBIAN_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(DEBIAN_PYTHON)
  add_test(NAME figures COMMAND ${DEBIAN_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/figures/test_make_figures.py)
  # ASE reads the snapshots back (docs/collision.md, "Snapshots"); skipped where ASE is missing.
  add_test(NAME ase_snapshots COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/ase_snapshots.py
           $<TARGET_FILE:dustsim> ${CMAKE_CURRENT_BINARY_DIR}/ase-snapshots-work)
  set_tests_properties(ase_snapshots PROPERTIES SKIP_RETURN_CODE 77)
  # The kept settle validation (docs/collision.md, "Validation"): every settled
  # run within the bounds of scripts/settle_validation.py.
  add_test(NAME settle_validation COMMAND ${DEBIAN_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/settle_validation.py
           ${PROJECT_SOURCE_DIR}/docs/validation/settle-validation)
  # The reproduction's report on its tiny committed subset (docs/reproduction.md).
  add_test(NAME reproduction_report COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/sweep/reproduction_report_test.py
           $<TARGET_FILE:dustsim> ${CMAKE_CURRENT_BINARY_DIR}/reproduction-report-work ${PROJECT_SOURCE_DIR})
  # The size study's page (docs/size-study.md) on synthetic kept runs.
  add_test(NAME size_study_report COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/sweep/size_study_report_test.py
           ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/size-study-report-work)
  # Keeping a study's small results (and, on demand, compressed final states).
  add_test(NAME export_study COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/sweep/export_study_test.py
           ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/export-study-work)
  # The kept aggregate study (docs/aggregates.md): its tables as the docs print them.
  add_test(NAME aggregates_table COMMAND ${DEBIAN_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/aggregates_table.py
           ${PROJECT_SOURCE_DIR}/docs/aggregates --check ${PROJECT_SOURCE_DIR}/docs/aggregates.md)
  # The kept model-comparison study (docs/model-comparison.md): its tables as the docs print them.
  add_test(NAME model_comparison_table COMMAND ${DEBIAN_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/model_comparison_table.py
           ${PROJECT_SOURCE_DIR}/docs/model-comparison --check ${PROJECT_SOURCE_DIR}/docs/model-comparison.md)
  # Outcome tables of the quick phase diagram, checked against its results.json files.
  add_test(NAME table COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep/table_test.sh $<TARGET_FILE:dustsim>
           ${CMAKE_CURRENT_BINARY_DIR}/table-work ${PROJECT_SOURCE_DIR} ${DEBIAN_PYTHON})
endif()

# The pair style dustsim/ringl2012 inside LAMMPS against dustsim's engine
# (docs/lammps.md): the same collision at 1 and 2 MPI ranks, two grains, bad
# input. Skipped, saying so, where dustsim-lammps is not built.
if(DUSTSIM_BUILD_LAMMPS AND DEBIAN_PYTHON)
  add_test(NAME lammps COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/lammps/lammps_test.py
           $<TARGET_FILE:dustsim> $<TARGET_FILE:dustsim-lammps> ${CMAKE_CURRENT_BINARY_DIR}/lammps-work)
else()
  add_test(NAME lammps COMMAND sh -c "echo 'skipped: dustsim-lammps is not built (it needs liblammps-dev, which \
scripts/setup.sh installs, and Debian python3)'; exit 77")
  set_tests_properties(lammps PROPERTIES SKIP_RETURN_CODE 77)
endif()

# Robustness: a table of bad inputs; checkpoint, kill and resume.
add_test(NAME bad_inputs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_inputs.sh $<TARGET_FILE:dustsim>
         ${CMAKE_CURRENT_BINARY_DIR}/bad-inputs-work)
add_test(NAME resume COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/robustness/resume_test.sh $<TARGET_FILE:dustsim>
         ${CMAKE_CURRENT_BINARY_DIR}/resume-work)

# The Python module against the command line (docs/python.md).
if(DUSTSIM_BUILD_PYTHON)
  add_test(NAME python_module COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_module.py
           $<TARGET_FILE:dustsim> ${CMAKE_CURRENT_BINARY_DIR}/python-work)
  set_tests_properties(python_module PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
  # The interpolating reader of outcome tables on a synthetic table.
  add_test(NAME python_interpolate COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_interpolate.py)
  set_tests_properties(python_interpolate PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
  # One vocabulary: the table's, load_study's and the arguments' names against the config keys and the mapping.
  add_test(NAME python_names COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_names.py
           ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/names-work)
  set_tests_properties(python_names PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
  # cmake --install into a temporary prefix; the package and examples from an unrelated folder.
  add_test(NAME install COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/python/install_test.sh ${CMAKE_BINARY_DIR}
           ${DUSTSIM_PYTHON_INSTALL_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install-work)
endif()
