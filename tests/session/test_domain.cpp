// The domain of solids the kernel builds: closest-point searches over the
// many thin triangles of a cylinder's triangulation.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "mesh/domain.hpp"
#include "tests/session/helpers.hpp"

using namespace featc;
using namespace featc::mesh;

namespace {

Domain domainOf(const std::string& script) {
  auto design = test::designOf(script);
  auto boundary = kernel::triangulateBoundary(design.solid, 0.01, 0.25);
  REQUIRE(boundary.boundary);
  auto made = makeDomain(*boundary.boundary, session::designSubdomains(design.built.model, design.built.placement),
                         {1, 10});
  REQUIRE(made.domain);
  return *made.domain;
}

}  // namespace

TEST_CASE("a boundary patch finds the closest boundary point the whole boundary's search finds, or says it cannot", "[mesh]") {
  Domain d = domainOf("units mm;\ncylinder c(radius = 5, height = 20);\n");
  // About a point on the curved face, where many thin triangles meet.
  Vec3 centre = d.closestBoundaryPoint({6, 0.5, 7}).point;
  BoundaryPatch patch = d.patchAround(centre, 0.5);
  std::size_t answered = 0;
  for (int i = 0; i < 200; ++i) {
    double a = 0.1 * i, r = 0.002 * i;
    Vec3 p = centre + Vec3{r * std::cos(a), r * std::sin(a), r * std::cos(3 * a)};
    auto near = patch.closest(p);
    if (!near) continue;
    ++answered;
    BoundaryPoint all = d.closestBoundaryPoint(p);
    CHECK(near->distance == Approx(all.distance).margin(1e-12));
    CHECK(distance(near->point, all.point) < 1e-9);
    CHECK(near->face == all.face);
  }
  CHECK(answered > 150);
  // Beyond the patch's box it cannot vouch for its triangles.
  CHECK_FALSE(patch.closest(centre + Vec3{0.6, 0, 0}));
  CHECK_FALSE(patch.closest(Vec3{0, 0, 10}));
}

TEST_CASE("a boundary search finds, along a run of points, the closest points the whole boundary's search finds", "[mesh]") {
  Domain d = domainOf("units mm;\nblock b(width = 20, length = 10, height = 10);\n"
                      "cylinder c(radius = 5, height = 20);\nattach c.bottom to b.top;\n"
                      "position c.axis to b.left = 10;\nposition c.axis to b.front = 5;\n");
  BoundarySearch search(d, 1);
  // A spiral about the pin, a walk over the block's top, a jump far off:
  // never equally close to two faces.
  std::vector<Vec3> run;
  for (int i = 0; i < 300; ++i) {
    double a = 0.05 * i;
    run.push_back({10 + 5.2 * std::cos(a), 5 + 5.2 * std::sin(a), 28 - 0.05 * i});
  }
  for (int i = 0; i < 60; ++i) run.push_back({16 + 0.05 * i, 2 + 0.1 * i, 10.2});
  run.push_back({30, 5, 5});
  for (const Vec3& p : run) {
    BoundaryPoint near = search.closest(p), all = d.closestBoundaryPoint(p);
    CHECK(near.distance == Approx(all.distance).margin(1e-12));
    CHECK(distance(near.point, all.point) < 1e-9);
    CHECK(near.face == all.face);
  }
}

