include(${CMAKE_CURRENT_SOURCE_DIR}/robot.cmake)

add_executable(bolt bolt.cpp)
target_link_libraries(bolt PRIVATE bolt::run bolt_robot_commands CLI11::CLI11 bolt_warnings)
