#include <catch2/catch.hpp>
#include <cmath>

#include "tests/support/script.hpp"

using namespace featc;

namespace {

double paramValue(const std::string& expr, const std::string& extra = "") {
  auto b = test::build(extra + "param x = " + expr + ";\n");
  if (b.diagnostics.hasErrors()) throw std::runtime_error(b.diagnostics.all().front().message);
  return b.model.params[b.model.findParam("x")->v].value;
}

}  // namespace

TEST_CASE("arithmetic follows the precedence of LANGUAGE.md", "[kernel]") {
  CHECK(paramValue("1 + 2 * 3") == 7);
  CHECK(paramValue("(1 + 2) * 3") == 9);
  CHECK(paramValue("10 - 4 - 3") == 3);
  CHECK(paramValue("12 / 3 / 2") == 2);
  CHECK(paramValue("-2^2") == -4);
  CHECK(paramValue("2^3^2") == 512);
  CHECK(paramValue(".5 + 1e-3") == Approx(0.501));
}

TEST_CASE("functions take degrees and check their arity", "[kernel]") {
  CHECK(paramValue("min(3, 1, 2)") == 1);
  CHECK(paramValue("max(3, 7)") == 7);
  CHECK(paramValue("abs(-4)") == 4);
  CHECK(paramValue("sqrt(16)") == 4);
  CHECK(paramValue("sin(30)") == Approx(0.5));
  CHECK(paramValue("cos(60)") == Approx(0.5));
  CHECK(paramValue("tan(45)") == Approx(1.0));
  auto b = test::build("param x = min(1);\n");
  const auto& e = test::only(b.diagnostics, Severity::Error);
  CHECK(e.code == "function-arity");
  CHECK(test::at(e) == "1:11");
}

TEST_CASE("expression errors point at the sub-expression", "[kernel]") {
  struct Case {
    std::string text, code, where;
  };
  for (const auto& c : std::vector<Case>{
           {"param x = 1 / 0;\n", "division-by-zero", "1:15"},
           {"param x = 1 + sqrt(0 - 4);\n", "domain", "1:15"},
           {"param x = tan(90);\n", "domain", "1:11"},
           {"param x = foo(1);\n", "unknown-function", "1:11"},
           {"param x = sin(1, 2);\n", "function-arity", "1:11"},
           {"param x = 10^400;\n", "not-finite", "1:11"},
           {"param x = y + 1;\n", "unknown-param", "1:11"},
           {"param x = nothing.width;\n", "unknown-feature", "1:11"},
       }) {
    INFO(c.text);
    auto b = test::build(c.text);
    const auto& e = test::only(b.diagnostics, Severity::Error);
    CHECK(e.code == c.code);
    CHECK(test::at(e) == c.where);
  }
}

TEST_CASE("names may be used before they are defined", "[kernel]") {
  CHECK(paramValue("a * 2", "param a = b + 1;\nparam b = 4;\n") == 10);
  auto b = test::build("block box(width = w, length = box.width * 2, height = 1);\nparam w = 3;\n");
  REQUIRE_FALSE(b.diagnostics.hasErrors());
  CHECK(b.model.features[0].arg("length") == 6);
}

TEST_CASE("a plate's height and thickness are the same value", "[kernel]") {
  auto b = test::build(
      "plate p(width = 10, length = 10, thickness = 2);\n"
      "param a = p.height + p.thickness;\n");
  REQUIRE_FALSE(b.diagnostics.hasErrors());
  CHECK(b.model.params[0].value == 4);
}

TEST_CASE("a cycle is reported once, at its first member, naming every member", "[kernel]") {
  auto b = test::build("param a = c + 1;\nparam b = a * 2;\nparam c = b - 1;\nparam d = a;\n");
  const auto& e = test::only(b.diagnostics, Severity::Error);
  CHECK(e.code == "cycle");
  CHECK(test::at(e) == "1:7");
  CHECK(e.message ==
        "cyclic definition: parameter 'a' (test.feat:1:7) -> parameter 'c' (test.feat:3:7) -> "
        "parameter 'b' (test.feat:2:7) -> parameter 'a'");
  REQUIRE(e.notes.size() == 3);
}

TEST_CASE("a cycle through feature arguments names the arguments", "[kernel]") {
  auto b = test::build("block k(width = k.length, length = k.width, height = 1);\n");
  const auto& e = test::only(b.diagnostics, Severity::Error);
  CHECK(e.code == "cycle");
  CHECK(test::at(e) == "1:9");
  CHECK(e.message.find("'k.width' (test.feat:1:9)") != std::string::npos);
  CHECK(e.message.find("'k.length' (test.feat:1:27)") != std::string::npos);
}
