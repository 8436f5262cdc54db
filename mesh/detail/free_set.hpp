// The free set of a remesh's local optimisation (thesis 6.6): the nodes VTM
// moves, grown layer by layer along the mesh's edges.
#pragma once

#include <cstddef>
#include <vector>

#include "mesh/types.hpp"
#include "mesh/vtm.hpp"

namespace featc::mesh {

// Frees every fixed node that shares an edge of `tets` with a free node,
// except corners and except a step between two boundary nodes that have no
// interior node as a common neighbour (such an edge may cross the outside of
// a concave model). Returns the number of nodes freed.
std::size_t expandFreeSet(std::vector<Node>& nodes, const std::vector<Tet>& tets);

}  // namespace featc::mesh
