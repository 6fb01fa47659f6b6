# Robot commands for the bolt CLI (included from tools/CMakeLists.txt).
# bolt_robot_commands: registerRobotCommands(CLI::App&); link it into the bolt executable.
add_library(bolt_robot_commands STATIC ${CMAKE_CURRENT_LIST_DIR}/robot_commands.cpp)
target_include_directories(bolt_robot_commands PUBLIC ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(bolt_robot_commands PUBLIC CLI11::CLI11 PRIVATE bolt::collision nlohmann_json::nlohmann_json
  bolt_warnings)
# Stand-alone driver of these commands, used by the robot integration tests.
add_executable(bolt_robot_cli ${CMAKE_CURRENT_LIST_DIR}/bolt_robot_cli.cpp)
target_link_libraries(bolt_robot_cli PRIVATE bolt_robot_commands bolt_warnings)

# Collision-checking benchmark (docs/BENCHMARKS.md, "Collision checking").
add_executable(bolt_bench_collision ${CMAKE_CURRENT_LIST_DIR}/bench_collision.cpp)
target_link_libraries(bolt_bench_collision PRIVATE bolt::collision CLI11::CLI11 nlohmann_json::nlohmann_json
  bolt_warnings)
target_compile_definitions(bolt_bench_collision PRIVATE
  BOLT_DEFAULT_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared" BOLT_DEFAULT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
