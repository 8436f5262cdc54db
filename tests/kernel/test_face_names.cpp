// The design BRep's faces keep the script's names through every boolean and
// the same-domain merge: taken from OCCT's history, checked here on the cases
// a user meets (a hole, a split face, coincident faces).
#include <catch2/catch.hpp>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "kernel/solid.hpp"
#include "tests/support/script.hpp"

using namespace featc;

namespace {

std::vector<kernel::NamedFace> facesOf(const std::string& script) {
  auto b = test::build(script);
  REQUIRE(b.placed);
  auto solid = kernel::buildDesignSolid(b.model, b.placement);
  REQUIRE(solid.solid);
  return solid.solid->faces();
}

// Each face's names joined by " = ", sorted, for comparison with what a user expects.
std::vector<std::string> labels(const std::vector<kernel::NamedFace>& faces) {
  std::vector<std::string> out;
  for (const auto& f : faces) {
    std::string label;
    for (const auto& n : f.names) label += (label.empty() ? "" : " = ") + n;
    out.push_back(label);
  }
  std::sort(out.begin(), out.end());
  return out;
}

const kernel::NamedFace& named(const std::vector<kernel::NamedFace>& faces, const std::string& name) {
  for (const auto& f : faces)
    if (std::find(f.names.begin(), f.names.end(), name) != f.names.end()) return f;
  throw std::runtime_error("no face named " + name);
}

}  // namespace

TEST_CASE("a block's faces are named by their entities, with area, centroid and outward normal", "[kernel]") {
  auto faces = facesOf("block b(width = 7, length = 11, height = 13);\n");
  CHECK(labels(faces) == std::vector<std::string>{"b.back", "b.bottom", "b.front", "b.left", "b.right", "b.top"});
  const auto& top = named(faces, "b.top");
  CHECK(top.area == Approx(77));
  CHECK(top.centroid[2] == Approx(13));
  REQUIRE(top.normal);
  CHECK((*top.normal)[2] == Approx(1));
  CHECK((*named(faces, "b.left").normal)[0] == Approx(-1));
}

TEST_CASE("a hole through a plate names the plate's faces and the hole's wall", "[kernel]") {
  auto faces = facesOf(
      "plate p(width = 100, length = 60, thickness = 5);\nhole h(radius = 5, height = 5);\n"
      "position h.bottom to p.bottom = 0; position h.axis to p.left = 30; position h.axis to p.front = 20;\n");
  CHECK(labels(faces) ==
        std::vector<std::string>{"h.side", "p.back", "p.bottom", "p.front", "p.left", "p.right", "p.top"});
  CHECK(named(faces, "h.side").area == Approx(3.14159265 * 10 * 5).epsilon(1e-6));
  CHECK_FALSE(named(faces, "h.side").normal);
  CHECK(named(faces, "p.top").area == Approx(6000 - 3.14159265 * 25).epsilon(1e-6));
}

TEST_CASE("a block laid across another splits its top into parts numbered by area", "[kernel]") {
  auto faces = facesOf(
      "block a(width = 100, length = 40, height = 10);\nblock b(width = 20, length = 40, height = 10);\n"
      "attach b.bottom to a.top; position b.left to a.left = 30; position b.front to a.front = 0;\n");
  const auto& larger = named(faces, "a.top#1");
  const auto& smaller = named(faces, "a.top#2");
  CHECK(larger.area == Approx(50 * 40));
  CHECK(smaller.area == Approx(30 * 40));
  CHECK(larger.centroid[0] == Approx(75));
  // b's front lies flush with a's: the merged face carries both names.
  auto all = labels(faces);
  CHECK(std::count(all.begin(), all.end(), "a.front = b.front") == 1);
}

TEST_CASE("every face of every example's design BRep has a name, and split entities are numbered 1..n",
          "[kernel]") {
  for (const auto& entry : std::filesystem::directory_iterator(std::string(FEATC_SOURCE_DIR) + "/examples")) {
    if (entry.path().extension() != ".feat") continue;
    std::ifstream in(entry.path());
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    INFO(entry.path().filename().string());
    auto faces = facesOf(text);
    std::map<std::string, std::vector<int>> parts;
    for (const auto& f : faces) {
      CHECK_FALSE(f.names.empty());
      for (const auto& n : f.names) {
        auto hash = n.find('#');
        parts[n.substr(0, hash)].push_back(hash == std::string::npos ? 0 : std::stoi(n.substr(hash + 1)));
      }
    }
    for (auto& [name, numbers] : parts) {
      INFO(name);
      std::sort(numbers.begin(), numbers.end());
      std::vector<int> expected(numbers.size());
      for (std::size_t i = 0; i < expected.size(); ++i) expected[i] = numbers.size() == 1 ? 0 : int(i) + 1;
      CHECK(numbers == expected);
    }
  }
}
