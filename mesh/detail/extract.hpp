// Mesh extraction (thesis 4.4): which tets of the Delaunay triangulation of
// the nodes make the mesh of the model. Plain data in, plain data out, so
// that each rule can be tested on a constructed configuration.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "mesh/options.hpp"
#include "mesh/stats.hpp"
#include "mesh/types.hpp"

namespace featc::mesh {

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
//  4. the others stay, those below cleanupQuality become candidates, and
//     those below slabQuality slabs;
//  5. clean-up peeling: a candidate on the current boundary goes if two or
//     more of its faces are on it, or one and its q is below flatQuality;
//     repeated until nothing changes;
//  6. slabs, worst first: one goes when two or more of its faces are on the
//     boundary and face within slabAngle of one another (a thin tet lying on
//     a curved face), while the slabs gone stay within slabVolume of the
//     mesh's volume.
Extraction extractMesh(const std::vector<Vec3>& points, const std::vector<bool>& boundaryNode,
                       const std::vector<Tet>& tets, const std::vector<std::array<std::int64_t, 4>>& neighbours,
                       const std::function<bool(const Vec3&)>& inside,
                       const ExtractionOptions& options = {});

}  // namespace featc::mesh
