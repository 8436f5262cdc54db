// The analysis view's geometry as plain data, as the kernel describes its
// fused BRep (kernel/analysis_brep.hpp) and the mixed mesher meshes it: its
// vertices, its edges (junction lines shared by faces, and free edges: the
// beams' mid-lines), its planar faces (the plates' mid-surfaces with their
// outer and inner loops of edges, cut-outs being inner loops) and its solids,
// each face and free edge tagged with the feature it comes from.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "base/geometry.hpp"

namespace featc {

// An edge's curve, from its first vertex to its last: a segment, a circular
// arc (center + radius·(cos a·xAxis + sin a·yAxis), a from angle0 to
// angle1), or, for any other curve, a polyline fine enough to stand for it.
struct AnalysisCurve {
  enum class Kind { Line, Arc, Polyline };
  Kind kind = Kind::Line;
  Vec3 start{0, 0, 0}, end{0, 0, 0};                          // Line
  Vec3 center{0, 0, 0}, xAxis{1, 0, 0}, yAxis{0, 1, 0};       // Arc
  double radius = 0, angle0 = 0, angle1 = 0;                  // Arc, radians
  std::vector<Vec3> points;                                   // Polyline
  double length = 0;                                          // model units

  // The point at arc-length fraction t in [0, 1] of the curve.
  Vec3 pointAt(double t) const;
};

struct AnalysisGeometry {
  static constexpr std::uint32_t kNone = UINT32_MAX;

  struct Edge {
    std::uint32_t first = 0, last = 0;  // vertex indices; equal for a closed edge (a full circle)
    AnalysisCurve curve;
    std::vector<std::uint32_t> faces;   // the faces it bounds or lies in; empty for a free edge
    // The beam whose mid-line it lies on: every free edge, and an edge of a
    // plate that a beam runs along (on its boundary or across its face).
    std::uint32_t feature = kNone;
    // On a solid's boundary (a plate's edge on a solid's face): its nodes are
    // those the solid's tet mesh has along it.
    bool onSolid = false;
    // The feature entities it comes from: a plate's edge is named after the
    // face of the feature it stands for (`rib.left`, `head.bottom#2` where
    // a junction split it), the wall of a hole through a plate after the
    // hole (`bore.side`); empty for others (a beam's mid-line is its
    // feature's).
    std::vector<std::string> names;
    bool closed() const { return first == last; }
  };

  struct Face {
    std::uint32_t feature = kNone;  // the plate whose mid-surface it is part of
    // The plane: origin (the face's centroid) and right-handed axes with
    // u × v = normal, the normal being the plate's (its local flat axis in
    // the world), so every face of one plate has the same orientation.
    Vec3 origin{0, 0, 0}, normal{0, 0, 1}, u{1, 0, 0}, v{0, 1, 0};
    // The edges of each loop, in the order OCCT's wire lists them (not
    // necessarily end to end): the mesher needs them as constraints only.
    std::vector<std::uint32_t> outer;               // the outer loop
    std::vector<std::vector<std::uint32_t>> inner;  // each inner loop (a cut-out)
    // Edges and vertices inside the face that bound nothing (a junction with
    // another plate's edge or a beam's end ending inside it): the mesh must
    // have nodes there, but they do not cut the face.
    std::vector<std::uint32_t> internalEdges;
    std::vector<std::uint32_t> internalVertices;
    double area = 0;  // cut-outs subtracted
  };

  struct SolidPart {
    std::uint32_t feature = kNone;  // the solid piece containing its centroid
    double volume = 0;
  };

  std::vector<Vec3> vertices;
  std::vector<bool> vertexOnSolid;  // per vertex: on a solid's boundary
  // Per vertex the feature entities it is: a beam's end points (`leg1.bottom`).
  std::vector<std::vector<std::string>> vertexNames;
  std::vector<Edge> edges;
  std::vector<Face> faces;
  std::vector<SolidPart> solids;        // solids are counted, their faces not described
  std::vector<std::string> featureNames;  // every feature of the model, by FeatureId value
};

struct AnalysisGeometryResult {
  std::optional<AnalysisGeometry> geometry;
  std::string error;  // when there is no geometry: why
};

}  // namespace featc
