// The nodes of an analysis view's edges, placed once and shared by every
// face and beam that uses the edge: segments of about h (at most 45° of an
// arc), and on a plate edge that lies on a solid the solid's own boundary
// nodes along it.
#pragma once

#include <cstdint>
#include <vector>

#include "base/analysis_geometry.hpp"
#include "mesh/types.hpp"

namespace featc::mesh {

// Whether vertex `vertex` of `g` lies on a solid's boundary.
bool onSolid(const AnalysisGeometry& g, std::size_t vertex);

// The nodes of every edge, from its first vertex to its last: each edge
// discretised once at equal arc length, so every face and beam using it gets
// exactly these nodes; an edge on a solid takes the nodes the solids' tet
// mesh (`tets`, whose points `points` starts with) has along it. Throws
// std::runtime_error when the tet mesh lacks a junction node.
std::vector<std::vector<std::uint32_t>> discretiseEdges(const AnalysisGeometry& g, double h, const TetMesh* tets,
                                                        std::vector<Vec3>& points);

}  // namespace featc::mesh
