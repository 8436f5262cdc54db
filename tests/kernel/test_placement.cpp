#include <catch2/catch.hpp>

#include "tests/support/script.hpp"

using namespace featc;

namespace {

const std::string kCube = "block a(width = 100, length = 100, height = 100);\n";
const std::string kSmall = "block b(width = 10, length = 20, height = 30);\n";

const Frame& frameOf(const test::Built& b, const std::string& name) {
  return b.placement.frame(*b.model.findFeature(name));
}

int count(const Diagnostics& d, const std::string& code) {
  int n = 0;
  for (const auto& x : d.all()) n += x.code == code;
  return n;
}

}  // namespace

TEST_CASE("the bed of LANGUAGE.md places every board", "[kernel]") {
  auto b = test::build(R"(
param t = 20; param h = 200; param H = 450; param L = 2000; param W = 900; param z0 = 150;
block head(width = W, length = t, height = H);
block rail_l(width = t, length = L - 2*t, height = h);
attach rail_l.front to head.back; position rail_l.left to head.left = 0;
position rail_l.bottom to head.bottom = z0;
block rail_r(width = t, length = L - 2*t, height = h);
attach rail_r.front to head.back; position rail_r.right to head.right = 0;
position rail_r.bottom to head.bottom = z0;
block foot(width = W, length = t, height = H);
attach foot.front to rail_l.back; attach foot.front to rail_r.back;
position foot.left to head.left = 0; position foot.right to head.right = 0;
position foot.bottom to head.bottom = 0;
block base(width = W - 2*t, length = L - 2*t, height = t);
attach base.left to rail_l.right; attach base.right to rail_r.left;
attach base.front to head.back; attach base.back to foot.front;
position base.bottom to rail_l.bottom = 0; position base.bottom to rail_r.bottom = 0;
)");
  REQUIRE(b.placed);
  CHECK(b.diagnostics.all().empty());  // redundant but consistent: no warning either
  CHECK(frameOf(b, "rail_l").origin == Vec3{0, 20, 150});
  CHECK(frameOf(b, "rail_r").origin == Vec3{880, 20, 150});
  CHECK(frameOf(b, "foot").origin == Vec3{0, 1980, 0});
  CHECK(frameOf(b, "base").origin == Vec3{20, 20, 150});
  for (const auto& f : b.placement.frames) CHECK(f.rotation == kIdentity);
}

TEST_CASE("a 90 degree rotation: the smallest one that satisfies the normals", "[kernel]") {
  // b.left must face down onto a.top: local +x becomes world +z, a rotation
  // of -90 degrees about y.
  auto b = test::build(kCube + kSmall + "attach b.left to a.top;\n" +
                       "position b.bottom to a.right = 0;\nposition b.front to a.front = 0;\n");
  REQUIRE(b.placed);
  const auto& f = frameOf(b, "b");
  CHECK(f.rotation == Rotation{{{0, 0, -1}, {0, 1, 0}, {1, 0, 0}}});
  // b.left (local x=0) lies on a.top (z=100); its local z runs along world -x
  // from a.right (x=100).
  CHECK(f.origin == Vec3{100, 0, 100});
  auto box = kernel::worldBox(b.model.feature(*b.model.findFeature("b")), f);
  CHECK(box.min == Vec3{70, 0, 100});
  CHECK(box.max == Vec3{100, 20, 110});
}

TEST_CASE("a 180 degree tie goes to the rotation about x", "[kernel]") {
  // b.top against a.top (opposed normals) needs local z -> world -z: 180
  // degrees about x, about y or about two diagonals; x wins.
  auto b = test::build(kCube + kSmall + "attach b.top to a.top;\n" +
                       "position b.left to a.left = 0;\nposition b.front to a.front = 0;\n");
  REQUIRE(b.placed);
  const auto& f = frameOf(b, "b");
  CHECK(f.rotation == Rotation{{{1, 0, 0}, {0, -1, 0}, {0, 0, -1}}});
  auto box = kernel::worldBox(b.model.feature(*b.model.findFeature("b")), f);
  CHECK(f.origin == Vec3{0, 0, 130});
  CHECK(box.min == Vec3{0, -20, 100});
  CHECK(box.max == Vec3{10, 0, 130});
}

TEST_CASE("rotations compose with the parent's", "[kernel]") {
  auto b = test::build(kCube + kSmall + "attach b.left to a.top;\n" +
                       "position b.bottom to a.right = 0;\nposition b.front to a.front = 0;\n" +
                       "block c(width = 1, length = 1, height = 1);\nattach c.bottom to b.top;\n" +
                       "position c.left to b.left = 0;\nposition c.front to b.front = 0;\n");
  REQUIRE(b.placed);
  // c sits on b's top: no rotation relative to b, so c takes b's rotation.
  CHECK(frameOf(b, "c").rotation == frameOf(b, "b").rotation);
}

TEST_CASE("a hole is positioned by its axis", "[kernel]") {
  auto b = test::build(kCube +
                       "hole h(radius = 5, height = 100);\n"
                       "attach h.top to a.top aligned;\n"
                       "position h.axis to a.left = 30;\n"
                       "position h.axis to a.front = 40;\n");
  REQUIRE(b.placed);
  CHECK(b.diagnostics.all().empty());
  CHECK(frameOf(b, "h").rotation == kIdentity);
  CHECK(frameOf(b, "h").origin == Vec3{30, 40, 0});
}

TEST_CASE("redundant constraints that agree are accepted", "[kernel]") {
  auto b = test::build(kCube + kSmall +
                       "attach b.bottom to a.top;\nposition b.left to a.left = 5;\n"
                       "position b.right to a.left = 15;\nposition b.front to a.front = 0;\n"
                       "position b.top to a.bottom = 130;\n");
  REQUIRE(b.placed);
  CHECK(b.diagnostics.all().empty());
  CHECK(frameOf(b, "b").origin == Vec3{5, 0, 100});
}

TEST_CASE("contradicting offsets are an error naming both constraints", "[kernel]") {
  auto b = test::build(kCube + kSmall +
                       "attach b.bottom to a.top;\nposition b.left to a.left = 5;\n"
                       "position b.front to a.front = 0;\nposition b.right to a.left = 20;\n");
  const auto& e = test::only(b.diagnostics, Severity::Error);
  CHECK(e.code == "inconsistent-constraints");
  CHECK(test::at(e) == "6:1");  // the later constraint
  CHECK(e.message.find("test.feat:4:1") != std::string::npos);
  REQUIRE(e.notes.size() == 1);
  CHECK(test::at(Diagnostic{Severity::Note, "", e.notes[0].range, "", {}}) == "4:1");
}

TEST_CASE("contradicting orientations are an error naming both constraints", "[kernel]") {
  auto b = test::build(kCube + kSmall +
                       "attach b.bottom to a.top;\nposition b.left to a.left = 0;\n"
                       "attach b.bottom to a.left;\n");
  const auto& e = test::only(b.diagnostics, Severity::Error);
  CHECK(e.code == "inconsistent-constraints");
  CHECK(test::at(e) == "5:1");
  CHECK(e.message.find("test.feat:3:1") != std::string::npos);
}

TEST_CASE("a free direction is a warning and takes the parent's coordinate", "[kernel]") {
  auto b = test::build(
      "block a(width = 100, length = 100, height = 100) at (7, 8, 9);\n" + kSmall +
      "attach b.bottom to a.top;\n");
  REQUIRE(b.placed);
  CHECK(count(b.diagnostics, "free-direction") == 2);
  CHECK(b.diagnostics.all()[0].message.find("world x") != std::string::npos);
  CHECK(b.diagnostics.all()[1].message.find("world y") != std::string::npos);
  CHECK(frameOf(b, "b").origin == Vec3{7, 8, 109});
}

TEST_CASE("a feature without constraints is placed like the root, with a warning", "[kernel]") {
  auto b = test::build(kCube + kSmall);
  REQUIRE(b.placed);
  const auto& w = test::only(b.diagnostics, Severity::Warning);
  CHECK(w.code == "unconstrained");
  CHECK(test::at(w) == "2:7");
  CHECK(frameOf(b, "b").origin == Vec3{0, 0, 0});
}

TEST_CASE("a constraint may name a later feature; placement cycles are errors", "[kernel]") {
  auto later = test::build(kCube + kSmall + "attach b.bottom to c.top;\n" +
                           "position b.left to c.left = 0;\nposition b.front to c.front = 0;\n" +
                           "block c(width = 5, length = 5, height = 5);\nattach c.bottom to a.top;\n" +
                           "position c.left to a.left = 0;\nposition c.front to a.front = 0;\n");
  REQUIRE(later.placed);
  CHECK(frameOf(later, "b").origin == Vec3{0, 0, 105});

  auto cycle = test::build(kCube + kSmall + "block c(width = 5, length = 5, height = 5);\n" +
                           "attach b.bottom to c.top;\nattach c.bottom to b.top;\n");
  const auto& e = test::only(cycle.diagnostics, Severity::Error);
  CHECK(e.code == "placement-cycle");
  CHECK(e.message.find("b -> c -> b") != std::string::npos);
}

TEST_CASE("placement is deterministic", "[kernel]") {
  std::string script = kCube + kSmall + "attach b.top to a.top;\n";
  auto first = test::build(script), second = test::build(script);
  CHECK(first.placement.frames[1].rotation == second.placement.frames[1].rotation);
  CHECK(first.placement.frames[1].origin == second.placement.frames[1].origin);
}

TEST_CASE("a coordinate that leaves the smallest size too few digits is an error where it comes in",
          "[kernel]") {
  const std::string block = "block b(width = 7, length = 11, height = 13)";
  for (const char* far : {"1e16", "1e300", "-2e7"}) {
    auto root = test::build(block + " at (" + far + ", 0, 0);\n");
    const auto& e = test::only(root.diagnostics, Severity::Error);
    CHECK(e.code == "coordinate-precision");
    CHECK(test::at(e) == "1:46");
    CHECK(e.message.find("from the origin along x") != std::string::npos);
  }

  // Placed far by a constraint's offset: reported at that constraint only,
  // not again for the feature placed on it.
  auto chain = test::build(kCube + kSmall + "block c(width = 5, length = 5, height = 5);\n" +
                           "attach b.bottom to a.top;\nposition b.left to a.left = -1e9;\n" +
                           "position b.front to a.front = 0;\n" +
                           "attach c.bottom to b.top;\nposition c.left to b.left = 0;\n" +
                           "position c.front to b.front = 0;\n");
  const auto& e = test::only(chain.diagnostics, Severity::Error);
  CHECK(test::at(e) == "5:1");
  CHECK(e.message.find("this puts 'b' 1e+09 mm from the origin along x") != std::string::npos);

  // The limit is 1e8 times the smallest size when that is below 1e7.
  auto fine = test::build("block b(width = 0.001, length = 1, height = 1) at (0, 2e5, 0);\n");
  CHECK(test::only(fine.diagnostics, Severity::Error).message.find(
            "at most 100000 mm, 1e+08 times the smallest size ('b.width' = 0.001 mm)") !=
        std::string::npos);
  CHECK(test::build("block b(width = 0.001, length = 1, height = 1) at (0, 9e4, 0);\n").placed);
  CHECK(test::build(block + " at (9.9e6, 0, 0);\n").placed);
}
