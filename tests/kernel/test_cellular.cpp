// The cellular model (thesis 5.2) and the exact point query.
#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <numbers>
#include <random>

#include "kernel/cellular.hpp"
#include "kernel/solid.hpp"
#include "tests/support/script.hpp"

using namespace featc;
using namespace featc::kernel;

namespace {

constexpr double kPi = std::numbers::pi;

CellularModel cellularOf(const test::Built& b) {
  REQUIRE(b.placed);
  auto result = buildCellularModel(b.model, b.placement);
  REQUIRE_FALSE(result.diagnostics.hasErrors());
  return *result.model;
}

// The summed volume of the cells owned by exactly `owners`.
double volumeOwnedBy(const CellularModel& c, const std::vector<std::uint32_t>& owners) {
  double sum = 0;
  for (std::size_t i = 0; i < c.owners.size(); ++i) {
    std::vector<std::uint32_t> ids;
    for (auto f : c.owners[i]) ids.push_back(f.v);
    if (ids == owners) sum += c.complex.measure(Dimension::Cell, i);
  }
  return sum;
}

double boundaryArea(const CellularModel& c, bool boundary) {
  double sum = 0;
  for (std::size_t f = 0; f < c.complex.count(Dimension::Face); ++f)
    if (c.boundary[index(Dimension::Face)][f] == boundary) sum += c.complex.measure(Dimension::Face, f);
  return sum;
}

const char* kOverlap =
    "block a(width = 10, length = 10, height = 10);\n"
    "block b(width = 10, length = 10, height = 10);\n"
    "position b.left to a.left = 5;\n"
    "position b.front to a.front = 0;\n"
    "position b.bottom to a.bottom = 0;\n";

const char* kHoleFilled =
    "block base(width = 40, length = 40, height = 10);\n"
    "hole bore(radius = 5, height = 10);\n"
    "attach bore.top to base.top aligned;\n"
    "position bore.axis to base.left = 20;\n"
    "position bore.axis to base.front = 20;\n"
    "cylinder plug(radius = 3, height = 10);\n"
    "attach plug.top to base.top aligned;\n"
    "position plug.axis to base.left = 20;\n"
    "position plug.axis to base.front = 20;\n";

}  // namespace

TEST_CASE("overlapping blocks give three cells with their owners", "[kernel]") {
  auto c = cellularOf(test::build(kOverlap));
  REQUIRE(c.owners.size() == 3);
  CHECK(volumeOwnedBy(c, {0}) == Approx(500).epsilon(1e-9));
  CHECK(volumeOwnedBy(c, {0, 1}) == Approx(500).epsilon(1e-9));
  CHECK(volumeOwnedBy(c, {1}) == Approx(500).epsilon(1e-9));
  for (Nature n : c.nature) CHECK(n == Nature::Additive);
  // The outer skin of the 15 x 10 x 10 union is boundary; the two inner walls are not.
  CHECK(boundaryArea(c, true) == Approx(2 * (150 + 150 + 100)).epsilon(1e-9));
  CHECK(boundaryArea(c, false) == Approx(200).epsilon(1e-9));
}

TEST_CASE("the last-declared owner decides a cell's nature", "[kernel]") {
  auto c = cellularOf(test::build(kHoleFilled));
  CHECK(volumeOwnedBy(c, {0}) == Approx(1600 * 10 - 250 * kPi).epsilon(1e-9));
  CHECK(volumeOwnedBy(c, {0, 1}) == Approx((25 - 9) * 10 * kPi).epsilon(1e-9));
  CHECK(volumeOwnedBy(c, {0, 1, 2}) == Approx(90 * kPi).epsilon(1e-9));
  double material = 0;
  for (std::size_t i = 0; i < c.owners.size(); ++i)
    if (c.nature[i] == Nature::Additive) material += c.complex.measure(Dimension::Cell, i);
  CHECK(material == Approx(16000 - 160 * kPi).epsilon(1e-9));
  // The ring is void: its walls are boundary, its floor and top (void against
  // outside) are not.
  CHECK(boundaryArea(c, true) ==
        Approx(2 * (1600 - 16 * kPi) + 4 * 400 + 2 * kPi * (5 + 3) * 10).epsilon(1e-9));
}

TEST_CASE("edges and vertices are boundary where a boundary face meets them", "[kernel]") {
  auto c = cellularOf(test::build(kOverlap));
  // Every edge and vertex of two overlapping blocks touches the outer skin.
  for (bool b : c.boundary[index(Dimension::Edge)]) CHECK(b);
  for (bool b : c.boundary[index(Dimension::Vertex)]) CHECK(b);
  CHECK(c.complex.count(Dimension::Vertex) == 16);
}

TEST_CASE("the point query gives owners and nature exactly", "[kernel]") {
  auto b = test::build(kHoleFilled);
  REQUIRE(b.placed);
  PointQuery query(b.model, b.placement);
  std::vector<FeatureId> owners;
  query.owners({1, 1, 1}, owners);
  CHECK(owners == std::vector<FeatureId>{FeatureId{0}});
  CHECK(query.natureAt({1, 1, 1}) == Nature::Additive);
  query.owners({24, 20, 5}, owners);  // in the ring between plug and hole wall
  CHECK(owners == std::vector<FeatureId>{FeatureId{0}, FeatureId{1}});
  CHECK(query.natureAt({24, 20, 5}) == Nature::Subtractive);
  CHECK(query.natureAt({20, 20, 5}) == Nature::Additive);  // the plug fills it again
  // Closed extents: the hole's wall belongs to the hole.
  query.owners({25, 20, 5}, owners);
  CHECK(owners.size() == 2);
  CHECK_FALSE(query.natureAt({41, 20, 5}).has_value());
  CHECK_FALSE(query.natureAt({20, 20, 10.001}).has_value());
  PointQuery tolerant(b.model, b.placement, 0.01);
  CHECK(tolerant.natureAt({20, 20, 10.001}) == Nature::Additive);
  // The nature of a point's owners is its nature.
  for (Vec3 p : {Vec3{1, 1, 1}, Vec3{24, 20, 5}, Vec3{20, 20, 5}, Vec3{41, 20, 5}}) {
    query.owners(p, owners);
    CHECK(query.natureOf(owners) == query.natureAt(p));
  }
}

// A cylinder standing on a block's right face: its local z runs along world +x.
constexpr const char* kCylinderOnRight =
    "block a(width = 10, length = 10, height = 10);\n"
    "cylinder c(radius = 2, height = 5);\n"
    "attach c.bottom to a.right;\n"
    "position c.axis to a.front = 5;\n"
    "position c.axis to a.bottom = 5;\n";

TEST_CASE("the point query follows rotated frames", "[kernel]") {
  auto b = test::build(kCylinderOnRight);
  REQUIRE(b.placed);
  PointQuery query(b.model, b.placement);
  CHECK(query.natureAt({14.9, 5, 5}) == Nature::Additive);
  CHECK(query.natureAt({12, 6.9, 5}) == Nature::Additive);
  CHECK_FALSE(query.natureAt({12, 7.1, 5}).has_value());
  CHECK_FALSE(query.natureAt({15.1, 5, 5}).has_value());
}

TEST_CASE("the point query of an analysis view's solids holds only them, in their analysis extents", "[kernel]") {
  // The block stays a solid, lengthened 2 along its local z (an
  // adjustment); the cylinder on its right face is a beam: it owns nothing.
  auto b = test::build(kCylinderOnRight);
  REQUIRE(b.placed);
  std::vector<AnalysisPiece> pieces{{FeatureId{0}, AnalysisPiece::Dimension::Solid, {{0, 0, 0}, {10, 10, 12}}},
                                    {FeatureId{1}, AnalysisPiece::Dimension::Edge, {{0, 0, 0}, {0, 0, 5}}}};
  PointQuery query(b.model, b.placement, pieces);
  std::vector<FeatureId> owners;
  query.owners({5, 5, 11}, owners);
  CHECK(owners == std::vector<FeatureId>{FeatureId{0}});
  CHECK(query.natureAt({5, 5, 11}) == Nature::Additive);
  CHECK_FALSE(query.natureAt({5, 5, 12.1}).has_value());
  CHECK_FALSE(query.natureAt({12, 5, 5}).has_value());  // inside the cylinder
  CHECK(PointQuery(b.model, b.placement).natureAt({12, 5, 5}) == Nature::Additive);
}

TEST_CASE("the point query agrees with the cellular model's volumes", "[kernel]") {
  // A regular sampling of the box [0,40]^2 x [0,10]: the material fraction
  // converges to the material volume.
  auto b = test::build(kHoleFilled);
  REQUIRE(b.placed);
  PointQuery query(b.model, b.placement);
  constexpr int n = 200;
  int material = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < 10; ++k) {
        Vec3 p{(i + 0.5) * 40.0 / n, (j + 0.5) * 40.0 / n, k + 0.5};
        if (query.natureAt(p) == Nature::Additive) ++material;
      }
  double volume = 16000.0 * material / (n * n * 10);
  CHECK(volume == Approx(16000 - 160 * kPi).epsilon(2e-3));
}

TEST_CASE("the cellular model's material is the design's volume", "[kernel]") {
  // Every example, rotated features included, against the declaration-order booleans.
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(FEATC_SOURCE_DIR) + "/examples")) {
    if (entry.path().extension() != ".feat") continue;
    CAPTURE(entry.path().filename().string());
    std::ifstream in(entry.path());
    std::ostringstream text;
    text << in.rdbuf();
    auto b = test::build(text.str());
    auto c = cellularOf(b);
    double material = 0;
    for (std::size_t i = 0; i < c.owners.size(); ++i) {
      CHECK_FALSE(c.owners[i].empty());
      if (c.nature[i] == Nature::Additive) material += c.complex.measure(Dimension::Cell, i);
    }
    auto design = buildDesignSolid(b.model, b.placement);
    REQUIRE(design.solid);
    CHECK(material == Approx(design.solid->volume()).epsilon(1e-9));
  }
}

TEST_CASE("a point's material is the last additive feature holding it, else the closest additive one", "[kernel]") {
  // A base with a pin on top, a bore through the base, and an arm on its
  // left side (turned: its axis runs along -x).
  auto b = test::build(
      "units mm;\n"
      "block base(width = 40, length = 20, height = 10);\n"
      "cylinder pin(radius = 4, height = 10);\n"
      "attach pin.bottom to base.top;\n"
      "position pin.axis to base.left = 30;\n"
      "position pin.axis to base.front = 10;\n"
      "hole bore(radius = 2, height = 10);\n"
      "attach bore.top to base.top aligned;\n"
      "position bore.axis to base.left = 10;\n"
      "position bore.axis to base.front = 10;\n"
      "cylinder arm(radius = 3, height = 8);\n"
      "attach arm.bottom to base.left;\n"
      "position arm.axis to base.front = 10;\n"
      "position arm.axis to base.bottom = 5;\n");
  REQUIRE(b.placed);
  PointQuery query(b.model, b.placement, 1e-6);
  auto at = [&](const Vec3& p) { return b.model.feature(query.materialFeature(p)).name; };
  CHECK(at({20, 10, 5}) == "base");
  CHECK(at({30, 10, 15}) == "pin");
  CHECK(at({30, 10, 10}) == "pin");    // on the face they share: the later one
  CHECK(at({10, 10, 5}) == "base");    // in the bore: the material around it is the base's
  CHECK(at({-6, 10, 5}) == "arm");     // in the turned arm
  CHECK(at({-6, 12.9, 5}) == "arm");
  CHECK(at({-6, 10, 8.5}) == "arm");   // just outside the arm, far from the rest
  CHECK(at({100, 10, 5}) == "base");   // far beyond the base's right side
  CHECK(at({30, 10, 22}) == "pin");    // above the pin
}
