// Remeshing after an edit (thesis chapter 6): the mesh of a modified model
// built from the mesh of the original. Nodes are copied feature by feature
// through each feature's old inverse and new transformation, the volume no
// feature can supply is filled with new nodes at the previous density, and
// VTM then moves only the free nodes (new ones, copied ones near faces
// between copies of different origin and near persistent-different faces,
// and two layers around them) with only the boundary samples near them
// pulling. Extraction, check, improvement and attributes are meshSolid's.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "kernel/analysis_brep.hpp"
#include "kernel/model.hpp"
#include "kernel/placement.hpp"
#include "kernel/solid.hpp"
#include "mesh/mesher.hpp"
#include "mesh/types.hpp"
#include "mesh/vtm.hpp"

namespace featc::mesh {

struct RemeshStats {
  std::size_t reused = 0;  // copied nodes kept fixed throughout
  std::size_t moved = 0;   // copied nodes freed, so moved by the optimisation
  std::size_t fresh = 0;   // new nodes (the newcells, splits; all of them when `full`)
  // The node density asked for differs from the previous mesh's by more than
  // kDensityTolerance in spacing (or the boundary's spacing does), or graded
  // sizing is asked for, or the previous mesh has nothing to copy from (a
  // mixed mesh from solids only), or the change reaches nearly every node,
  // or the copied nodes could not be meshed: the model was meshed from
  // scratch and every node is new. `whyFull` says which.
  bool full = false;
  std::string whyFull;
  // Nothing changed: the previous mesh itself, every node reused.
  bool unchanged = false;
  std::size_t activeSamples = 0, borderSamples = 0;  // boundary samples that pulled
  // Thesis 6.8: previous tets kept with their connectivity, and whether the
  // new tets stayed in the zone around the changes (else the whole mesh was
  // extracted and improved again).
  std::size_t keptTets = 0;
  bool spliced = false;
  double seconds = 0;  // the whole remesh, as MeshStats::seconds
};

struct RemeshResult : MeshResult {
  RemeshStats remesh;
};

// A mesh made from scratch as a remesh's result (a RemeshResult of a
// MeshResult, a MixedRemeshResult of a MixedMeshResult): every node new.
// With `whyFull` it stands in for a remesh that did not copy (RemeshStats::full).
template <class Remeshed, class Meshed>
Remeshed fromScratch(Meshed meshed, std::string whyFull = {}) {
  Remeshed result;
  static_cast<Meshed&>(result) = std::move(meshed);
  if (result.mesh) result.remesh.fresh = result.mesh->points.size();
  result.remesh.full = !whyFull.empty();
  result.remesh.whyFull = std::move(whyFull);
  result.remesh.seconds = result.stats.seconds;
  return result;
}

// Relative change of the node spacing (the previous mesh's against the one
// `options` asks for: options.size, else options.vtm.nodes over the modified
// volume) above which the model is meshed from scratch.
inline constexpr double kDensityTolerance = 0.05;

// An analysis view's solid pieces before and after an edit (cli's
// analysisPieces): a remesh of the view's solids (kernel::solidsOf) copies
// nodes from and into these, in their analysis extents, and not into the
// models' plates and beams.
struct AnalysisSolids {
  const std::vector<kernel::AnalysisPiece>& before;
  const std::vector<kernel::AnalysisPiece>& after;
};

// The mesh of `solid` (the design of `model` placed by `placement`, or with
// `solids` the solids of its analysis view) from `previous`, the mesh of
// `previousModel` placed by `previousPlacement` (meshSolid's or
// remeshSolid's result). `options` as for meshSolid; new nodes get the
// previous mesh's density. When the copied and new nodes cannot be meshed
// (the boundary check fails on them), the model is meshed from scratch:
// failures are meshSolid's.
RemeshResult remeshSolid(const kernel::Model& previousModel, const kernel::Placement& previousPlacement,
                         const TetMesh& previous, const kernel::Solid& solid, const kernel::Model& model,
                         const kernel::Placement& placement, const MeshOptions& options,
                         const ProgressFn& progress = {}, const AnalysisSolids* solids = nullptr);

// Thesis 6.6: frees every fixed node that shares an edge of `tets` with a
// free node, except corners and except a step between two boundary nodes
// that have no interior node as a common neighbour (such an edge may cross
// the outside of a concave model). Returns the number of nodes freed.
std::size_t expandFreeSet(std::vector<Node>& nodes, const std::vector<Tet>& tets);

}  // namespace featc::mesh
