#include "mesh/detail/free_set.hpp"

#include <algorithm>
#include <numeric>
#include <unordered_map>

#include "mesh/detail/remesh_tuning.hpp"

namespace featc::mesh {

namespace {

// Per node of `wanted` its neighbours along the tets' edges, sorted, in one
// array.
class EdgeNeighbours {
 public:
  EdgeNeighbours(const std::vector<bool>& wanted, const std::vector<Tet>& tets)
      : start_(wanted.size() + 1, 0), end_(wanted.size()) {
    for (const Tet& t : tets)
      for (std::uint32_t v : t)
        if (wanted[v]) start_[v + 1] += 3;
    std::partial_sum(start_.begin(), start_.end(), start_.begin());
    list_.resize(start_.back());
    std::vector<std::size_t> next(start_.begin(), start_.end() - 1);
    for (const Tet& t : tets)
      for (int a = 0; a < 4; ++a)
        if (wanted[t[a]])
          for (int b = 0; b < 4; ++b)
            if (a != b) list_[next[t[a]]++] = t[b];
    for (std::size_t v = 0; v < wanted.size(); ++v) {
      auto first = list_.begin() + static_cast<std::ptrdiff_t>(start_[v]);
      auto last = list_.begin() + static_cast<std::ptrdiff_t>(start_[v + 1]);
      std::sort(first, last);
      end_[v] = static_cast<std::size_t>(std::unique(first, last) - list_.begin());
    }
  }
  std::span<const std::uint32_t> of(std::uint32_t v) const {
    return {list_.data() + start_[v], end_[v] - start_[v]};
  }

 private:
  std::vector<std::size_t> start_, end_;
  std::vector<std::uint32_t> list_;
};

// Whether a step between two boundary nodes stays inside the model, as far
// as the thesis's rule tells: they have a common interior neighbour.
bool sharesInteriorNeighbour(const std::vector<Node>& nodes, const EdgeNeighbours& adjacent, std::uint32_t a,
                             std::uint32_t b) {
  auto la = adjacent.of(a), lb = adjacent.of(b);
  for (std::size_t i = 0, j = 0; i < la.size() && j < lb.size();) {
    if (la[i] < lb[j]) {
      ++i;
    } else if (lb[j] < la[i]) {
      ++j;
    } else {
      if (nodes[la[i]].kind == NodeKind::Interior) return true;
      ++i;
      ++j;
    }
  }
  return false;
}

// The copied nodes next to a copied node of another origin (a face between
// copies), when the step between them stays inside the model. The relation
// is symmetric, so only the nodes of the origins other than the most common
// one look around, and mark both ends.
std::vector<bool> besideOtherOrigin(const Domain& domain, double spacing, const std::vector<Node>& nodes,
                                    const std::vector<std::size_t>& origin, const NodeGrid& grid) {
  std::size_t copied = origin.size();
  std::vector<bool> beside(nodes.size(), false);
  std::unordered_map<std::size_t, std::size_t> count;
  for (std::size_t o : origin) ++count[o];
  if (count.size() < 2) return beside;
  std::size_t common = std::max_element(count.begin(), count.end(), [](const auto& a, const auto& b) {
                         return a.second < b.second;
                       })->first;
  for (std::uint32_t a = 0; a < copied; ++a) {
    if (origin[a] == common) continue;
    grid.within(nodes[a].p, kNeighbourhood * spacing, [&](std::uint32_t b) {
      if (b < copied && origin[a] != origin[b] && domain.inside(0.5 * (nodes[a].p + nodes[b].p)))
        beside[a] = beside[b] = true;
    });
  }
  return beside;
}

}  // namespace

void freeCopiedNodes(const Domain& domain, double spacing, std::vector<Node>& nodes,
                     const std::vector<std::size_t>& origin, const std::vector<BoundaryPoint>& closest,
                     std::size_t added, const NodeGrid& grid, const NearestNodes& nearest, BareSamples& bare) {
  std::size_t copied = origin.size();
  auto addedCorner = [&](std::uint32_t i) { return i >= copied && i < copied + added; };
  std::vector<bool> freed = besideOtherOrigin(domain, spacing, nodes, origin, grid);
  std::vector<bool> offBoundary(copied, false);
  for (std::uint32_t a = 0; a < copied; ++a) {
    Node& n = nodes[a];
    if (n.kind == NodeKind::Face || n.kind == NodeKind::Edge) {
      const BoundaryPoint& b = closest[a];
      offBoundary[a] = b.distance > kTolerance * spacing;
      if (offBoundary[a]) bare.offBoundary.push_back({a, b});
      n.entity = n.kind == NodeKind::Face ? b.face : UINT32_MAX;
    }
  }
  auto copiedNear = [&](const Vec3& p, auto&& accept) {
    return grid.any(p, kNeighbourhood * spacing,
                    [&](std::uint32_t b) { return b < copied && !offBoundary[b] && accept(nodes[b]); });
  };
  auto onCurve = [&](const Node& n, std::uint32_t curve) {
    return (n.kind == NodeKind::Edge || n.kind == NodeKind::Corner) &&
           distance(n.p, domain.closestOnCurve(curve, n.p)) <= kTolerance * spacing;
  };
  for (std::size_t k = 0; k < nearest.face.size(); ++k) {
    const Sample& s = domain.faceSamples()[k];
    std::uint32_t i = nearest.face[k];
    auto onFace = [&s](const Node& n) {
      return n.kind == NodeKind::Edge || n.kind == NodeKind::Corner || (n.kind == NodeKind::Face && n.entity == s.entity);
    };
    if (addedCorner(i) || (i < copied && !offBoundary[i] && onFace(nodes[i])) || copiedNear(s.p, onFace)) continue;
    bare.face.push_back(static_cast<std::uint32_t>(k));
    if (i < copied && !isBoundary(nodes[i].kind)) freed[i] = true;
  }
  for (std::size_t k = 0; k < nearest.edge.size(); ++k) {
    const Sample& s = domain.edgeSamples()[k];
    std::uint32_t i = nearest.edge[k];
    if (addedCorner(i) || nodes[i].kind == NodeKind::Corner) continue;
    if (i < copied && onCurve(nodes[i], s.entity)) {
      nodes[i].entity = s.entity;
    } else if (!copiedNear(s.p, [&](const Node& n) { return onCurve(n, s.entity); })) {
      if (i < copied) freed[i] = true;
      bare.edge.push_back(static_cast<std::uint32_t>(k));
    }
  }
  for (const auto& [a, b] : bare.offBoundary) freed[a] = true;
  for (std::uint32_t a = 0; a < copied; ++a)
    if (nodes[a].kind == NodeKind::Edge && nodes[a].entity == UINT32_MAX) freed[a] = true;
  for (std::size_t c = copied; c < copied + added; ++c)
    grid.within(nodes[c].p, spacing, [&](std::uint32_t a) {
      if (a < copied) freed[a] = true;
    });
  for (std::uint32_t a = 0; a < copied; ++a)
    if (freed[a] && nodes[a].kind != NodeKind::Corner) nodes[a].fixed = false;
}

std::vector<std::size_t> layersFrom(const std::vector<Node>& nodes, const std::vector<bool>& start,
                                    const NodeGrid& grid, double spacing, std::size_t layers) {
  std::vector<std::size_t> layer(nodes.size(), SIZE_MAX);
  std::vector<std::uint32_t> front;
  // Per grid cell, its nodes in no layer yet: a front node whose search
  // would visit no cell with any has nothing left to reach and is not
  // searched (most of a large start set lies inside it).
  std::vector<std::uint32_t> open(grid.cellCount(), 0);
  for (std::uint32_t i = 0; i < nodes.size(); ++i)
    if (start[i]) {
      layer[i] = 0;
      front.push_back(i);
    } else {
      ++open[grid.cellOf(i)];
    }
  double reach = kNeighbourhood * spacing;
  for (std::size_t l = 1; l <= layers && !front.empty(); ++l) {
    std::vector<std::uint32_t> next;
    for (std::uint32_t a : front) {
      if (!grid.anyCellAround(nodes[a].p, reach, [&open](std::size_t c) { return open[c] > 0; })) continue;
      grid.within(nodes[a].p, reach, [&](std::uint32_t b) {
        if (layer[b] != SIZE_MAX) return;
        layer[b] = l;
        --open[grid.cellOf(b)];
        next.push_back(b);
      });
    }
    front = std::move(next);
  }
  return layer;
}

std::vector<bool> pullingSamples(const std::vector<std::uint32_t>& nearest, const std::vector<std::size_t>& layer,
                                 RemeshStats& stats) {
  std::vector<bool> pulling;
  pulling.reserve(nearest.size());
  for (std::uint32_t i : nearest) {
    std::size_t l = layer[i];
    pulling.push_back(l <= kSampleLayers);
    if (l == 0) ++stats.activeSamples;
    else if (pulling.back()) ++stats.borderSamples;
  }
  return pulling;
}

std::size_t expandFreeSet(std::vector<Node>& nodes, const std::vector<Tet>& tets) {
  std::vector<bool> freed(nodes.size(), false), listed(nodes.size(), false);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> boundarySteps;
  for (const Tet& t : tets)
    for (std::uint32_t a : t) {
      if (!nodes[a].fixed || nodes[a].kind == NodeKind::Corner || freed[a]) continue;
      for (std::uint32_t b : t) {
        if (nodes[b].fixed) continue;
        if (!isBoundary(nodes[a].kind) || !isBoundary(nodes[b].kind)) {
          freed[a] = true;
          break;
        }
        boundarySteps.emplace_back(a, b);
        listed[a] = listed[b] = true;
      }
    }
  EdgeNeighbours adjacent(listed, tets);
  for (auto [a, b] : boundarySteps)
    if (!freed[a] && sharesInteriorNeighbour(nodes, adjacent, a, b)) freed[a] = true;
  std::size_t count = 0;
  for (std::size_t a = 0; a < nodes.size(); ++a)
    if (freed[a]) {
      nodes[a].fixed = false;
      ++count;
    }
  return count;
}

}  // namespace featc::mesh
