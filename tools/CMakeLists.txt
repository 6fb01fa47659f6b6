# Placeholder in branch `robot` only: main's tools/CMakeLists.txt replaces this file on merge
# and includes robot.cmake itself.
include(${CMAKE_CURRENT_LIST_DIR}/robot.cmake)
