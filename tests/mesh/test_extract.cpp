// Each rule of the extraction (thesis 4.4) on a small constructed configuration.
#include <catch2/catch.hpp>

#include "mesh/detail/extract.hpp"
#include "mesh/quality.hpp"
#include "mesh/detail/topology.hpp"

using namespace featc;
using namespace featc::mesh;

namespace {

Tet positive(const std::vector<Vec3>& p, Tet t) {
  if (signedVolume(p[t[0]], p[t[1]], p[t[2]], p[t[3]]) < 0) std::swap(t[0], t[1]);
  return t;
}

auto everywhere = [](const Vec3&) { return true; };
auto nowhere = [](const Vec3&) { return false; };

// A flat tet abcd (d at `lift` above the centroid of abc) capped on its three
// upper faces by tets with an interior apex e: its only face on the boundary is abc.
struct Capped {
  std::vector<Vec3> points;
  std::vector<Tet> tets;
  std::vector<bool> boundary{true, true, true, true, false};
};

Capped capped(double lift) {
  Capped c;
  c.points = {{0, 0, 0}, {1, 0, 0}, {0.5, 0.9, 0}, {0.5, 0.3, lift}, {0.5, 0.3, 1}};
  c.tets.push_back(positive(c.points, {0, 1, 2, 3}));
  c.tets.push_back(positive(c.points, {0, 1, 3, 4}));
  c.tets.push_back(positive(c.points, {1, 2, 3, 4}));
  c.tets.push_back(positive(c.points, {2, 0, 3, 4}));
  return c;
}

}  // namespace

TEST_CASE("extraction rule 2: a tet with an interior node stays, wherever its centroid is", "[mesh]") {
  std::vector<Vec3> p{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  std::vector<Tet> tets{positive(p, {0, 1, 2, 3})};
  auto e = extractMesh(p, {true, true, true, false}, tets, tetNeighbours(tets), nowhere);
  CHECK(e.kept[0]);
  CHECK(e.stats.allBoundary == 0);
}

TEST_CASE("extraction rule 3: a tet of four boundary nodes with its centroid outside goes", "[mesh]") {
  std::vector<Vec3> p{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  std::vector<Tet> tets{positive(p, {0, 1, 2, 3})};
  auto e = extractMesh(p, {true, true, true, true}, tets, tetNeighbours(tets), nowhere);
  CHECK_FALSE(e.kept[0]);
  CHECK(e.stats.centroidOutside == 1);
}

TEST_CASE("extraction rule 4: a good tet of four boundary nodes with its centroid inside stays", "[mesh]") {
  std::vector<Vec3> p{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  std::vector<Tet> tets{positive(p, {0, 1, 2, 3})};
  auto e = extractMesh(p, {true, true, true, true}, tets, tetNeighbours(tets), everywhere);
  CHECK(e.kept[0]);
  CHECK(e.stats.candidates == 0);
}

TEST_CASE("extraction rule 5: a flat candidate with two or more faces on the boundary is peeled", "[mesh]") {
  std::vector<Vec3> p{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, 0.3, 0.01}};
  std::vector<Tet> tets{positive(p, {0, 1, 2, 3})};
  REQUIRE(tetQuality(p, tets[0]) < 0.1);
  auto e = extractMesh(p, {true, true, true, true}, tets, tetNeighbours(tets), everywhere);
  CHECK(e.stats.candidates == 1);
  CHECK_FALSE(e.kept[0]);
  CHECK(e.stats.peeled == 1);
}

TEST_CASE("extraction rule 5: a candidate with one face on the boundary goes only below 1e-4", "[mesh]") {
  Capped nearlyFlat = capped(1e-6);
  REQUIRE(tetQuality(nearlyFlat.points, nearlyFlat.tets[0]) < 1e-4);
  auto e = extractMesh(nearlyFlat.points, nearlyFlat.boundary, nearlyFlat.tets, tetNeighbours(nearlyFlat.tets), everywhere);
  CHECK_FALSE(e.kept[0]);
  CHECK(e.kept[1]);
  CHECK(e.kept[2]);
  CHECK(e.kept[3]);

  Capped flat = capped(0.02);
  double q = tetQuality(flat.points, flat.tets[0]);
  REQUIRE(q > 1e-4);
  REQUIRE(q < 0.1);
  e = extractMesh(flat.points, flat.boundary, flat.tets, tetNeighbours(flat.tets), everywhere);
  CHECK(e.stats.candidates == 1);
  CHECK(e.kept[0]);
}

TEST_CASE("extraction rule 5 peels layer by layer until nothing changes", "[mesh]") {
  // A flat tet capped by three nearly flat ones (apex just above its top
  // node): the caps go first, each with one face on the boundary and q below
  // 1e-4, which leaves the flat tet with all its faces on the boundary.
  std::vector<Vec3> p{{0, 0, 0}, {1, 0, 0}, {0.5, 0.9, 0}, {0.5, 0.3, 0.01}, {0.5, 0.3, 0.0100001}};
  std::vector<Tet> tets{positive(p, {0, 1, 2, 3}), positive(p, {0, 1, 3, 4}), positive(p, {1, 2, 3, 4}),
                        positive(p, {2, 0, 3, 4})};
  auto e = extractMesh(p, {true, true, true, true, true}, tets, tetNeighbours(tets), everywhere);
  CHECK(e.stats.peeled == 4);
}
