# bench_remesh: remeshing against a full VTM mesh on the thesis's six cases
# (issue 6), run by hand.
add_executable(bench_remesh bench_remesh.cpp)
target_include_directories(bench_remesh PRIVATE ${PROJECT_SOURCE_DIR} ${FEATC_BENCH_BUILD_INFO_DIR})
add_dependencies(bench_remesh bench_build_info)
target_compile_options(bench_remesh PRIVATE ${FEATC_WARNINGS})
target_compile_definitions(bench_remesh PRIVATE FEATC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_remesh PRIVATE featc_session)
