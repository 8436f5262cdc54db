// The mixed-dimensional mesher of an analysis view: plates become
// triangle meshes on their mid-surfaces, beams segment meshes on their
// mid-lines, conforming at every junction because every edge of the
// analysis shape is discretised once and each face and beam uses those
// nodes unchanged. Each plate face is meshed in its plane: a constrained
// Delaunay triangulation of its discretised loops (cut-outs as holes) and of
// interior nodes seeded on a lattice at the element size, then moved by ODT
// sweeps (VTM in two dimensions, thesis 4.1) while the boundary nodes stay
// where they are. CGAL stays in mesh/detail/plate_face.cpp.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "base/analysis_geometry.hpp"
#include "mesh/failure.hpp"
#include "mesh/options.hpp"
#include "mesh/remesh.hpp"
#include "mesh/results.hpp"
#include "mesh/stats.hpp"
#include "mesh/types.hpp"

namespace featc::mesh {

// Meshes an analysis view's solids at element size h (model units): from
// `previous`, their mesh before an edit, by remeshSolid, else by meshSolid
// (session/ gives it the view's solids as a DomainSource).
using SolidMesher = std::function<RemeshResult(double spacing, const TetMesh* previous)>;

// Meshes the plates and beams of an analysis view, and with `meshSolids` its
// solids first at the same h: the tet mesh's nodes come first, and every
// plate edge on a solid's face takes the tet mesh's boundary nodes along it,
// so the junction nodes are nodes of the solid's boundary. Refused: solids
// without `meshSolids`, beams meeting solids, curved plate–solid junctions.
// A view of solids only is meshed by meshSolid and converted by mixedMeshOf.
// Without `size`, h is the size that gives about `nodes` nodes in all.
MixedMeshResult meshAnalysisView(const AnalysisGeometry& geometry, const MixedMeshOptions& options,
                                 const SolidMesher& meshSolids = {});

// The mesh of `geometry` (the modified analysis view) from `previous`:
// meshAnalysisView's or this function's result for `previousGeometry`.
// Per plate face, the previous interior nodes of the same plate, mapped
// through the plate's map in `change`, that land inside the face farther
// than h from its edges are copied; the rest of the face is filled on the
// jittered lattice; the edges are discretised afresh; the ODT sweeps move
// the new nodes and the copies within 2h of an edge or of a new node, the
// other copies stay (reused). An unchanged model (change.unchanged) of the
// same geometry gives `previous` itself; a spacing more than
// kDensityTolerance off the previous one meshes from scratch, as for
// solids. The solids are remeshed from the previous mesh's by `meshSolids`.
// Failures as meshAnalysisView's, and PreviousMeshEmpty.
MixedRemeshResult remeshAnalysisView(const AnalysisGeometry& previousGeometry, const MixedMeshResult& previous,
                                     const AnalysisGeometry& geometry, const DomainChange& change,
                                     const MixedMeshOptions& options, const SolidMesher& meshSolids = {});

}  // namespace featc::mesh
