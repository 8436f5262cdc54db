// Expressions (LANGUAGE.md section 2): numbers, precedence, associativity,
// calls, references, their ranges, and parseExpression.
#include <catch2/catch.hpp>

#include <cmath>

#include "tests/grammar/parse_helpers.hpp"

using namespace featc::grammar;
using namespace featc::grammar::test;

namespace {

// The value expression of `param x = TEXT;`, parsed as a script.
ExprPtr paramValue(const std::string& text) {
  ParseResult result = parse("param x = " + text + ";");
  REQUIRE(result.diagnostics.all().empty());
  auto params = statementsOf<ParamStmt>(result);
  REQUIRE(params.size() == 1);
  return params[0].value;
}

}  // namespace

TEST_CASE("numbers in every form", "[grammar]") {
  CHECK(paramValue("12")->value == 12);
  CHECK(paramValue("12.5")->value == 12.5);
  CHECK(paramValue(".5")->value == 0.5);
  CHECK(paramValue("1e-3")->value == 1e-3);
  CHECK(paramValue("1.5E+3")->value == 1500);
  CHECK(paramValue("7.85e-9")->value == 7.85e-9);
  CHECK(paramValue(".25e2")->value == 25);
  CHECK(paramValue("0012")->value == 12);
  ExprPtr number = paramValue("1.5E+3");
  CHECK(number->kind == Expr::Kind::Number);
  CHECK(span(number->range) == "1:11-1:16");
}

TEST_CASE("* and / bind tighter than + and -", "[grammar]") {
  CHECK(show(paramValue("1 + 2 * 3")) == "(+ 1 (* 2 3))");
  CHECK(show(paramValue("1 * 2 + 3")) == "(+ (* 1 2) 3)");
  CHECK(show(paramValue("a - b / c")) == "(- a (/ b c))");
  CHECK(show(paramValue("(1 + 2) * 3")) == "(* (+ 1 2) 3)");
}

TEST_CASE("+ - * / are left-associative", "[grammar]") {
  CHECK(show(paramValue("a-b-c")) == "(- (- a b) c)");
  CHECK(show(paramValue("a/b/c")) == "(/ (/ a b) c)");
  CHECK(show(paramValue("a-b+c")) == "(+ (- a b) c)");
  CHECK(show(paramValue("a*b/c*d")) == "(* (/ (* a b) c) d)");
}

TEST_CASE("^ is right-associative and binds tighter than unary minus", "[grammar]") {
  CHECK(show(paramValue("2^3^2")) == "(^ 2 (^ 3 2))");
  CHECK(show(paramValue("-2^2")) == "(- (^ 2 2))");
  CHECK(show(paramValue("2*3^2")) == "(* 2 (^ 3 2))");
  CHECK(show(paramValue("(-2)^2")) == "(^ (- 2) 2)");
  CHECK(show(paramValue("a^b^c^d")) == "(^ a (^ b (^ c d)))");
}

TEST_CASE("an exponent may carry a sign", "[grammar]") {
  CHECK(show(paramValue("2^-1")) == "(^ 2 (- 1))");
  CHECK(show(paramValue("2^-3^2")) == "(^ 2 (- (^ 3 2)))");
  CHECK(show(paramValue("2^+3")) == "(^ 2 3)");
  CHECK(show(paramValue("-2^-2^-2")) == "(- (^ 2 (- (^ 2 (- 2)))))");
}

TEST_CASE("unary minus and plus", "[grammar]") {
  CHECK(show(paramValue("-a")) == "(- a)");
  CHECK(show(paramValue("--a")) == "(- (- a))");
  CHECK(show(paramValue("+a")) == "a");
  CHECK(show(paramValue("-a * b")) == "(* (- a) b)");
  CHECK(show(paramValue("a - -b")) == "(- a (- b))");
  CHECK(show(paramValue("a * -b")) == "(* a (- b))");
  ExprPtr negation = paramValue("- t");
  CHECK(negation->kind == Expr::Kind::Unary);
  CHECK(negation->op == '-');
  CHECK(span(negation->range) == "1:11-1:13");
}

TEST_CASE("function calls", "[grammar]") {
  CHECK(show(paramValue("max(a, b, 3)")) == "(max a b 3)");
  CHECK(show(paramValue("sqrt(2 * t)")) == "(sqrt (* 2 t))");
  CHECK(show(paramValue("min(abs(-a), cos(90))")) == "(min (abs (- a)) (cos 90))");
  CHECK(show(paramValue("f()")) == "(f)");
  ExprPtr call = paramValue("max(a, 1)");
  CHECK(call->kind == Expr::Kind::Call);
  CHECK(call->name == "max");
  CHECK(span(call->range) == "1:11-1:19");
  CHECK(span(call->args[1]->range) == "1:18-1:18");
}

TEST_CASE("references to model and feature parameters", "[grammar]") {
  ExprPtr param = paramValue("t");
  CHECK(param->kind == Expr::Kind::Param);
  CHECK(param->name == "t");
  ExprPtr member = paramValue("head.width");
  CHECK(member->kind == Expr::Kind::FeatureParam);
  CHECK(member->name == "head");
  CHECK(member->member == "width");
  CHECK(span(member->range) == "1:11-1:20");
}

TEST_CASE("expression ranges cover their operands", "[grammar]") {
  ExprPtr sum = paramValue("(a + b) * 2");
  CHECK(span(sum->range) == "1:12-1:21");           // from a: brackets are not part of it
  CHECK(span(sum->args[0]->range) == "1:12-1:16");  // a + b
  ExprPtr power = paramValue("2 ^ -x");
  CHECK(span(power->range) == "1:11-1:16");
  CHECK(span(power->args[1]->range) == "1:15-1:16");
}

TEST_CASE("parseExpression parses one expression", "[grammar]") {
  ExprParseResult result = parseExpr("25");
  REQUIRE(result.diagnostics.all().empty());
  CHECK(show(result.expr) == "25");
  CHECK(show(parseExpr(" 2 * t + head.width ").expr) == "(+ (* 2 t) head.width)");
  CHECK(show(parseExpr("-2^2 # a comment").expr) == "(- (^ 2 2))");
}

TEST_CASE("parseExpression rejects trailing junk and empty input", "[grammar]") {
  ExprParseResult junk = parseExpr("25 mm");
  CHECK(junk.expr == nullptr);
  CHECK(messages(junk.diagnostics) ==
        std::vector<std::string>{"1:4 unexpected 'mm'; expected end of input"});
  CHECK(junk.diagnostics.all()[0].code == "syntax");

  ExprParseResult semicolon = parseExpr("25;");
  CHECK(semicolon.expr == nullptr);
  CHECK(messages(semicolon.diagnostics) ==
        std::vector<std::string>{"1:3 unexpected ';'; expected end of input"});

  ExprParseResult empty = parseExpr("");
  CHECK(empty.expr == nullptr);
  CHECK(messages(empty.diagnostics) ==
        std::vector<std::string>{"1:1 unexpected end of input; expected an expression"});

  ExprParseResult unfinished = parseExpr("2 *");
  CHECK(unfinished.expr == nullptr);
  CHECK(messages(unfinished.diagnostics) ==
        std::vector<std::string>{"1:4 unexpected end of input; expected an expression"});
}

TEST_CASE("a number overflowing to infinity is an error at the number", "[grammar]") {
  ParseResult result = parse("param big = 2 * 1e400;");
  CHECK(messages(result.diagnostics) ==
        std::vector<std::string>{"1:17 number '1e400' is out of range"});
  CHECK(result.diagnostics.all()[0].code == "number-out-of-range");
  CHECK(span(result.diagnostics.all()[0].range) == "1:17-1:21");

  ExprParseResult expression = parseExpr("1e400");
  CHECK(expression.expr == nullptr);
  CHECK(expression.diagnostics.hasErrors());
}

TEST_CASE("a subnormal number is kept", "[grammar]") {
  ExprParseResult result = parseExpr("1e-310");
  REQUIRE(result.expr != nullptr);
  CHECK(result.expr->value > 0);
  CHECK(std::isfinite(result.expr->value));
}
