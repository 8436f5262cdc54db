// Mesh extraction (thesis 4.4): which tets of the Delaunay triangulation of
// the nodes make the mesh of the model. Plain data in, plain data out, so
// that each rule can be tested on a constructed configuration.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "mesh/types.hpp"

namespace featc::mesh {

struct ExtractionOptions {
  double cleanupQuality = 1e-1;  // rule 4: all-boundary tets below this q are peeling candidates
  double flatQuality = 1e-4;     // rule 5: a candidate with one boundary face goes below this q
};

struct ExtractionStats {
  std::size_t allBoundary = 0;     // tets with four boundary nodes
  std::size_t centroidOutside = 0;  // removed by rule 3
  std::size_t candidates = 0;       // rule 4: kept for the clean-up peeling
  std::size_t peeled = 0;           // removed by rule 5
  std::size_t faultPeeled = 0;      // removed after the boundary check (mesher.cpp)
};

struct Extraction {
  std::vector<bool> kept;  // per input tet
  ExtractionStats stats;
};

// `boundaryNode[i]`: node i lies on the model boundary (it was pulled by a
// boundary sample in the last iteration and projected onto the boundary).
// `neighbours`: the tet across each face (topology.hpp tetNeighbours).
// `inside(p)`: p is inside the control mesh.
//  1. every tet starts inside;
//  2. a tet with an interior node stays;
//  3. a tet of four boundary nodes whose centroid is outside goes;
//  4. the others stay, those below cleanupQuality become candidates;
//  5. clean-up peeling: a candidate on the current boundary goes if two or
//     more of its faces are on it, or one and its q is below flatQuality;
//     repeated until nothing changes.
Extraction extractMesh(const std::vector<Vec3>& points, const std::vector<bool>& boundaryNode,
                       const std::vector<Tet>& tets, const std::vector<std::array<std::int64_t, 4>>& neighbours,
                       const std::function<bool(const Vec3&)>& inside,
                       const ExtractionOptions& options = {});

}  // namespace featc::mesh
