find_package(antlr4-runtime REQUIRED)
find_program(ANTLR4_TOOL antlr4 REQUIRED)

# The parser is generated at build time by Debian's antlr4 tool, never committed.
set(FEATC_ANTLR_DIR ${CMAKE_CURRENT_BINARY_DIR}/antlr)
set(FEATC_ANTLR_SOURCES
  ${FEATC_ANTLR_DIR}/FeatLexer.cpp
  ${FEATC_ANTLR_DIR}/FeatParser.cpp
  ${FEATC_ANTLR_DIR}/FeatBaseVisitor.cpp
  ${FEATC_ANTLR_DIR}/FeatVisitor.cpp)
add_custom_command(
  OUTPUT ${FEATC_ANTLR_SOURCES}
  COMMAND ${ANTLR4_TOOL} -Dlanguage=Cpp -visitor -no-listener -package featc_antlr
          -o ${FEATC_ANTLR_DIR} -Xexact-output-dir ${CMAKE_CURRENT_SOURCE_DIR}/Feat.g4
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/Feat.g4
  COMMENT "Generating the .feat parser with antlr4")

add_library(featc_antlr_generated OBJECT ${FEATC_ANTLR_SOURCES})
target_include_directories(featc_antlr_generated SYSTEM PUBLIC ${FEATC_ANTLR_DIR} ${ANTLR4_INCLUDE_DIR})
set_target_properties(featc_antlr_generated PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Generated code is not ours to fix: no warnings from it. The 4.7.2 tool writes
# u8"..." literals into std::string, which C++20's char8_t no longer allows.
target_compile_options(featc_antlr_generated PRIVATE -w -fno-char8_t)

add_library(featc_grammar STATIC
  parse.cpp
  directives.cpp
  $<TARGET_OBJECTS:featc_antlr_generated>)
featc_module_headers(featc_grammar grammar)
target_compile_options(featc_grammar PRIVATE ${FEATC_WARNINGS})
# ANTLR stays private: its types never leave grammar/*.cpp.
target_include_directories(featc_grammar SYSTEM PRIVATE ${FEATC_ANTLR_DIR} ${ANTLR4_INCLUDE_DIR})
target_link_libraries(featc_grammar PUBLIC featc_base PRIVATE antlr4_shared)
