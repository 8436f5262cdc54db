// remeshSolid (thesis chapter 6), stage by stage: the nodes transferred
// (mesh/detail/node_transfer), the bare boundary seeded and the count
// matched (mesh/detail/boundary_seeding), the free set and its local
// optimisation (mesh/detail/free_set), then the previous connectivity kept
// where it still holds (thesis 6.8) and the mesh finished as meshSolid's.
// Each way out to a mesh from scratch says why (docs/session.md).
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
#include "mesh/detail/boundary_seeding.hpp"
#include "mesh/detail/feature_map.hpp"
#include "mesh/detail/free_set.hpp"
#include "mesh/detail/node_grid.hpp"
#include "mesh/detail/node_transfer.hpp"
#include "mesh/detail/remesh_tuning.hpp"
#include "mesh/detail/splice.hpp"
#include "mesh/detail/stages.hpp"
#include "mesh/detail/subdomain_query.hpp"

namespace featc::mesh {

namespace {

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
  // Another density: every node changes, so this is a mesh from scratch.
  if (std::abs(asked / previousSpacing - 1) > kDensityTolerance) return meshFromScratch("the node density changed");
  if (change.unchanged && previous.localSizes == localSizesOf(options)) {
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
  auto meshDomain = domainStage(solid, nodes, options, result, timer);
  if (!meshDomain) return result;
  const Domain* domain = &meshDomain->domain;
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
    meshOnDomain(*meshDomain, options, progress, full, rest);
    double after = rest.total();
    full.stats.seconds = domainSeconds + after;
    auto fresh = fromScratch<RemeshResult>(std::move(full), std::move(why));
    fresh.remesh.seconds = spent + after;
    return fresh;
  };

  // A graded field's count is the field's; its cells place the fill.
  const SizingField& sizing = meshDomain->sizing;
  nodes = meshDomain->nodes;
  // Other local sizes: the field of the previous ones over the new model
  // says where the density changed, and what the count would be without.
  std::optional<SizingField> before;
  std::size_t nodesBefore = nodes;
  if (previous.localSizes != localSizesOf(options) && options.vtm.graded) {
    before.emplace(*domain, previousSpacing, previous.localSizes);
    nodesBefore = domain->corners().size() +
                  static_cast<std::size_t>(std::llround(before->uniform() ? nodeCountFor(stats.modelVolume, previousSpacing)
                                                                          : gradedCells(*domain, *before).total));
  }
  // The boundary's spacing follows the walls' thickness as well (a thin
  // wall's faces hold most of its nodes): copies would keep the previous one.
  double previousSurface = surfaceSpacing(previousVolume, boundaryArea(previous), previous.points.size());
  if (std::abs(surfaceSpacing(*domain, nodesBefore) / previousSurface - 1) > kDensityTolerance)
    return meshFromScratchOnDomain("the boundary's node spacing changed (walls changed thickness)");

  double tolerance = kTolerance * previousSpacing;
  Correspondence correspondence(SubdomainQuery(change.before, tolerance), SubdomainQuery(change.after, tolerance));
  auto maps = featureMaps(change);
  std::size_t features = change.after.size();
  std::vector<CopiedNode> copies = copyNodes(previous, *domain, tolerance, correspondence, maps, features);
  // Where other local sizes changed the density, copies go and the fill
  // takes their place at the new density.
  std::function<bool(const Vec3&)> densityChanged;
  if (before) {
    densityChanged = [&sizing, &before](const Vec3& p) {
      return std::abs(sizing(p) / (*before)(p) - 1) > kDensityTolerance;
    };
    std::size_t kept = copies.size();
    std::erase_if(copies, [&](const CopiedNode& c) { return densityChanged(c.node.p); });
    result.remesh.resized = kept - copies.size();
  }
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
  std::vector<Vec3> candidates =
      meshDomain->cells ? fillCandidates(*meshDomain->cells, options.vtm.seed)
                        : fillCandidates(*domain, stats.modelVolume / static_cast<double>(nodes), options.vtm.seed);
  std::vector<Node> fresh = fillNewCells(*domain, correspondence, maps, features, candidates,
                                         NodeGrid(all, previousSpacing),
                                         [&sizing](const Vec3& p) { return kFillClearance * sizing(p); },
                                         densityChanged);
  all.insert(all.end(), fresh.begin(), fresh.end());
  timer.done(Stage::Copy, copies.size(), "nodes copied");

  std::optional<NodeGrid> grid;
  grid.emplace(all, kNeighbourhood * previousSpacing);  // cells of a neighbour's step, as most queries reach
  NearestNodes nearest(*domain, *grid);
  BareSamples bare;
  freeCopiedNodes(*domain, previousSpacing, all, origin, closest, added.size(), *grid, nearest, bare);
  std::vector<std::uint32_t> taken;
  SeedRadius seedRadii = seedRadius(*domain, sizing, meshDomain->cells ? &*meshDomain->cells : nullptr, nodes);
  std::vector<Node> seeds =
      seedBareBoundary(*domain, seedRadii, kSnap * previousSpacing, all, origin.size(), *grid, bare, taken);
  std::size_t firstSeed = all.size();
  all.insert(all.end(), seeds.begin(), seeds.end());
  std::size_t countAim = sizing.uniform()
                           ? countTarget(stats.modelVolume, previousVolume, previous.points.size(), previousSpacing)
                           : nodes;
  auto newIndex = matchNodeCount(*domain, previousSpacing, countAim, all, origin, {origin.size() + added.size(), firstSeed},
                                 kSeedDepth * seedRadii.largest, taken, options.vtm.seed);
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
  OptimisedNodes optimised = optimiseNodes(*domain, std::move(inside), vtm, meshDomain->sizing, progress, local);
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
  if (!finishSplicedStages(*meshDomain, optimised, reused, options, result, timer)) {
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
