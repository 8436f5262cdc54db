featc_add_test_suite(featc_mesh_tests
  SOURCES
    test_quality.cpp
    test_extract.cpp
    test_improve.cpp
    test_vtm.cpp
    test_cache.cpp
    test_splice.cpp
    test_free_set.cpp
    test_random.cpp
    test_mesher.cpp
  LIBS featc_mesh)
