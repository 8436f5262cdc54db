# The library under the command line: a script evaluated into its views, the
# meshing orchestration over both meshers, the editing session, and where
# the mesher meets the kernel (solid_domain).
add_library(featc_session STATIC
  difference.cpp
  evaluation.cpp
  heap.cpp
  mesh_cache.cpp
  meshing.cpp
  session.cpp
  solid_domain.cpp
  solve_problem.cpp
  solving.cpp
)
featc_module_headers(featc_session session)
target_compile_options(featc_session PRIVATE ${FEATC_WARNINGS})
target_link_libraries(featc_session PUBLIC featc_views featc_grammar featc_kernel featc_mesh featc_solve)
