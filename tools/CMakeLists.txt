add_executable(bolt bolt.cpp)
target_link_libraries(bolt PRIVATE bolt::run CLI11::CLI11 bolt_warnings)
