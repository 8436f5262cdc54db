// Syntax errors: every one reported in one run, at the offending token, in
// plain words; statements with errors left out, all others kept.
#include <catch2/catch.hpp>

#include <iostream>
#include <sstream>

#include "tests/grammar/parse_helpers.hpp"

using namespace featc;
using namespace featc::grammar;
using namespace featc::grammar::test;

namespace {

using Messages = std::vector<std::string>;

std::vector<std::string> paramNames(const ParseResult& result) {
  std::vector<std::string> names;
  for (const ParamStmt& param : statementsOf<ParamStmt>(result)) names.push_back(param.name.text);
  return names;
}

}  // namespace

TEST_CASE("every syntax error of a script is reported, in source order", "[grammar]") {
  ParseResult result = parse(
      "param a = 1\n"
      "param b = 2;\n"
      "block c(width = );\n"
      "attach d.top to e;\n"
      "param e = 3 @;\n"
      "param f = 4;\n");
  CHECK(messages(result.diagnostics) == Messages{
                                            "1:12 expected ';' after '1'",
                                            "3:17 unexpected ')'; expected an expression",
                                            "4:18 unexpected ';'; expected '.'",
                                            "5:13 unexpected character '@'",
                                        });
  for (const Diagnostic& diagnostic : result.diagnostics.all()) {
    CHECK(diagnostic.code == "syntax");
    CHECK(diagnostic.severity == Severity::Error);
  }
  // The statements with an error are left out, the others kept.
  CHECK(paramNames(result) == std::vector<std::string>{"b", "f"});
  CHECK(statementsOf<FeatureStmt>(result).empty());
  CHECK(statementsOf<ConstraintStmt>(result).empty());
}

TEST_CASE("recovery skips to the end of the broken statement", "[grammar]") {
  ParseResult result =
      parse("block b(w = 1 h = 2);\nblock c(w = 1);\nanalysis { meshsize 10; plate c; }");
  CHECK(messages(result.diagnostics) ==
        Messages{"1:15 unexpected 'h'; expected ')'", "3:21 unexpected '10'"});
  auto features = statementsOf<FeatureStmt>(result);
  REQUIRE(features.size() == 1);
  CHECK(features[0].name.text == "c");
  CHECK(directivesOf<AbstractionDirective>(result).size() == 1);
}

TEST_CASE("a missing ';'", "[grammar]") {
  // Where the statement should have ended, not where the next one starts.
  CHECK(messages(parse("param a = 1\nparam b = 2;").diagnostics) ==
        Messages{"1:12 expected ';' after '1'"});
  CHECK(messages(parse("units mm\nblock b();").diagnostics) ==
        Messages{"1:9 expected ';' after 'mm'"});
  CHECK(messages(parse("param a = 1 # no semicolon\n").diagnostics) ==
        Messages{"1:12 expected ';' after '1'"});
  CHECK(messages(parse("param a = 1 2;").diagnostics) ==
        Messages{"1:13 unexpected '2'; expected ';'"});
}

TEST_CASE("an error token range covers the whole token", "[grammar]") {
  ParseResult result = parse("param a = 1 head;");
  REQUIRE(result.diagnostics.all().size() == 1);
  CHECK(span(result.diagnostics.all()[0].range) == "1:13-1:16");
}

TEST_CASE("unknown characters are errors at the characters", "[grammar]") {
  CHECK(messages(parse("param a = 1 $ 2;").diagnostics) ==
        Messages{"1:13 unexpected character '$'"});
  CHECK(messages(parse("param a = 1;\n  @@ param b = 2;").diagnostics) ==
        Messages{"2:3 unexpected characters '@@'"});
  CHECK(messages(parse("param \xC2\xB5 = 1;").diagnostics) ==
        Messages{"1:7 unexpected character '\xC2\xB5'"});
  CHECK(messages(parse("param a = 1;\x01").diagnostics) ==
        Messages{"1:13 unexpected character '\\x01'"});
  CHECK(messages(parse("param a = 1;\xFF\xFE").diagnostics) ==
        Messages{"1:13 unexpected characters '\\xFF\\xFE'"});
  // A statement after the bad character still parses.
  CHECK(paramNames(parse("param a = 1;\n  @@ param b = 2;")) == std::vector<std::string>{"a", "b"});
}

TEST_CASE("an unterminated block comment is an error at its start", "[grammar]") {
  ParseResult result = parse("param a = 1;\n  /* never closed\nparam b = 2;");
  CHECK(messages(result.diagnostics) ==
        Messages{"2:3 unterminated block comment: '/*' without '*/'"});
  CHECK(span(result.diagnostics.all()[0].range) == "2:3-2:4");
  CHECK(paramNames(result) == std::vector<std::string>{"a"});
  CHECK(messages(parse("param a = /* 1;").diagnostics) ==
        Messages{"1:11 unterminated block comment: '/*' without '*/'"});
  CHECK(messages(parse("param a = 1; /* ends in a star *").diagnostics) ==
        Messages{"1:14 unterminated block comment: '/*' without '*/'"});
}

TEST_CASE("a reserved word used as a name", "[grammar]") {
  CHECK(messages(parse("param units = 1;").diagnostics) ==
        Messages{"1:7 'units' is a reserved word and cannot be used as a name"});
  CHECK(messages(parse("block at(width = 1);").diagnostics) ==
        Messages{"1:7 'at' is a reserved word and cannot be used as a name"});
  CHECK(messages(parse("attach to.top to b.top;").diagnostics) ==
        Messages{"1:8 'to' is a reserved word and cannot be used as a name"});
  CHECK(messages(parse("param x = via + 1;").diagnostics) ==
        Messages{"1:11 'via' is a reserved word and cannot be used as a name"});
}

TEST_CASE("unexpected tokens name what was expected", "[grammar]") {
  CHECK(messages(parse("block b(w = 1) at (1, 2);").diagnostics) ==
        Messages{"1:24 unexpected ')'; expected ','"});
  CHECK(messages(parse("block b(w 1);").diagnostics) == Messages{"1:10 expected '=' after 'w'"});
  CHECK(messages(parse("analysis { plate a; ").diagnostics) ==
        Messages{"1:20 unexpected end of file; expected '}' or a name"});
  CHECK(messages(parse("foo;").diagnostics) == Messages{"1:4 unexpected ';'; expected a name"});
  CHECK(messages(parse("; param a = 1;").diagnostics) ==
        Messages{"1:1 unexpected ';'; expected a statement or end of file"});
  CHECK(messages(parse("param a = 1;\n) ) param b = 2;").diagnostics) ==
        Messages{"2:1 unexpected ')'; expected a statement or end of file"});
}

TEST_CASE("junk at the start of a script or block loses nothing after it", "[grammar]") {
  ParseResult script = parse(") ) param a = 1;");
  CHECK(messages(script.diagnostics) ==
        Messages{"1:1 unexpected ')'; expected a statement or end of file"});
  CHECK(paramNames(script) == std::vector<std::string>{"a"});
  ParseResult block = parse("analysis { ) ) plate a; }");
  CHECK(messages(block.diagnostics) == Messages{"1:12 unexpected ')'; expected '}' or a name"});
  CHECK(directivesOf<AbstractionDirective>(block).size() == 1);
}

TEST_CASE("nesting deeper than 200 brackets is refused at the bracket", "[grammar]") {
  auto nested = [](std::size_t depth) {
    return "param x = " + std::string(depth, '(') + "1" + std::string(depth, ')') + ";";
  };
  ParseResult deepest = parse(nested(200));
  CHECK(deepest.diagnostics.all().empty());
  CHECK(show(statementsOf<ParamStmt>(deepest).at(0).value) == "1");

  ParseResult tooDeep = parse(nested(201));
  CHECK(messages(tooDeep.diagnostics) ==
        Messages{"1:211 nesting too deep: more than 200 open brackets"});
  CHECK(tooDeep.diagnostics.all()[0].code == "too-deep");
  CHECK(tooDeep.script.statements.empty());

  ParseResult stillTooDeep = parse(nested(100000));
  CHECK(stillTooDeep.diagnostics.all().size() == 1);
  CHECK(parseExpr(std::string(100000, '(')).diagnostics.all().size() == 1);
}

TEST_CASE("more than 1000 operators in one statement are refused", "[grammar]") {
  auto sum = [](std::size_t operators) {
    std::string text = "param x = 1";
    for (std::size_t i = 0; i < operators; ++i) text += "+1";
    return text + ";";
  };
  CHECK(parse(sum(1000)).diagnostics.all().empty());
  CHECK(messages(parse(sum(1001)).diagnostics) ==
        Messages{"1:2012 expression too long: more than 1000 operators in one statement"});
  CHECK(parse("param x = " + std::string(100000, '-') + "1;").diagnostics.all().size() == 1);
  // The count starts again with each statement.
  CHECK(parse(sum(1000) + sum(1000)).diagnostics.all().empty());
}

TEST_CASE("formatDiagnostic shows the place, the line and a caret", "[grammar]") {
  ParseResult result = parse("param a = 1;\nparam b = 2 3;\n");
  REQUIRE(result.diagnostics.all().size() == 1);
  CHECK(formatDiagnostic(result.diagnostics.all()[0]) ==
        "test.feat:2:13: error: unexpected '3'; expected ';'\n"
        "  param b = 2 3;\n"
        "              ^\n");

  ParseResult reserved = parse("units mm;\n\tparam units = 1;");
  REQUIRE(reserved.diagnostics.all().size() == 1);
  CHECK(formatDiagnostic(reserved.diagnostics.all()[0]) ==
        "test.feat:2:8: error: 'units' is a reserved word and cannot be used as a name\n"
        "  \tparam units = 1;\n"
        "  \t      ^~~~~\n");
}

TEST_CASE("ANTLR prints nothing to stderr", "[grammar]") {
  std::ostringstream captured;
  std::streambuf* original = std::cerr.rdbuf(captured.rdbuf());
  ParseResult result = parse("param = ; block ( ; attach . to ; analysis { x }");
  ExprParseResult expression = parseExpr(") 1 (");
  std::cerr.rdbuf(original);
  CHECK(result.diagnostics.hasErrors());
  CHECK(expression.diagnostics.hasErrors());
  CHECK(captured.str().empty());
}

TEST_CASE("arbitrary bytes give diagnostics, never an exception", "[grammar]") {
  std::string bytes;
  for (int i = 0; i < 256; ++i) bytes += static_cast<char>(i);
  bytes += bytes;
  ParseResult result;
  REQUIRE_NOTHROW(result = parse(bytes));
  CHECK(result.diagnostics.hasErrors());
  for (const Diagnostic& diagnostic : result.diagnostics.all()) {
    CHECK(diagnostic.code != "internal-error");
    CHECK(diagnostic.range.begin.line >= 1);
    CHECK(diagnostic.range.begin.col >= 1);
  }
  REQUIRE_NOTHROW(parseExpr(bytes));
  CHECK(parseExpr(std::string("1\0+2", 4)).expr == nullptr);
}
