// A remesh's boundary and node count: seeds for the boundary a change left
// bare, as a mesh from scratch seeds its boundary, and the node count matched
// to a mesh from scratch's (nodes dropped where the seeds crowd the fill,
// added in the gaps).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "mesh/detail/free_set.hpp"
#include "mesh/detail/node_grid.hpp"
#include "mesh/detail/vtm.hpp"
#include "mesh/domain.hpp"
#include "mesh/types.hpp"

namespace featc::mesh {

// Seeds for the boundary that a change left bare, as a mesh from scratch
// seeds its boundary (distributeNodes). A face that moved in by less than a
// spacing lost its copied boundary nodes, and pulling the interior layer
// onto it left its wall a layer short; a face (or curve) that moved out by
// less than a spacing left its boundary nodes just inside it, within
// `snap`. So first each bare curve sample not within `radius` of a seed
// takes the nearest copied boundary node within `snap` onto the curve, or
// else becomes a new free node (curves first, as distributeNodes seeds); then
// the copied boundary nodes off the boundary by at most `snap`, with a bare
// face sample within `radius`, go onto the boundary; then the bare face
// samples not within `radius` of any of these become new free nodes
// (greedy Poisson-disk seeds, in the samples' order). The nodes taken are
// freed and listed in `taken`; returns the new ones.
std::vector<Node> seedBareBoundary(const Domain& domain, const SeedRadius& radius, double snap, std::vector<Node>& nodes,
                                   std::size_t copied, const NodeGrid& grid, const BareSamples& bare,
                                   std::vector<std::uint32_t>& taken);

// Where the nodes after the copies begin: the fill of the newcells, then
// the seeds of the bare boundary.
struct NodeRanges {
  std::size_t firstFill = 0, firstSeed = 0;
};

// The seeds of a bare boundary give a face that moved in the boundary layer
// it lost, while its wall keeps the interior layers it had: too many nodes
// for the thinner wall. A face that moved out gets its old boundary layer
// back, but not the nodes of the volume it gained; nor does the layer of a
// newcell within kFillClearance of the copies. This drops crowdedNodes;
// then where the node count is below `target` (countTarget's), by
// more than kCountTolerance, it adds nodes half a spacing inside the copies
// the seeds took, then half a spacing from other free nodes (where no node
// lies within kAddClearance: the gaps), until it matches. Keeps `origin`
// (of the first nodes, the copies) in step; returns each node's index after
// (kDropped: dropped).
std::vector<std::uint32_t> matchNodeCount(const Domain& domain, double spacing, std::size_t target,
                                          std::vector<Node>& nodes, std::vector<std::size_t>& origin,
                                          const NodeRanges& ranges, double seedDepth,
                                          const std::vector<std::uint32_t>& taken, std::uint32_t seed);

// The volume and the boundary area of a tet mesh, model units.
double meshVolume(const TetMesh& mesh);
double boundaryArea(const TetMesh& mesh);

// The node count matchNodeCount aims at: a mesh from scratch's at the
// spacing, unless the previous mesh fell short of its own volume's by more
// than kCountTolerance. A mesh from scratch fills boards thinner than about
// a spacing with their boundary seeds and little else, so its count
// depends on the boards, and then the previous mesh's density is the
// target (thesis 6.5): aiming at the volume's count would squeeze nodes
// between the seeds of such boards (docs/decisions/0020). Otherwise the
// volume's count: each remesh's count may miss by kCountTolerance, and a
// chain of edits would add up the misses.
std::size_t countTarget(double volume, double previousVolume, std::size_t previousNodes, double spacing);

}  // namespace featc::mesh
