// What the meshers return: a mesh or the failure that kept it from being
// made, with the stats of how it was made; a remesh's results add what they
// reused of the previous mesh.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mesh/failure.hpp"
#include "mesh/quality.hpp"
#include "mesh/stats.hpp"
#include "mesh/types.hpp"

namespace featc::mesh {

struct MeshResult {
  std::optional<TetMesh> mesh;          // empty on failure
  std::optional<MeshFailure> failure;   // why there is no mesh
  MeshStats stats;
  QualityReport quality;
};

struct RemeshResult : MeshResult {
  RemeshStats remesh;
};

struct MixedMeshResult {
  std::optional<MixedMesh> mesh;         // empty on failure
  std::optional<MeshFailure> failure;    // why there is no mesh, naming the feature where it can
  MixedMeshStats stats;
  // Per edge of the geometry: its nodes in order from its first vertex to its
  // last (a closed edge repeats its first node), shared by every face using it.
  std::vector<std::vector<std::uint32_t>> edgeNodes;
  // The solids' tet mesh, whose nodes are the first of `mesh`: what their
  // next remesh starts from. Empty without solids.
  std::optional<TetMesh> solids;
};

struct MixedRemeshResult : MixedMeshResult {
  // reused: copied plate interior nodes kept fixed, and the solids' reused
  // nodes; moved: copied ones the ODT sweeps or VTM moved; created: the
  // rest (every edge node, new interior nodes, the solids' new nodes). As
  // for solids, `unchanged` and `fromScratch` (RemeshStats).
  RemeshStats remesh;
};

// A mesh made from scratch as a remesh's result (a RemeshResult of a
// MeshResult, a MixedRemeshResult of a MixedMeshResult): every node new.
// With `why` it stands in for a remesh that did not copy
// (RemeshStats::fromScratch).
template <class Remeshed, class Meshed>
Remeshed fromScratch(Meshed meshed, std::string why = {}) {
  Remeshed result;
  static_cast<Meshed&>(result) = std::move(meshed);
  if (result.mesh) result.remesh.created = result.mesh->points.size();
  result.remesh.fromScratch = !why.empty();
  result.remesh.whyFromScratch = std::move(why);
  result.remesh.seconds = result.stats.seconds;
  return result;
}

}  // namespace featc::mesh
