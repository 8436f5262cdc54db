// The analysis directives of LANGUAGE.md 5.1 and 5.4: each form, and the
// checks of directive words and modifiers.
#include <catch2/catch.hpp>

#include "tests/grammar/parse_helpers.hpp"

using namespace featc::grammar;
using namespace featc::grammar::test;

namespace {

// The directives of `analysis { TEXT }`, which must parse without diagnostics.
ParseResult parseAnalysis(const std::string& text) {
  ParseResult result = parse("analysis { " + text + " }");
  CHECK(messages(result.diagnostics).empty());
  return result;
}

// The messages of `analysis { TEXT }` and the number of directives it kept.
std::vector<std::string> analysisErrors(const std::string& text, std::size_t kept = 0) {
  ParseResult result = parse("analysis { " + text + " }");
  auto blocks = statementsOf<AnalysisBlock>(result);
  REQUIRE(blocks.size() == 1);
  CHECK(blocks[0].directives.size() == kept);
  return messages(result.diagnostics);
}

using Messages = std::vector<std::string>;

}  // namespace

TEST_CASE("plate and beam, with and without a dimension", "[grammar]") {
  ParseResult result =
      parseAnalysis("plate head; plate rail drop width; beam leg; beam post along height;");
  auto directives = directivesOf<AbstractionDirective>(result);
  REQUIRE(directives.size() == 4);
  CHECK(directives[0].kind == AbstractionDirective::Kind::Plate);
  CHECK(directives[0].feature.text == "head");
  CHECK(span(directives[0].feature.range) == "1:18-1:21");
  CHECK_FALSE(directives[0].dimension.has_value());
  CHECK(span(directives[0].range) == "1:12-1:22");
  CHECK(directives[1].kind == AbstractionDirective::Kind::Plate);
  CHECK(directives[1].feature.text == "rail");
  REQUIRE(directives[1].dimension.has_value());
  CHECK(directives[1].dimension->text == "width");
  CHECK(span(directives[1].dimension->range) == "1:40-1:44");
  CHECK(directives[2].kind == AbstractionDirective::Kind::Beam);
  CHECK(directives[2].feature.text == "leg");
  CHECK_FALSE(directives[2].dimension.has_value());
  CHECK(directives[3].kind == AbstractionDirective::Kind::Beam);
  CHECK(directives[3].dimension->text == "height");
}

TEST_CASE("omit and keep", "[grammar]") {
  auto directives = directivesOf<AbstractionDirective>(parseAnalysis("omit bore; keep pin;"));
  REQUIRE(directives.size() == 2);
  CHECK(directives[0].kind == AbstractionDirective::Kind::Omit);
  CHECK(directives[0].feature.text == "bore");
  CHECK(directives[1].kind == AbstractionDirective::Kind::Keep);
  CHECK(directives[1].feature.text == "pin");
  CHECK(at(directives[1].feature.range) == "1:28");
}

TEST_CASE("auto ratio", "[grammar]") {
  auto directives = directivesOf<AutoRatioDirective>(parseAnalysis("auto ratio 0.1;"));
  REQUIRE(directives.size() == 1);
  CHECK(show(directives[0].ratio) == "0.1");
  CHECK(span(directives[0].ratio->range) == "1:23-1:25");
  CHECK(span(directives[0].range) == "1:12-1:26");
}

TEST_CASE("mesh size and mesh nodes", "[grammar]") {
  auto directives =
      directivesOf<MeshDirective>(parseAnalysis("mesh size 2 * t; mesh nodes 15000;"));
  REQUIRE(directives.size() == 2);
  CHECK(directives[0].kind == MeshDirective::Kind::Size);
  CHECK(show(directives[0].value) == "(* 2 t)");
  CHECK(directives[1].kind == MeshDirective::Kind::Nodes);
  CHECK(show(directives[1].value) == "15000");
}

TEST_CASE("material", "[grammar]") {
  auto directives = directivesOf<MaterialDirective>(
      parseAnalysis("material steel(E = 210000, nu = 0.3, density = 7.85e-9);"));
  REQUIRE(directives.size() == 1);
  const MaterialDirective& steel = directives[0];
  CHECK(steel.name.text == "steel");
  CHECK(span(steel.name.range) == "1:21-1:25");
  REQUIRE(steel.args.size() == 3);
  CHECK(steel.args[0].name.text == "E");
  CHECK(at(steel.args[0].name.range) == "1:27");
  CHECK(show(steel.args[0].value) == "210000");
  CHECK(steel.args[1].name.text == "nu");
  CHECK(steel.args[2].name.text == "density");
  CHECK(steel.args[2].value->value == 7.85e-9);
}

TEST_CASE("use, for every feature and for some", "[grammar]") {
  auto directives =
      directivesOf<UseDirective>(parseAnalysis("use steel; use wood for head, foot, plate;"));
  REQUIRE(directives.size() == 2);
  CHECK(directives[0].material.text == "steel");
  CHECK(directives[0].features.empty());
  CHECK(directives[1].material.text == "wood");
  REQUIRE(directives[1].features.size() == 3);
  CHECK(directives[1].features[0].text == "head");
  CHECK(at(directives[1].features[0].range) == "1:36");
  CHECK(directives[1].features[2].text == "plate");
}

TEST_CASE("fix", "[grammar]") {
  auto directives = directivesOf<FixDirective>(parseAnalysis("fix head.bottom;"));
  REQUIRE(directives.size() == 1);
  CHECK(directives[0].entity.feature.text == "head");
  CHECK(directives[0].entity.entity.text == "bottom");
  CHECK(span(directives[0].entity.range) == "1:16-1:26");
  CHECK(span(directives[0].range) == "1:12-1:27");
}

TEST_CASE("load pressure and load force", "[grammar]") {
  auto directives = directivesOf<LoadDirective>(
      parseAnalysis("load base.top pressure 0.002; load rail_l.top force (0, 0, -500);"));
  REQUIRE(directives.size() == 2);
  CHECK(directives[0].kind == LoadDirective::Kind::Pressure);
  CHECK(directives[0].entity.feature.text == "base");
  CHECK(directives[0].entity.entity.text == "top");
  CHECK(show(directives[0].pressure) == "0.002");
  CHECK(directives[1].kind == LoadDirective::Kind::Force);
  CHECK(directives[1].entity.feature.text == "rail_l");
  CHECK(show(directives[1].force[0]) == "0");
  CHECK(show(directives[1].force[2]) == "(- 500)");
  CHECK(at(directives[1].force[2]->range) == "1:71");
}

TEST_CASE("directive words name features and materials", "[grammar]") {
  ParseResult result = parseAnalysis("plate plate; omit mesh; use load for beam, fix;");
  auto abstractions = directivesOf<AbstractionDirective>(result);
  REQUIRE(abstractions.size() == 2);
  CHECK(abstractions[0].feature.text == "plate");
  CHECK(abstractions[1].feature.text == "mesh");
  auto uses = directivesOf<UseDirective>(result);
  REQUIRE(uses.size() == 1);
  CHECK(uses[0].material.text == "load");
  CHECK(uses[0].features[1].text == "fix");
}

TEST_CASE("an unknown directive word is an error at the word", "[grammar]") {
  CHECK(analysisErrors("plat head;") == Messages{"1:12 unknown analysis directive 'plat'"});
  CHECK(analysisErrors("meshsize fine;") == Messages{"1:12 unknown analysis directive 'meshsize'"});
  CHECK(analysisErrors("fx a.top;") == Messages{"1:12 unknown analysis directive 'fx'"});
  CHECK(analysisErrors("metal steel(E = 1);") ==
        Messages{"1:12 unknown analysis directive 'metal'"});
  CHECK(analysisErrors("mesh_size is 10;") ==
        Messages{"1:12 unknown analysis directive 'mesh_size'"});
  // A word and a value do not make a directive at all.
  CHECK(analysisErrors("meshsize 10;") == Messages{"1:21 unexpected '10'"});
  ParseResult result = parse("analysis { plat head; }");
  CHECK(result.diagnostics.all()[0].code == "unknown-directive");
}

TEST_CASE("an unknown modifier is an error at the modifier", "[grammar]") {
  CHECK(analysisErrors("plate rail dropp width;") ==
        Messages{"1:23 unknown modifier 'dropp' for 'plate'; expected 'drop'"});
  CHECK(analysisErrors("beam leg drop width;") ==
        Messages{"1:21 unknown modifier 'drop' for 'beam'; expected 'along'"});
  CHECK(analysisErrors("auto ratios 0.1;") ==
        Messages{"1:17 unknown modifier 'ratios' for 'auto'; expected 'ratio'"});
  CHECK(analysisErrors("mesh sizes 10;") ==
        Messages{"1:17 unknown modifier 'sizes' for 'mesh'; expected 'size' or 'nodes'"});
  CHECK(analysisErrors("use steel fr head;") ==
        Messages{"1:22 unknown modifier 'fr' for 'use'; expected 'for'"});
  CHECK(analysisErrors("load a.top presure 1;") ==
        Messages{"1:23 unknown modifier 'presure' for 'load'; expected 'pressure' or 'force'"});
  ParseResult result = parse("analysis { mesh sizes 10; }");
  CHECK(result.diagnostics.all()[0].code == "unknown-modifier");
}

TEST_CASE("a directive in a form its word does not take", "[grammar]") {
  CHECK(analysisErrors("omit bore drop width;") ==
        Messages{"1:22 'omit' is written 'omit FEATURE;'"});
  CHECK(analysisErrors("mesh size;") ==
        Messages{"1:12 'mesh' is written 'mesh size VALUE;', 'mesh nodes VALUE;', 'mesh size VALUE near F;' "
                 "or 'mesh size VALUE on F.E;'"});
  CHECK(analysisErrors("plate head.top;") ==
        Messages{"1:12 'plate' is written 'plate FEATURE;' or 'plate FEATURE drop DIMENSION;'"});
  CHECK(analysisErrors("material steel;") ==
        Messages{"1:12 'material' is written 'material NAME(ARG = VALUE, ...);'"});
  CHECK(analysisErrors("fix head.top pressure 1;") ==
        Messages{"1:25 'fix' is written 'fix FEATURE.ENTITY;'"});
  CHECK(analysisErrors("load head.top;") ==
        Messages{"1:12 'load' is written 'load FEATURE.ENTITY pressure VALUE;' or "
                 "'load FEATURE.ENTITY force (X, Y, Z);'"});
  CHECK(analysisErrors("plate rail drop width, height;") ==
        Messages{"1:35 'drop' takes one dimension"});
  CHECK(analysisErrors("load a.top pressure (1, 2, 3);") ==
        Messages{"1:23 'pressure' takes one value, not (X, Y, Z)"});
  CHECK(analysisErrors("load a.top force 5;") ==
        Messages{"1:23 'force' takes three values: (X, Y, Z)"});
  ParseResult result = parse("analysis { mesh size; }");
  CHECK(result.diagnostics.all()[0].code == "malformed-directive");
}

TEST_CASE("a bad directive is left out, the others are kept", "[grammar]") {
  CHECK(analysisErrors("plate a; plat b; mesh size 10; omit c", 2) ==
        Messages{"1:21 unknown analysis directive 'plat'", "1:50 unexpected '}'"});
}
