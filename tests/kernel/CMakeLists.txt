featc_add_test_suite(featc_kernel_tests
  SOURCES test_expression.cpp test_model.cpp test_placement.cpp test_solid.cpp
  LIBS featc_kernel)
