#include "solve/quadratic.hpp"

#include <unordered_map>

namespace featc::solve {

namespace {

std::uint64_t edgeKey(std::uint32_t a, std::uint32_t b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

// Adds (once per edge) the node in the middle of corner nodes a and b.
class MidNodes {
 public:
  explicit MidNodes(std::vector<Vec3>& points) : points_(points) {}
  std::uint32_t between(std::uint32_t a, std::uint32_t b) {
    auto [it, added] = index_.try_emplace(edgeKey(a, b), static_cast<std::uint32_t>(points_.size()));
    if (added) points_.push_back(0.5 * (points_[a] + points_[b]));
    return it->second;
  }

 private:
  std::vector<Vec3>& points_;
  std::unordered_map<std::uint64_t, std::uint32_t> index_;
};

}  // namespace

QuadraticMesh quadraticMesh(const mesh::MixedMesh& m) {
  QuadraticMesh q;
  q.points = m.points;
  q.cornerCount = m.points.size();
  q.featureNames = m.featureNames;
  MidNodes mid(q.points);
  for (const auto& t : m.tets)
    q.tets.push_back({t[0], t[1], t[2], t[3], mid.between(t[0], t[1]), mid.between(t[1], t[2]),
                      mid.between(t[2], t[0]), mid.between(t[0], t[3]), mid.between(t[1], t[3]),
                      mid.between(t[2], t[3])});
  for (const auto& t : m.triangles)
    q.triangles.push_back({t[0], t[1], t[2], mid.between(t[0], t[1]), mid.between(t[1], t[2]),
                           mid.between(t[2], t[0])});
  for (const auto& s : m.segments) q.segments.push_back({s[0], mid.between(s[0], s[1]), s[1]});
  q.tetFeature = m.tetFeature;
  q.triangleFeature = m.triangleFeature;
  q.segmentFeature = m.segmentFeature;
  q.boundaryTriangles = m.boundaryTriangles;
  q.boundaryFace = m.boundaryFace;
  q.faceNames = m.faceNames;
  for (const auto& s : m.edgeSegments) q.edgeSegments.push_back({s[0], mid.between(s[0], s[1]), s[1]});
  q.edgeSegmentEdge = m.edgeSegmentEdge;
  q.edgeNames = m.edgeNames;
  for (const auto& v : m.vertexNodes) q.vertexNodes.push_back(v[0]);
  q.vertexNodeVertex = m.vertexNodeVertex;
  q.vertexNames = m.vertexNames;
  return q;
}

}  // namespace featc::solve
