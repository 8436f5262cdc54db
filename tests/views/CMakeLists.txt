featc_add_test_suite(featc_views_tests
  SOURCES test_abstraction.cpp test_analysis_features.cpp test_analysis_view.cpp
    test_inverse_edit.cpp
  LIBS featc_views)
