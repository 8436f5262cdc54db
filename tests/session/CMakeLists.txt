featc_add_test_suite(featc_session_tests
  SOURCES
    test_mesh_examples.cpp
    test_mixed.cpp
    test_remesh.cpp
    test_fingerprints.cpp
    test_domain.cpp
    test_subdomains.cpp
    test_deck.cpp
    test_mesh_names.cpp
    test_deck_names.cpp
    test_local_sizes.cpp
  LIBS featc_session)
