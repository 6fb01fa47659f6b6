cmake_minimum_required(VERSION 3.22)
project(bolt VERSION 0.1.0 LANGUAGES C CXX)

# Bolt: sparse roadmap spanners (Coleman & Correll, "Sparser Sparse Roadmaps").
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(BOLT_BUILD_TESTS "Build the unit and integration tests" ON)
option(BOLT_WERROR "Treat compiler warnings as errors (tools/bootstrap.sh test and CI turn it on)" OFF)
# Sanitizer builds (tools/sanitize.sh, run by .ci/run): "address,undefined" or "thread". Every
# finding is fatal (no recovery), so a test that triggers one fails. They check, they do not
# change results.
set(BOLT_SANITIZE "" CACHE STRING "Sanitizers to build with: address,undefined or thread (empty: none)")
# Fuzz targets (tests/fuzz, tools/fuzz.sh): clang only; instruments the whole build for
# coverage and turns on ASan + UBSan unless BOLT_SANITIZE says otherwise.
option(BOLT_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang)" OFF)
if(BOLT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "BOLT_FUZZ=ON needs clang (cmake -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++)")
  endif()
  if(NOT BOLT_BUILD_TESTS)
    message(FATAL_ERROR "BOLT_FUZZ=ON needs BOLT_BUILD_TESTS=ON (the targets live in tests/fuzz)")
  endif()
  if(NOT BOLT_SANITIZE)
    set(BOLT_SANITIZE "address,undefined")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(BOLT_SANITIZE)
  add_compile_options(-fsanitize=${BOLT_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${BOLT_SANITIZE})
endif()

include(GNUInstallDirs)
# Installed programs keep the folders of the libraries they link outside the system's (Debian's
# HDF5 lives in /usr/lib/x86_64-linux-gnu/hdf5/serial).
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH TRUE)
include(cmake/BoltDependencies.cmake)

# Warnings are set per target (STYLE.md: no global flags that change results).
add_library(bolt_warnings INTERFACE)
target_compile_options(bolt_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-unused-parameter
  $<$<BOOL:${BOLT_WERROR}>:-Werror>)

add_subdirectory(src)
add_subdirectory(tools)

if(BOLT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
