// The checks every mesh of a design must pass, from scratch or remeshed:
// volume within 0.5 %, positive volumes, no element
// below q 0.1, every model corner a node, every model edge covered by mesh
// edges, every design face tagged on the boundary.
#pragma once

#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <optional>
#include <set>

#include "mesh/detail/topology.hpp"
#include "tests/session/helpers.hpp"

namespace featc::test {

using namespace featc;
using namespace featc::mesh;

inline double distanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b, double& t) {
  Vec3 d = b - a;
  t = std::clamp(dot(p - a, d) / dot(d, d), 0.0, 1.0);
  return distance(p, a + t * d);
}

// The arc-length position of p along the curve, if p lies on it.
inline std::optional<double> positionOn(const BoundaryTriangulation& b, const BoundaryTriangulation::Curve& c,
                                 const Vec3& p, double tolerance) {
  double along = 0;
  for (std::size_t i = 0; i + 1 < c.points.size(); ++i) {
    const Vec3& a = b.points[c.points[i]];
    const Vec3& e = b.points[c.points[i + 1]];
    double t = 0;
    if (distanceToSegment(p, a, e, t) < tolerance) return along + t * distance(a, e);
    along += distance(a, e);
  }
  return std::nullopt;
}

// Every model edge is covered by mesh edges: the mesh nodes on it, in order
// along it, are joined by edges of the mesh.
inline void checkEdgesCovered(const TetMesh& m, const BoundaryTriangulation& b, double tolerance) {
  auto edges = test::meshEdges(m);
  for (const auto& curve : b.curves) {
    std::vector<std::pair<double, std::uint32_t>> on;
    for (std::uint32_t i = 0; i < m.points.size(); ++i) {
      if (m.nodeKind[i] != NodeKind::Edge && m.nodeKind[i] != NodeKind::Corner) continue;
      if (auto s = positionOn(b, curve, m.points[i], tolerance)) on.emplace_back(*s, i);
    }
    std::sort(on.begin(), on.end());
    INFO("model edge " << curve.edge);
    REQUIRE(on.size() >= (curve.closed() ? 3u : 2u));
    std::size_t pairs = curve.closed() ? on.size() : on.size() - 1;
    for (std::size_t k = 0; k < pairs; ++k) {
      auto a = on[k].second, c = on[(k + 1) % on.size()].second;
      CHECK(edges.count(std::minmax(a, c)) == 1);
    }
  }
}

inline double areaOf(const std::vector<Vec3>& p, const Triangle& f) {
  return 0.5 * norm(cross(p[f[1]] - p[f[0]], p[f[2]] - p[f[0]]));
}

// The tets form one conforming mesh: every face belongs to one tet (then it
// is one of the mesh's boundary triangles, with the same orientation) or to
// two on opposite sides, and the boundary's area is the model's, so that
// no crack inside the model is counted as boundary.
inline void checkConforming(const TetMesh& m, const BoundaryTriangulation& b) {
  std::map<Triangle, std::vector<Triangle>> faces;  // sorted face -> its oriented copies
  for (const Tet& t : m.tets)
    for (int k = 0; k < 4; ++k) {
      Triangle f = tetFace(t, k), key = f;
      std::sort(key.begin(), key.end());
      faces[key].push_back(f);
    }
  auto rotations = [](const Triangle& f) {
    std::set<Triangle> r;
    for (int i = 0; i < 3; ++i) r.insert({f[i], f[(i + 1) % 3], f[(i + 2) % 3]});
    return r;
  };
  std::set<Triangle> open;
  std::size_t shared = 0;
  for (const auto& [key, copies] : faces) {
    REQUIRE(copies.size() <= 2);
    if (copies.size() == 1) {
      open.insert(*rotations(copies[0]).begin());
    } else {
      CHECK(rotations(copies[0]).count({copies[1][0], copies[1][2], copies[1][1]}) == 1);
      ++shared;
    }
  }
  std::set<Triangle> tagged;
  for (const Triangle& f : m.boundaryTriangles) tagged.insert(*rotations(f).begin());
  CHECK(tagged.size() == m.boundaryTriangles.size());
  CHECK(tagged == open);
  double area = 0, modelArea = 0;
  for (const Triangle& f : m.boundaryTriangles) area += areaOf(m.points, f);
  for (const auto& t : b.triangles) modelArea += areaOf(b.points, {t[0], t[1], t[2]});
  CHECK(std::abs(area - modelArea) / modelArea < 0.01);
}

// No design face's triangles cover more than its area: a triangle tagged
// with the wrong face adds area to it. (Less is the chords of a curved face.)
inline void checkFaceAreas(const TetMesh& m, const BoundaryTriangulation& b) {
  std::vector<double> mesh(m.faceCount, 0), model(m.faceCount, 0);
  for (std::size_t i = 0; i < m.boundaryTriangles.size(); ++i)
    mesh[m.triangleFace[i]] += areaOf(m.points, m.boundaryTriangles[i]);
  for (std::size_t i = 0; i < b.triangles.size(); ++i)
    model[b.triangleFace[i]] += areaOf(b.points, {b.triangles[i][0], b.triangles[i][1], b.triangles[i][2]});
  for (std::size_t f = 0; f < m.faceCount; ++f) {
    INFO("face " << f << ": mesh area " << mesh[f] << ", model area " << model[f]);
    CHECK(mesh[f] <= 1.01 * model[f]);
  }
}

inline void checkMesh(const test::Design& d, const MeshResult& r) {
  INFO((r.failure ? r.failure->message : ""));
  REQUIRE(r.mesh);
  const TetMesh& m = *r.mesh;
  double modelVolume = d.solid.volume();
  CHECK(std::abs(r.quality.volume - modelVolume) / modelVolume < 0.005);
  for (const Tet& t : m.tets) REQUIRE(signedVolume(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]) > 0);
  CHECK(r.quality.below01 == 0);
  CHECK(r.quality.qMin >= 0.1);

  auto boundary = d.domain().boundary(r.stats.spacing);
  REQUIRE(boundary.boundary);
  std::set<Vec3> points(m.points.begin(), m.points.end());
  for (std::uint32_t c : boundary.boundary->corners) CHECK(points.count(boundary.boundary->points[c]) == 1);
  checkEdgesCovered(m, *boundary.boundary, 1e-6 * r.stats.spacing);
  checkConforming(m, *boundary.boundary);

  REQUIRE(m.tetFeature.size() == m.tets.size());
  REQUIRE(m.triangleFace.size() == m.boundaryTriangles.size());
  for (std::uint32_t f : m.triangleFace) CHECK(f < m.faceCount);
  std::set<std::uint32_t> faces(m.triangleFace.begin(), m.triangleFace.end());
  CHECK(faces.size() == m.faceCount);
  checkFaceAreas(m, *boundary.boundary);
}


}  // namespace featc::test
