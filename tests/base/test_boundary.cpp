// How messages name a boundary's design faces: by the script's names, a
// split entity's part as "part k of n".
#include <catch2/catch.hpp>

#include "base/boundary.hpp"

using namespace featc;

TEST_CASE("a face is named as the script names it, a part as part k of n, coincident faces together", "[base]") {
  BoundaryTriangulation b;
  b.faceNames = {{"base.top#1"}, {"base.top#2"}, {"head.left", "rail_l.left#2"}, {"rail_l.left#1"}, {}};
  b.faceCount = 5;
  CHECK(faceLabel(b, 0) == "face base.top (part 1 of 2)");
  CHECK(faceLabel(b, 1) == "face base.top (part 2 of 2)");
  CHECK(faceLabel(b, 2) == "face head.left (shared with rail_l.left (part 2 of 2))");
  CHECK(faceLabel(b, 4) == "design face 4");  // a boundary no script named
}
