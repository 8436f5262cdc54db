add_library(featc_views STATIC
  abstraction.cpp
  analysis_features.cpp
  analysis_view.cpp
  inverse_edit.cpp
)
featc_module_headers(featc_views views)
target_compile_options(featc_views PRIVATE ${FEATC_WARNINGS})
find_package(NLopt REQUIRED)
target_link_libraries(featc_views PUBLIC featc_kernel PRIVATE NLopt::nlopt)
