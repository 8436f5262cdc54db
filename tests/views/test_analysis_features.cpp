// Materials, supports and loads (LANGUAGE.md 5.4) resolved against the
// analysis view's entities.
#include <catch2/catch.hpp>

#include "tests/support/script.hpp"
#include "views/analysis_features.hpp"

using namespace featc;
using views::EntityRole;

namespace {

const std::string kParts =
    "plate deck(width = 1000, length = 200, thickness = 10);\n"               // 1
    "beam post(width = 20, length = 20, height = 500);\n"                     // 2
    "attach post.top to deck.bottom;\n"                                       // 3
    "position post.left to deck.left = 0; position post.front to deck.front = 0;\n"  // 4
    "block foot(width = 100, length = 100, height = 30);\n"                   // 5
    "attach foot.top to post.bottom;\n"                                       // 6
    "position foot.left to deck.left = 0; position foot.front to deck.front = 0;\n"  // 7
    "hole bore(radius = 5, height = 10);\n"                                   // 8
    "attach bore.top to deck.top aligned;\n"                                  // 9
    "position bore.axis to deck.left = 500; position bore.axis to deck.front = 100;\n"  // 10
    "block tag(width = 5, length = 5, height = 5);\n"                         // 11
    "attach tag.bottom to deck.top;\n"                                        // 12
    "position tag.left to deck.left = 0; position tag.front to deck.front = 0;\n";  // 13

views::AnalysisFeaturesResult resolve(const std::string& analysis) {
  auto built = test::build(kParts + "analysis {\n  omit tag;\n" + analysis + "}\n");
  INFO(analysis);
  REQUIRE(built.placed);
  auto abstraction = views::chooseAbstractions(built.model);
  REQUIRE_FALSE(abstraction.diagnostics.hasErrors());
  auto view = views::deriveAnalysisView(built.model, built.placement, abstraction);
  REQUIRE_FALSE(view.diagnostics.hasErrors());
  return views::resolveAnalysisFeatures(built.model, view.view);
}

}  // namespace

TEST_CASE("entities resolve to what the abstraction made of them", "[views]") {
  auto r = resolve(
      "  fix foot.bottom;\n"
      "  fix post.bottom;\n"
      "  fix post.left;\n"
      "  load deck.top pressure 0.002;\n"
      "  load deck.right force (0, 0, -500);\n");
  REQUIRE_FALSE(r.diagnostics.hasErrors());
  const auto& f = r.features;
  REQUIRE(f.supports.size() == 3);
  CHECK(f.supports[0].at.role == EntityRole::Face);
  CHECK(f.supports[1].at.role == EntityRole::EndPoint);
  CHECK(f.supports[2].at.role == EntityRole::Axis);
  REQUIRE(f.loads.size() == 2);
  CHECK(f.loads[0].at.role == EntityRole::MidSurface);
  CHECK(f.loads[0].pressure == 0.002);
  CHECK(f.loads[1].at.role == EntityRole::Edge);
  CHECK(f.loads[1].force == Vec3{0, 0, -500});
}

TEST_CASE("a cylinder's side is a face of a solid, a disc's rim, a rod's axis; a hole's side the face it leaves",
          "[views]") {
  auto built = test::build(
      "block base(width = 100, length = 100, height = 10);\n"
      "cylinder pin(radius = 5, height = 40);\n"
      "attach pin.bottom to base.top; position pin.axis to base.left = 20; position pin.axis to base.front = 20;\n"
      "cylinder rod(radius = 2, height = 300);\n"
      "attach rod.bottom to base.top; position rod.axis to base.left = 80; position rod.axis to base.front = 80;\n"
      "disc lid(radius = 30, thickness = 1);\n"
      "attach lid.bottom to rod.top; position lid.axis to base.left = 80; position lid.axis to base.front = 80;\n"
      "hole bore(radius = 2, height = 10);\n"
      "attach bore.top to base.top aligned; position bore.axis to base.left = 50; position bore.axis to base.front = 50;\n"
      "analysis { keep pin; keep base; beam rod; fix pin.side; fix lid.side; fix rod.side; load bore.side pressure 1; }\n");
  REQUIRE(built.placed);
  auto abstraction = views::chooseAbstractions(built.model);
  auto view = views::deriveAnalysisView(built.model, built.placement, abstraction);
  REQUIRE_FALSE(view.diagnostics.hasErrors());
  auto r = views::resolveAnalysisFeatures(built.model, view.view);
  INFO(formatDiagnostics(r.diagnostics));
  REQUIRE_FALSE(r.diagnostics.hasErrors());
  const auto& f = r.features;
  REQUIRE(f.supports.size() == 3);
  CHECK(f.supports[0].at.role == EntityRole::Face);
  CHECK(f.supports[1].at.role == EntityRole::Edge);
  CHECK(f.supports[2].at.role == EntityRole::Axis);
  REQUIRE(f.loads.size() == 1);
  CHECK(f.loads[0].at.role == EntityRole::Face);
  CHECK(f.loads[0].at.entity == kernel::Entity::Side);
}

TEST_CASE("materials are checked and used per feature or for every feature", "[views]") {
  auto r = resolve(
      "  use steel;\n"
      "  use alu for foot;\n"
      "  material steel(E = 210000, nu = 0.3, density = 7.85e-9);\n"
      "  material alu(E = 70000, nu = 0.33);\n");
  REQUIRE_FALSE(r.diagnostics.hasErrors());
  const auto& f = r.features;
  REQUIRE(f.materials.size() == 2);
  CHECK(f.materialOf[0] == 0u);  // deck: steel
  CHECK(f.materialOf[1] == 0u);  // post: steel
  CHECK(f.materialOf[2] == 1u);  // foot: alu
  CHECK_FALSE(f.materialOf[3]);  // the hole carries no material
  CHECK_FALSE(f.materialOf[4]);  // the omitted tag neither
  CHECK_FALSE(f.materials[1].density);
}

TEST_CASE("analysis feature errors point at the directive's words", "[views]") {
  struct Case {
    std::string directive, code, where;
  };
  // The directive is on line 16 after "analysis {" and "omit tag;".
  for (const auto& c : std::vector<Case>{
           {"load post.top pressure 1;", "load-on-entity", "16:8"},
           {"load deck.left pressure 1;", "load-on-entity", "16:8"},
           {"fix tag.bottom;", "omitted-feature", "16:7"},
           {"fix bore.top;", "subtractive-feature", "16:7"},
           {"fix nothing.top;", "unknown-feature", "16:7"},
           {"fix deck.axis;", "unknown-entity", "16:12"},
           {"use titanium;", "unknown-material", "16:7"},
           {"material m(E = 1, nu = 0.7);", "bad-material-value", "16:21"},
           {"material m(E = -1, nu = 0.3);", "bad-material-value", "16:14"},
           {"material m(E = 1, nu = 0.3, colour = 2);", "unknown-argument", "16:31"},
           {"material m(E = 1);", "missing-argument", "16:12"},
           {"material m(E = 1, nu = 0.3); material m(E = 2, nu = 0.3);", "duplicate-material",
            "16:41"},
       }) {
    auto r = resolve("  " + c.directive + "\n");
    INFO(c.directive);
    const auto& e = test::only(r.diagnostics, Severity::Error);
    CHECK(e.code == c.code);
    CHECK(test::at(e) == c.where);
  }
}
