find_package(CGAL REQUIRED)

add_library(featc_mesh STATIC
  cache.cpp
  failure.cpp
  stats.cpp
  detail/control_mesh_tetgen.cpp
  detail/subdomain_query.cpp
  domain.cpp
  detail/extract.cpp
  detail/feature_map.cpp
  detail/improve.cpp
  mesher.cpp
  mixed_mesher.cpp
  detail/edge_nodes.cpp
  detail/plate_face.cpp
  quality.cpp
  remesh.cpp
  detail/boundary_seeding.cpp
  detail/free_set.cpp
  detail/node_transfer.cpp
  detail/splice.cpp
  detail/topology.cpp
  types.cpp
  detail/sizing.cpp
  detail/vtm.cpp
  writers.cpp
  write_medit.cpp
  write_msh.cpp
  quality_svg.cpp
)
featc_module_headers(featc_mesh mesh)
target_compile_options(featc_mesh PRIVATE ${FEATC_WARNINGS})
target_link_libraries(featc_mesh PUBLIC featc_base)
# CGAL and TetGen stay private: only mesh/*.cpp include them, and never in
# the same file as OCCT (whose Handle macro breaks CGAL).
target_link_libraries(featc_mesh PRIVATE CGAL::CGAL tet)
