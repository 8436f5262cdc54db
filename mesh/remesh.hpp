// Remeshing after an edit (thesis chapter 6): the mesh of a modified model
// built from the mesh of the original. Nodes are copied feature by feature
// through each feature's rigid map from the original to the modified model,
// the volume no feature can supply is filled with new nodes at the previous
// density, and VTM then moves only the free nodes (new ones, copied ones near
// faces between copies of different origin and near persistent-different
// faces, and two layers around them) with only the boundary samples near
// them pulling. Extraction, check, improvement and attributes are
// meshSolid's, around the previous connectivity kept where it still holds.
#pragma once

#include <string>
#include <vector>

#include "base/geometry.hpp"
#include "mesh/domain.hpp"
#include "mesh/mesher.hpp"
#include "mesh/results.hpp"
#include "mesh/subdomains.hpp"

namespace featc::mesh {

// A feature present before and after an edit (the same name), and the map
// of its points from the original to the modified model:
// M(p) = rotation · p + shift = R_new R_oldᵀ (p − o_old) + o_new.
struct SubdomainMap {
  SubdomainId before, after;
  Rotation rotation = kIdentity;
  Vec3 shift{0, 0, 0};

  Vec3 forward(const Vec3& p) const;
  Vec3 backward(const Vec3& p) const;
};

// What changed between the model a mesh was made of and the modified one,
// as session/ tells the remesher.
struct DomainChange {
  std::vector<SubdomainMap> maps;  // every feature of the modified model present before, in its order
  // The same features, arguments and frames (and, for an analysis view, the
  // same pieces): the previous mesh is the mesh.
  bool unchanged = false;
  // The features nodes are copied from and into, before and after: the
  // design's, or an analysis view's solids in the view's extents (plates and
  // beams owning no points).
  Subdomains before, after;
};

// Relative change of the node spacing (the previous mesh's against the one
// `options` asks for: options.size, else options.vtm.nodes over the modified
// volume) above which the model is meshed from scratch.
inline constexpr double kDensityTolerance = 0.05;

// The mesh of `solid` (the modified model) from `previous`, the mesh of the
// original (meshSolid's or remeshSolid's result). `options` as for
// meshSolid; new nodes get the previous mesh's density. When the copied and
// new nodes cannot be meshed (the boundary check fails on them), the model
// is meshed from scratch: failures are meshSolid's, and PreviousMeshEmpty,
// PreviousMeshNoSpacing.
RemeshResult remeshSolid(const TetMesh& previous, const DomainSource& solid, const DomainChange& change,
                         const MeshOptions& options, const ProgressFn& progress = {});

}  // namespace featc::mesh
