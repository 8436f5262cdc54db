# Benchmark programs, run by hand (not by CTest), built only on request:
# `cmake --build build --target bench_difference`.
add_executable(bench_difference bench_difference.cpp)
target_compile_options(bench_difference PRIVATE ${FEATC_WARNINGS})
target_link_libraries(bench_difference PRIVATE featc_session)

# The commit the meshing benchmarks are built from, which they print above
# their tables: they are built only on request, and a binary left from an
# older build must say so in its output.
add_custom_target(bench_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/build_info.hpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/build_info.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/build_info.hpp
  COMMENT "Naming the commit the benchmarks are built from")
set(FEATC_BENCH_BUILD_INFO_DIR ${CMAKE_CURRENT_BINARY_DIR})

add_subdirectory(mesh)
add_subdirectory(remesh)

add_executable(bench_views bench_views.cpp)
target_compile_options(bench_views PRIVATE ${FEATC_WARNINGS})
target_link_libraries(bench_views PRIVATE featc_session)

add_executable(bench_solve bench_solve.cpp)
target_compile_options(bench_solve PRIVATE ${FEATC_WARNINGS})
target_compile_definitions(bench_solve PRIVATE FEATC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_solve PRIVATE featc_session)
