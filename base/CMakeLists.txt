# The shared vocabulary of every module: source text and diagnostics, atomic
# file writing, geometry values, number formatting, the VTU writer, and the
# plain geometry the kernel hands the mesher. No third party.
add_library(featc_base STATIC
  analysis_geometry.cpp
  atomic_file.cpp
  diagnostics.cpp
  geometry.cpp
  number.cpp
  source.cpp
  vtu.cpp
)
featc_module_headers(featc_base base)
target_compile_options(featc_base PRIVATE ${FEATC_WARNINGS})
