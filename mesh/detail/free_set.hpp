// Thesis 6.5-6.6, the free set of a remesh's local optimisation: the copied
// nodes that need attention freed, the layers of neighbours around them,
// the boundary samples that pull, and the set grown along the mesh's edges
// between iterations.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "mesh/detail/node_grid.hpp"
#include "mesh/detail/remesh_tuning.hpp"
#include "mesh/detail/vtm.hpp"
#include "mesh/domain.hpp"
#include "mesh/stats.hpp"
#include "mesh/types.hpp"

namespace featc::mesh {

// Per face and edge sample its nearest node (the nodes do not move until
// the optimisation).
struct NearestNodes {
  std::vector<std::uint32_t> face, edge;
  NearestNodes(const Domain& domain, const NodeGrid& grid) {
    grid.forNearest(domain.faceSamples(), {}, [&](const Sample&, std::uint32_t i) { face.push_back(i); });
    grid.forNearest(domain.edgeSamples(), {}, [&](const Sample&, std::uint32_t i) { edge.push_back(i); });
  }

  // The same after the nodes changed (`grid` is over them): those from
  // `firstNew` on are new, the `taken` ones moved, and `newIndex` maps each
  // node before to its index now (kDropped: gone). A sample keeps its nearest
  // node unless that node moved or went, or a changed node lies as near:
  // the answers of a new search for every sample, at less cost.
  void follow(const Domain& domain, const NodeGrid& grid, const std::vector<Node>& nodes,
              const std::vector<std::uint32_t>& newIndex, std::size_t firstNew,
              const std::vector<std::uint32_t>& taken, double spacing) {
    std::vector<bool> changed(nodes.size(), false);
    for (std::uint32_t j : taken) changed[newIndex[j]] = true;
    for (std::size_t i = firstNew; i < nodes.size(); ++i) changed[i] = true;
    std::vector<Node> changedNodes;
    for (std::size_t i = 0; i < nodes.size(); ++i)
      if (changed[i]) changedNodes.push_back(nodes[i]);
    NodeGrid near(changedNodes, 2 * spacing, domain.box());  // a query within a spacing visits 8 cells
    auto update = [&](const std::vector<Sample>& samples, std::vector<std::uint32_t>& nearest) {
      for (std::size_t k = 0; k < samples.size(); ++k) {
        const Vec3& p = samples[k].p;
        std::uint32_t i = newIndex[nearest[k]];
        bool kept = i != kDropped && !changed[i] &&
                    !near.any(p, distance(nodes[i].p, p), [](std::uint32_t) { return true; });
        nearest[k] = kept ? i : i == kDropped ? grid.nearest(p) : grid.nearest(p, i);
      }
    };
    update(domain.faceSamples(), face);
    update(domain.edgeSamples(), edge);
  }
};

// The face and edge samples (indices into the domain's) where a change left
// the modified model's boundary without copied nodes of its own.
struct BareSamples {
  std::vector<std::uint32_t> edge, face;
  // The copied boundary nodes no longer on the boundary, with the boundary
  // point closest to each.
  std::vector<std::pair<std::uint32_t, BoundaryPoint>> offBoundary;
};

// Thesis 6.5: the copied nodes that need attention, freed.
//  - next to a copied node of another origin (a face between copies), when
//    the step between them stays inside the model;
//  - a boundary node that is no longer on the boundary, or a node on a
//    model edge that no edge sample finds (persistent-different faces and
//    edges, one way);
//  - the nearest node of a face sample that is not a boundary node, of an
//    edge sample that is not on that sample's model edge (persistent-
//    different, the other way), unless a copied node still on that face or
//    edge lies within a neighbour's step: then the boundary was there
//    before, and the previous mesh merely placed an interior node nearest;
//  - near a model corner no copy supplied (`added`, after the copies).
// Copied boundary nodes that stay fixed get the modified model's face or
// curve as their entity. The samples whose nearest node is a copy or a
// newcell's fill node (after the added corners), with no copy still on
// their face or curve within a neighbour's step, go into `bare`, and so do
// the copied boundary nodes no longer on the boundary: the newcells'
// boundary is seeded as a mesh from scratch's is (filled alone, a face or
// edge would take the fill nodes nearest it from both sides;
// docs/decisions/0018).
// `closest`: each boundary copy's closest boundary point, from
// snapCopiesOntoBoundary.
void freeCopiedNodes(const Domain& domain, double spacing, std::vector<Node>& nodes,
                     const std::vector<std::size_t>& origin, const std::vector<BoundaryPoint>& closest,
                     std::size_t added, const NodeGrid& grid, const NearestNodes& nearest, BareSamples& bare);

// Layer of each node counted from the `start` nodes in steps of neighbours
// (0: start), up to `layers`; SIZE_MAX beyond.
std::vector<std::size_t> layersFrom(const std::vector<Node>& nodes, const std::vector<bool>& start,
                                    const NodeGrid& grid, double spacing, std::size_t layers);

// Per sample (of `nearest`, its nearest node each) whether it pulls in the
// local optimisation: its nearest node lies within kSampleLayers layers of
// the free set. Counts the active (layer 0) and border samples in `stats`.
std::vector<bool> pullingSamples(const std::vector<std::uint32_t>& nearest, const std::vector<std::size_t>& layer,
                                 RemeshStats& stats);

// Frees every fixed node that shares an edge of `tets` with a free node,
// except corners and except a step between two boundary nodes that have no
// interior node as a common neighbour (such an edge may cross the outside of
// a concave model). Returns the number of nodes freed.
std::size_t expandFreeSet(std::vector<Node>& nodes, const std::vector<Tet>& tets);

}  // namespace featc::mesh
