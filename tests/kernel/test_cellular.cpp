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
