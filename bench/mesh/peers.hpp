// The peers of the VTM benchmark, behind plain types: TetGen and CGAL
// Mesh_3 on the same boundary triangulation VTM samples.
#pragma once

#include <string>
#include <vector>

#include "kernel/solid.hpp"
#include "mesh/types.hpp"

namespace featc::bench {

struct PeerMesh {
  std::vector<Vec3> points;
  std::vector<mesh::Tet> tets;  // positively oriented
  double seconds = 0;
  std::string error;  // when the peer failed
};

// TetGen 1.5 with `switches` (e.g. "pq1.2a0.5O0Q").
PeerMesh tetgenMesh(const BoundaryTriangulation& boundary, const std::string& switches);

struct CgalMeshes {
  PeerMesh plain;      // make_mesh_3 without optimisers
  PeerMesh optimised;  // the same, then ODT, perturb and exude (time: both)
};

// CGAL Mesh_3 with Polyhedral_mesh_domain_with_features_3 (features at 60°):
// edge and facet size h, facet distance h/20, radius-edge 2, cell size h.
CgalMeshes cgalMeshes(const BoundaryTriangulation& boundary, double h, bool optimise);

}  // namespace featc::bench
