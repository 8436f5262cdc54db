# The fuzz targets, built only with FEATC_FUZZ=ON and clang (see README.md):
# the parser, the mesh cache reader and the CalculiX .frd reader.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FEATC_FUZZ needs clang's libFuzzer: configure with CC=clang CXX=clang++")
endif()

set(FEATC_SANITIZERS address,undefined)

# featc_add_fuzz_target(NAME SOURCES a.cpp ... LIBS ...): a libFuzzer
# executable whose own sources get libFuzzer's coverage and the sanitizers.
function(featc_add_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${FEATC_WARNINGS}
                         -fsanitize=fuzzer,${FEATC_SANITIZERS} -fno-sanitize-recover=all)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,${FEATC_SANITIZERS})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
endfunction()

# clang rejects Debian's ANTLR 4.9 headers (GCC lets them pass): dfa::Vocabulary
# has const std::vector members without initializers, so its defaulted
# constructor is deleted. The fuzz build compiles against a copy of the headers
# with `{}` initializers added, which changes neither layout nor ABI.
find_package(antlr4-runtime REQUIRED)
set(FEATC_PATCHED_ANTLR ${CMAKE_CURRENT_BINARY_DIR}/antlr4-runtime)
file(COPY ${ANTLR4_INCLUDE_DIR}/ DESTINATION ${FEATC_PATCHED_ANTLR})
file(READ ${FEATC_PATCHED_ANTLR}/Vocabulary.h vocabulary)
string(REGEX REPLACE "(std::vector<std::string> const _[a-zA-Z]+Names);" "\\1{};"
       vocabulary "${vocabulary}")
file(WRITE ${FEATC_PATCHED_ANTLR}/Vocabulary.h "${vocabulary}")
foreach(target featc_grammar featc_antlr_generated)
  target_include_directories(${target} SYSTEM BEFORE PRIVATE ${FEATC_PATCHED_ANTLR})
endforeach()

# The grammar (our code and the generated parser) gets libFuzzer's coverage
# and the sanitizers too; the ANTLR runtime is the system's, uninstrumented.
foreach(target featc_grammar featc_antlr_generated)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link,${FEATC_SANITIZERS}
                                           -fno-sanitize-recover=all)
endforeach()
featc_add_fuzz_target(fuzz_parse SOURCES fuzz_parse.cpp LIBS featc_grammar)

# The readers are compiled into their targets from their modules' sources,
# so that only they are instrumented (not the mesher or the deck writer)
# and the fuzz build needs neither CGAL's nor the solver's code.
featc_add_fuzz_target(fuzz_mesh_cache
  SOURCES fuzz_mesh_cache.cpp ${PROJECT_SOURCE_DIR}/mesh/cache.cpp
  LIBS featc_base)
featc_add_fuzz_target(fuzz_frd
  SOURCES fuzz_frd.cpp ${PROJECT_SOURCE_DIR}/solve/results.cpp
  LIBS featc_base)
