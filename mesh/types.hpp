// The meshes the mesher makes, as plain data, and the element vocabulary
// every stage shares. CGAL and TetGen types never appear in mesh/ headers;
// the stages meet through these.
//
// Attributes (the contract the writers, the cache and solve/ rely on):
// every element carries the feature (SubdomainId value, an index into
// featureNames) whose material it is; every boundary triangle of a tet mesh
// its design face (an index below faceCount), and every design face the
// names of the feature entities it comes from (`rail_r.right`); every node
// its kind and the design face or model edge it lies on.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "base/geometry.hpp"

namespace featc::mesh {

using Tet = std::array<std::uint32_t, 4>;       // node indices, positively oriented
using Triangle = std::array<std::uint32_t, 3>;  // node indices
using Segment = std::array<std::uint32_t, 2>;   // node indices along a beam's mid-line

enum class NodeKind : std::uint8_t {
  Interior,  // pulled by no boundary sample
  Face,      // pulled by face samples only: lies on a design face
  Edge,      // pulled by edge samples: lies on a model edge
  Corner,    // a model corner, added explicitly (thesis 4.3)
};

bool isBoundary(NodeKind kind);

// A tet mesh of a solid with its named per-element attributes.
// A spacing of at most `size` (model units) asked for on the design faces a
// name gives: with `feature`, every face with a name "NAME.ENTITY" (a
// feature's faces); else the faces named NAME ("rail_l.top", and its parts
// "rail_l.top#2").
struct LocalSize {
  std::string name;
  bool feature = true;
  double size = 0;
  bool operator==(const LocalSize&) const = default;
};

struct TetMesh {
  std::vector<Vec3> points;
  std::vector<NodeKind> nodeKind;         // per point
  // Per point: fixed in the optimisation (a corner; a reused node when
  // remeshing, which the improvement may still move in a tet below q 0.3).
  std::vector<bool> nodeFixed;
  std::vector<std::uint32_t> nodeEntity;  // per point: design face (Face) or curve index (Edge)
  std::vector<Tet> tets;                  // positively oriented
  std::vector<std::uint32_t> tetFeature;  // per tet: its feature
  std::vector<Triangle> boundaryTriangles;   // outward
  std::vector<std::uint32_t> triangleFace;   // per boundary triangle: design face id
  std::vector<std::string> featureNames;     // indexed by feature
  std::uint32_t faceCount = 0;               // design faces
  // Per design face, the names of the feature entities it comes from
  // (kernel::NamedFace); empty where the geometry names none.
  std::vector<std::vector<std::string>> faceNames;
  // The node spacing h it was meshed at: a remesh keeps its previous mesh's,
  // so that a chain of edits keeps the density asked for at first.
  double spacing = 0;
  // The local sizes it was meshed with: where a remesh's differ, the
  // density changed.
  std::vector<LocalSize> localSizes;

  // Hash of the points' bits and the connectivity: same seed, same value.
  std::uint64_t fingerprint() const;
};

// The mesh of an analysis view: one node array shared by the tetrahedra of
// solid features, the triangles of plates' mid-surfaces and the segments of
// beams' mid-lines, so that junctions share their nodes.
struct MixedMesh {
  std::vector<Vec3> points;
  std::vector<Tet> tets;                       // positively oriented
  std::vector<std::uint32_t> tetFeature;       // per tet
  std::vector<Triangle> triangles;             // on plates' mid-surfaces
  std::vector<std::uint32_t> triangleFeature;  // per triangle
  std::vector<Segment> segments;               // on beams' mid-lines
  std::vector<std::uint32_t> segmentFeature;   // per segment
  std::vector<std::string> featureNames;       // indexed by feature
  // The boundary of its solids as their tet mesh has it (TetMesh's
  // boundaryTriangles, triangleFace and faceNames): where the entities of
  // solid features lie.
  std::vector<Triangle> boundaryTriangles;
  std::vector<std::uint32_t> boundaryFace;
  std::vector<std::vector<std::string>> faceNames;
  // The geometry's named edges (plates' edges: `head.bottom`) as segments,
  // each with its geometry edge, and per geometry edge its names; its named
  // vertices (beams' end points: `leg1.bottom`) as nodes, each with its
  // geometry vertex, and per geometry vertex its names.
  std::vector<Segment> edgeSegments;
  std::vector<std::uint32_t> edgeSegmentEdge;
  std::vector<std::vector<std::string>> edgeNames;
  std::vector<std::array<std::uint32_t, 1>> vertexNodes;
  std::vector<std::uint32_t> vertexNodeVertex;
  std::vector<std::vector<std::string>> vertexNames;

  // TetMesh::fingerprint's hash over the points and every element.
  std::uint64_t fingerprint() const;
};

// A tet mesh as a mixed mesh (tets and their boundary, features and face names kept).
MixedMesh mixedMeshOf(const TetMesh& mesh);

// Signed volume: positive when d lies on the side of abc that abc's
// counter-clockwise normal points away from (the orientation of our Tet).
inline double signedVolume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return dot(cross(b - a, c - a), d - a) / 6.0;
}

// The circumcentre of the tet abcd (not degenerate).
inline Vec3 circumcentre(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  Vec3 u = b - a, v = c - a, w = d - a;
  double twice = 2 * dot(u, cross(v, w));
  return a + (1 / twice) * (dot(u, u) * cross(v, w) + dot(v, v) * cross(w, u) + dot(w, w) * cross(u, v));
}

}  // namespace featc::mesh
