// The mesher on an analytic domain, without the kernel: two boxes side by
// side meshed from scratch fill their volume, every tet's feature is the
// domain's subdomain at its centroid (as CGAL's
// test_is_in_domain_consistency checks), and the same seed gives the same mesh.
#include <catch2/catch.hpp>

#include <set>

#include "mesh/mesher.hpp"
#include "mesh/remesh.hpp"
#include "tests/mesh/analytic.hpp"

using namespace featc;
using namespace featc::mesh;

namespace {

const Vec3 kSize{40, 20, 10};

MeshResult meshTwoBoxes(std::uint32_t seed) {
  MeshOptions options;
  options.vtm.nodes = 2000;
  options.vtm.seed = seed;
  return meshSolid(test::TwoBoxes(kSize), options);
}

}  // namespace

TEST_CASE("two boxes mesh to their volume, each tet the subdomain at its centroid", "[mesh]") {
  auto r = meshTwoBoxes(1);
  REQUIRE(r.mesh);
  const TetMesh& m = *r.mesh;
  CHECK(r.quality.volume == Approx(kSize[0] * kSize[1] * kSize[2]).epsilon(0.005));
  CHECK(r.quality.qMin > 0.1);
  CHECK(m.featureNames == std::vector<std::string>{"left", "right"});
  test::TwoBoxes source(kSize);
  auto domain = makeDomain(*source.boundary(r.stats.spacing).boundary, source.subdomains(), {r.stats.spacing, 10});
  REQUIRE(domain.domain);
  REQUIRE(m.tetFeature.size() == m.tets.size());
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    const Tet& tet = m.tets[t];
    Vec3 c = 0.25 * (m.points[tet[0]] + m.points[tet[1]] + m.points[tet[2]] + m.points[tet[3]]);
    REQUIRE(m.tetFeature[t] == domain.domain->subdomainAt(c).v);
  }
  std::set<std::uint32_t> features(m.tetFeature.begin(), m.tetFeature.end());
  CHECK(features == std::set<std::uint32_t>{0, 1});
  std::set<std::uint32_t> faces(m.triangleFace.begin(), m.triangleFace.end());
  CHECK(faces.size() == 6);
}

TEST_CASE("the same seed gives the same mesh, another seed another", "[mesh]") {
  auto a = meshTwoBoxes(1), b = meshTwoBoxes(1), c = meshTwoBoxes(2);
  REQUIRE(a.mesh);
  REQUIRE(b.mesh);
  REQUIRE(c.mesh);
  CHECK(a.mesh->fingerprint() == b.mesh->fingerprint());
  CHECK(a.mesh->fingerprint() != c.mesh->fingerprint());
}

TEST_CASE("an unchanged domain remeshes to the previous mesh itself", "[mesh][remesh]") {
  auto a = meshTwoBoxes(1);
  REQUIRE(a.mesh);
  test::TwoBoxes source(kSize);
  DomainChange change{{{SubdomainId{0}, SubdomainId{0}}, {SubdomainId{1}, SubdomainId{1}}},
                      true,
                      source.subdomains(),
                      source.subdomains()};
  MeshOptions options;
  options.size = a.stats.spacing;
  auto r = remeshSolid(*a.mesh, source, change, options);
  REQUIRE(r.mesh);
  CHECK(r.remesh.unchanged);
  CHECK(r.mesh->fingerprint() == a.mesh->fingerprint());
}

TEST_CASE("failures are typed: what failed and what would work", "[mesh]") {
  MeshOptions tooFew;
  tooFew.vtm.nodes = 8;
  auto r = meshSolid(test::TwoBoxes(kSize), tooFew);
  REQUIRE_FALSE(r.mesh);
  REQUIRE(r.failure);
  CHECK(r.failure->code == MeshError::FewerNodesThanCorners);
  CHECK(r.failure->nodes == 80u);
  CHECK(toString(r.failure->code) == "fewer-nodes-than-corners");
  MeshOptions negative;
  negative.size = -1;
  CHECK(meshSolid(test::TwoBoxes(kSize), negative).failure->code == MeshError::SizeNotPositive);
}

TEST_CASE("a mesh size that asks for more nodes than the mesher takes is refused before anything is allocated",
          "[mesh]") {
  for (double size : {1e-200, 1e-130, 1e-10, 1e-3}) {
    MeshOptions tiny;
    tiny.size = size;
    auto r = meshSolid(test::TwoBoxes(kSize), tiny);
    INFO("size " << size);
    REQUIRE(r.failure);
    CHECK(r.failure->code == MeshError::TooManyNodes);
    CHECK_THAT(r.failure->message, Catch::Contains("nodes, more than 100 million"));
    CHECK_THAT(r.failure->message, !Catch::Contains("-9223372036854775808") && !Catch::Contains("18446744"));
  }
  MeshOptions tiny;
  tiny.size = 1e-3;
  CHECK(meshSolid(test::TwoBoxes(kSize), tiny).failure->message ==
        "the mesh size 0.001 asks for about 12.3 trillion nodes, more than 100 million");
}
