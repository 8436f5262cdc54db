# The CalculiX hand-off: the quadratic mesh, the input deck of a Problem,
# running ccx, and reading its results back. Plain inputs only: session/
# builds the Problem from a model.
add_library(featc_solve STATIC
  deck.cpp
  problem.cpp
  quadratic.cpp
  results.cpp
  run.cpp
)
featc_module_headers(featc_solve solve)
target_compile_options(featc_solve PRIVATE ${FEATC_WARNINGS})
target_link_libraries(featc_solve PUBLIC featc_mesh featc_base)
