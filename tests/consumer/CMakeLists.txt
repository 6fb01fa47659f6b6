# A project outside Bolt's tree that uses the installed library (issue 14): configured with
# find_package(bolt) against an install prefix, nothing from Bolt's build tree
# (tests/integration/consumer.sh installs, configures, builds and runs it).
cmake_minimum_required(VERSION 3.22)
project(bolt_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(bolt 0.1 REQUIRED)
add_executable(plan_on_roadmap plan_on_roadmap.cpp)
target_link_libraries(plan_on_roadmap PRIVATE bolt::storage bolt::omplbridge bolt::space)
