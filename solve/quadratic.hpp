// A mixed mesh made quadratic for CalculiX: a node in the middle of every
// element edge (C3D10 tets, S6 shells, B32R beams).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "base/geometry.hpp"
#include "mesh/types.hpp"

namespace featc::solve {

// The mixed mesh with a node in the middle of every element edge: the
// corners keep their indices, the mid-edge nodes follow. Node orders are
// CalculiX's: a tet's corners then the middles of 12, 23, 31, 14, 24, 34; a
// triangle's corners then 12, 23, 31; a segment's ends with the middle
// between them.
struct QuadraticMesh {
  std::vector<Vec3> points;
  std::size_t cornerCount = 0;  // points[0, cornerCount) are the mixed mesh's nodes
  std::vector<std::array<std::uint32_t, 10>> tets;
  std::vector<std::uint32_t> tetFeature;
  std::vector<std::array<std::uint32_t, 6>> triangles;
  std::vector<std::uint32_t> triangleFeature;
  std::vector<std::array<std::uint32_t, 3>> segments;  // end, middle, end
  std::vector<std::uint32_t> segmentFeature;
  std::vector<std::string> featureNames;
  // The solids' boundary (mesh::MixedMesh's): corner triangles, each one's
  // design face, and each face's names (`base.top`, `base.top#2`); where the
  // entities of solid features lie.
  std::vector<std::array<std::uint32_t, 3>> boundaryTriangles;
  std::vector<std::uint32_t> boundaryFace;
  std::vector<std::vector<std::string>> faceNames;
  // The named edges' segments (end, middle, end) and vertices' nodes, as
  // mesh::MixedMesh has them: where plates' edges and beams' ends lie.
  std::vector<std::array<std::uint32_t, 3>> edgeSegments;
  std::vector<std::uint32_t> edgeSegmentEdge;
  std::vector<std::vector<std::string>> edgeNames;
  std::vector<std::uint32_t> vertexNodes;
  std::vector<std::uint32_t> vertexNodeVertex;
  std::vector<std::vector<std::string>> vertexNames;

  std::size_t elementCount() const { return tets.size() + triangles.size() + segments.size(); }
};

QuadraticMesh quadraticMesh(const mesh::MixedMesh& mesh);

}  // namespace featc::solve
