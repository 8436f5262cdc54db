#include <catch2/catch.hpp>

#include "tests/support/script.hpp"
#include "views/abstraction.hpp"

using namespace featc;
using views::Abstraction;

namespace {

struct Chosen {
  test::Built built;
  views::AbstractionResult result;
  const views::FeatureAbstraction& of(const std::string& name) const {
    return result.features[built.model.findFeature(name)->v];
  }
};

Chosen choose(const std::string& text) {
  Chosen c{test::build(text), {}};
  REQUIRE(c.built.placed);
  c.result = views::chooseAbstractions(c.built.model);
  return c;
}

const std::string kKinds =
    "block b(width = 10, length = 20, height = 30);\n"
    "plate p(width = 10, length = 20, thickness = 1);\n"
    "disc d(radius = 5, thickness = 1);\n"
    "beam m(width = 2, length = 2, height = 50);\n"
    "rod r(radius = 1, height = 40);\n"
    "hole h(radius = 1, height = 5);\n"
    "slot s(width = 1, length = 1, height = 1);\n";

}  // namespace

TEST_CASE("each kind has its default abstraction", "[views]") {
  auto c = choose(kKinds);
  CHECK(c.result.diagnostics.all().empty());
  CHECK(c.of("b").kind == Abstraction::Solid);
  CHECK(c.of("p").kind == Abstraction::Plate);
  CHECK(views::dimensionName(c.built.model.features[1], c.of("p").axis) == "thickness");
  CHECK(c.of("d").kind == Abstraction::Plate);
  CHECK(c.of("d").axis == 2);
  CHECK(c.of("m").kind == Abstraction::Beam);
  CHECK(c.of("m").axis == 2);
  CHECK(c.of("r").kind == Abstraction::Beam);
  CHECK(c.of("h").kind == Abstraction::Solid);
  CHECK(c.of("s").kind == Abstraction::Solid);
}

TEST_CASE("directives choose plate, beam, omit and keep", "[views]") {
  auto c = choose(kKinds +
                  "analysis {\n"
                  "  plate b;\n"          // thinnest of 10, 20, 30: width
                  "  beam p along width;\n"
                  "  omit h;\n"
                  "  keep m;\n"
                  "  plate r;\n"          // a cylinder's plate drops its height
                  "}\n");
  CHECK(c.result.diagnostics.all().empty());
  CHECK(c.of("b").kind == Abstraction::Plate);
  CHECK(c.of("b").axis == 0);
  CHECK(c.of("p").kind == Abstraction::Beam);
  CHECK(c.of("p").axis == 0);
  CHECK(c.of("h").kind == Abstraction::Omitted);
  CHECK(c.of("m").kind == Abstraction::Solid);
  CHECK(c.of("r").kind == Abstraction::Plate);
  CHECK(c.of("r").axis == 2);
}

TEST_CASE("ties go to height, then length, then width", "[views]") {
  auto c = choose(
      "block cube(width = 5, length = 5, height = 5);\n"
      "block flat(width = 5, length = 2, height = 2);\n"
      "analysis { plate cube; beam flat; }\n");
  CHECK(c.of("cube").axis == 2);
  CHECK(c.of("flat").axis == 0);  // longest: width alone
  auto d = choose(
      "block a(width = 9, length = 9, height = 1);\n"
      "block l(width = 3, length = 7, height = 7);\n"
      "analysis { beam a; plate l; }\n");
  CHECK(d.of("a").axis == 1);  // width and length tie: length
  CHECK(d.of("l").axis == 0);
}

TEST_CASE("auto ratio abstracts thin blocks without a directive", "[views]") {
  auto c = choose(
      "block thin(width = 100, length = 50, height = 4);\n"
      "block thick(width = 100, length = 50, height = 30);\n"
      "block kept(width = 100, length = 50, height = 2);\n"
      "analysis { auto ratio 0.1; keep kept; mesh size 5; }\n");
  CHECK(c.result.diagnostics.all().empty());
  CHECK(c.of("thin").kind == Abstraction::Plate);
  CHECK(c.of("thin").axis == 2);
  CHECK(c.of("thick").kind == Abstraction::Solid);
  CHECK(c.of("kept").kind == Abstraction::Solid);
  CHECK(c.result.settings.autoRatio == 0.1);
  CHECK(c.result.settings.meshSize == 5);
}

TEST_CASE("directive errors point at what is wrong", "[views]") {
  struct Case {
    std::string analysis, code, where;
  };
  for (const auto& x : std::vector<Case>{
           {"plate nothing;", "unknown-feature", "8:18"},
           {"plate h;", "abstract-subtractive", "8:12"},
           {"beam s;", "abstract-subtractive", "8:12"},
           {"plate b; omit b;", "duplicate-directive", "8:21"},
           {"plate b drop radius;", "unknown-dimension", "8:25"},
           {"beam r along width;", "unknown-dimension", "8:25"},
           {"mesh size 0;", "non-positive-setting", "8:22"},
           {"mesh size 1; mesh nodes 100;", "duplicate-directive", "8:25"},
           {"auto ratio -1;", "non-positive-setting", "8:23"},
       }) {
    INFO(x.analysis);
    auto c = choose(kKinds + "analysis { " + x.analysis + " }\n");
    const auto& e = test::only(c.result.diagnostics, Severity::Error);
    CHECK(e.code == x.code);
    CHECK(test::at(e) == x.where);
  }
}
