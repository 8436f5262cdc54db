// The design BRep against exact volumes: booleans in declaration order with
// the last-declared feature deciding where features overlap.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "session/evaluation.hpp"
#include "tests/support/script.hpp"
#include "tests/support/temp_dir.hpp"

using namespace featc;
using std::numbers::pi;

namespace {

session::Evaluation evaluateText(const std::string& text) {
  auto e = session::evaluateScript(test::source(text), {});
  INFO(text);
  // A local: diagnosticsOf returns by value, and a range-for over the
  // temporary's all() would read a destroyed vector.
  auto diagnostics = session::diagnosticsOf(e, session::View::Analysis);
  for (const auto& d : diagnostics.all()) UNSCOPED_INFO(d.message);
  REQUIRE_FALSE(diagnostics.hasErrors());
  REQUIRE(e.design);
  return e;
}

session::Evaluation evaluateExample(const std::string& name) {
  std::ifstream in(std::string(FEATC_SOURCE_DIR) + "/examples/" + name);
  std::ostringstream text;
  text << in.rdbuf();
  return evaluateText(text.str());
}

const std::string kBlock = "block b(width = 40, length = 30, height = 20);\n";
const std::string kHole =
    "hole h(radius = 5, height = 20);\n"
    "attach h.top to b.top aligned;\n"
    "position h.axis to b.left = 20;\n"
    "position h.axis to b.front = 15;\n";

}  // namespace

TEST_CASE("the bed's volume is the sum of its boards", "[cli][geometry]") {
  auto e = evaluateExample("bed.feat");
  double boards = 0;
  for (const auto& f : e.model.features) {
    auto x = f.extent();
    boards += x[0] * x[1] * x[2];
  }
  CHECK(boards == 2 * 900 * 20 * 450 + 2 * 20 * 1960 * 200 + 860 * 1960 * 20);
  CHECK(e.design->volume() == Approx(boards).epsilon(1e-9));
}

TEST_CASE("a hole cuts the block declared before it", "[cli][geometry]") {
  auto e = evaluateText(kBlock + kHole);
  CHECK(e.design->volume() == Approx(40 * 30 * 20 - pi * 25 * 20).epsilon(1e-6));
}

TEST_CASE("a cylinder declared after the hole fills it again", "[cli][geometry]") {
  auto e = evaluateText(kBlock + kHole +
                        "cylinder plug(radius = 5, height = 20);\n"
                        "attach plug.top to b.top aligned;\n"
                        "position plug.axis to b.left = 20;\n"
                        "position plug.axis to b.front = 15;\n");
  CHECK(e.design->volume() == Approx(40 * 30 * 20).epsilon(1e-6));
}

TEST_CASE("a hole declared first cuts nothing declared after it", "[cli][geometry]") {
  auto e = evaluateText(
      "hole h(radius = 5, height = 20);\n"
      "block b(width = 40, length = 30, height = 20);\n"
      "attach b.bottom to h.bottom aligned;\n");  // x, y free: the hole's axis is b's corner
  CHECK(e.design->volume() == Approx(40 * 30 * 20).epsilon(1e-9));
}

TEST_CASE("the pins example: four pins, each with a through hole", "[cli][geometry]") {
  auto e = evaluateExample("pins.feat");
  double expected = 120 * 80 * 15 + 4 * pi * 8 * 8 * 20 - 4 * pi * 3 * 3 * 35;
  CHECK(e.design->volume() == Approx(expected).epsilon(1e-6));
}

TEST_CASE("the bracket's slot goes through its leg", "[cli][geometry]") {
  auto e = evaluateExample("bracket.feat");
  CHECK(e.design->volume() == Approx(80 * 60 * 10 + 80 * 10 * 70 - 16 * 10 * 40).epsilon(1e-9));
}

TEST_CASE("the bed's analysis view exports as one shape whose plates share their junctions",
          "[cli][geometry]") {
  auto e = evaluateExample("bed.feat");
  test::TempDir dir("featc_geometry");
  auto path = dir.file("bed_analysis.step");
  REQUIRE_FALSE(session::exportView(e, session::View::Analysis, path));
  auto read = kernel::importSolid(path);
  INFO(read.error);
  REQUIRE(read.solid);
  auto counts = kernel::countTopology(*read.solid);
  CHECK(counts.solids == 0);
  // The base's edges split the head and the foot at z = 160: 7 faces. The
  // junctions: head/base and foot/base (each edge bounding three faces),
  // four rail ends on the head's and foot's side edges, two rail/base lines.
  CHECK(counts.faces == 7);
  CHECK(counts.edgesSharedByFaces == 8);
  CHECK(read.solid->area() == Approx(2 * 880 * 450 + 2 * 1980 * 190 + 880 * 1980).epsilon(1e-9));
}

TEST_CASE("a hole through a plate becomes a cut-out of its mid-surface", "[cli][geometry]") {
  const std::string plate =
      "plate p(width = 100, length = 80, thickness = 6);\n"
      "hole h(radius = 10, height = 6);\n"
      "attach h.top to p.top aligned;\n"
      "position h.axis to p.left = 50; position h.axis to p.front = 40;\n";
  auto cut = evaluateText(plate);
  session::buildAnalysisGeometry(cut);
  REQUIRE(cut.analysisShape);
  CHECK(cut.analysisShape->area() == Approx(100 * 80 - pi * 100).epsilon(1e-9));
  // A blind hole from the top that stops short of the mid-surface leaves it whole.
  auto blind = evaluateText(
      "plate p(width = 100, length = 80, thickness = 6);\n"
      "hole h(radius = 10, height = 2);\n"
      "attach h.top to p.top aligned;\n"
      "position h.axis to p.left = 50; position h.axis to p.front = 40;\n");
  session::buildAnalysisGeometry(blind);
  REQUIRE(blind.analysisShape);
  CHECK(blind.analysisShape->area() == Approx(100 * 80).epsilon(1e-9));
}
