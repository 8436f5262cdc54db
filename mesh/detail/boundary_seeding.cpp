#include "mesh/detail/boundary_seeding.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "mesh/detail/remesh_tuning.hpp"
#include "mesh/detail/scramble.hpp"

namespace featc::mesh {

namespace {

// The nodes that matchNodeCount drops: the newcells' fill nodes within
// `seedDepth` of a new seed, as a mesh from scratch starts its interior
// nodes behind its boundary seeds (not of a node the seeds took: the thin
// newcell beside a face that moved out keeps its fill, which the count
// would otherwise replace at random; docs/decisions/0018); then,
// while the count is above `target` by more than kCountTolerance, the
// interior copies nearest the seeds (a wall that thinned keeps the
// interior layers it had beside its new boundary layer).
std::vector<bool> crowdedNodes(double spacing, std::size_t target, const std::vector<Node>& nodes,
                               std::size_t copied, const NodeRanges& ranges, double seedDepth) {
  std::vector<bool> drop(nodes.size(), false);
  NodeGrid grid(nodes, spacing);
  for (std::size_t k = ranges.firstSeed; k < nodes.size(); ++k)
    grid.within(nodes[k].p, seedDepth, [&](std::uint32_t j) {
      if (j >= ranges.firstFill && j < ranges.firstSeed) drop[j] = true;
    });
  double kept = static_cast<double>(nodes.size()) - static_cast<double>(std::count(drop.begin(), drop.end(), true));
  double excess = kept - static_cast<double>(target);
  if (excess <= kCountTolerance * static_cast<double>(target)) return drop;
  std::vector<std::pair<double, std::uint32_t>> beside;  // (distance to the nearest seed, copy)
  std::vector<double> closest(copied, std::numeric_limits<double>::infinity());
  for (std::size_t k = ranges.firstSeed; k < nodes.size(); ++k)
    grid.within(nodes[k].p, spacing, [&](std::uint32_t j) {
      if (j < copied && nodes[j].kind == NodeKind::Interior)
        closest[j] = std::min(closest[j], distance(nodes[j].p, nodes[k].p));
    });
  for (std::uint32_t j = 0; j < copied; ++j)
    if (std::isfinite(closest[j])) beside.push_back({closest[j], j});
  std::sort(beside.begin(), beside.end());
  beside.resize(std::min(beside.size(), static_cast<std::size_t>(excess)));
  for (auto [d, j] : beside) drop[j] = true;
  return drop;
}

}  // namespace

std::vector<Node> seedBareBoundary(const Domain& domain, const SeedRadius& radius, double snap, std::vector<Node>& nodes,
                                   std::size_t copied, const NodeGrid& grid, const BareSamples& bare,
                                   std::vector<std::uint32_t>& taken) {
  SparsePoints seeds(domain.box(), radius.largest), bareFace(domain.box(), radius.largest);
  auto take = [&](std::uint32_t j, const Vec3& at) {
    nodes[j].p = at;
    nodes[j].fixed = false;
    taken.push_back(j);
    seeds.add(at);
  };
  std::vector<bool> takenAlready(copied, false);
  std::vector<Node> fresh;
  for (std::uint32_t k : bare.edge) {
    const Sample& s = domain.edgeSamples()[k];
    if (seeds.anyCloser(s.p, radius.at(s.p))) continue;
    std::optional<std::uint32_t> nearest;
    double nearestDistance = snap;
    grid.within(s.p, snap, [&](std::uint32_t j) {
      if (j >= copied || takenAlready[j] || !isBoundary(nodes[j].kind) || nodes[j].kind == NodeKind::Corner) return;
      double d = distance(nodes[j].p, s.p);
      if (d > nearestDistance) return;
      nearest = j;
      nearestDistance = d;
    });
    if (nearest) {
      takenAlready[*nearest] = true;
      take(*nearest, domain.closestOnCurve(s.entity, nodes[*nearest].p));
    } else {
      fresh.push_back({s.p, NodeKind::Interior, false, UINT32_MAX});
      seeds.add(s.p);
    }
  }
  for (std::uint32_t k : bare.face) bareFace.add(domain.faceSamples()[k].p);
  for (const auto& [j, b] : bare.offBoundary) {
    double r = radius.at(b.point);
    if (takenAlready[j] || b.distance > snap || !bareFace.anyCloser(b.point, r) || seeds.anyCloser(b.point, 0.5 * r))
      continue;
    take(j, b.point);
  }
  for (std::uint32_t k : bare.face) {
    const Sample& s = domain.faceSamples()[k];
    if (seeds.anyCloser(s.p, radius.at(s.p))) continue;
    fresh.push_back({s.p, NodeKind::Interior, false, UINT32_MAX});
    seeds.add(s.p);
  }
  return fresh;
}

std::vector<std::uint32_t> matchNodeCount(const Domain& domain, double spacing, std::size_t target,
                                          std::vector<Node>& nodes, std::vector<std::size_t>& origin,
                                          const NodeRanges& ranges, double seedDepth,
                                          const std::vector<std::uint32_t>& taken, std::uint32_t seed) {
  std::size_t copied = origin.size();
  std::vector<bool> drop = crowdedNodes(spacing, target, nodes, copied, ranges, seedDepth);
  std::vector<std::uint32_t> newIndex(nodes.size());
  std::uint32_t kept = 0, keptCopies = 0;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (drop[i]) {
      newIndex[i] = kDropped;
      continue;
    }
    if (i < copied) origin[keptCopies++] = origin[i];
    newIndex[i] = kept;
    nodes[kept++] = nodes[i];
  }
  nodes.resize(kept);
  origin.resize(keptCopies);
  double miss = static_cast<double>(nodes.size()) - static_cast<double>(target);
  if (-miss <= kCountTolerance * static_cast<double>(target)) return newIndex;
  NodeGrid grid(nodes, spacing);
  auto inScrambledOrder = [seed](std::vector<std::uint32_t> v) {
    std::sort(v.begin(), v.end(), [seed](std::uint32_t a, std::uint32_t b) {
      return scrambled(a, seed) < scrambled(b, seed);
    });
    return v;
  };
  std::vector<std::uint32_t> takenNow;
  for (std::uint32_t j : taken) takenNow.push_back(newIndex[j]);
  std::vector<bool> isTaken(nodes.size(), false);
  for (std::uint32_t j : takenNow) isTaken[j] = true;
  std::vector<std::uint32_t> otherFree;
  for (std::uint32_t j = 0; j < nodes.size(); ++j)
    if (!nodes[j].fixed && !isTaken[j]) otherFree.push_back(j);
  double clearance = kAddClearance * spacing;
  SparsePoints added(domain.box(), spacing);
  std::vector<Node> fresh;
  auto tryAdd = [&](const Vec3& p) {
    if (static_cast<double>(fresh.size()) >= -miss || !domain.inside(p) ||
        grid.any(p, clearance, [](std::uint32_t) { return true; }) || added.anyCloser(p, clearance))
      return;
    added.add(p);
    fresh.push_back({p, NodeKind::Interior, false, UINT32_MAX});
  };
  for (std::uint32_t j : inScrambledOrder(takenNow))
    tryAdd(nodes[j].p - 0.5 * spacing * domain.closestBoundaryPoint(nodes[j].p).normal);
  for (std::uint32_t j : inScrambledOrder(otherFree)) tryAdd(nodes[j].p + 0.5 * spacing * randomDirection(j, seed));
  nodes.insert(nodes.end(), fresh.begin(), fresh.end());
  return newIndex;
}

double meshVolume(const TetMesh& mesh) {
  double v = 0;
  for (const Tet& t : mesh.tets) v += signedVolume(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]);
  return v;
}

double boundaryArea(const TetMesh& mesh) {
  double a = 0;
  for (const Triangle& t : mesh.boundaryTriangles) {
    const Vec3& p = mesh.points[t[0]];
    a += 0.5 * norm(cross(mesh.points[t[1]] - p, mesh.points[t[2]] - p));
  }
  return a;
}

std::size_t countTarget(double volume, double previousVolume, std::size_t previousNodes, double spacing) {
  std::size_t forVolume = nodesForSpacing(volume, spacing);
  double previousShare = static_cast<double>(previousNodes) / static_cast<double>(nodesForSpacing(previousVolume, spacing));
  if (previousShare >= 1 - kCountTolerance) return forVolume;
  return static_cast<std::size_t>(std::llround(previousShare * static_cast<double>(forVolume)));
}

}  // namespace featc::mesh
