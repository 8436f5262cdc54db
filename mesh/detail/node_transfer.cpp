#include "mesh/detail/node_transfer.hpp"

#include <algorithm>
#include <numeric>

#include "mesh/detail/remesh_tuning.hpp"
#include "mesh/detail/scramble.hpp"

namespace featc::mesh {

namespace {

// Copycell of a feature earlier in the copy order (rank below `rank`) at p:
// those are filled already. Leaves p's owners in the modified model in
// `owners`.
bool filledBefore(const Correspondence& c, const std::vector<FeatureMap>& maps, const std::vector<std::size_t>& rankOf,
                  std::size_t rank, const Vec3& p, std::vector<SubdomainId>& owners) {
  c.ownersAfter(p, owners);
  for (SubdomainId f : owners) {
    std::size_t r = rankOf[f.v];
    if (r < rank && c.persistentAt(maps[r], maps[r].backward(p), owners)) return true;
  }
  return false;
}


}  // namespace

std::vector<CopiedNode> copyNodes(const TetMesh& previous, const Domain& domain, double tolerance,
                                  const Correspondence& c, std::vector<FeatureMap>& maps, std::size_t afterFeatures) {
  // Per map, where each original node's copy is persistent-identical.
  std::vector<std::vector<bool>> persistent = c.persistentUnder(maps, previous.points);
  for (std::size_t k = 0; k < maps.size(); ++k)
    maps[k].volume = static_cast<std::size_t>(std::count(persistent[k].begin(), persistent[k].end(), true));
  std::vector<std::size_t> order(maps.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return maps[a].volume > maps[b].volume; });
  std::vector<FeatureMap> sorted;
  for (std::size_t k : order) sorted.push_back(maps[k]);
  maps = std::move(sorted);
  std::vector<std::size_t> rankOf(afterFeatures, SIZE_MAX);
  for (std::size_t r = 0; r < maps.size(); ++r) rankOf[maps[r].after.v] = r;
  std::vector<CopiedNode> copied;
  std::vector<SubdomainId> owners;
  for (std::size_t r = 0; r < maps.size(); ++r) {
    const FeatureMap& m = maps[r];
    if (m.volume == 0) continue;
    for (std::size_t i = 0; i < previous.points.size(); ++i) {
      if (!persistent[order[r]][i]) continue;
      Vec3 p = m.forward(previous.points[i]);
      if (filledBefore(c, maps, rankOf, r, p, owners)) continue;
      if (!c.additiveAmong(owners) && domain.closestBoundaryPoint(p).distance > tolerance) continue;
      copied.push_back({{p, previous.nodeKind[i], true, previous.nodeEntity[i]}, m.origin, static_cast<std::uint32_t>(i)});
    }
  }
  return copied;
}

std::vector<Vec3> fillCandidates(const Domain& domain, double volumePerNode, std::uint32_t seed) {
  Box3 box = domain.box();
  double cell = std::cbrt(volumePerNode);
  std::array<std::size_t, 3> n{};
  for (int j = 0; j < 3; ++j) n[j] = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(box.size()[j] / cell)));
  Vec3 size{box.size()[0] / n[0], box.size()[1] / n[1], box.size()[2] / n[2]};
  std::vector<Vec3> points;
  for (std::size_t z = 0; z < n[2]; ++z)
    for (std::size_t y = 0; y < n[1]; ++y)
      for (std::size_t x = 0; x < n[0]; ++x) {
        auto [u, v, w] = cellFractions((z * n[1] + y) * n[0] + x, seed);
        points.push_back({box.min[0] + (x + u) * size[0], box.min[1] + (y + v) * size[1], box.min[2] + (z + w) * size[2]});
      }
  return points;
}

std::vector<Vec3> fillCandidates(const GradedCells& cells, std::uint32_t seed) {
  std::vector<Vec3> points;
  double owed = 0;
  std::uint64_t drawn = 0;
  for (std::size_t k = 0; k < cells.corners.size(); ++k)
    for (owed += cells.nodes[k]; owed >= 1; owed -= 1) {
      auto [u, v, w] = cellFractions(drawn++, seed);
      const Vec3& c = cells.corners[k];
      points.push_back({c[0] + u * cells.sizes[3 * k], c[1] + v * cells.sizes[3 * k + 1], c[2] + w * cells.sizes[3 * k + 2]});
    }
  return points;
}

std::vector<Node> fillNewCells(const Domain& domain, const Correspondence& c, const std::vector<FeatureMap>& maps,
                               std::size_t afterFeatures, const std::vector<Vec3>& candidates,
                               const NodeGrid& copied, const std::function<double(const Vec3&)>& clearance,
                               const std::function<bool(const Vec3&)>& refill) {
  std::vector<std::size_t> rankOf(afterFeatures, SIZE_MAX);
  for (std::size_t r = 0; r < maps.size(); ++r) rankOf[maps[r].after.v] = r;
  std::vector<SubdomainId> owners;
  std::vector<Node> fresh;
  for (const Vec3& p : candidates) {
    // The point queries first: most points lie in copycells, and the
    // inside test costs more.
    bool again = refill && refill(p);
    if ((!again && filledBefore(c, maps, rankOf, maps.size(), p, owners)) || !domain.inside(p)) continue;
    if (copied.any(p, clearance(p), [](std::uint32_t) { return true; })) continue;
    fresh.push_back({p, NodeKind::Interior, false, UINT32_MAX});
  }
  return fresh;
}

std::vector<BoundaryPoint> snapCopiesOntoBoundary(const Domain& domain, double spacing, std::vector<Node>& copied) {
  double tolerance = kTolerance * spacing;
  std::vector<Node> edgeSamples;
  for (const Sample& s : domain.edgeSamples()) edgeSamples.push_back({s.p, NodeKind::Edge, false, s.entity});
  NodeGrid nearCurves(edgeSamples, spacing);
  BoundarySearch search(domain, spacing);  // consecutive copies mostly lie close
  std::vector<BoundaryPoint> closest(copied.size());
  for (std::size_t a = 0; a < copied.size(); ++a) {
    Node& n = copied[a];
    if (n.kind != NodeKind::Face && n.kind != NodeKind::Edge) continue;
    closest[a] = search.closest(n.p);
    if (closest[a].distance > tolerance) continue;
    if (n.kind == NodeKind::Face) {
      n.p = closest[a].point;
    } else if (!edgeSamples.empty()) {
      Vec3 onCurve = domain.closestOnCurve(edgeSamples[nearCurves.nearest(n.p)].entity, n.p);
      if (distance(onCurve, n.p) <= tolerance) n.p = onCurve;
    }
  }
  return closest;
}

void placeCorners(const Domain& domain, double spacing, std::vector<Node>& copied, std::vector<Node>& added) {
  std::vector<bool> supplied(domain.corners().size(), false);
  for (Node& n : copied) {
    if (n.kind != NodeKind::Corner) continue;
    std::size_t k = 0;
    for (; k < domain.corners().size(); ++k)
      if (distance(domain.corners()[k], n.p) < kSamePoint * spacing) break;
    if (k == domain.corners().size()) {
      n.kind = NodeKind::Interior;
      n.fixed = false;
    } else {
      n.p = domain.corners()[k];
      supplied[k] = true;
    }
  }
  for (std::size_t k = 0; k < supplied.size(); ++k)
    if (!supplied[k]) added.push_back({domain.corners()[k], NodeKind::Corner, true, UINT32_MAX});
}

}  // namespace featc::mesh
