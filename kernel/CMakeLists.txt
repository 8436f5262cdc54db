find_package(OpenCASCADE REQUIRED)

add_library(featc_kernel STATIC
  model.cpp
  expression.cpp
  placement.cpp
  solid_occt.cpp
  face_history_occt.cpp
  analysis_brep_occt.cpp
  analysis_brep_describe_occt.cpp
  cellular.cpp
  cellular_occt.cpp
  difference.cpp
  combined.cpp
  difference_vtu.cpp
)
featc_module_headers(featc_kernel kernel)
target_compile_options(featc_kernel PRIVATE ${FEATC_WARNINGS})
target_link_libraries(featc_kernel PUBLIC featc_base featc_grammar)
# OCCT stays private: its headers are included only by kernel/*.cpp.
target_include_directories(featc_kernel SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(featc_kernel PRIVATE
  TKernel TKMath TKG3d TKBRep TKGeomBase TKTopAlgo TKPrim TKBO TKBool TKShHealing
  TKMesh TKSTEP TKSTEPBase TKSTEPAttr TKSTEP209 TKXSBase TKSTL)
