// Adjacency of a tetrahedral mesh given as plain index quadruples.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "mesh/types.hpp"

namespace featc::mesh {

// The face of a positively oriented tet opposite its vertex k, as local
// indices ordered so that the face's counter-clockwise normal points out.
inline constexpr std::array<std::array<int, 3>, 4> kTetFaces{{{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}}};

inline Triangle tetFace(const Tet& t, int k) {
  return {t[kTetFaces[k][0]], t[kTetFaces[k][1]], t[kTetFaces[k][2]]};
}

inline constexpr std::int64_t kNoNeighbour = -1;

// neighbours[i][k]: the tet across the face of tets[i] opposite vertex k, or
// kNoNeighbour on the boundary.
using TetNeighbours = std::vector<std::array<std::int64_t, 4>>;

// The neighbours of `tets`. Tets with `alive[i] == false` are ignored
// (empty `alive`: all tets count).
TetNeighbours tetNeighbours(const std::vector<Tet>& tets, const std::vector<bool>& alive = {});

// The neighbours of the tets `kept` marks, in their order, from all the
// tets' `neighbours`: a face towards a tet that is not kept is on the
// boundary. (tetNeighbours of the kept tets, without pairing their faces.)
TetNeighbours keptNeighbours(const TetNeighbours& neighbours, const std::vector<bool>& kept);

// The tets around each node, as offsets into one array: the tets of node v
// are tets[start[v]] .. tets[start[v + 1] - 1].
struct NodeRings {
  std::vector<std::size_t> start;
  std::vector<std::uint32_t> tets;

  NodeRings(std::size_t nodes, const std::vector<Tet>& all);
  template <class Visit>
  void around(std::uint32_t v, Visit visit) const {
    for (std::size_t k = start[v]; k < start[v + 1]; ++k) visit(tets[k]);
  }
};

// The faces that belong to one tet only, oriented outward; `neighbours`:
// tetNeighbours(tets), when known.
std::vector<Triangle> boundaryFaces(const std::vector<Tet>& tets);
std::vector<Triangle> boundaryFaces(const std::vector<Tet>& tets, const TetNeighbours& neighbours);

}  // namespace featc::mesh
