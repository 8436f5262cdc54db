// Which features hold a point (the mesher's SubdomainQuery) over the
// subdomains session/ builds from a model: owners and nature exactly, in
// rotated frames, for an analysis view's solids, against the cellular
// model's volumes, and the material feature of a point.
#include <catch2/catch.hpp>

#include <numbers>
#include <vector>

#include "mesh/detail/subdomain_query.hpp"
#include "session/solid_domain.hpp"
#include "tests/support/script.hpp"

using namespace featc;
using namespace featc::kernel;

namespace {

constexpr double kPi = std::numbers::pi;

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

TEST_CASE("the point query gives owners and nature exactly", "[session]") {
  auto b = test::build(kHoleFilled);
  REQUIRE(b.placed);
  mesh::SubdomainQuery query(session::designSubdomains(b.model, b.placement));
  std::vector<mesh::SubdomainId> owners;
  query.owners({1, 1, 1}, owners);
  CHECK(owners == std::vector<mesh::SubdomainId>{mesh::SubdomainId{0}});
  CHECK(query.natureAt({1, 1, 1}) == mesh::Nature::Additive);
  query.owners({24, 20, 5}, owners);  // in the ring between plug and hole wall
  CHECK(owners == std::vector<mesh::SubdomainId>{mesh::SubdomainId{0}, mesh::SubdomainId{1}});
  CHECK(query.natureAt({24, 20, 5}) == mesh::Nature::Subtractive);
  CHECK(query.natureAt({20, 20, 5}) == mesh::Nature::Additive);  // the plug fills it again
  // Closed extents: the hole's wall belongs to the hole.
  query.owners({25, 20, 5}, owners);
  CHECK(owners.size() == 2);
  CHECK_FALSE(query.natureAt({41, 20, 5}).has_value());
  CHECK_FALSE(query.natureAt({20, 20, 10.001}).has_value());
  mesh::SubdomainQuery tolerant(session::designSubdomains(b.model, b.placement), 0.01);
  CHECK(tolerant.natureAt({20, 20, 10.001}) == mesh::Nature::Additive);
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

TEST_CASE("the point query follows rotated frames", "[session]") {
  auto b = test::build(kCylinderOnRight);
  REQUIRE(b.placed);
  mesh::SubdomainQuery query(session::designSubdomains(b.model, b.placement));
  CHECK(query.natureAt({14.9, 5, 5}) == mesh::Nature::Additive);
  CHECK(query.natureAt({12, 6.9, 5}) == mesh::Nature::Additive);
  CHECK_FALSE(query.natureAt({12, 7.1, 5}).has_value());
  CHECK_FALSE(query.natureAt({15.1, 5, 5}).has_value());
}

TEST_CASE("the point query of an analysis view's solids holds only them, in their analysis extents", "[session]") {
  // The block stays a solid, lengthened 2 along its local z (an
  // adjustment); the cylinder on its right face is a beam: it owns nothing.
  auto b = test::build(kCylinderOnRight);
  REQUIRE(b.placed);
  std::vector<AnalysisPiece> pieces{{FeatureId{0}, AnalysisPiece::Dimension::Solid, {{0, 0, 0}, {10, 10, 12}}},
                                    {FeatureId{1}, AnalysisPiece::Dimension::Edge, {{0, 0, 0}, {0, 0, 5}}}};
  mesh::SubdomainQuery query(session::solidSubdomains(b.model, b.placement, pieces));
  std::vector<mesh::SubdomainId> owners;
  query.owners({5, 5, 11}, owners);
  CHECK(owners == std::vector<mesh::SubdomainId>{mesh::SubdomainId{0}});
  CHECK(query.natureAt({5, 5, 11}) == mesh::Nature::Additive);
  CHECK_FALSE(query.natureAt({5, 5, 12.1}).has_value());
  CHECK_FALSE(query.natureAt({12, 5, 5}).has_value());  // inside the cylinder
  CHECK(mesh::SubdomainQuery(session::designSubdomains(b.model, b.placement)).natureAt({12, 5, 5}) == mesh::Nature::Additive);
}

TEST_CASE("the point query agrees with the cellular model's volumes", "[session]") {
  // A regular sampling of the box [0,40]^2 x [0,10]: the material fraction
  // converges to the material volume.
  auto b = test::build(kHoleFilled);
  REQUIRE(b.placed);
  mesh::SubdomainQuery query(session::designSubdomains(b.model, b.placement));
  constexpr int n = 200;
  int material = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < 10; ++k) {
        Vec3 p{(i + 0.5) * 40.0 / n, (j + 0.5) * 40.0 / n, k + 0.5};
        if (query.natureAt(p) == mesh::Nature::Additive) ++material;
      }
  double volume = 16000.0 * material / (n * n * 10);
  CHECK(volume == Approx(16000 - 160 * kPi).epsilon(2e-3));
}

TEST_CASE("a point's material is the last additive feature holding it, else the closest additive one", "[session]") {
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
  mesh::SubdomainQuery query(session::designSubdomains(b.model, b.placement), 1e-6);
  auto at = [&](const Vec3& p) { return b.model.features[query.materialAt(p).v].name; };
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
