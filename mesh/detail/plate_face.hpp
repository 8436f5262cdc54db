// One plate face of an analysis view meshed in its plane: a CGAL constrained
// Delaunay triangulation of its edges' nodes (cut-outs as holes) and of
// interior nodes seeded on a jittered lattice at the element size, then
// moved by ODT sweeps (VTM in two dimensions, thesis 4.1) while the edge
// nodes stay; when remeshing, the previous interior nodes mapped into it are
// kept where they lie away from the edges and the new nodes. CGAL stays in
// plate_face.cpp.
#pragma once

#include <cstdint>
#include <exception>
#include <vector>

#include "base/analysis_geometry.hpp"
#include "mesh/options.hpp"
#include "mesh/stats.hpp"
#include "mesh/types.hpp"

namespace featc::mesh {

// The edges of a face cross each other: it cannot be triangulated.
struct CrossingEdges : std::exception {
  const char* what() const noexcept override { return "the edges of the face cross each other"; }
};

// Meshes `face` into `mesh` (its free nodes appended to mesh.points) at
// element size h over the nodes of its edges (`edgeNodes`, per edge of the
// geometry), starting from `candidates` (the previous interior nodes mapped
// into its plate; none when meshing from scratch), which `remesh` counts.
// Throws CrossingEdges, or std::runtime_error when the face leaves its
// plane or two of its nodes coincide.
void meshPlateFace(const AnalysisGeometry::Face& face, const std::vector<std::vector<std::uint32_t>>& edgeNodes,
                   const MixedMeshOptions& options, double h, const std::vector<Vec3>& candidates, MixedMesh& mesh,
                   RemeshStats& remesh);

}  // namespace featc::mesh
