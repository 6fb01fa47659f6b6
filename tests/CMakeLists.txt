find_package(GTest REQUIRED)
include(GoogleTest)
set(BOLT_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The team's shared folder (optional test data)")

add_executable(bolt_unit_tests
  unit/util/test_util.cpp
  unit/space/test_space.cpp
  unit/space/test_shortcut.cpp
  unit/space/test_continuous.cpp
  unit/graph/test_graph.cpp
  unit/graph/test_nearest.cpp
  unit/graph/test_frozen_roadmap.cpp
  unit/graph/test_boost_graph.cpp
  unit/spanner/test_formulas.cpp
  unit/spanner/test_criteria.cpp
  unit/spanner/test_build.cpp
  unit/spanner/test_cluster.cpp
  unit/spanner/test_resume.cpp
  unit/spanner/test_interface_store.cpp
  unit/spanner/test_sizing.cpp
  unit/spanner/test_composite.cpp
  unit/storage/test_composite_file.cpp
  unit/storage/test_roadmap_file.cpp
  unit/storage/test_checkpoint_file.cpp
  unit/checkpoint/test_checkpointed_build.cpp
  unit/run/test_job.cpp
  unit/run/test_progress.cpp
  unit/eval/test_reference.cpp
  unit/lattice/test_lattice.cpp
  unit/storage/test_tile_spool_file.cpp
  unit/storage/test_checkpoint_log.cpp
  unit/eval/test_prm_reference.cpp
  unit/eval/test_separation.cpp
  unit/omplbridge/test_gnat_index.cpp
  unit/omplbridge/test_planner_data_file.cpp
  unit/omplbridge/test_bolt_planner.cpp
  unit/omplbridge/test_planner_stages.cpp
  unit/export/test_text_export.cpp
  unit/util/test_atomic_file.cpp
  unit/util/test_executor.cpp
  unit/storage/test_roadmap_bounds.cpp)
# bolt::ompl and hdf5: the OMPL export test loads the file with OMPL itself; the bounds test
# writes broken files with the HDF5 C API.
target_link_libraries(bolt_unit_tests PRIVATE bolt::run bolt::ompl hdf5::hdf5 GTest::gtest_main bolt_warnings)
# The planner-stage test reaches omplbridge's private header through the source tree.
target_include_directories(bolt_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(bolt_unit_tests PRIVATE
  BOLT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BOLT_SHARED_DIR="${BOLT_SHARED_DIR}")
gtest_discover_tests(bolt_unit_tests DISCOVERY_TIMEOUT 60)

# End-to-end tests through the CLI.
add_test(NAME cli_end_to_end
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/cli_test.sh $<TARGET_FILE:bolt> ${PROJECT_SOURCE_DIR})
add_test(NAME cli_h5py_reads_roadmap
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/h5py_test.sh $<TARGET_FILE:bolt> ${PROJECT_SOURCE_DIR})
add_test(NAME cli_export
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/export_test.sh $<TARGET_FILE:bolt> ${PROJECT_SOURCE_DIR})

# The tests that load robot models (robot, collision and the modules on an arm): the same layout
# as bolt_unit_tests (tests/unit/MODULE/test_*.cpp, namespace bolt, helpers in
# tests/unit/test_support.hpp and tests/unit/robot/test_support.hpp), a binary of their own
# because they need the models (../shared/robots in CI) and run under the label "robot".
add_executable(bolt_robot_tests
  unit/robot/test_model.cpp
  unit/robot/test_kinematics.cpp
  unit/robot/test_collision.cpp
  unit/robot/test_meshes.cpp
  unit/robot/test_shared_models.cpp
  unit/robot/test_arm_space.cpp
  unit/robot/test_acm.cpp
  unit/robot/test_ompl_arm.cpp
  unit/robot/test_arm_spanner.cpp
  unit/robot/test_arm_query.cpp
  unit/robot/test_composite_arm.cpp
  unit/robot/test_continuous_arm.cpp
  unit/robot/test_separation_arm.cpp)
target_link_libraries(bolt_robot_tests PRIVATE bolt::collision bolt::eval bolt::omplbridge bolt::ompl GTest::gtest_main bolt_warnings)
# Real third-party models used as test data, found next to the project (never copied in).
target_compile_definitions(bolt_robot_tests PRIVATE
  BOLT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BOLT_SHARED_DIR="${BOLT_SHARED_DIR}")
gtest_discover_tests(bolt_robot_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS robot)

# End to end: robot-info and acm on every model, bad input exits 2 with one line.
add_test(NAME robot_cli
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/robot_cli.sh $<TARGET_FILE:bolt>
          ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/../shared)
set_tests_properties(robot_cli PROPERTIES LABELS robot TIMEOUT 300)
add_test(NAME cli_arm_build
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/arm_build.sh $<TARGET_FILE:bolt> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_arm_build PROPERTIES TIMEOUT 600)
add_test(NAME cli_resume
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/resume.sh $<TARGET_FILE:bolt> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_resume PROPERTIES TIMEOUT 900)
add_test(NAME cli_spool
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/spool.sh $<TARGET_FILE:bolt> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_spool PROPERTIES TIMEOUT 600)
add_test(NAME cli_query
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/query_test.sh $<TARGET_FILE:bolt> ${PROJECT_SOURCE_DIR})
add_test(NAME cli_arm_query
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/arm_query.sh $<TARGET_FILE:bolt> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_arm_query PROPERTIES TIMEOUT 300)
add_test(NAME cli_continuous_arm
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/continuous_arm.sh $<TARGET_FILE:bolt> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_continuous_arm PROPERTIES TIMEOUT 300)
add_test(NAME cli_arm_verify
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/arm_verify.sh $<TARGET_FILE:bolt> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_arm_verify PROPERTIES TIMEOUT 300)
add_test(NAME cli_estimate
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/estimate.sh $<TARGET_FILE:bolt> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_estimate PROPERTIES TIMEOUT 300)
add_test(NAME cli_composite
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/composite.sh $<TARGET_FILE:bolt> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_composite PROPERTIES TIMEOUT 600)
add_test(NAME cli_consumer
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/consumer.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_consumer PROPERTIES TIMEOUT 600)
add_test(NAME format_check COMMAND bash ${PROJECT_SOURCE_DIR}/tools/check_format.sh)
add_test(NAME cli_lock
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/lock.sh $<TARGET_FILE:bolt> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_lock PROPERTIES TIMEOUT 300)
add_test(NAME cli_budget
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/budget.sh $<TARGET_FILE:bolt> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_budget PROPERTIES TIMEOUT 400)

# The fuzz targets (libFuzzer with -DBOLT_FUZZ=ON; else replaying their kept inputs).
add_subdirectory(fuzz)
# Builds over MPI ranks through mpirun (issue 15): needs OpenMPI's mpirun (skips without it, fails
# in CI).
add_test(NAME cli_mpi
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/mpi.sh $<TARGET_FILE:bolt> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_mpi PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77)
# MPI ranks that end with messages unread between them end cleanly (no hang in MPI_Finalize).
add_executable(bolt_mpi_session_end mpi/session_end.cpp)
target_link_libraries(bolt_mpi_session_end PRIVATE bolt::cluster bolt_warnings)
add_test(NAME mpi_session_end
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/mpi_session_end.sh $<TARGET_FILE:bolt_mpi_session_end>)
set_tests_properties(mpi_session_end PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77)
# The Slurm template on a one-node Slurm cluster the scripts start and stop themselves (issue 15):
# with a stand-in for bolt, and with the real one. Skip without Slurm (fail in CI).
add_test(NAME slurm_template_stub COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/slurm_stub_test.sh)
add_test(NAME cli_slurm
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/slurm.sh $<TARGET_FILE:bolt> ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm_template_stub cli_slurm PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
