cmake_minimum_required(VERSION 3.25)
project(featc VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(FEATC_FUZZ "Build the parser fuzz target (needs clang with libFuzzer)" OFF)

# Every module includes headers by their path from the project root:
# #include "grammar/ast.hpp".
# Designated initializers leave the members they skip at their defaults, as
# meant: GCC 12's -Wmissing-field-initializers warns about each of them.
set(FEATC_WARNINGS -Wall -Wextra -Wpedantic -Wno-missing-field-initializers)

add_subdirectory(base)
add_subdirectory(grammar)
add_subdirectory(kernel)
add_subdirectory(views)
add_subdirectory(mesh)
add_subdirectory(solve)
add_subdirectory(session)
add_subdirectory(cli)

if(FEATC_FUZZ)
  add_subdirectory(tests/fuzz)
else()
  enable_testing()
  add_subdirectory(tests)
  # Benchmarks build only when asked for (cmake --build build --target
  # bench_views ...): CI does not need them, and the mesher's peers are slow to
  # compile.
  add_subdirectory(bench EXCLUDE_FROM_ALL)
endif()
