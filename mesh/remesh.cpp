// Remeshing after an edit (thesis 6.3-6.6). The cells of the combined
// modified model are decided pointwise with the exact point query of both
// models: a point p of the modified model lies in a copycell of feature f
// when f covers p in the modified model and the point M_f⁻¹(p) in the
// original (M_f: f's old inverse and new transformation), and the nature
// there is the same in both, i.e. f's difference is persistent-identical at
// p. That is the same partition as the combined model's cells, without
// building it, and the original's nodes are tested once each.
#include "mesh/remesh.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>
#include <numeric>
#include <optional>
#include <span>
#include <unordered_map>

#include "base/number.hpp"
#include "mesh/detail/subdomain_query.hpp"
#include "mesh/detail/free_set.hpp"
#include "mesh/feature_map.hpp"
#include "mesh/node_grid.hpp"
#include "mesh/splice.hpp"
#include "mesh/stages.hpp"

namespace featc::mesh {

namespace {

// Of the spacing h: a node this close to a feature's extent lies in it, a
// boundary node this close to the boundary lies on it (the boundary
// triangulations of both models deviate from the geometry by up to 0.02h).
constexpr double kTolerance = 0.05;
// A copied node this close (of h) to a model corner is that corner.
constexpr double kSamePoint = 1e-3;
// The free set grows by one layer after these iterations (thesis 6.6).
constexpr std::array<int, 2> kExpansions{1, 4};
// Nodes closer than this (of h) are neighbours when the free set is marked
// and its surroundings are layered: about a Delaunay edge, without building
// the Delaunay triangulation of every node.
constexpr double kNeighbourhood = 1.25;
// Samples whose nearest node lies within kSampleLayers layers of the free
// set pull (active: layer 0; border-active: the rest, which covers the two
// expansions). The local optimisation holds the fixed nodes within
// kHaloLayers more layers than the free set has, so that the free nodes'
// one-rings and their samples' nearest nodes are those of the whole mesh.
constexpr std::size_t kSampleLayers = 3;
constexpr std::size_t kHaloLayers = 1;
// A new node this close (of h) to a copied one would crowd it: the copies
// hold that layer already. Where a face moved outward by less than a
// spacing, its copied boundary nodes lie just inside the new face, and the
// thin newcell beside them, filled as well, gave the new face half as many
// nodes again (docs/mesh.md, *New nodes beside copied ones*).
constexpr double kFillClearance = 0.6;
// A seed on a bare face takes a copy off the boundary this close (of h):
// the boundary node of a face that moved out by less than that.
constexpr double kSnap = 0.6;
// How far (of the count) a remesh's nodes may miss a mesh from scratch's
// count before matchNodeCount corrects them.
constexpr double kCountTolerance = 0.01;
// When fewer than this share of the nodes lie beyond the free set's
// expansions (in neighbour steps), the local optimisation is a whole one
// from a worse start: the bed's boards 20 -> 18, 22 or 25 thick (0.1 %,
// 5 % and 2 % beyond) remeshed 0.011, 0.001 and 0.038 below the full mesh's
// q mean, in about 1.1 times its time. The table's top 3 -> 2.7 (18 %
// beyond) remeshes in 0.8 times it.
constexpr double kLeastBeyond = 0.1;
// A remesh whose worst element has a lower volume-length ratio than this is
// meshed from scratch instead (issue 6 asks a remesh for its full mesh's
// worst element or above 0.1; full meshes of our models stay above 0.1).
constexpr double kLeastWorstQuality = 0.1;
// A node matchNodeCount adds lies half a spacing from a free node (inside,
// from a boundary node the seeds took), and no nearer than this (of h) to
// any other.
constexpr double kAddClearance = 0.4;
// The index of a node matchNodeCount dropped.
constexpr std::uint32_t kDropped = UINT32_MAX;

// Both models' point queries: where a feature's difference is
// persistent-identical.
class Correspondence {
 public:
  Correspondence(SubdomainQuery before, SubdomainQuery after)
      : before_(std::move(before)), after_(std::move(after)) {}

  // For p = m.forward(q), where feature m covers p in the modified model
  // (among `ownersOfP`, ownersAfter(p)): m covers q in the original too,
  // with the same nature at both, so p lies in one of its copycells. The
  // natures come from the owners found: each search of a point's owners
  // costs as much as the rest.
  bool persistentAt(const FeatureMap& m, const Vec3& q, const std::vector<SubdomainId>& ownersOfP) const {
    return covers(before_, m.before, q) && before_.natureOf(scratch_) == after_.natureOf(ownersOfP);
  }
  // Per map, whether it makes each of the original's `points` persistent:
  // the features covering a point are found once for all maps.
  std::vector<std::vector<bool>> persistentUnder(const std::vector<FeatureMap>& maps,
                                                 const std::vector<Vec3>& points) const {
    std::vector<std::vector<bool>> persistent(maps.size(), std::vector<bool>(points.size(), false));
    std::vector<std::size_t> mapOf;  // per original feature
    for (std::size_t k = 0; k < maps.size(); ++k) {
      if (maps[k].before.v >= mapOf.size()) mapOf.resize(maps[k].before.v + 1, SIZE_MAX);
      mapOf[maps[k].before.v] = k;
    }
    std::vector<SubdomainId> owners;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Vec3& q = points[i];
      before_.owners(q, owners);
      std::optional<std::optional<Nature>> nature;  // at q, once asked
      for (SubdomainId f : owners) {
        std::size_t k = f.v < mapOf.size() ? mapOf[f.v] : SIZE_MAX;
        if (k == SIZE_MAX) continue;
        Vec3 p = maps[k].forward(q);
        if (!covers(after_, maps[k].after, p)) continue;
        if (!nature) nature = before_.natureOf(owners);
        persistent[k][i] = *nature == after_.natureOf(scratch_);
      }
    }
    return persistent;
  }
  void ownersAfter(const Vec3& p, std::vector<SubdomainId>& out) const { after_.owners(p, out); }
  // Whether the modified model is additive at a point of these owners.
  bool additiveAmong(const std::vector<SubdomainId>& ownersOfP) const {
    return after_.natureOf(ownersOfP) == Nature::Additive;
  }

 private:
  // Whether f is among p's owners, which it leaves in scratch_.
  bool covers(const SubdomainQuery& query, SubdomainId f, const Vec3& p) const {
    query.owners(p, scratch_);
    return std::find(scratch_.begin(), scratch_.end(), f) != scratch_.end();
  }
  SubdomainQuery before_, after_;
  mutable std::vector<SubdomainId> scratch_;
};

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

struct CopiedNode {
  Node node;
  std::size_t origin = 0;
  std::uint32_t source = 0;  // the previous node copied
};

// Thesis 6.4: the original nodes of each feature, largest persistent-
// identical volume first, mapped into its copycells not filled before.
// Near a hole (the nature there is subtractive within the tolerance) a copy
// must also lie on the modified model's boundary: a node beside a hole that
// moved could otherwise land inside the hole's new place. Sorts `maps` into
// the copy order.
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

// Splitmix64 of i and the seed: random bits that need no generator's state.
std::uint64_t scrambled(std::uint64_t i, std::uint32_t seed) {
  std::uint64_t z = i + (static_cast<std::uint64_t>(seed) + 1) * 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Three numbers in [0, 1) for grid cell `cell`, scrambled from the cell and
// the seed. Every cell of the box draws its point before the queries tell
// whether it lies in a newcell; a generator's draws cost as much as them.
std::array<double, 3> cellFractions(std::uint64_t cell, std::uint32_t seed) {
  std::uint64_t z = scrambled(cell, seed);
  constexpr std::uint64_t kBits = (1ULL << 21) - 1;
  constexpr double kScale = 1.0 / (1ULL << 21);
  return {static_cast<double>(z >> 43) * kScale, static_cast<double>((z >> 22) & kBits) * kScale,
          static_cast<double>((z >> 1) & kBits) * kScale};
}

// A unit vector drawn from a hash of i and `seed`: of `scrambled(i, seed)`
// hashed again, as that orders the nodes it is drawn for.
Vec3 randomDirection(std::uint64_t i, std::uint32_t seed) {
  std::array<double, 3> f = cellFractions(scrambled(i, seed), seed);
  double z = 2 * f[0] - 1, angle = 2 * std::numbers::pi * f[1];
  double r = std::sqrt(1 - z * z);
  return {r * std::cos(angle), r * std::sin(angle), z};
}

// Thesis 6.5: the newcells (material in no feature's copycells) filled at
// the previous density: one random point per grid cell of that volume, kept
// when it lies in a newcell (so that a newcell thinner than a cell gets its
// share of nodes) and no node of `copied` lies within `clearance` of it.
std::vector<Node> fillNewCells(const Domain& domain, const Correspondence& c, const std::vector<FeatureMap>& maps,
                               std::size_t afterFeatures, double volumePerNode, const NodeGrid& copied,
                               double clearance, std::uint32_t seed) {
  std::vector<std::size_t> rankOf(afterFeatures, SIZE_MAX);
  for (std::size_t r = 0; r < maps.size(); ++r) rankOf[maps[r].after.v] = r;
  Box3 box = domain.box();
  double cell = std::cbrt(volumePerNode);
  std::array<std::size_t, 3> n{};
  for (int j = 0; j < 3; ++j) n[j] = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(box.size()[j] / cell)));
  Vec3 size{box.size()[0] / n[0], box.size()[1] / n[1], box.size()[2] / n[2]};
  std::vector<SubdomainId> owners;
  std::vector<Node> fresh;
  for (std::size_t z = 0; z < n[2]; ++z)
    for (std::size_t y = 0; y < n[1]; ++y)
      for (std::size_t x = 0; x < n[0]; ++x) {
        auto [u, v, w] = cellFractions((z * n[1] + y) * n[0] + x, seed);
        Vec3 p{box.min[0] + (x + u) * size[0], box.min[1] + (y + v) * size[1], box.min[2] + (z + w) * size[2]};
        // The point queries first: most points lie in copycells, and the
        // inside test costs more.
        if (filledBefore(c, maps, rankOf, maps.size(), p, owners) || !domain.inside(p)) continue;
        if (copied.any(p, clearance, [](std::uint32_t) { return true; })) continue;
        fresh.push_back({p, NodeKind::Interior, false, UINT32_MAX});
      }
  return fresh;
}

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

// Per face and edge sample its nearest node (the nodes do not move until
// the optimisation).
struct NearestNodes {
  std::vector<std::uint32_t> face, edge;
  NearestNodes(const Domain& domain, const NodeGrid& grid) {
    grid.forNearest(domain.faceSamples(), {}, [&](const Sample&, std::uint32_t i) { face.push_back(i); });
    grid.forNearest(domain.edgeSamples(), {}, [&](const Sample&, std::uint32_t i) { edge.push_back(i); });
  }

  // The same after the nodes changed (`grid` is over them): those from
  // `firstNew` on are new, the `taken` ones moved, and `newIndex` maps each
  // node before to its index now (kDropped: gone). A sample keeps its nearest
  // node unless that node moved or went, or a changed node lies as near:
  // the answers of a new search for every sample, which cost 0.012 s more
  // in simple's free stage at 100,000 nodes (0.059 s against 0.047 s).
  void follow(const Domain& domain, const NodeGrid& grid, const std::vector<Node>& nodes,
              const std::vector<std::uint32_t>& newIndex, std::size_t firstNew,
              const std::vector<std::uint32_t>& taken, double spacing) {
    std::vector<bool> changed(nodes.size(), false);
    for (std::uint32_t j : taken) changed[newIndex[j]] = true;
    for (std::size_t i = firstNew; i < nodes.size(); ++i) changed[i] = true;
    std::vector<Node> changedNodes;
    for (std::size_t i = 0; i < nodes.size(); ++i)
      if (changed[i]) changedNodes.push_back(nodes[i]);
    NodeGrid near(changedNodes, 2 * spacing, domain.box());  // a query within a spacing visits 8 cells
    auto update = [&](const std::vector<Sample>& samples, std::vector<std::uint32_t>& nearest) {
      for (std::size_t k = 0; k < samples.size(); ++k) {
        const Vec3& p = samples[k].p;
        std::uint32_t i = newIndex[nearest[k]];
        bool kept = i != kDropped && !changed[i] &&
                    !near.any(p, distance(nodes[i].p, p), [](std::uint32_t) { return true; });
        nearest[k] = kept ? i : i == kDropped ? grid.nearest(p) : grid.nearest(p, i);
      }
    };
    update(domain.faceSamples(), face);
    update(domain.edgeSamples(), edge);
  }
};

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

// The face and edge samples (indices into the domain's) where a change left
// the modified model's boundary without copied nodes of its own.
struct BareSamples {
  std::vector<std::uint32_t> edge, face;
  // The copied boundary nodes no longer on the boundary, with the boundary
  // point closest to each.
  std::vector<std::pair<std::uint32_t, BoundaryPoint>> offBoundary;
};

// Thesis 6.5: the copied nodes that need attention, freed.
//  - next to a copied node of another origin (a face between copies), when
//    the step between them stays inside the model;
//  - a boundary node that is no longer on the boundary, or a node on a
//    model edge that no edge sample finds (persistent-different faces and
//    edges, one way);
//  - the nearest node of a face sample that is not a boundary node, of an
//    edge sample that is not on that sample's model edge (persistent-
//    different, the other way), unless a copied node still on that face or
//    edge lies within a neighbour's step: then the boundary was there
//    before, and the previous mesh merely placed an interior node nearest;
//  - near a model corner no copy supplied (`added`, after the copies).
// Copied boundary nodes that stay fixed get the modified model's face or
// curve as their entity. The samples whose nearest node is a copy or a
// newcell's fill node (after the added corners), with no copy still on
// their face or curve within a neighbour's step, go into `bare`, and so do
// the copied boundary nodes no longer on the boundary: the newcells'
// boundary is seeded as a mesh from scratch's is (filled alone, a face or
// edge took the fill nodes nearest it from both sides: the rib's junction
// 33 % denser than a full mesh's after its body grew by 3 spacings).
// `closest`: each boundary copy's closest boundary point, from
// snapCopiesOntoBoundary.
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
std::vector<Node> seedBareBoundary(const Domain& domain, double radius, double snap, std::vector<Node>& nodes,
                                   std::size_t copied, const NodeGrid& grid, const BareSamples& bare,
                                   std::vector<std::uint32_t>& taken) {
  SparsePoints seeds(domain.box(), radius), bareFace(domain.box(), radius);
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
    if (seeds.anyCloser(s.p, radius)) continue;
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
    if (takenAlready[j] || b.distance > snap || !bareFace.anyCloser(b.point, radius) ||
        seeds.anyCloser(b.point, 0.5 * radius))
      continue;
    take(j, b.point);
  }
  for (std::uint32_t k : bare.face) {
    const Sample& s = domain.faceSamples()[k];
    if (seeds.anyCloser(s.p, radius)) continue;
    fresh.push_back({s.p, NodeKind::Interior, false, UINT32_MAX});
    seeds.add(s.p);
  }
  return fresh;
}

// Where the nodes after the copies begin: the fill of the newcells, then
// the seeds of the bare boundary.
struct NodeRanges {
  std::size_t firstFill = 0, firstSeed = 0;
};

// The nodes that matchNodeCount drops: the newcells' fill nodes within
// `seedDepth` of a new seed, as a mesh from scratch starts its interior
// nodes behind its boundary seeds (not of a node the seeds took: the thin
// newcell beside a face that moved out keeps its fill, which the count
// would otherwise replace at random; the table's legs 2 -> 2.5 in radius
// then remeshed with q min 0.139 against the full mesh's 0.200); then,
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

// A copied boundary node within kTolerance of the modified model's boundary
// goes onto it, as a mesh from scratch projects its boundary nodes: a face
// node to its closest boundary point, an edge node to the closest point of
// the model edge whose sample lies nearest. Left where they were, the copies
// of a face that moved by less than kTolerance lay that far inside it, beside
// the seeds and free nodes projected onto it: the bed's boards 20 -> 21 thick
// at 12,000 nodes remeshed with 2,671 tets below q 0.1. Returns each boundary
// copy's closest boundary point from where it was (for freeCopiedNodes).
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

// The corners of the modified model: a copied corner at one stays (fixed);
// copied corners that are none any more are freed; the corners no copy
// supplies are added (fixed) after the copies.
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

// Layer of each node counted from the `start` nodes in steps of neighbours
// (0: start), up to `layers`; SIZE_MAX beyond.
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

// The fixed nodes by their exact position, in an open-addressing table: a
// node-based hash map spent most of the reuse stage allocating its entries.
// Of fixed nodes at one place it finds the first.
class FixedNodes {
 public:
  explicit FixedNodes(const std::vector<Node>& nodes)
      : nodes_(nodes), slots_(std::bit_ceil(2 * nodes.size() + 1), kNotReused), mask_(slots_.size() - 1) {
    for (std::uint32_t i = 0; i < nodes.size(); ++i) {
      if (!nodes[i].fixed) continue;
      std::size_t s = slotOf(nodes[i].p);
      while (slots_[s] != kNotReused) s = (s + 1) & mask_;
      slots_[s] = i;
    }
  }
  std::uint32_t at(const Vec3& p) const {
    for (std::size_t s = slotOf(p); slots_[s] != kNotReused; s = (s + 1) & mask_)
      if (nodes_[slots_[s]].p == p) return slots_[s];
    return kNotReused;
  }

 private:
  std::size_t slotOf(const Vec3& p) const {
    std::uint64_t h = 0;
    for (double x : p) h = (h ^ std::bit_cast<std::uint64_t>(x + 0.0)) * 0x9E3779B97F4A7C15ULL;  // + 0.0: -0 is 0
    return static_cast<std::size_t>(h ^ (h >> 29)) & mask_;
  }
  const std::vector<Node>& nodes_;
  std::vector<std::uint32_t> slots_;
  std::size_t mask_;
};

// Thesis 6.8: the optimised nodes that are copies never moved, and the
// previous tets whose four nodes are such copies through one feature map,
// in the optimised nodes' indices; the layers around where they changed.
ReusedConnectivity reusedConnectivity(const TetMesh& previous, const std::vector<CopiedNode>& copies,
                                      const std::vector<Node>& nodes, double spacing) {
  ReusedConnectivity r{previous, {}, std::vector<std::uint32_t>(nodes.size(), kNotReused), {}};
  FixedNodes fixedAt(nodes);
  std::vector<std::uint32_t> copyAt(copies.size(), kNotReused);  // per copy its node, if unmoved
  std::vector<std::size_t> start(previous.points.size() + 1, 0);
  for (std::size_t k = 0; k < copies.size(); ++k) {
    std::uint32_t found = fixedAt.at(copies[k].node.p);
    if (found == kNotReused || r.previousOf[found] != kNotReused) continue;
    r.previousOf[found] = copies[k].source;
    copyAt[k] = found;
    ++start[copies[k].source + 1];
  }
  // Per previous node v its unmoved copies, (origin, node), in
  // unmoved[start[v] .. start[v + 1]).
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<std::pair<std::size_t, std::uint32_t>> unmoved(start.back());
  std::vector<std::size_t> next(start.begin(), start.end() - 1);
  for (std::size_t k = 0; k < copies.size(); ++k)
    if (copyAt[k] != kNotReused) unmoved[next[copies[k].source]++] = {copies[k].origin, copyAt[k]};
  auto copiesOf = [&](std::uint32_t v) {
    return std::span<const std::pair<std::size_t, std::uint32_t>>(unmoved.data() + start[v],
                                                                   unmoved.data() + start[v + 1]);
  };
  r.mapped.assign(previous.tets.size(), Tet{kNotReused, kNotReused, kNotReused, kNotReused});
  for (std::size_t o = 0; o < previous.tets.size(); ++o) {
    const Tet& t = previous.tets[o];
    for (auto [origin, first] : copiesOf(t[0])) {
      Tet m{first, kNotReused, kNotReused, kNotReused};
      for (int j = 1; j < 4; ++j)
        for (auto [o2, node] : copiesOf(t[j]))
          if (o2 == origin) m[j] = node;
      if (m[1] != kNotReused && m[2] != kNotReused && m[3] != kNotReused) {
        r.mapped[o] = m;
        break;
      }
    }
  }
  // Changed: the nodes not reused, and the copies of the nodes of previous
  // tets that cannot be kept (a node of theirs moved, went, or was copied
  // through another map): the connectivity changes around both.
  std::vector<bool> changed;
  for (std::uint32_t v : r.previousOf) changed.push_back(v == kNotReused);
  for (std::size_t o = 0; o < previous.tets.size(); ++o)
    if (r.mapped[o][0] == kNotReused)
      for (std::uint32_t v : previous.tets[o])
        for (auto [origin, node] : copiesOf(v)) changed[node] = true;
  r.layers = [&nodes, changed = std::move(changed), spacing](std::size_t layers) {
    return layersFrom(nodes, changed, NodeGrid(nodes, kNeighbourhood * spacing), spacing, layers);
  };
  return r;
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

// The node count matchNodeCount aims at: a mesh from scratch's at the
// spacing, unless the previous mesh fell short of its own volume's by more
// than kCountTolerance. A mesh from scratch fills boards thinner than about
// a spacing with their boundary seeds and little else, so its count
// depends on the boards, and then the previous mesh's density is the
// target (thesis 6.5): aiming at the volume's count added nodes squeezed
// between the seeds of the bed's boards 0.98 spacings thick (docs/mesh.md,
// *Copies on a face that moved, and thin boards' count*). Otherwise the
// volume's count: each remesh's count may miss by kCountTolerance, and a
// chain of edits would add up the misses.
std::size_t countTarget(double volume, double previousVolume, std::size_t previousNodes, double spacing) {
  std::size_t forVolume = nodesForSpacing(volume, spacing);
  double previousShare = static_cast<double>(previousNodes) / static_cast<double>(nodesForSpacing(previousVolume, spacing));
  if (previousShare >= 1 - kCountTolerance) return forVolume;
  return static_cast<std::size_t>(std::llround(previousShare * static_cast<double>(forVolume)));
}

}  // namespace

// A step to a free node frees a fixed one at once unless both are boundary
// nodes; only those steps need the nodes' neighbours
// (sharesInteriorNeighbour), and only theirs are listed: listing every
// node's took most of an expansion (tool3's two at 100,000 nodes,
// 0.12-0.14 s).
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

namespace {

}  // namespace

RemeshResult remeshSolid(const TetMesh& previous, const DomainSource& solid, const DomainChange& change,
                         const MeshOptions& options, const ProgressFn& progress) {
  RemeshResult result;
  MeshStats& stats = result.stats;
  StageTimer timer(stats);
  auto fail = [&result](MeshError code, std::string message) {
    result.failure = MeshFailure{.code = code, .message = std::move(message)};
    return std::move(result);
  };
  if (solid.empty()) return fail(MeshError::NoMaterial, "the design has no material to mesh");
  if (previous.tets.empty()) return fail(MeshError::PreviousMeshEmpty, "the previous mesh has no elements");
  if (!(previous.spacing > 0)) return fail(MeshError::PreviousMeshNoSpacing, "the previous mesh has no node spacing");
  stats.modelVolume = solid.volume();
  auto target = nodeTarget(options, result);
  if (!target) return result;
  double previousVolume = meshVolume(previous);
  // The spacing the previous mesh was made at, not the one its node count
  // gives: each remesh's count may miss by kCountTolerance, and a chain of
  // edits would add up the misses.
  double previousSpacing = previous.spacing;
  double asked = options.size ? *options.size : nodeSpacing(stats.modelVolume, *target);
  // Its time includes what the remesh spent before it gave up.
  auto meshFromScratch = [&](std::string why) {
    double spent = timer.total();
    auto full = fromScratch<RemeshResult>(meshSolid(solid, options, progress), std::move(why));
    full.remesh.seconds += spent;
    return full;
  };
  // Another density (or graded sizing, which copying does not follow):
  // every node changes, so this is a mesh from scratch.
  if (options.vtm.graded) return meshFromScratch("graded sizing was asked for");
  if (std::abs(asked / previousSpacing - 1) > kDensityTolerance) return meshFromScratch("the node density changed");
  if (change.unchanged) {
    result.mesh = previous;
    result.quality = qualityOf(previous.points, previous.tets);
    result.remesh.unchanged = true;
    result.remesh.reused = previous.points.size();
    stats.spacing = previousSpacing;
    timer.done(Stage::Unchanged, previous.points.size(), "nodes reused");
    result.remesh.seconds = stats.seconds = timer.total();
    return result;
  }
  stats.spacing = previousSpacing;
  std::size_t nodes = nodesForSpacing(stats.modelVolume, previousSpacing);
  auto domain = domainStage(solid, nodes, options, result, timer);
  if (!domain) return result;
  // From here a mesh from scratch at the spacing the domain was built at (a
  // remesh at the kept spacing, as the REPL's and the cache's are) is
  // meshSolid's on this domain: it is not built again.
  MeshStats afterDomain = stats;
  double domainSeconds = timer.total();
  auto meshFromScratchOnDomain = [&](std::string why) {
    if (!options.size || *options.size != previousSpacing) return meshFromScratch(std::move(why));
    double spent = timer.total();
    MeshResult full;
    full.stats = afterDomain;
    StageTimer rest(full.stats);
    meshOnDomain(*domain, nodes, options, progress, full, rest);
    double after = rest.total();
    full.stats.seconds = domainSeconds + after;
    auto fresh = fromScratch<RemeshResult>(std::move(full), std::move(why));
    fresh.remesh.seconds = spent + after;
    return fresh;
  };

  // The boundary's spacing follows the walls' thickness as well (a thin
  // wall's faces hold most of its nodes): copies would keep the previous one.
  double previousSurface = surfaceSpacing(previousVolume, boundaryArea(previous), previous.points.size());
  if (std::abs(surfaceSpacing(*domain, nodes) / previousSurface - 1) > kDensityTolerance)
    return meshFromScratchOnDomain("the boundary's node spacing changed (walls changed thickness)");

  double tolerance = kTolerance * previousSpacing;
  Correspondence correspondence(SubdomainQuery(change.before, tolerance), SubdomainQuery(change.after, tolerance));
  auto maps = featureMaps(change);
  std::size_t features = change.after.size();
  std::vector<CopiedNode> copies = copyNodes(previous, *domain, tolerance, correspondence, maps, features);
  std::vector<Node> all;
  std::vector<std::size_t> origin;
  for (const CopiedNode& c : copies) {
    all.push_back(c.node);
    origin.push_back(c.origin);
  }
  std::vector<Node> added;
  std::vector<BoundaryPoint> closest = snapCopiesOntoBoundary(*domain, previousSpacing, all);
  placeCorners(*domain, previousSpacing, all, added);
  for (std::size_t k = 0; k < copies.size(); ++k) copies[k].node = all[k];
  all.insert(all.end(), added.begin(), added.end());
  double volumePerNode = stats.modelVolume / static_cast<double>(nodes);
  std::vector<Node> fresh = fillNewCells(*domain, correspondence, maps, features, volumePerNode,
                                         NodeGrid(all, previousSpacing), kFillClearance * previousSpacing,
                                         options.vtm.seed);
  all.insert(all.end(), fresh.begin(), fresh.end());
  timer.done(Stage::Copy, copies.size(), "nodes copied");

  std::optional<NodeGrid> grid;
  grid.emplace(all, kNeighbourhood * previousSpacing);  // cells of a neighbour's step, as most queries reach
  NearestNodes nearest(*domain, *grid);
  BareSamples bare;
  freeCopiedNodes(*domain, previousSpacing, all, origin, closest, added.size(), *grid, nearest, bare);
  std::vector<std::uint32_t> taken;
  double seedRadius = boundarySeedRadius(*domain, nodes);
  std::vector<Node> seeds =
      seedBareBoundary(*domain, seedRadius, kSnap * previousSpacing, all, origin.size(), *grid, bare, taken);
  std::size_t firstSeed = all.size();
  all.insert(all.end(), seeds.begin(), seeds.end());
  auto newIndex = matchNodeCount(*domain, previousSpacing,
                                 countTarget(stats.modelVolume, previousVolume, previous.points.size(), previousSpacing),
                                 all, origin,
                                 {origin.size() + added.size(), firstSeed}, kSeedDepth * seedRadius, taken,
                                 options.vtm.seed);
  std::size_t dropped = static_cast<std::size_t>(std::count(newIndex.begin(), newIndex.end(), kDropped));
  if (!taken.empty() || dropped > 0 || all.size() != firstSeed) {
    grid.emplace(all, kNeighbourhood * previousSpacing);
    nearest.follow(*domain, *grid, all, newIndex, firstSeed - dropped, taken, previousSpacing);
  }
  std::size_t moved = std::count_if(all.begin(), all.begin() + static_cast<long>(origin.size()),
                                    [](const Node& n) { return !n.fixed; });
  std::size_t expansions = kExpansions.size();
  std::vector<bool> isFree;
  for (const Node& n : all) isFree.push_back(!n.fixed);
  auto layer = layersFrom(all, isFree, *grid, previousSpacing, expansions + kHaloLayers);
  std::size_t beyond = static_cast<std::size_t>(
      std::count_if(layer.begin(), layer.end(), [expansions](std::size_t l) { return l > expansions; }));
  if (static_cast<double>(beyond) < kLeastBeyond * static_cast<double>(all.size()))
    return meshFromScratchOnDomain("the change reaches nearly every node");
  LocalOptimisation local;
  local.faceSamples = pullingSamples(nearest.face, layer, result.remesh);
  local.edgeSamples = pullingSamples(nearest.edge, layer, result.remesh);
  // The local optimisation starts with the free nodes and kHaloLayers of
  // fixed ones; each expansion of the free set brings in the next layer.
  std::vector<Node> inside, outside;
  std::vector<std::vector<Node>> later(expansions);
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (layer[i] <= kHaloLayers) inside.push_back(all[i]);
    else if (layer[i] <= kHaloLayers + expansions) later[layer[i] - kHaloLayers - 1].push_back(all[i]);
    else outside.push_back(all[i]);
  }
  timer.done(Stage::Free, inside.size(), "nodes in the local optimisation");

  std::size_t expanded = 0;
  // The expansion follows the Delaunay edges of the iteration's interior
  // step: its nodes have moved since by a fraction of an edge, and a
  // triangulation of their new places would cost as much as an iteration's.
  local.expansions.assign(kExpansions.begin(), kExpansions.end());
  local.expand = [&](std::vector<Node>& current, const std::vector<Tet>& delaunay) {
    moved += expandFreeSet(current, delaunay);
    current.insert(current.end(), later[expanded].begin(), later[expanded].end());
    ++expanded;
  };
  VtmOptions vtm = options.vtm;
  vtm.nodes = nodes;
  OptimisedNodes optimised = optimiseNodes(*domain, std::move(inside), vtm, progress, local);
  stats.iterations = optimised.iterations;
  stats.splits = optimised.splits;
  for (std::size_t e = expanded; e < expansions; ++e)
    optimised.nodes.insert(optimised.nodes.end(), later[e].begin(), later[e].end());
  optimised.nodes.insert(optimised.nodes.end(), outside.begin(), outside.end());
  timer.done(Stage::Optimise, optimised.nodes.size(), "nodes");

  // Reused: the copied nodes VTM kept fixed (the improvement may still move
  // those of the worst tets, see finishStages).
  std::size_t fixedCount = static_cast<std::size_t>(
      std::count_if(optimised.nodes.begin(), optimised.nodes.end(), [](const Node& n) { return n.fixed; }));
  result.remesh.reused = fixedCount - std::min(fixedCount, added.size());
  result.remesh.moved = moved;
  ReusedConnectivity reused = reusedConnectivity(previous, copies, optimised.nodes, previousSpacing);
  timer.done(Stage::Reuse, reused.previous.tets.size(), "previous tets");
  if (!finishSplicedStages(*domain, optimised, reused, options, result, timer)) {
    // The copied and new nodes could not be meshed (a face that moved in by
    // less than a spacing has lost the boundary nodes it had): the mesher
    // from scratch may still mesh the model.
    return meshFromScratchOnDomain("the remesh failed: " + result.failure->message);
  }
  if (result.quality.qMin < kLeastWorstQuality) {
    return meshFromScratchOnDomain("the remesh's worst element has q " + formatNumber(result.quality.qMin, 3) +
                                   ", below " + formatNumber(kLeastWorstQuality, 3));
  }
  // Extraction may leave a node out of every element: take it from the
  // new ones first, then from the moved ones.
  std::size_t count = result.mesh->points.size();
  result.remesh.reused = std::min(result.remesh.reused, count);
  result.remesh.moved = std::min(result.remesh.moved, count - result.remesh.reused);
  result.remesh.created = count - result.remesh.reused - result.remesh.moved;
  result.remesh.seconds = stats.seconds = timer.total();
  return result;
}

}  // namespace featc::mesh
