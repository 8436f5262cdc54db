// The mixed-dimensional mesher of an analysis view (issue 7): plates become
// triangle meshes on their mid-surfaces, beams segment meshes on their
// mid-lines, conforming at every junction because every edge of the
// analysis shape is discretised once and each face and beam uses those
// nodes unchanged. Each plate face is meshed in its plane: a constrained
// Delaunay triangulation of its discretised loops (cut-outs as holes) and of
// interior nodes seeded on a lattice at the element size, then moved by ODT
// sweeps (VTM in two dimensions, thesis 4.1) while the boundary nodes stay
// where they are. CGAL stays in mixed_mesher.cpp.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "base/analysis_geometry.hpp"
#include "kernel/model.hpp"
#include "kernel/placement.hpp"
#include "mesh/mesher.hpp"
#include "mesh/mixed_mesh.hpp"
#include "mesh/remesh.hpp"

namespace featc::mesh {

struct MixedMeshOptions {
  std::optional<double> size;  // element size h, model units; replaces `nodes` when set
  std::size_t nodes = 15000;   // target node count (plates and beams)
  int iterations = 10;         // ODT sweeps of each plate face's interior nodes
  std::uint32_t seed = 1;      // jitter of the initial lattice: same seed, same mesh
};

struct MixedMeshStats {
  double spacing = 0;  // element size h used
  std::size_t faces = 0, freeEdges = 0, junctionEdges = 0;  // of the geometry; junction: used by 2+ faces
  // Triangle quality 4·√3·A / (l1² + l2² + l3²): 1 for the equilateral triangle.
  double triangleQMin = 0, triangleQMean = 0;
  double area = 0, modelArea = 0;      // of the triangles, of the faces (cut-outs subtracted)
  double length = 0, modelLength = 0;  // of the segments, of the beams' edges
  double seconds = 0;
};

struct MixedMeshResult {
  std::optional<MixedMesh> mesh;  // empty on failure
  std::string error;              // what failed, naming the feature where it can
  std::string hint;               // what the user can do about it
  MixedMeshStats stats;
  // Per edge of the geometry: its nodes in order from its first vertex to its
  // last (a closed edge repeats its first node), shared by every face using it.
  std::vector<std::vector<std::uint32_t>> edgeNodes;
  // The solids' tet mesh, whose nodes are the first of `mesh`: what their
  // next remesh starts from. Empty without solids.
  std::optional<TetMesh> solids;
};

// Meshes an analysis view's solids at element size h (model units), those of
// kernel::solidsOf the analysis shape (cli::meshAnalysis): from `previous`,
// their mesh before an edit, by remeshSolid, else by meshSolid.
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

struct MixedRemeshResult : MixedMeshResult {
  // reused: copied plate interior nodes kept fixed, and the solids' reused
  // nodes; moved: copied ones the ODT sweeps or VTM moved; fresh: the rest
  // (every edge node, new interior nodes, the solids' new nodes). As for
  // solids, `unchanged` and `full` (RemeshStats).
  RemeshStats remesh;
};

// The mesh of `geometry` (the analysis view of `model` placed by
// `placement`) from `previous`: meshAnalysisView's or this function's result
// for `previousGeometry`, the analysis view of `previousModel` placed by
// `previousPlacement`. Per plate face, the previous interior nodes of the
// same plate (by name), mapped through the plate's feature map
// (mesh/feature_map.hpp), that land inside the face farther than h from its
// edges are copied; the rest of the face is filled on the jittered lattice;
// the edges are discretised afresh; the ODT sweeps move the new nodes and the
// copies within 2h of an edge or of a new node, the other copies stay
// (reused). The same features and geometry give `previous` itself; a spacing
// more than kDensityTolerance off the previous one meshes from scratch
// (`remesh.full`), as for solids. The solids are remeshed from the previous
// mesh's by `meshSolids`. Failures as meshAnalysisView's, and "the previous
// mesh has no nodes".
MixedRemeshResult remeshAnalysisView(const kernel::Model& previousModel, const kernel::Placement& previousPlacement,
                                     const AnalysisGeometry& previousGeometry, const MixedMeshResult& previous,
                                     const AnalysisGeometry& geometry, const kernel::Model& model,
                                     const kernel::Placement& placement,
                                     const MixedMeshOptions& options, const SolidMesher& meshSolids = {});

// A tet mesh as a mixed mesh (tets only, features kept).
MixedMesh mixedMeshOf(const TetMesh& mesh);

}  // namespace featc::mesh
