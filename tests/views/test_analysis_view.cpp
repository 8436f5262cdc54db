// The adjustments of LANGUAGE.md 5.2 on the thesis's Figures 8.5-8.9.
#include <catch2/catch.hpp>

#include "tests/support/script.hpp"
#include "views/analysis_view.hpp"

using namespace featc;

namespace {

struct Derived {
  test::Built built;
  views::AnalysisResult result;

  Box3 box(const std::string& name) const {
    auto id = *built.model.findFeature(name);
    return worldBox(result.view.feature(id).local, built.placement.frame(id));
  }
  const std::vector<views::Adjustment>& adjustments(const std::string& name) const {
    return result.view.feature(*built.model.findFeature(name)).adjustments;
  }
};

Derived derive(const std::string& text) {
  Derived d{test::build(text), {}};
  INFO(text);
  REQUIRE(d.built.placed);
  auto abstraction = views::chooseAbstractions(d.built.model);
  REQUIRE_FALSE(abstraction.diagnostics.hasErrors());
  d.result = views::deriveAnalysisView(d.built.model, d.built.placement, abstraction);
  return d;
}

void requireBox(const Box3& box, Vec3 min, Vec3 max) {
  CHECK(box.min == min);
  CHECK(box.max == max);
}

int lineOf(const Derived& d, const views::Adjustment& a) {
  return static_cast<int>(d.built.model.constraint(a.constraint).range.begin.line);
}

}  // namespace

TEST_CASE("Figures 8.5/8.6: two compositions of one L give one analysis view", "[views]") {
  // A horizontal board with an upright standing on its right end ...
  auto standing = derive(
      "block floor(width = 100, length = 50, height = 10);\n"
      "block wall(width = 10, length = 50, height = 90);\n"
      "attach wall.bottom to floor.top;\n"
      "position wall.right to floor.right = 0;\n"
      "position wall.front to floor.front = 0;\n"
      "analysis { plate floor; plate wall; }\n");
  // ... and the same boundary as a full-height upright with the board
  // attached to its side.
  auto beside = derive(
      "block wall(width = 10, length = 50, height = 100) at (90, 0, 0);\n"
      "block floor(width = 90, length = 50, height = 10);\n"
      "attach floor.right to wall.left;\n"
      "position floor.bottom to wall.bottom = 0;\n"
      "position floor.front to wall.front = 0;\n"
      "analysis { plate floor; plate wall; }\n");
  for (const auto* d : {&standing, &beside}) {
    CHECK(d->result.diagnostics.all().empty());
    requireBox(d->box("floor"), {0, 0, 5}, {95, 50, 5});
    requireBox(d->box("wall"), {95, 0, 5}, {95, 50, 100});
  }
}

TEST_CASE("Figure 8.7: one board extends to the other's mid-surface, which retracts",
          "[views]") {
  auto d = derive(
      "block back(width = 100, length = 10, height = 60);\n"
      "block side(width = 10, length = 80, height = 60);\n"
      "attach side.back to back.front;\n"
      "position side.left to back.left = 0;\n"
      "position side.bottom to back.bottom = 0;\n"
      "analysis { plate back; plate side; }\n");
  CHECK(d.result.diagnostics.all().empty());
  const auto& side = d.adjustments("side");
  REQUIRE(side.size() == 1);
  CHECK(side[0].face == kernel::Entity::Back);
  CHECK(side[0].delta == 5);  // extended to y = 5, the back board's mid-surface
  CHECK(lineOf(d, side[0]) == 3);
  const auto& back = d.adjustments("back");
  REQUIRE(back.size() == 1);
  CHECK(back[0].face == kernel::Entity::Left);
  CHECK(back[0].delta == -5);  // retracted to x = 5, the side board's mid-surface
  CHECK(lineOf(d, back[0]) == 4);
  requireBox(d.box("side"), {5, -80, 0}, {5, 5, 60});
  requireBox(d.box("back"), {5, 5, 0}, {100, 5, 60});
}

TEST_CASE("Figure 8.8: a moved face drags the faces attached to it", "[views]") {
  // b stands beside a; a plate c stands on a, flush with b's left face. c's
  // mid-surface pulls b's left face, and a's right face, attached to it,
  // comes along.
  auto d = derive(
      "block a(width = 50, length = 40, height = 20);\n"
      "block b(width = 50, length = 40, height = 20);\n"
      "attach b.left to a.right;\n"
      "position b.front to a.front = 0;\n"
      "position b.bottom to a.bottom = 0;\n"
      "block c(width = 10, length = 40, height = 30);\n"
      "attach c.bottom to a.top;\n"
      "position c.right to b.left = 0;\n"
      "position c.front to a.front = 0;\n"
      "analysis { plate c drop width; }\n");
  CHECK(d.result.diagnostics.all().empty());
  const auto& b = d.adjustments("b");
  REQUIRE(b.size() == 1);
  CHECK(b[0].face == kernel::Entity::Left);
  CHECK(b[0].delta == 5);
  CHECK(lineOf(d, b[0]) == 8);
  const auto& a = d.adjustments("a");
  REQUIRE(a.size() == 1);
  CHECK(a[0].face == kernel::Entity::Right);
  CHECK(a[0].delta == -5);
  CHECK(lineOf(d, a[0]) == 3);  // dragged along the attach
  requireBox(d.box("a"), {0, 0, 0}, {45, 40, 20});
  requireBox(d.box("b"), {45, 0, 0}, {100, 40, 20});
  requireBox(d.box("c"), {45, 0, 20}, {45, 40, 50});
}

TEST_CASE("Figure 8.9: conflicting adjustments are an error naming every constraint",
          "[views]") {
  auto d = derive(
      "block a(width = 100, length = 40, height = 20);\n"
      "block b(width = 30, length = 40, height = 10);\n"
      "attach b.bottom to a.top;\n"
      "position b.left to a.left = 0;\n"
      "position b.front to a.front = 0;\n"
      "block c(width = 30, length = 40, height = 20);\n"
      "attach c.bottom to a.top;\n"
      "position c.right to a.right = 0;\n"
      "position c.front to a.front = 0;\n"
      "analysis { plate b; plate c; }\n");
  const auto& e = test::only(d.result.diagnostics, Severity::Error);
  CHECK(e.code == "conflicting-adjustments");
  CHECK(test::at(e) == "7:1");
  CHECK(e.message.find("'a.top': +5 (from test.feat:3:1) and +10 (from test.feat:7:1)") !=
        std::string::npos);
  REQUIRE(e.notes.size() == 2);
  CHECK(e.notes[0].range.begin.line == 3);
  CHECK(e.notes[1].range.begin.line == 7);
}

TEST_CASE("the same movement reached twice is no conflict", "[views]") {
  // Both rails move the head's faces; the foot's are dragged along from the
  // head and reached again from the rails: the bed of LANGUAGE.md.
  auto d = derive(
      "block head(width = 100, length = 10, height = 50);\n"
      "block rail(width = 10, length = 200, height = 20);\n"
      "attach rail.front to head.back; position rail.left to head.left = 0;\n"
      "position rail.bottom to head.bottom = 10;\n"
      "block foot(width = 100, length = 10, height = 50);\n"
      "attach foot.front to rail.back; position foot.left to head.left = 0;\n"
      "position foot.left to rail.left = 0;\n"
      "position foot.bottom to head.bottom = 0;\n"
      "analysis { plate head; plate rail; plate foot; }\n");
  CHECK_FALSE(d.result.diagnostics.hasErrors());
  requireBox(d.box("foot"), {5, 215, 0}, {100, 215, 50});
}

TEST_CASE("stacked plates leave an unbridgeable gap, reported as a warning", "[views]") {
  auto d = derive(
      "block low(width = 100, length = 100, height = 4);\n"
      "block high(width = 100, length = 100, height = 6);\n"
      "attach high.bottom to low.top;\n"
      "position high.left to low.left = 0; position high.front to low.front = 0;\n"
      "analysis { plate low; plate high; }\n");
  const auto& w = test::only(d.result.diagnostics, Severity::Warning);
  CHECK(w.code == "unbridgeable");
  CHECK(test::at(w) == "3:1");
  CHECK(w.message.find("gap of 5") != std::string::npos);
}

TEST_CASE("an axis cannot follow a displaced face: a warning", "[views]") {
  auto d = derive(
      "block deck(width = 100, length = 100, height = 4);\n"
      "cylinder post(radius = 2, height = 50);\n"
      "attach post.top to deck.bottom;\n"
      "position post.axis to deck.left = 0;\n"
      "position post.axis to deck.front = 0;\n"
      "analysis { plate deck drop length; }\n");
  const auto& w = test::only(d.result.diagnostics, Severity::Warning);
  CHECK(w.code == "unbridgeable");
  CHECK(test::at(w) == "5:1");
  CHECK(w.message.find("is an axis") != std::string::npos);
}

TEST_CASE("an omitted feature causes no adjustment and is reported when referenced",
          "[views]") {
  auto d = derive(
      "block a(width = 100, length = 40, height = 20);\n"
      "block b(width = 100, length = 40, height = 4);\n"
      "attach b.bottom to a.top;\n"
      "position b.left to a.left = 0; position b.front to a.front = 0;\n"
      "block tab(width = 10, length = 10, height = 10);\n"
      "attach tab.bottom to b.top;\n"
      "position tab.left to b.left = 0; position tab.front to b.front = 0;\n"
      "analysis { omit a; plate b; }\n");
  CHECK(d.adjustments("a").empty());
  REQUIRE(d.adjustments("tab").size() == 1);  // tab still follows b's mid-surface
  CHECK(d.adjustments("tab")[0].delta == 2);
  int omitted = 0;
  for (const auto& w : d.result.diagnostics.all()) {
    if (w.code != "omitted-reference") continue;
    ++omitted;
    REQUIRE(w.notes.size() == 1);
    CHECK(w.notes[0].range.begin.line == 8);
  }
  CHECK(omitted == 3);  // b's three constraints on a
}

TEST_CASE("subtractive features are never adjusted", "[views]") {
  auto d = derive(
      "block p(width = 100, length = 100, height = 10);\n"
      "hole h(radius = 5, height = 10);\n"
      "attach h.top to p.top aligned;\n"
      "position h.axis to p.left = 50; position h.axis to p.front = 50;\n"
      "analysis { plate p; }\n");
  CHECK(d.result.diagnostics.all().empty());
  CHECK(d.adjustments("h").empty());
  CHECK(d.adjustments("p").empty());
}

TEST_CASE("a position with an offset moves nothing", "[views]") {
  auto d = derive(
      "block body(width = 100, length = 60, height = 20);\n"
      "block rib(width = 100, length = 6, height = 25);\n"
      "attach rib.bottom to body.top;\n"
      "position rib.left to body.left = 0;\n"
      "position rib.front to body.front = 27;\n"
      "analysis { plate rib; }\n");
  CHECK(d.result.diagnostics.all().empty());
  CHECK(d.adjustments("body").empty());
  requireBox(d.box("rib"), {0, 30, 20}, {100, 30, 45});
}

TEST_CASE("analysis dims drop the abstracted dimension", "[views]") {
  auto d = derive(
      "plate p(width = 100, length = 50, thickness = 4);\n"
      "rod r(radius = 2, height = 30);\n"
      "attach r.bottom to p.top;\n"
      "position r.axis to p.left = 50; position r.axis to p.front = 25;\n");
  auto dims = views::analysisDims(d.built.model.features[0], d.result.view.features[0]);
  REQUIRE(dims.size() == 3);
  CHECK(dims[2] == std::pair<std::string, double>{"thickness", 0});
  auto rod = views::analysisDims(d.built.model.features[1], d.result.view.features[1]);
  CHECK(rod[0] == std::pair<std::string, double>{"radius", 0});
  CHECK(rod[1] == std::pair<std::string, double>{"height", 32});  // extended to p's mid-surface
}
