find_package(nlohmann_json 3 REQUIRED)

featc_add_test_suite(featc_mesh_tests
  SOURCES
    test_quality.cpp
    test_extract.cpp
    test_improve.cpp
    test_vtm.cpp
    test_examples.cpp
    test_command.cpp
    test_cache.cpp
    test_mixed.cpp
    test_remesh.cpp
    test_remesh_command.cpp
    test_splice.cpp
    test_fingerprints.cpp
  LIBS featc_mesh featc_cli nlohmann_json::nlohmann_json)
