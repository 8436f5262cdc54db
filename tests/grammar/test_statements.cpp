// Statements of LANGUAGE.md section 2, their AST contents and source ranges.
#include <catch2/catch.hpp>

#include "tests/grammar/parse_helpers.hpp"

using namespace featc::grammar;
using namespace featc::grammar::test;

TEST_CASE("units statement", "[grammar]") {
  ParseResult result = parse("units cm;");
  REQUIRE(result.diagnostics.all().empty());
  auto units = statementsOf<UnitsStmt>(result);
  REQUIRE(units.size() == 1);
  CHECK(units[0].unit.text == "cm");
  CHECK(span(units[0].unit.range) == "1:7-1:8");
  CHECK(span(units[0].range) == "1:1-1:9");
  CHECK(units[0].range.file == result.script.source);
  CHECK(units[0].range.path() == "test.feat");
}

TEST_CASE("param statement", "[grammar]") {
  ParseResult result = parse("param  thick = 2 * t;");
  REQUIRE(result.diagnostics.all().empty());
  auto params = statementsOf<ParamStmt>(result);
  REQUIRE(params.size() == 1);
  CHECK(params[0].name.text == "thick");
  CHECK(span(params[0].name.range) == "1:8-1:12");
  CHECK(show(params[0].value) == "(* 2 t)");
  CHECK(span(params[0].value->range) == "1:16-1:20");
  CHECK(span(params[0].range) == "1:1-1:21");
}

TEST_CASE("feature statement with arguments and at", "[grammar]") {
  ParseResult result = parse("block head(width = W, length = t, height = 450) at (1, -2, z0);");
  REQUIRE(result.diagnostics.all().empty());
  auto features = statementsOf<FeatureStmt>(result);
  REQUIRE(features.size() == 1);
  const FeatureStmt& head = features[0];
  CHECK(head.kind.text == "block");
  CHECK(span(head.kind.range) == "1:1-1:5");
  CHECK(head.name.text == "head");
  CHECK(span(head.name.range) == "1:7-1:10");
  REQUIRE(head.args.size() == 3);
  CHECK(head.args[0].name.text == "width");
  CHECK(at(head.args[0].name.range) == "1:12");
  CHECK(show(head.args[0].value) == "W");
  CHECK(head.args[1].name.text == "length");
  CHECK(at(head.args[1].name.range) == "1:23");
  CHECK(head.args[2].name.text == "height");
  CHECK(show(head.args[2].value) == "450");
  REQUIRE(head.at.has_value());
  CHECK(show((*head.at)[0]) == "1");
  CHECK(show((*head.at)[1]) == "(- 2)");
  CHECK(show((*head.at)[2]) == "z0");
  CHECK(span(head.atRange) == "1:49-1:62");
  CHECK(span(head.range) == "1:1-1:63");
}

TEST_CASE("feature statement without arguments or at", "[grammar]") {
  ParseResult result = parse("hole bore();");
  REQUIRE(result.diagnostics.all().empty());
  auto features = statementsOf<FeatureStmt>(result);
  REQUIRE(features.size() == 1);
  CHECK(features[0].kind.text == "hole");
  CHECK(features[0].args.empty());
  CHECK_FALSE(features[0].at.has_value());
}

TEST_CASE("feature kinds and directive words are names where they do not start a statement",
          "[grammar]") {
  ParseResult result = parse("block plate(width = 1);\nplate mesh(width = beam.width);");
  REQUIRE(result.diagnostics.all().empty());
  auto features = statementsOf<FeatureStmt>(result);
  REQUIRE(features.size() == 2);
  CHECK(features[0].kind.text == "block");
  CHECK(features[0].name.text == "plate");
  CHECK(span(features[0].name.range) == "1:7-1:11");
  CHECK(features[1].kind.text == "plate");
  CHECK(features[1].name.text == "mesh");
  CHECK(show(features[1].args[0].value) == "beam.width");
}

TEST_CASE("attach statement, plain and aligned", "[grammar]") {
  ParseResult result =
      parse("attach rail.front to head.back;\nattach bore.top to base.top aligned;");
  REQUIRE(result.diagnostics.all().empty());
  auto constraints = statementsOf<ConstraintStmt>(result);
  REQUIRE(constraints.size() == 2);
  const ConstraintStmt& plain = constraints[0];
  CHECK(plain.kind == ConstraintStmt::Kind::Attach);
  CHECK(plain.a.feature.text == "rail");
  CHECK(plain.a.entity.text == "front");
  CHECK(span(plain.a.feature.range) == "1:8-1:11");
  CHECK(span(plain.a.entity.range) == "1:13-1:17");
  CHECK(span(plain.a.range) == "1:8-1:17");
  CHECK(plain.b.feature.text == "head");
  CHECK(plain.b.entity.text == "back");
  CHECK(span(plain.b.range) == "1:22-1:30");
  CHECK_FALSE(plain.aligned);
  CHECK(plain.offset == nullptr);
  CHECK(span(plain.range) == "1:1-1:31");
  CHECK(constraints[1].aligned);
  CHECK(at(constraints[1].a.feature.range) == "2:8");
  CHECK(span(constraints[1].range) == "2:1-2:36");
}

TEST_CASE("position statement, with and without offset", "[grammar]") {
  ParseResult result =
      parse("position rail.bottom to head.bottom = z0 + 1;\nposition a.left to b.left;");
  REQUIRE(result.diagnostics.all().empty());
  auto constraints = statementsOf<ConstraintStmt>(result);
  REQUIRE(constraints.size() == 2);
  CHECK(constraints[0].kind == ConstraintStmt::Kind::Position);
  CHECK(constraints[0].a.feature.text == "rail");
  CHECK(constraints[0].a.entity.text == "bottom");
  CHECK(constraints[0].b.feature.text == "head");
  CHECK(show(constraints[0].offset) == "(+ z0 1)");
  CHECK(span(constraints[0].offset->range) == "1:39-1:44");
  CHECK(constraints[1].kind == ConstraintStmt::Kind::Position);
  CHECK(constraints[1].offset == nullptr);
  CHECK(at(constraints[1].b.entity.range) == "2:22");
}

TEST_CASE("analysis block range and an empty block", "[grammar]") {
  ParseResult result = parse("analysis {\n  plate head;\n}\nanalysis {}");
  REQUIRE(result.diagnostics.all().empty());
  auto blocks = statementsOf<AnalysisBlock>(result);
  REQUIRE(blocks.size() == 2);
  CHECK(span(blocks[0].range) == "1:1-3:1");
  CHECK(blocks[0].directives.size() == 1);
  CHECK(blocks[1].directives.empty());
}

TEST_CASE("names may be used before the statement that defines them", "[grammar]") {
  ParseResult result = parse(
      "position a.top to b.bottom = gap;\n"
      "block a(width = b.width, length = 1, height = 1);\n"
      "block b(width = w, length = 1, height = 1);\n"
      "param gap = w / 2;\n"
      "param w = 10;\n");
  CHECK(result.diagnostics.all().empty());
  CHECK(result.script.statements.size() == 5);
}

TEST_CASE("comments of all three kinds", "[grammar]") {
  ParseResult result = parse(
      "# hash comment\n"
      "param a = 1; // slash comment\n"
      "/* block\n"
      "   comment */ param /* inside */ b = 2; # param c = 3;\n"
      "// param d = 4;\n");
  REQUIRE(result.diagnostics.all().empty());
  auto params = statementsOf<ParamStmt>(result);
  REQUIRE(params.size() == 2);
  CHECK(params[0].name.text == "a");
  CHECK(at(params[0].name.range) == "2:7");
  CHECK(params[1].name.text == "b");
  CHECK(at(params[1].name.range) == "4:34");
  CHECK(span(params[1].range) == "4:15-4:39");
}

TEST_CASE("statements keep their order", "[grammar]") {
  ParseResult result = parse("units m; param a = 1; block b(); attach b.top to c.top; analysis {}");
  REQUIRE(result.diagnostics.all().empty());
  const auto& statements = result.script.statements;
  REQUIRE(statements.size() == 5);
  CHECK(std::holds_alternative<UnitsStmt>(statements[0]));
  CHECK(std::holds_alternative<ParamStmt>(statements[1]));
  CHECK(std::holds_alternative<FeatureStmt>(statements[2]));
  CHECK(std::holds_alternative<ConstraintStmt>(statements[3]));
  CHECK(std::holds_alternative<AnalysisBlock>(statements[4]));
}

TEST_CASE("columns count bytes, lines end with LF or CRLF", "[grammar]") {
  ParseResult result = parse("# größe\r\n/* µ */ param x = 1;\r\nparam y = 2;");
  REQUIRE(result.diagnostics.all().empty());
  auto params = statementsOf<ParamStmt>(result);
  REQUIRE(params.size() == 2);
  CHECK(at(params[0].name.range) == "2:16");  // "µ" is two bytes
  CHECK(at(params[1].name.range) == "3:7");
}

TEST_CASE("a UTF-8 byte order mark is ignored", "[grammar]") {
  ParseResult result = parse("\xEF\xBB\xBFparam x = 1;");
  REQUIRE(result.diagnostics.all().empty());
  auto params = statementsOf<ParamStmt>(result);
  REQUIRE(params.size() == 1);
  CHECK(at(params[0].name.range) == "1:10");
}

TEST_CASE("an empty script or one of comments only has no statements", "[grammar]") {
  CHECK(parse("").script.statements.empty());
  CHECK(parse("").diagnostics.all().empty());
  CHECK(parse("  # nothing\n/* at all */\n").diagnostics.all().empty());
}

TEST_CASE("the complete example of LANGUAGE.md section 6 parses", "[grammar]") {
  ParseResult result = parse(R"(units mm;
param t  = 20;     # board thickness
param h  = 200;    # side rail height
param H  = 450;    # head and foot board height
param L  = 2000;   # outer length
param W  = 900;    # outer width
param z0 = 150;    # rail bottom above the floor

block head(width = W, length = t, height = H);          # root, at the origin

block rail_l(width = t, length = L - 2*t, height = h);
attach   rail_l.front  to head.back;
position rail_l.left   to head.left = 0;
position rail_l.bottom to head.bottom = z0;

block rail_r(width = t, length = L - 2*t, height = h);
attach   rail_r.front  to head.back;
position rail_r.right  to head.right = 0;
position rail_r.bottom to head.bottom = z0;

block foot(width = W, length = t, height = H);
attach   foot.front  to rail_l.back;
attach   foot.front  to rail_r.back;       # redundant: the foot meets both rails
position foot.left   to head.left = 0;
position foot.right  to head.right = 0;    # redundant
position foot.bottom to head.bottom = 0;

block base(width = W - 2*t, length = L - 2*t, height = t);
attach   base.left   to rail_l.right;
attach   base.right  to rail_r.left;       # redundant
attach   base.front  to head.back;
attach   base.back   to foot.front;        # redundant
position base.bottom to rail_l.bottom = 0;
position base.bottom to rail_r.bottom = 0; # redundant

analysis {
  plate head; plate foot; plate rail_l; plate rail_r; plate base;
  mesh size 25;
}
)");
  CHECK(result.diagnostics.all().empty());
  CHECK(statementsOf<UnitsStmt>(result).size() == 1);
  CHECK(statementsOf<ParamStmt>(result).size() == 6);
  CHECK(statementsOf<FeatureStmt>(result).size() == 5);
  CHECK(statementsOf<ConstraintStmt>(result).size() == 17);
  CHECK(directivesOf<AbstractionDirective>(result).size() == 5);
  CHECK(directivesOf<MeshDirective>(result).size() == 1);
}
