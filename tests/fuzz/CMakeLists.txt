# The parser fuzz target, built only with FEATC_FUZZ=ON and clang (see README.md).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FEATC_FUZZ needs clang's libFuzzer: configure with CC=clang CXX=clang++")
endif()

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
set(FEATC_SANITIZERS address,undefined)
foreach(target featc_grammar featc_antlr_generated)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link,${FEATC_SANITIZERS}
                                           -fno-sanitize-recover=all)
endforeach()

add_executable(fuzz_parse fuzz_parse.cpp)
target_include_directories(fuzz_parse PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(fuzz_parse PRIVATE ${FEATC_WARNINGS}
                       -fsanitize=fuzzer,${FEATC_SANITIZERS} -fno-sanitize-recover=all)
target_link_options(fuzz_parse PRIVATE -fsanitize=fuzzer,${FEATC_SANITIZERS})
target_link_libraries(fuzz_parse PRIVATE featc_grammar)
