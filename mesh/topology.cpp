#include "mesh/topology.hpp"

#include <algorithm>
#include <unordered_map>

namespace featc::mesh {

namespace {

struct FaceKeyHash {
  std::size_t operator()(const Triangle& f) const {
    std::uint64_t h = f[0];
    h = h * 0x9E3779B97F4A7C15ULL ^ f[1];
    h = h * 0x9E3779B97F4A7C15ULL ^ f[2];
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

Triangle sortedFace(Triangle f) {
  std::sort(f.begin(), f.end());
  return f;
}

}  // namespace

std::vector<std::array<std::int64_t, 4>> tetNeighbours(const std::vector<Tet>& tets,
                                                       const std::vector<bool>& alive) {
  std::vector<std::array<std::int64_t, 4>> neighbours(
      tets.size(), {kNoNeighbour, kNoNeighbour, kNoNeighbour, kNoNeighbour});
  std::unordered_map<Triangle, std::pair<std::int64_t, int>, FaceKeyHash> open;
  open.reserve(tets.size() * 2);
  for (std::size_t i = 0; i < tets.size(); ++i) {
    if (!alive.empty() && !alive[i]) continue;
    for (int k = 0; k < 4; ++k) {
      Triangle key = sortedFace(tetFace(tets[i], k));
      auto [it, inserted] = open.try_emplace(key, static_cast<std::int64_t>(i), k);
      if (inserted) continue;
      auto [other, otherK] = it->second;
      neighbours[i][k] = other;
      neighbours[other][otherK] = static_cast<std::int64_t>(i);
      open.erase(it);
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

std::vector<Triangle> boundaryFaces(const std::vector<Tet>& tets) {
  auto neighbours = tetNeighbours(tets);
  std::vector<Triangle> faces;
  for (std::size_t i = 0; i < tets.size(); ++i)
    for (int k = 0; k < 4; ++k)
      if (neighbours[i][k] == kNoNeighbour) faces.push_back(tetFace(tets[i], k));
  return faces;
}

}  // namespace featc::mesh
