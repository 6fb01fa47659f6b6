# Placeholder in branch `robot` only: main's tests/CMakeLists.txt replaces this file on merge
# and includes robot.cmake itself.
find_package(GTest REQUIRED)
include(GoogleTest)
include(${CMAKE_CURRENT_LIST_DIR}/robot.cmake)
