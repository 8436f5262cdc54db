featc_add_test_suite(featc_cli_tests
  SOURCES test_commands.cpp test_geometry.cpp test_golden.cpp test_repl.cpp
    test_diff.cpp
  LIBS featc_cli)
# The golden tests run the real executable.
add_dependencies(featc_cli_tests featc)
