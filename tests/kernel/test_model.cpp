#include <catch2/catch.hpp>

#include "tests/support/script.hpp"

using namespace featc;

namespace {

struct ErrorCase {
  std::string text, code, where;
};

void checkSingleError(const ErrorCase& c) {
  INFO(c.text);
  auto b = test::build(c.text);
  const auto& e = test::only(b.diagnostics, Severity::Error);
  CHECK(e.code == c.code);
  CHECK(test::at(e) == c.where);
}

}  // namespace

TEST_CASE("features keep their arguments in canonical order", "[kernel]") {
  auto b = test::build(
      "units cm;\n"
      "block b(height = 3, width = 1, length = 2);\n"
      "plate p(width = 4, length = 5, height = 0.5);\n"
      "hole h(radius = 1, height = 9);\n");
  REQUIRE_FALSE(b.diagnostics.hasErrors());
  CHECK(b.model.units == kernel::Units::Cm);
  const auto& block = b.model.features[0];
  REQUIRE(block.args.size() == 3);
  CHECK(block.args[0].name == "width");
  CHECK(block.extent() == std::array<double, 3>{1, 2, 3});
  CHECK(b.model.features[1].args[2].name == "thickness");
  CHECK(b.model.features[1].arg("thickness") == 0.5);
  CHECK(b.model.features[2].nature() == kernel::Nature::Subtractive);
  CHECK(b.model.features[2].extent() == std::array<double, 3>{2, 2, 9});
}

TEST_CASE("feature and argument errors point at the name", "[kernel]") {
  for (const auto& c : std::vector<ErrorCase>{
           {"blok b(width = 1, length = 1, height = 1);\n", "unknown-kind", "1:1"},
           {"block b(width = 1, length = 1, height = 1, radius = 2);\n", "unknown-argument",
            "1:44"},
           {"block b(width = 1, length = 1);\n", "missing-argument", "1:7"},
           {"block b(width = 1, width = 2, length = 1, height = 1);\n", "duplicate-argument",
            "1:20"},
           {"block b(width = 1, length = 0, height = 1);\n", "non-positive-size", "1:20"},
           {"param w = 5;\nblock b(width = 1 - w, length = 1, height = 1);\n", "non-positive-size",
            "2:9"},
           {"block b(width = 1, length = 1, height = 1);\nblock b(width = 1, length = 1, height "
            "= 1);\n",
            "duplicate-feature", "2:7"},
           {"param a = 1;\nparam a = 2;\n", "duplicate-param", "2:7"},
           {"units ft;\n", "unknown-units", "1:7"},
           {"units mm;\nunits cm;\n", "duplicate-units", "2:1"},
           {"block b(width = 1, length = 1, height = b.radius);\n", "unknown-member", "1:41"},
       })
    checkSingleError(c);
}

TEST_CASE("constraint errors point at the reference", "[kernel]") {
  const std::string two =
      "block a(width = 10, length = 10, height = 10);\n"
      "block b(width = 1, length = 1, height = 1);\n";
  for (const auto& c : std::vector<ErrorCase>{
           {two + "attach b.bottom to c.top;\n", "unknown-feature", "3:20"},
           {two + "attach b.bottom to a.up;\n", "unknown-entity", "3:22"},
           {two + "attach b.axis to a.top;\n", "unknown-entity", "3:10"},
           {two + "attach a.bottom to b.top;\n", "constrained-root", "3:8"},
           {two + "attach b.bottom to b.top;\n", "self-constraint", "3:20"},
           {two + "block c(width = 1, length = 1, height = 1) at (1, 2, 3);\n", "at-not-root",
            "3:44"},
           {two + "cylinder c(radius = 1, height = 1);\nattach c.axis to a.top;\n",
            "axis-attach", "4:10"},
           {two + "cylinder c(radius = 1, height = 1);\nposition b.left to c.axis = 0;\n",
            "axis-reference", "4:22"},
           {two + "cylinder c(radius = 1, height = 1);\nattach b.bottom to c.side;\n",
            "side-constraint", "4:22"},
           {two + "attach b.side to a.top;\n", "unknown-entity", "3:10"},  // a block has no side
       })
    checkSingleError(c);
  auto side = test::build("block a(width = 10, length = 10, height = 10);\ncylinder c(radius = 1, height = 1);\n"
                          "attach c.side to a.top;\n");
  CHECK(test::only(side.diagnostics, Severity::Error).message ==
        "'c.side' is not planar and cannot be constrained; a cylinder is placed by its bottom, top or axis");
}

TEST_CASE("sizes outside what featc models are errors at the argument, before any geometry",
          "[kernel]") {
  auto tiny = test::build("block b(width = 1e-8, length = 11, height = 13);\n");
  const auto& t = test::only(tiny.diagnostics, Severity::Error);
  CHECK(t.code == "size-out-of-range");
  CHECK(test::at(t) == "1:9");
  CHECK(t.message == "'b.width' = 1e-08 mm is below the smallest size featc models (1e-05 mm to "
                     "1e+07 mm)");

  auto huge = test::build("units m;\nparam w = 1e150;\nblock b(width = 7, length = w, height = 13);\n");
  const auto& h = test::only(huge.diagnostics, Severity::Error);
  CHECK(h.code == "size-out-of-range");
  CHECK(test::at(h) == "3:20");
  CHECK(h.message.find("'b.length' = 1e+150 m is above the largest size") != std::string::npos);

  auto spread = test::build(
      "block plate(width = 2e6, length = 10, height = 10);\n"
      "block wire(width = 1, length = 1, height = 1);\nattach wire.bottom to plate.top;\n");
  const auto& r = test::only(spread.diagnostics, Severity::Error);
  CHECK(r.code == "size-ratio");
  CHECK(r.message.find("'wire.width' = 1 mm is less than 1/1e+06 of 'plate.width' = 2e+06 mm") !=
        std::string::npos);
  REQUIRE(r.notes.size() == 1);
  CHECK(r.notes[0].range.begin.col == 13);

  CHECK(test::build("block plate(width = 1e6, length = 10, height = 10);\n"
                    "block wire(width = 1, length = 1, height = 1);\n"
                    "attach wire.bottom to plate.top;\n")
            .placed);
}

TEST_CASE("the root may be placed by 'at'", "[kernel]") {
  auto b = test::build("param z = 4;\nblock a(width = 1, length = 1, height = 1) at (1, 2, z);\n");
  REQUIRE(b.placed);
  CHECK(b.placement.frames[0].origin == Vec3{1, 2, 4});
}

TEST_CASE("a feature kind word names a feature where it does not start a statement",
          "[kernel]") {
  auto b = test::build("block plate(width = 1, length = 2, height = 3);\n");
  REQUIRE_FALSE(b.diagnostics.hasErrors());
  CHECK(b.model.features[0].name == "plate");
  CHECK(b.model.features[0].kind == kernel::FeatureKind::Block);
}
