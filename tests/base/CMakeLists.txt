featc_add_test_suite(featc_base_tests
  SOURCES test_atomic_file.cpp test_number.cpp test_boundary.cpp
  LIBS featc_base)
