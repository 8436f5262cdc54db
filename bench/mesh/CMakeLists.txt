# bench_mesh: VTM against TetGen and CGAL Mesh_3 on the same boundary, run
# by hand. Built without the project's warnings: the peers' glue includes
# TetGen's and CGAL's headers, which raise them.
find_package(CGAL REQUIRED)
add_executable(bench_mesh bench_mesh.cpp peer_tetgen.cpp peer_cgal.cpp)
target_include_directories(bench_mesh PRIVATE ${PROJECT_SOURCE_DIR} ${FEATC_BENCH_BUILD_INFO_DIR})
add_dependencies(bench_mesh bench_build_info)
target_compile_definitions(bench_mesh PRIVATE FEATC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_mesh PRIVATE featc_session CGAL::CGAL tet)
