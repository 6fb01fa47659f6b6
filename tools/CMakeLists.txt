# The CLI; robot_commands.cpp holds robot-info and acm.
add_executable(bolt bolt.cpp robot_commands.cpp)
target_link_libraries(bolt PRIVATE bolt::run bolt::collision CLI11::CLI11 nlohmann_json::nlohmann_json bolt_warnings)
install(TARGETS bolt RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Collision-checking benchmark (docs/BENCHMARKS.md, "Collision checking").
add_executable(bolt_bench_collision bench_collision.cpp)
target_link_libraries(bolt_bench_collision PRIVATE bolt::collision CLI11::CLI11 nlohmann_json::nlohmann_json
  bolt_warnings)
target_compile_definitions(bolt_bench_collision PRIVATE
  BOLT_DEFAULT_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared" BOLT_DEFAULT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Heap bytes per roadmap vertex and edge (docs/BENCHMARKS.md "Lattice tiles").
add_executable(bolt_bench_memory bench_memory.cpp)
target_link_libraries(bolt_bench_memory PRIVATE bolt::graph bolt::lattice bolt::spanner bolt_warnings)

# Nearest-neighbour benchmark (docs/BENCHMARKS.md, "Nearest neighbours"); GNAT through omplbridge.
add_executable(bolt_bench_nn bench_nn.cpp)
target_link_libraries(bolt_bench_nn PRIVATE bolt::graph bolt::omplbridge CLI11::CLI11 nlohmann_json::nlohmann_json
  bolt_warnings)

# Query benchmark (docs/BENCHMARKS.md, "Queries and repair"): Bolt planner vs RRTConnect.
add_executable(bolt_bench_query bench_query.cpp)
target_link_libraries(bolt_bench_query PRIVATE bolt::run CLI11::CLI11 nlohmann_json::nlohmann_json bolt_warnings)

# A* benchmark (docs/BENCHMARKS.md, "Queries and repair"): L1 heuristic against landmarks.
add_executable(bolt_bench_astar bench_astar.cpp)
target_link_libraries(bolt_bench_astar PRIVATE bolt::graph bolt::storage CLI11::CLI11 nlohmann_json::nlohmann_json
  bolt_warnings)

# A full checkpoint of a large synthetic roadmap, timed (docs/BENCHMARKS.md, "Roadmap memory").
add_executable(bolt_bench_big_checkpoint bench_big_checkpoint.cpp)
target_link_libraries(bolt_bench_big_checkpoint PRIVATE bolt::checkpoint bolt::storage bolt_warnings)

# Bolt's shortcutter against OMPL's PathSimplifier on the Bolt planner's raw paths.
add_executable(bolt_bench_shortcut bench_shortcut.cpp)
target_link_libraries(bolt_bench_shortcut PRIVATE bolt::run CLI11::CLI11 nlohmann_json::nlohmann_json bolt_warnings)
