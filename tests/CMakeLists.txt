find_package(Catch2 2 REQUIRED)
include(Catch)

# The Catch2 test spec that chooses which test cases CTest runs: all of them
# unless set. FEATC_TEST_SPEC_<suite> (FEATC_TEST_SPEC_featc_mesh_tests, say)
# sets it for one suite. The sanitizer build (scripts/sanitize.sh) uses both.
set(FEATC_TEST_SPEC "" CACHE STRING "Catch2 test spec of the test cases CTest runs (empty: all)")

add_library(featc_test_main OBJECT main.cpp)
target_link_libraries(featc_test_main PUBLIC Catch2::Catch2)

# featc_add_test_suite(NAME SOURCES a.cpp b.cpp LIBS featc_kernel ...):
# one Catch2 executable per module, each TEST_CASE a CTest test.
function(featc_add_test_suite name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${FEATC_WARNINGS})
  target_link_libraries(${name} PRIVATE featc_test_main ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE
    FEATC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FEATC_BINARY="$<TARGET_FILE:featc>")
  set(spec "${FEATC_TEST_SPEC}")
  if(DEFINED FEATC_TEST_SPEC_${name})
    set(spec "${FEATC_TEST_SPEC_${name}}")
  endif()
  catch_discover_tests(${name} TEST_SPEC ${spec} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()

add_subdirectory(base)
add_subdirectory(grammar)
add_subdirectory(kernel)
add_subdirectory(views)
add_subdirectory(mesh)
add_subdirectory(session)
add_subdirectory(cli)
add_subdirectory(solve)
