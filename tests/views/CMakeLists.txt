featc_add_test_suite(featc_views_tests
  SOURCES test_abstraction.cpp
  LIBS featc_views)
