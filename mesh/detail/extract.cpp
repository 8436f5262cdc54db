#include "mesh/detail/extract.hpp"

#include "mesh/quality.hpp"
#include "mesh/detail/topology.hpp"

namespace featc::mesh {

namespace {

bool allBoundary(const Tet& t, const std::vector<bool>& boundaryNode) {
  return boundaryNode[t[0]] && boundaryNode[t[1]] && boundaryNode[t[2]] && boundaryNode[t[3]];
}

Vec3 centroid(const std::vector<Vec3>& points, const Tet& t) {
  return 0.25 * (points[t[0]] + points[t[1]] + points[t[2]] + points[t[3]]);
}

int facesOnBoundary(std::size_t i, const std::vector<std::array<std::int64_t, 4>>& neighbours,
                    const std::vector<bool>& kept) {
  int count = 0;
  for (std::int64_t n : neighbours[i])
    if (n == kNoNeighbour || !kept[static_cast<std::size_t>(n)]) ++count;
  return count;
}

// Rule 5, until no candidate can go.
std::size_t peel(const std::vector<Vec3>& points, const std::vector<Tet>& tets,
                 const std::vector<std::array<std::int64_t, 4>>& neighbours, const std::vector<std::size_t>& candidates,
                 const ExtractionOptions& options, std::vector<bool>& kept) {
  std::size_t peeled = 0;
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i : candidates) {
      if (!kept[i]) continue;
      int onBoundary = facesOnBoundary(i, neighbours, kept);
      if (onBoundary == 0) continue;
      if (onBoundary >= 2 || tetQuality(points, tets[i]) < options.flatQuality) {
        kept[i] = false;
        ++peeled;
        changed = true;
      }
    }
  }
  return peeled;
}

}  // namespace

Extraction extractMesh(const std::vector<Vec3>& points, const std::vector<bool>& boundaryNode,
                       const std::vector<Tet>& tets, const std::vector<std::array<std::int64_t, 4>>& neighbours,
                       const std::function<bool(const Vec3&)>& inside,
                       const ExtractionOptions& options) {
  Extraction e;
  e.kept.assign(tets.size(), true);  // rule 1
  std::vector<std::size_t> candidates;
  for (std::size_t i = 0; i < tets.size(); ++i) {
    if (!allBoundary(tets[i], boundaryNode)) continue;  // rule 2
    ++e.stats.allBoundary;
    if (!inside(centroid(points, tets[i]))) {  // rule 3
      e.kept[i] = false;
      ++e.stats.centroidOutside;
    } else if (tetQuality(points, tets[i]) < options.cleanupQuality) {  // rule 4
      candidates.push_back(i);
    }
  }
  e.stats.candidates = candidates.size();
  e.stats.peeled = peel(points, tets, neighbours, candidates, options, e.kept);
  return e;
}

}  // namespace featc::mesh
