#include <catch2/catch.hpp>

#include "mesh/features.hpp"
#include "tests/support/script.hpp"

namespace featc::mesh {

namespace {

// A base with a pin on top, a bore through the base, and an arm on its
// left side (turned: its axis runs along -x).
constexpr const char* kScript =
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
    "position arm.axis to base.bottom = 5;\n";

}  // namespace

TEST_CASE("the feature at a point is the last additive one containing it, else the closest additive one", "[mesh]") {
  test::Built b = test::build(kScript);
  REQUIRE(b.placed);
  FeatureLocator locator(b.model, b.placement);
  auto at = [&](const Vec3& p) { return b.model.features.at(locator.featureAt(p)).name; };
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

}  // namespace featc::mesh
