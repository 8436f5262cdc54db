// Thesis 6.8: a remesh keeps the previous mesh's connectivity where its
// nodes were reused unmoved. The previous mesh was improved by flips and
// moves after extraction, so it is not the Delaunay triangulation of its
// nodes; triangulating the copied nodes again would bring its slivers back
// and make the whole mesh worth improving again. Here only the Delaunay
// tets near the new and moved nodes are built, and they replace previous
// tets just where the two connectivities differ and reach such a node, so
// that extraction, improvement and the boundary check stay local.
// Plain data in, plain data out, as extraction.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "mesh/detail/extract.hpp"
#include "mesh/types.hpp"

namespace featc::mesh {

inline constexpr std::uint32_t kNotReused = UINT32_MAX;

struct SpliceInput {
  const std::vector<Vec3>& points;
  const std::vector<bool>& boundaryNode;  // as for extractMesh
  // The previous mesh's tets, in its own node indices, and per tet the same
  // tet in indices of `points` when its four nodes were reused unmoved
  // through one feature map (the mappable ones), else kNotReused in [0].
  const std::vector<Tet>& previous;
  const std::vector<Tet>& mapped;
  std::size_t previousNodes = 0;
  // Per node of `points`: its previous node when it was reused unmoved, else kNotReused.
  const std::vector<std::uint32_t>& previousOf;
  // The previous mesh's boundary triangles (its own indices, outward).
  const std::vector<Triangle>& previousBoundary;
  // The nodes the Delaunay triangulation is built over, and the ones a new
  // tet may use (within `zone`, away from its edge, where the triangulation
  // of the zone is that of all nodes). New and moved nodes lie in `core`.
  // A new tet beyond the core is used when `delaunay` says it is a tet of
  // the triangulation of all nodes.
  const std::vector<bool>& zone;
  const std::vector<bool>& core;
  std::function<bool(const Vec3&)> inside;  // inside the control mesh
  std::function<bool(const Tet&)> delaunay;  // no node inside or on t's circumsphere
  ExtractionOptions extraction;
};

struct Splice {
  // The previous tets kept (in indices of `points`), then the new ones.
  std::vector<Tet> tets;
  std::size_t keptCount = 0;
  // The boundary of the mesh, outward; `zoneBoundary[i]`: triangle i is new
  // or lies in the zone (the rest are previous boundary triangles far from
  // any change, which need no check).
  std::vector<Triangle> boundary;
  std::vector<bool> zoneBoundary;
  std::size_t replaced = 0;  // previous mappable tets replaced by new ones
  ExtractionStats extraction;
};

// The spliced mesh, or empty when the new tets would reach the edge of the
// zone (a larger zone, or the whole mesh, is needed).
std::optional<Splice> spliceConnectivity(const SpliceInput& in);

}  // namespace featc::mesh
