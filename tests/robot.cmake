# Tests of the robot and collision modules (included from tests/CMakeLists.txt).
# Needs GTest (find_package(GTest) and include(GoogleTest) done by the includer, or here).
if(NOT TARGET GTest::gtest_main)
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)
add_executable(bolt_robot_tests
  ${CMAKE_CURRENT_LIST_DIR}/unit/robot/test_model.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unit/robot/test_kinematics.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unit/robot/test_collision.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unit/robot/test_meshes.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unit/robot/test_shared_models.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unit/robot/test_arm_space.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unit/robot/test_acm.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unit/robot/test_ompl_arm.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unit/robot/test_arm_spanner.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unit/robot/test_arm_query.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unit/robot/test_composite_arm.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unit/robot/test_continuous_arm.cpp)
target_link_libraries(bolt_robot_tests PRIVATE bolt::collision bolt::eval bolt::omplbridge bolt::ompl GTest::gtest_main bolt_warnings)
# Real third-party models used as test data, found next to the project (never copied in).
target_compile_definitions(bolt_robot_tests PRIVATE
  BOLT_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
  BOLT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(bolt_robot_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS robot)

# End to end: robot-info and acm on every model, bad input exits 2 with one line.
if(TARGET bolt_robot_cli)
  add_test(NAME robot_cli
    COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/integration/robot_cli.sh $<TARGET_FILE:bolt_robot_cli>
            ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/../shared)
  set_tests_properties(robot_cli PROPERTIES LABELS robot TIMEOUT 300)
endif()
