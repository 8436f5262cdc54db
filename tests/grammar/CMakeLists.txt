featc_add_test_suite(featc_grammar_tests
  SOURCES test_statements.cpp test_expressions.cpp test_directives.cpp test_errors.cpp
    test_source.cpp
  LIBS featc_grammar)
