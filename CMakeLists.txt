cmake_minimum_required(VERSION 3.25)
project(featc VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(FEATC_FUZZ "Build the fuzz targets only (needs clang with libFuzzer)" OFF)
option(FEATC_SANITIZE "Build with AddressSanitizer, UBSan and libstdc++'s assertions" OFF)

# Designated initializers leave the members they skip at their defaults, as
# meant: GCC 12's -Wmissing-field-initializers warns about each of them.
set(FEATC_WARNINGS -Wall -Wextra -Wpedantic -Wno-missing-field-initializers)

# The sanitizer build (scripts/sanitize.sh, docs/testing.md): every target,
# our code only (the system's libraries are not rebuilt). Any finding ends
# the process, so that a test fails on it.
if(FEATC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
                      -D_GLIBCXX_ASSERTIONS)
  add_link_options(-fsanitize=address,undefined)
endif()

# featc_module_headers(TARGET DIR): the module's headers are included by
# their path from the project root (#include "mesh/domain.hpp"), through an
# include root that holds DIR alone. A library sees only the roots of the
# modules it links, so an include that reaches a module it does not link
# (mesh/ including kernel/) fails to build.
function(featc_module_headers target dir)
  set(root ${PROJECT_BINARY_DIR}/include/${dir})
  file(MAKE_DIRECTORY ${root})
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${dir} ${root}/${dir} SYMBOLIC)
  target_include_directories(${target} PUBLIC ${root})
endfunction()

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
