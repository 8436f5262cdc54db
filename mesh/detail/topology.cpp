#include "mesh/detail/topology.hpp"

#include <algorithm>

namespace featc::mesh {

// The tet across a face is found in the ring of one of the face's nodes,
// the one with the fewest tets: a hash table of faces cost three times as
// much (an allocation per face). A face already paired is skipped, so that
// equal faces pair off in tet order even where more than two tets share one.
TetNeighbours tetNeighbours(const std::vector<Tet>& tets, const std::vector<bool>& alive) {
  TetNeighbours neighbours(
      tets.size(), {kNoNeighbour, kNoNeighbour, kNoNeighbour, kNoNeighbour});
  auto counted = [&alive](std::size_t i) { return alive.empty() || alive[i]; };
  std::uint32_t nodes = 0;
  for (const Tet& t : tets)
    for (std::uint32_t v : t) nodes = std::max(nodes, v + 1);
  NodeRings rings(nodes, tets);
  auto ringSize = [&rings](std::uint32_t v) { return rings.start[v + 1] - rings.start[v]; };
  for (std::size_t i = 0; i < tets.size(); ++i) {
    if (!counted(i)) continue;
    for (int k = 0; k < 4; ++k) {
      if (neighbours[i][k] != kNoNeighbour) continue;
      Triangle f = tetFace(tets[i], k);
      std::rotate(f.begin(), std::min_element(f.begin(), f.end(), [&](std::uint32_t a, std::uint32_t b) {
                    return ringSize(a) < ringSize(b);
                  }), f.end());
      for (std::size_t q = rings.start[f[0]]; q < rings.start[f[0] + 1]; ++q) {
        std::uint32_t j = rings.tets[q];
        if (j == i || !counted(j)) continue;
        int opposite = -1, shared = 0;
        for (int r = 0; r < 4; ++r) {
          if (tets[j][r] == f[1] || tets[j][r] == f[2]) ++shared;
          else if (tets[j][r] != f[0]) opposite = r;
        }
        if (shared != 2 || neighbours[j][opposite] != kNoNeighbour) continue;
        neighbours[i][k] = j;
        neighbours[j][opposite] = static_cast<std::int64_t>(i);
        break;
      }
    }
  }
  return neighbours;
}

NodeRings::NodeRings(std::size_t nodes, const std::vector<Tet>& all) : start(nodes + 1, 0) {
  for (const Tet& t : all)
    for (std::uint32_t v : t) ++start[v + 1];
  for (std::size_t i = 0; i < nodes; ++i) start[i + 1] += start[i];
  tets.resize(start[nodes]);
  std::vector<std::size_t> fill(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < all.size(); ++i)
    for (std::uint32_t v : all[i]) tets[fill[v]++] = static_cast<std::uint32_t>(i);
}

std::vector<Triangle> boundaryFaces(const std::vector<Tet>& tets) { return boundaryFaces(tets, tetNeighbours(tets)); }

TetNeighbours keptNeighbours(const TetNeighbours& neighbours, const std::vector<bool>& kept) {
  std::vector<std::int64_t> index(neighbours.size(), kNoNeighbour);
  std::int64_t count = 0;
  for (std::size_t i = 0; i < neighbours.size(); ++i)
    if (kept[i]) index[i] = count++;
  TetNeighbours result;
  result.reserve(static_cast<std::size_t>(count));
  for (std::size_t i = 0; i < neighbours.size(); ++i) {
    if (!kept[i]) continue;
    std::array<std::int64_t, 4> across;
    for (int k = 0; k < 4; ++k)
      across[k] = neighbours[i][k] == kNoNeighbour ? kNoNeighbour : index[static_cast<std::size_t>(neighbours[i][k])];
    result.push_back(across);
  }
  return result;
}

std::vector<Triangle> boundaryFaces(const std::vector<Tet>& tets, const TetNeighbours& neighbours) {
  std::vector<Triangle> faces;
  for (std::size_t i = 0; i < tets.size(); ++i)
    for (int k = 0; k < 4; ++k)
      if (neighbours[i][k] == kNoNeighbour) faces.push_back(tetFace(tets[i], k));
  return faces;
}

}  // namespace featc::mesh
