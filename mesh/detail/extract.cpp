#include "mesh/detail/extract.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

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

// Whether the tet's faces on the current boundary (two or more) all face
// within `angle` degrees of one another: the tet lies flat on the boundary.
bool facesAlike(const std::vector<Vec3>& points, const Tet& t, const std::array<std::int64_t, 4>& across,
                const std::vector<bool>& kept, double angle) {
  std::vector<Vec3> normals;
  for (int k = 0; k < 4; ++k) {
    if (across[k] != kNoNeighbour && kept[static_cast<std::size_t>(across[k])]) continue;
    Triangle f = tetFace(t, k);
    Vec3 n = cross(points[f[1]] - points[f[0]], points[f[2]] - points[f[0]]);
    if (!(norm(n) > 0)) return false;
    normals.push_back((1.0 / norm(n)) * n);
  }
  double minCos = std::cos(angle * std::numbers::pi / 180);
  for (std::size_t a = 0; a < normals.size(); ++a)
    for (std::size_t b = a + 1; b < normals.size(); ++b)
      if (dot(normals[a], normals[b]) < minCos) return false;
  return normals.size() >= 2;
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

double volumeOf(const std::vector<Vec3>& points, const Tet& t) {
  return std::abs(signedVolume(points[t[0]], points[t[1]], points[t[2]], points[t[3]]));
}

// Rule 6: the slabs, worst first, each while it lies flat on the boundary
// and the slabs peeled stay within slabVolume of the mesh's volume (a slab
// on a rod takes material the rod's chords already lack).
std::size_t peelSlabs(const std::vector<Vec3>& points, const std::vector<Tet>& tets,
                      const std::vector<std::array<std::int64_t, 4>>& neighbours, std::vector<std::size_t> slabs,
                      const ExtractionOptions& options, std::vector<bool>& kept) {
  double budget = 0;
  for (std::size_t i = 0; i < tets.size(); ++i)
    if (kept[i]) budget += volumeOf(points, tets[i]);
  budget *= options.slabVolume;
  std::sort(slabs.begin(), slabs.end(), [&](std::size_t a, std::size_t b) {
    double qa = tetQuality(points, tets[a]), qb = tetQuality(points, tets[b]);
    return qa != qb ? qa < qb : a < b;
  });
  std::size_t peeled = 0;
  for (std::size_t i : slabs) {
    double volume = volumeOf(points, tets[i]);
    if (!kept[i] || volume > budget || facesOnBoundary(i, neighbours, kept) < 2 ||
        !facesAlike(points, tets[i], neighbours[i], kept, options.slabAngle))
      continue;
    kept[i] = false;
    budget -= volume;
    ++peeled;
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
  std::vector<std::size_t> candidates, slabs;
  for (std::size_t i = 0; i < tets.size(); ++i) {
    if (!allBoundary(tets[i], boundaryNode)) continue;  // rule 2
    ++e.stats.allBoundary;
    if (!inside(centroid(points, tets[i]))) {  // rule 3
      e.kept[i] = false;
      ++e.stats.centroidOutside;
    } else if (double q = tetQuality(points, tets[i]); q < options.cleanupQuality) {  // rule 4
      candidates.push_back(i);
    } else if (q < options.slabQuality) {
      slabs.push_back(i);
    }
  }
  e.stats.candidates = candidates.size();
  e.stats.peeled = peel(points, tets, neighbours, candidates, options, e.kept);
  e.stats.peeled += peelSlabs(points, tets, neighbours, std::move(slabs), options, e.kept);
  return e;
}

}  // namespace featc::mesh
