find_package(nlohmann_json 3 REQUIRED)

featc_add_test_suite(featc_cli_tests
  SOURCES test_bad_inputs.cpp test_commands.cpp test_geometry.cpp test_golden.cpp test_repl.cpp
    test_diff.cpp test_mesh_command.cpp test_remesh_command.cpp
    test_solve_command.cpp test_verification.cpp test_repl_terminal.cpp test_entity_names.cpp
  LIBS featc_cli nlohmann_json::nlohmann_json)
# The golden tests run the real executable.
add_dependencies(featc_cli_tests featc)
