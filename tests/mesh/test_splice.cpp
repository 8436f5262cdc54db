// The splice of thesis 6.8 on a constructed configuration: a cube meshed by
// Delaunay tets improved by flips (so not Delaunay any more), then one node
// moved.
#include <catch2/catch.hpp>

#include <functional>
#include <map>
#include <set>

#include "mesh/detail/extract.hpp"
#include "mesh/detail/improve.hpp"
#include "mesh/detail/splice.hpp"
#include "mesh/detail/topology.hpp"
#include "mesh/detail/vtm.hpp"

using namespace featc;
using namespace featc::mesh;

namespace {

constexpr int kSide = 7;  // nodes per side of the cube [0, 6]³

// A grid of nodes, the inner ones shifted a little so that no five are
// cospherical; the boundary ones stay on their faces.
struct Cube {
  std::vector<Vec3> points;
  std::vector<bool> boundary;
  std::uint32_t centre = 0;

  Cube() {
    for (int z = 0; z < kSide; ++z)
      for (int y = 0; y < kSide; ++y)
        for (int x = 0; x < kSide; ++x) {
          int c[3] = {x, y, z};
          Vec3 p{0, 0, 0};
          bool onFace = false;
          for (int j = 0; j < 3; ++j) {
            bool side = c[j] == 0 || c[j] == kSide - 1;
            onFace = onFace || side;
            p[j] = c[j] + (side ? 0.0 : 0.13 * std::sin(7.1 * x + 3.3 * y + 5.7 * z + j));
          }
          if (x == 3 && y == 3 && z == 3) centre = static_cast<std::uint32_t>(points.size());
          points.push_back(p);
          boundary.push_back(onFace);
        }
    // The boundary nodes off the cube's edges move within their face.
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (!boundary[i]) continue;
      int onSides = 0;
      for (int j = 0; j < 3; ++j) onSides += points[i][j] == 0 || points[i][j] == kSide - 1;
      if (onSides != 1) continue;
      for (int j = 0; j < 3; ++j)
        if (points[i][j] != 0 && points[i][j] != kSide - 1) points[i][j] += 0.11 * std::cos(5.3 * i + j);
    }
  }
  static bool inside(const Vec3& p) {
    for (double x : p)
      if (x < -1e-9 || x > kSide - 1 + 1e-9) return false;
    return true;
  }
};

// The Delaunay mesh of the cube, then flipped wherever that raises the worst q.
std::vector<Tet> improvedMesh(const Cube& c, std::size_t& flips) {
  DelaunayTets delaunay = delaunayTets(c.points);
  Extraction e = extractMesh(c.points, c.boundary, delaunay.tets, delaunay.neighbours, Cube::inside);
  std::vector<Tet> kept;
  for (std::size_t i = 0; i < delaunay.tets.size(); ++i)
    if (e.kept[i]) kept.push_back(delaunay.tets[i]);
  FlipStats s = improveByFlips(c.points, kept, {.target = 0.9, .maxPasses = 8});
  flips = s.flips23 + s.flips32;
  return kept;
}

double volumeOf(const std::vector<Vec3>& p, const std::vector<Tet>& tets) {
  double v = 0;
  for (const Tet& t : tets) v += signedVolume(p[t[0]], p[t[1]], p[t[2]], p[t[3]]);
  return v;
}

Triangle sorted(Triangle f) {
  std::sort(f.begin(), f.end());
  return f;
}

// Every face in one tet is a boundary triangle, every other in two tets.
void checkConforming(const std::vector<Tet>& tets, const std::vector<Triangle>& boundary) {
  std::map<Triangle, int> uses;
  for (const Tet& t : tets)
    for (int k = 0; k < 4; ++k) ++uses[sorted(tetFace(t, k))];
  std::set<Triangle> open, tagged;
  for (const auto& [face, n] : uses) {
    REQUIRE(n <= 2);
    if (n == 1) open.insert(face);
  }
  for (const Triangle& f : boundary) tagged.insert(sorted(f));
  CHECK(tagged.size() == boundary.size());
  CHECK(open == tagged);
}

struct Reuse {
  std::vector<Tet> mapped;
  std::vector<std::uint32_t> previousOf;
  std::vector<bool> zone, core;
};

// Every node reused but `moved`; the core: nodes within `coreRadius` of it.
Reuse reuseAllBut(const Cube& c, const std::vector<Tet>& previous, std::optional<std::uint32_t> moved,
                  double coreRadius) {
  Reuse r;
  for (std::uint32_t i = 0; i < c.points.size(); ++i) {
    r.previousOf.push_back(moved == i ? kNotReused : i);
    r.zone.push_back(true);
    r.core.push_back(!moved || distance(c.points[i], c.points[*moved]) <= coreRadius);
  }
  for (const Tet& t : previous) {
    bool touches = moved && std::find(t.begin(), t.end(), *moved) != t.end();
    r.mapped.push_back(touches ? Tet{kNotReused, kNotReused, kNotReused, kNotReused} : t);
  }
  return r;
}

// Whether no point lies inside or on t's circumsphere (every point tried).
bool delaunayAmong(const std::vector<Vec3>& points, const Tet& t) {
  const auto& p = points;
  for (std::uint32_t i = 0; i < p.size(); ++i)
    if (std::find(t.begin(), t.end(), i) == t.end() && inOrOnCircumsphere(p[t[0]], p[t[1]], p[t[2]], p[t[3]], p[i]))
      return false;
  return true;
}

// `delaunay` answers for the new tets beyond the core; by default every
// point is tried.
std::optional<Splice> splice(const std::vector<Vec3>& points, const Cube& c, const std::vector<Tet>& previous,
                             const std::vector<Triangle>& previousBoundary, const Reuse& r,
                             std::function<bool(const Tet&)> delaunay = {}) {
  if (!delaunay) delaunay = [&points](const Tet& t) { return delaunayAmong(points, t); };
  return spliceConnectivity({points, c.boundary, previous, r.mapped, c.points.size(), r.previousOf, previousBoundary,
                             r.zone, r.core, Cube::inside, delaunay, {}});
}

}  // namespace

TEST_CASE("a splice with every node reused keeps the previous mesh, flips and all", "[mesh][remesh]") {
  Cube c;
  std::size_t flips = 0;
  auto previous = improvedMesh(c, flips);
  REQUIRE(flips > 0);  // the previous mesh is not the Delaunay one
  auto boundary = boundaryFaces(previous);
  auto s = splice(c.points, c, previous, boundary, reuseAllBut(c, previous, std::nullopt, 0));
  REQUIRE(s);
  CHECK(s->keptCount == previous.size());
  CHECK(s->tets == previous);
  CHECK(s->replaced == 0);
  checkConforming(s->tets, s->boundary);
}

TEST_CASE("a splice around a moved node replaces only tets near it, and the mesh conforms", "[mesh][remesh]") {
  Cube c;
  std::size_t flips = 0;
  auto previous = improvedMesh(c, flips);
  auto boundary = boundaryFaces(previous);
  auto points = c.points;
  points[c.centre] = points[c.centre] + Vec3{0.3, -0.2, 0.25};
  auto s = splice(points, c, previous, boundary, reuseAllBut(c, previous, c.centre, 10));
  REQUIRE(s);
  checkConforming(s->tets, s->boundary);
  CHECK(volumeOf(points, s->tets) == Approx(216.0).epsilon(1e-12));
  for (const Tet& t : s->tets) CHECK(signedVolume(points[t[0]], points[t[1]], points[t[2]], points[t[3]]) > 0);
  // Every previous tet away from the moved node is kept as it was.
  std::set<Tet> kept(s->tets.begin(), s->tets.begin() + static_cast<long>(s->keptCount));
  std::size_t far = 0;
  for (const Tet& t : previous) {
    bool near = false;
    for (std::uint32_t v : t) near = near || distance(c.points[v], c.points[c.centre]) < 2.5;
    if (near) continue;
    ++far;
    CHECK(kept.count(t) == 1);
  }
  CHECK(far > previous.size() / 3);
  CHECK(s->keptCount < previous.size());
  CHECK(s->keptCount + s->replaced <= previous.size());
}

TEST_CASE("a splice whose new tets would leave the core, where they are not Delaunay tets of all nodes, gives nothing",
          "[mesh][remesh]") {
  Cube c;
  std::size_t flips = 0;
  auto previous = improvedMesh(c, flips);
  auto points = c.points;
  points[c.centre] = points[c.centre] + Vec3{0.3, -0.2, 0.25};
  CHECK_FALSE(splice(points, c, previous, boundaryFaces(previous), reuseAllBut(c, previous, c.centre, 1.1),
                     [](const Tet&) { return false; }));
}

TEST_CASE("a splice uses new tets beyond the core that are Delaunay tets of all nodes", "[mesh][remesh]") {
  Cube c;
  std::size_t flips = 0;
  auto previous = improvedMesh(c, flips);
  auto points = c.points;
  points[c.centre] = points[c.centre] + Vec3{0.3, -0.2, 0.25};
  Reuse r = reuseAllBut(c, previous, c.centre, 1.1);
  std::size_t asked = 0;
  auto s = splice(points, c, previous, boundaryFaces(previous), r, [&](const Tet& t) {
    ++asked;
    return delaunayAmong(points, t);
  });
  REQUIRE(s);
  CHECK(asked > 0);
  checkConforming(s->tets, s->boundary);
  CHECK(volumeOf(points, s->tets) == Approx(216.0).epsilon(1e-12));
  for (const Tet& t : s->tets) CHECK(signedVolume(points[t[0]], points[t[1]], points[t[2]], points[t[3]]) > 0);
  // Beyond the core only Delaunay tets of all nodes were added.
  for (std::size_t i = s->keptCount; i < s->tets.size(); ++i) {
    const Tet& t = s->tets[i];
    if (!(r.core[t[0]] && r.core[t[1]] && r.core[t[2]] && r.core[t[3]])) CHECK(delaunayAmong(points, t));
  }
}
