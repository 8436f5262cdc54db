featc_add_test_suite(featc_kernel_tests
  SOURCES test_expression.cpp test_model.cpp test_placement.cpp test_solid.cpp
    test_cellular.cpp test_difference.cpp test_face_names.cpp
    test_analysis_brep.cpp
  LIBS featc_kernel)

# test_solid.cpp reads exported files back with OCCT to check their validity
# and topology, which the kernel's public API rightly does not expose.
find_package(OpenCASCADE REQUIRED)
target_include_directories(featc_kernel_tests SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(featc_kernel_tests PRIVATE TKernel TKMath TKG3d TKBRep TKTopAlgo TKSTEP TKXSBase)
