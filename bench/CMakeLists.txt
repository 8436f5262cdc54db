# Benchmark programs, run by hand (not by CTest), built only on request:
# `cmake --build build --target bench_difference`.

# The commit the benchmarks are built from, which each prints on its first
# line: they are built only on request, and a binary left from an older build
# must say so in its output.
add_custom_target(bench_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/build_info.hpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/build_info.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/build_info.hpp
  COMMENT "Naming the commit the benchmarks are built from")
set(FEATC_BENCH_BUILD_INFO_DIR ${CMAKE_CURRENT_BINARY_DIR})

# featc_benchmark(NAME SOURCES...): a benchmark over the session library,
# with the commit it is built from.
function(featc_benchmark name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR} ${FEATC_BENCH_BUILD_INFO_DIR})
  add_dependencies(${name} bench_build_info)
  target_compile_options(${name} PRIVATE ${FEATC_WARNINGS})
  target_compile_definitions(${name} PRIVATE FEATC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(${name} PRIVATE featc_session)
endfunction()

featc_benchmark(bench_difference bench_difference.cpp)
featc_benchmark(bench_views bench_views.cpp)
featc_benchmark(bench_solve bench_solve.cpp)

add_subdirectory(mesh)
add_subdirectory(remesh)
