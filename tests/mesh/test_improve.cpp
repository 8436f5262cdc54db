// The flips of thesis 4.5 on constructed configurations.
#include <catch2/catch.hpp>
#include <cmath>

#include "mesh/detail/improve.hpp"
#include "mesh/quality.hpp"

using namespace featc;
using namespace featc::mesh;

namespace {

Tet positive(const std::vector<Vec3>& p, Tet t) {
  if (signedVolume(p[t[0]], p[t[1]], p[t[2]], p[t[3]]) < 0) std::swap(t[0], t[1]);
  return t;
}

// An equilateral triangle of side 1 in z = 0 (points 0-2) and apexes on its
// axis at z = -height (3) and z = +height (4).
std::vector<Vec3> bipyramid(double height) {
  double r = 1 / std::sqrt(3.0);
  std::vector<Vec3> p;
  for (int k = 0; k < 3; ++k) {
    double angle = 2 * M_PI * k / 3;
    p.push_back({r * std::cos(angle), r * std::sin(angle), 0});
  }
  p.push_back({0, 0, -height});
  p.push_back({0, 0, height});
  return p;
}

double volumeOf(const std::vector<Vec3>& p, const std::vector<Tet>& tets) {
  double v = 0;
  for (const Tet& t : tets) v += signedVolume(p[t[0]], p[t[1]], p[t[2]], p[t[3]]);
  return v;
}

double worstOf(const std::vector<Vec3>& p, const std::vector<Tet>& tets) {
  double q = 1;
  for (const Tet& t : tets) q = std::min(q, tetQuality(p, t));
  return q;
}

// A regular tetrahedron (points 0-3) split in four at the off-centre point 4.
std::vector<Vec3> offCentreSplit() { return {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}, {0.3, 0.3, 0.28}}; }

std::vector<Tet> splitTets(const std::vector<Vec3>& p) {
  std::vector<Tet> tets;
  for (int k = 0; k < 4; ++k) {
    Tet t{0, 1, 2, 3};
    t[k] = 4;
    tets.push_back(positive(p, t));
  }
  return tets;
}

}  // namespace

TEST_CASE("a 2-3 flip replaces two flat tets by three better ones", "[mesh]") {
  auto p = bipyramid(0.1);
  std::vector<Tet> tets{positive(p, {0, 1, 2, 3}), positive(p, {0, 1, 2, 4})};
  double before = worstOf(p, tets);
  double volume = volumeOf(p, tets);
  auto stats = improveByFlips(p, tets, {.target = 0.3, .maxPasses = 8});
  CHECK(stats.flips23 == 1);
  REQUIRE(tets.size() == 3);
  CHECK(worstOf(p, tets) > before);
  CHECK(volumeOf(p, tets) == Approx(volume));
}

TEST_CASE("a 3-2 flip replaces three tets around a long edge by two", "[mesh]") {
  auto p = bipyramid(0.8);
  std::vector<Tet> tets{positive(p, {0, 1, 3, 4}), positive(p, {1, 2, 3, 4}), positive(p, {2, 0, 3, 4})};
  double before = worstOf(p, tets);
  double volume = volumeOf(p, tets);
  auto stats = improveByFlips(p, tets, {.target = 0.9, .maxPasses = 8});
  CHECK(stats.flips32 == 1);
  REQUIRE(tets.size() == 2);
  CHECK(worstOf(p, tets) > before);
  CHECK(volumeOf(p, tets) == Approx(volume));
}

TEST_CASE("no flip is made when it would not raise the worst quality", "[mesh]") {
  auto p = bipyramid(0.8);
  std::vector<Tet> tets{positive(p, {0, 1, 2, 3}), positive(p, {0, 1, 2, 4})};
  auto stats = improveByFlips(p, tets, {.target = 0.999, .maxPasses = 8});
  CHECK(stats.flips23 + stats.flips32 == 0);
  CHECK(tets.size() == 2);
}

TEST_CASE("moving a free node raises the worst quality of its ring, a fixed one stays", "[mesh]") {
  // A node pushed towards one face of the tetrahedron around it makes a flat
  // tet; moving it back towards the centre helps.
  std::vector<Vec3> p = offCentreSplit();
  std::vector<Tet> tets = splitTets(p);
  double before = worstOf(p, tets);
  auto fixed = p;
  CHECK(improveByMoves(fixed, tets, {false, false, false, false, false}, {}, {.target = 0.9}).moved == 0);
  CHECK(fixed == p);
  auto stats = improveByMoves(p, tets, {false, false, false, false, true}, {}, {.target = 0.9, .passes = 8});
  CHECK(stats.moved > 0);
  CHECK(worstOf(p, tets) > before);
  for (const Tet& t : tets) CHECK(tetQuality(p, t) > 0);
}

TEST_CASE("eq. 4.1 on the final connectivity moves a free node when it raises its ring's mean quality", "[mesh]") {
  // The off-centre node of the tetrahedron split in four: its ring's
  // circumcentres, weighted by volume, lie towards the centre.
  std::vector<Vec3> p = offCentreSplit();
  std::vector<Tet> tets = splitTets(p);
  auto mean = [&tets](const std::vector<Vec3>& points) {
    double sum = 0;
    for (const Tet& t : tets) sum += tetQuality(points, t);
    return sum / static_cast<double>(tets.size());
  };
  MoveOptions smoothOnly{.target = 0, .meanTarget = 0, .passes = 0, .trials = 0, .smoothPasses = 1, .smoothFloor = 0.6};
  std::vector<bool> movable{false, false, false, false, true};

  auto refused = p;
  auto nowhere = [](std::uint32_t, const Vec3&) -> std::optional<Vec3> { return std::nullopt; };
  CHECK(improveByMoves(refused, tets, movable, nowhere, smoothOnly).smoothed == 0);
  CHECK(refused == p);

  double before = mean(p), offCentre = norm(p[4]);
  auto stats = improveByMoves(p, tets, movable, {}, smoothOnly);
  CHECK(stats.moved == 0);
  CHECK(stats.smoothed == 1);
  CHECK(mean(p) > before);
  CHECK(norm(p[4]) < 0.5 * offCentre);
  for (const Tet& t : tets) CHECK(tetQuality(p, t) > 0);
}
