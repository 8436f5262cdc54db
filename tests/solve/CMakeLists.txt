featc_add_test_suite(featc_solve_tests
  SOURCES test_solve.cpp
  LIBS featc_solve)
