// The VTM loop on a CGAL Delaunay triangulation. The triangulation is
// rebuilt from the nodes after each phase (spatially sorted insertion),
// which keeps the node array the one source of truth.
#include "mesh/detail/vtm.hpp"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <unordered_map>

#include "mesh/detail/node_grid.hpp"
#include "mesh/detail/scramble.hpp"
#include "mesh/quality.hpp"
#include "mesh/detail/topology.hpp"

namespace featc::mesh {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_3<std::uint32_t, K>;
// A cell's info: its index among the finite cells, for their neighbours.
using Cb = CGAL::Triangulation_cell_base_with_info_3<std::size_t, K, CGAL::Delaunay_triangulation_cell_base_3<K>>;
using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb>;
using Dt = CGAL::Delaunay_triangulation_3<K, Tds>;

K::Point_3 toPoint(const Vec3& p) { return {p[0], p[1], p[2]}; }
Vec3 toVec(const K::Point_3& p) { return {p.x(), p.y(), p.z()}; }

Dt triangulate(const std::vector<Vec3>& points) {
  std::vector<std::pair<K::Point_3, std::uint32_t>> input;
  input.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    input.emplace_back(toPoint(points[i]), static_cast<std::uint32_t>(i));
  return Dt(input.begin(), input.end());
}

std::vector<Vec3> positions(const std::vector<Node>& nodes) {
  std::vector<Vec3> p;
  p.reserve(nodes.size());
  for (const Node& n : nodes) p.push_back(n.p);
  return p;
}

// The triangulation of the nodes; a node that coincides with another (and so
// has no vertex of its own) is dropped. Of a fixed and a free node at the
// same place the fixed one stays: a copied node must not give way (thesis 6.5).
Dt triangulateNodes(std::vector<Node>& nodes) {
  Dt dt = triangulate(positions(nodes));
  if (dt.number_of_vertices() == nodes.size()) return dt;
  std::vector<bool> present(nodes.size(), false);
  for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v) present[v->info()] = true;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (present[i] || !nodes[i].fixed) continue;
    std::uint32_t taken = dt.nearest_vertex(toPoint(nodes[i].p))->info();
    if (nodes[taken].fixed) continue;
    present[taken] = false;
    present[i] = true;
  }
  std::vector<Node> kept;
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (present[i]) kept.push_back(nodes[i]);
  nodes = std::move(kept);
  return triangulate(positions(nodes));
}

// Whether two nodes lie at exactly the same place (the triangulation would
// give them one vertex).
bool anyCoincide(const std::vector<Node>& nodes) {
  std::vector<Vec3> at = positions(nodes);
  std::sort(at.begin(), at.end());
  return std::adjacent_find(at.begin(), at.end()) != at.end();
}

// Per-sample pull weights of graded meshing: ds/μ⁴ (faces), dl/μ³ (edges).
// Null: μ = 1, the weight is the sample's measure.
struct Weights {
  std::vector<double> face, edge;
};

double weightOf(const std::vector<double>* w, const std::vector<Sample>& samples, const Sample& s) {
  return w ? (*w)[static_cast<std::size_t>(&s - samples.data())] : s.measure;
}

struct Pull {
  Vec3 sum{0, 0, 0};
  double weight = 0;
  std::uint32_t entity = 0;
  Vec3 mean() const { return (1.0 / weight) * sum; }
};

void pullByFaces(const NodeGrid& grid, const Domain& domain, std::vector<Node>& nodes, const Weights* weights,
                 const std::vector<bool>& pulling) {
  std::vector<Pull> pulls(nodes.size());
  const auto& samples = domain.faceSamples();
  grid.forNearest(samples, pulling, [&](const Sample& s, std::uint32_t i) {
    if (nodes[i].fixed) return;
    Pull& pull = pulls[i];
    double w = weightOf(weights ? &weights->face : nullptr, samples, s);  // ds / μ⁴
    if (pull.weight == 0 || w > pull.weight) pull.entity = s.entity;
    pull.sum = pull.sum + w * s.p;
    pull.weight += w;
  });
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (pulls[i].weight == 0) continue;
    nodes[i].p = pulls[i].mean();
    nodes[i].kind = NodeKind::Face;
    nodes[i].entity = pulls[i].entity;
  }
}

// Per node, the pull of each model edge whose samples reach it.
std::vector<std::vector<Pull>> edgePulls(const NodeGrid& grid, const Domain& domain, const std::vector<Node>& nodes,
                                         const Weights* weights, const std::vector<bool>& pulling) {
  std::vector<std::vector<Pull>> pulls(nodes.size());
  const auto& samples = domain.edgeSamples();
  grid.forNearest(samples, pulling, [&](const Sample& s, std::uint32_t i) {
    if (nodes[i].fixed) return;
    auto& groups = pulls[i];
    auto group = std::find_if(groups.begin(), groups.end(), [&](const Pull& p) { return p.entity == s.entity; });
    if (group == groups.end()) group = groups.insert(groups.end(), Pull{{0, 0, 0}, 0, s.entity});
    double w = weightOf(weights ? &weights->edge : nullptr, samples, s);  // dl / μ³
    group->sum = group->sum + w * s.p;
    group->weight += w;
  });
  return pulls;
}

std::size_t pullByEdges(std::vector<std::vector<Pull>> pulls, std::vector<Node>& nodes, bool split) {
  std::size_t splits = 0;
  std::size_t count = nodes.size();
  for (std::size_t i = 0; i < count; ++i) {
    auto& groups = pulls[i];
    if (groups.empty()) continue;
    std::sort(groups.begin(), groups.end(), [](const Pull& a, const Pull& b) {
      return a.weight != b.weight ? a.weight > b.weight : a.entity < b.entity;
    });
    nodes[i].kind = NodeKind::Edge;
    nodes[i].entity = groups[0].entity;
    if (!split || groups.size() == 1) {
      Pull all;
      for (const Pull& g : groups) {
        all.sum = all.sum + g.sum;
        all.weight += g.weight;
      }
      nodes[i].p = all.mean();
      continue;
    }
    // Hanging between edges (thesis 4.3, Figure 4.8): one node per edge.
    nodes[i].p = groups[0].mean();
    for (std::size_t g = 1; g < groups.size(); ++g) {
      nodes.push_back({groups[g].mean(), NodeKind::Edge, false, groups[g].entity});
      ++splits;
    }
  }
  return splits;
}

struct InteriorStep {
  double qMin = 1, qSum = 0;
  std::size_t cells = 0;
  std::vector<Tet> delaunay;  // with keepTets: the tets it moved the nodes on
};

// Equation 4.1: each free interior node to the mean of the circumcentres of
// its one-ring weighted by |T|/μ³ at the tets' centroids; a move that would
// leave the domain is not made.
InteriorStep moveInterior(const Domain& domain, std::vector<Node>& nodes, const SizingField& sizing, bool keepTets) {
  Dt dt = triangulateNodes(nodes);
  std::vector<Vec3> sum(nodes.size(), Vec3{0, 0, 0});
  std::vector<double> weight(nodes.size(), 0);
  InteriorStep step;
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c) {
    const K::Point_3 &a = c->vertex(0)->point(), &b = c->vertex(1)->point(), &cc = c->vertex(2)->point(),
                     &d = c->vertex(3)->point();
    double volume = std::abs(CGAL::volume(a, b, cc, d));
    bool hasInterior = false, movesOne = false;
    for (int k = 0; k < 4; ++k) {
      const Node& n = nodes[c->vertex(k)->info()];
      hasInterior = hasInterior || n.kind == NodeKind::Interior;
      movesOne = movesOne || (n.kind == NodeKind::Interior && !n.fixed);
    }
    if (hasInterior) {
      double q = std::abs(volumeLengthRatio(toVec(a), toVec(b), toVec(cc), toVec(d)));
      step.qMin = std::min(step.qMin, q);
      step.qSum += q;
      ++step.cells;
    }
    if (keepTets)
      step.delaunay.push_back({c->vertex(0)->info(), c->vertex(1)->info(), c->vertex(2)->info(), c->vertex(3)->info()});
    // Only free interior nodes move: a remesh's fixed ones need no sums.
    if (!movesOne || !(volume > 0)) continue;
    Vec3 centre = toVec(CGAL::circumcenter(a, b, cc, d));
    if (!sizing.uniform()) {
      double mu = sizing(0.25 * (toVec(a) + toVec(b) + toVec(cc) + toVec(d))) / sizing.spacing();
      volume /= mu * mu * mu;
    }
    for (int k = 0; k < 4; ++k) {
      std::uint32_t i = c->vertex(k)->info();
      sum[i] = sum[i] + volume * centre;
      weight[i] += volume;
    }
  }
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (nodes[i].fixed || nodes[i].kind != NodeKind::Interior || weight[i] == 0) continue;
    Vec3 target = (1.0 / weight[i]) * sum[i];
    if (domain.inside(target)) nodes[i].p = target;
  }
  return step;
}

void projectBoundaryNodes(const Domain& domain, std::vector<Node>& nodes) {
  for (Node& n : nodes) {
    if (n.fixed) continue;
    if (n.kind == NodeKind::Face) {
      // The face it lands on: a node that samples of both sides of a thin
      // wall pulled carries the heavier pull's face, not always that one.
      BoundaryPoint b = domain.closestBoundaryPoint(n.p);
      n.p = b.point;
      n.entity = b.face;
    }
    if (n.kind == NodeKind::Edge) n.p = domain.closestOnCurve(n.entity, n.p);
  }
}

std::size_t countBoundary(const std::vector<Node>& nodes) {
  return static_cast<std::size_t>(
      std::count_if(nodes.begin(), nodes.end(), [](const Node& n) { return isBoundary(n.kind); }));
}

// A node that no sample pulls any more stays where its last pull put it,
// which in a concave corner (the average of the samples there) lies just
// outside the model. As an interior node it would keep every Delaunay tet
// it has, across the air to other parts (extraction rule 2), and eq. 4.1
// does not move it while its target is outside too. So such a node goes
// back inside: a tenth of the node spacing behind the closest boundary point.
void keepInteriorInside(const Domain& domain, std::vector<Node>& nodes) {
  double step = 0.1 * std::cbrt(domain.controlVolume() / static_cast<double>(std::max<std::size_t>(nodes.size(), 1)));
  for (Node& n : nodes) {
    if (n.fixed || n.kind != NodeKind::Interior || domain.inside(n.p)) continue;
    BoundaryPoint b = domain.closestBoundaryPoint(n.p);
    n.p = b.point - step * b.normal;
  }
}

std::size_t boundaryPhase(const Domain& domain, std::vector<Node>& nodes, bool split, const Weights* weights,
                          const LocalOptimisation& local) {
  if (nodes.empty()) return 0;
  for (Node& n : nodes)
    if (!n.fixed) n.kind = NodeKind::Interior;
  // Both kinds of samples find their nearest node among the same positions;
  // the edges act second, so a node an edge pulls ends on the edge.
  std::vector<std::vector<Pull>> pulls;
  {
    double cell = std::cbrt(domain.controlVolume() / static_cast<double>(std::max<std::size_t>(nodes.size(), 1)));
    NodeGrid grid(nodes, cell, domain.box());
    pulls = edgePulls(grid, domain, nodes, weights, local.edgeSamples);
    pullByFaces(grid, domain, nodes, weights, local.faceSamples);
  }
  std::size_t splits = pullByEdges(std::move(pulls), nodes, split);
  keepInteriorInside(domain, nodes);
  return splits;
}

Weights gradedWeights(const Domain& domain, const SizingField& sizing) {
  Weights w;
  for (const Sample& s : domain.faceSamples()) {
    double mu = sizing(s.p) / sizing.spacing();
    w.face.push_back(s.measure / (mu * mu * mu * mu));
  }
  for (const Sample& s : domain.edgeSamples()) {
    double mu = sizing(s.p) / sizing.spacing();
    w.edge.push_back(s.measure / (mu * mu * mu));
  }
  return w;
}

// The uniform distribution seeds the boundary (see distributeNodes). Greedy
// Poisson-disk seeds at radius r are denser than a triangular lattice of
// spacing r; 0.85a keeps a thin wall's middle layer best
// (docs/decisions/0001). Interior nodes start 0.8·r deep where a cell
// allows: every sample lies within r of a seed, so few samples find an
// interior node nearer, and the seeds rather than random interior nodes
// become the boundary nodes.
constexpr double kSeedRadius = 0.85;  // seed radius over the surface spacing

// Greedy Poisson-disk selection of boundary samples, edges first, then faces
// (in their Morton order): no seed closer to another than the radius at it,
// and every sample within its radius of a seed.
std::vector<Vec3> surfaceSeeds(const Domain& domain, const SeedRadius& radius) {
  SparsePoints placed(domain.box(), radius.largest);
  std::vector<Vec3> seeds;
  auto consider = [&](const Vec3& p) {
    if (placed.anyCloser(p, radius.at(p))) return;
    placed.add(p);
    seeds.push_back(p);
  };
  for (const Sample& s : domain.edgeSamples()) consider(s.p);
  for (const Sample& s : domain.faceSamples()) consider(s.p);
  return seeds;
}

}  // namespace

double nodeSpacing(double volume, std::size_t nodes) {
  return std::cbrt(6.0 * std::numbers::sqrt2 * volume / (5.5 * static_cast<double>(std::max<std::size_t>(nodes, 1))));
}

double nodeCountFor(double volume, double spacing) {
  return 6.0 * std::numbers::sqrt2 * volume / (5.5 * spacing * spacing * spacing);
}

std::size_t nodesForSpacing(double volume, double spacing) {
  return static_cast<std::size_t>(std::llround(nodeCountFor(volume, spacing)));
}

double surfaceSpacing(double volume, double area, std::size_t nodes) {
  double c = 5.5 / (6.0 * std::numbers::sqrt2);
  auto count = [&](double a) { return volume / (c * a * a * a) + area / (std::sqrt(3.0) * a * a); };
  double lo = nodeSpacing(volume, nodes), hi = 2 * lo;
  while (count(hi) > static_cast<double>(nodes)) hi *= 2;
  for (int i = 0; i < 60; ++i) {
    double mid = 0.5 * (lo + hi);
    (count(mid) > static_cast<double>(nodes) ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double surfaceSpacing(const Domain& domain, std::size_t nodes) {
  double area = 0;
  for (const Sample& s : domain.faceSamples()) area += s.measure;
  return surfaceSpacing(domain.controlVolume(), area, nodes);
}

double boundarySeedRadius(const Domain& domain, std::size_t freeNodes) {
  return kSeedRadius * surfaceSpacing(domain, freeNodes);
}

namespace {

// The deepest of up to 8 random points, the first one at least `depth` from
// the boundary: in the cell, or with seeds in the box of twice its size
// around it (still a uniform density away from the boundary), so that a
// cell that a plate's core only grazes can reach it.
Vec3 pointInCell(const Domain& domain, const Vec3& corner, const Vec3& size, double depth, UnitRandom& unit) {
  Vec3 p = corner + 0.5 * size;
  Vec3 from = depth > 0 ? corner - 0.5 * size : corner;
  Vec3 span = depth > 0 ? 2.0 * size : size;
  double deepest = -1;
  for (int attempt = 0; attempt < 8 && deepest < depth; ++attempt) {
    Vec3 q{from[0] + unit() * span[0], from[1] + unit() * span[1], from[2] + unit() * span[2]};
    if (!domain.inside(q)) continue;
    double d = depth > 0 ? domain.closestBoundaryPoint(q).distance : 0;
    if (d > deepest) {
      deepest = d;
      p = q;
    }
  }
  return p;
}

// The cells of a grid of `cell` over the box in serpentine order: x runs
// back and forth along each row, the rows back and forth in each layer.
// Each visit gets the cell's corner and size.
template <class Visit>
void serpentineCells(const Box3& box, double cell, Visit visit) {
  std::array<std::size_t, 3> n{};
  for (int j = 0; j < 3; ++j) n[j] = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(box.size()[j] / cell)));
  Vec3 size{box.size()[0] / n[0], box.size()[1] / n[1], box.size()[2] / n[2]};
  for (std::size_t z = 0; z < n[2]; ++z)
    for (std::size_t yy = 0; yy < n[1]; ++yy) {
      std::size_t y = z % 2 == 0 ? yy : n[1] - 1 - yy;
      for (std::size_t xx = 0; xx < n[0]; ++xx) {
        std::size_t x = (y + z) % 2 == 0 ? xx : n[0] - 1 - xx;
        visit(Vec3{box.min[0] + x * size[0], box.min[1] + y * size[1], box.min[2] + z * size[2]}, size);
      }
    }
}

constexpr int kMaxCellSplits = 6;  // a cell of h/2 splits down to h/128 at most

void addGradedCell(const Domain& domain, const SizingField& sizing, const Vec3& corner, const Vec3& size, int splits,
                   GradedCells& cells) {
  Vec3 centre = corner + 0.5 * size;
  double mu = sizing(centre);
  if (splits < kMaxCellSplits && std::max({size[0], size[1], size[2]}) > 0.5 * mu) {
    Vec3 half = 0.5 * size;
    for (int k = 0; k < 8; ++k)
      addGradedCell(domain, sizing, corner + Vec3{(k & 1) * half[0], ((k >> 1) & 1) * half[1], ((k >> 2) & 1) * half[2]},
                    half, splits + 1, cells);
    return;
  }
  if (!domain.inside(centre)) return;
  cells.corners.push_back(corner);
  cells.sizes.push_back(size[0]);
  cells.sizes.push_back(size[1]);
  cells.sizes.push_back(size[2]);
  cells.nodes.push_back(nodeCountFor(size[0] * size[1] * size[2], mu));
  cells.total += cells.nodes.back();
}

}  // namespace

std::vector<Node> distributeNodes(const Domain& domain, const VtmOptions& options) {
  std::vector<Node> nodes;
  for (const Vec3& c : domain.corners()) nodes.push_back({c, NodeKind::Corner, true, UINT32_MAX});
  if (options.nodes <= nodes.size()) return nodes;
  double radius = boundarySeedRadius(domain, options.nodes - nodes.size());
  for (const Vec3& p : surfaceSeeds(domain, {[radius](const Vec3&) { return radius; }, radius})) {
    if (nodes.size() >= options.nodes) break;
    nodes.push_back({p, NodeKind::Interior, false, UINT32_MAX});
  }
  std::size_t free = options.nodes - nodes.size();
  if (free == 0) return nodes;
  double depth = kSeedDepth * radius;  // interior nodes start at least this far from the boundary
  std::vector<std::pair<Vec3, Vec3>> cells;
  serpentineCells(domain.box(), std::cbrt(domain.controlVolume() / static_cast<double>(free)),
                  [&](const Vec3& corner, const Vec3& size) {
                    if (domain.inside(corner + 0.5 * size)) cells.emplace_back(corner, size);
                  });
  if (cells.empty()) return nodes;
  UnitRandom unit(options.seed);
  double perCell = static_cast<double>(free) / static_cast<double>(cells.size());
  double owed = 0;  // spill-over into the next cell
  for (const auto& [corner, size] : cells)
    for (owed += perCell; owed >= 1; owed -= 1)
      nodes.push_back({pointInCell(domain, corner, size, depth, unit), NodeKind::Interior, false, UINT32_MAX});
  return nodes;
}

double surfaceScale(const Domain& domain, const SizingField& sizing, const GradedCells& cells, double freeNodes) {
  double surface = 0;
  for (const Sample& s : domain.faceSamples()) {
    double mu = sizing(s.p);
    surface += s.measure / (std::sqrt(3.0) * mu * mu);
  }
  auto count = [&](double lambda) { return cells.total / (lambda * lambda * lambda) + surface / (lambda * lambda); };
  double lo = std::cbrt(cells.total / freeNodes), hi = 2 * lo;
  while (count(hi) > freeNodes) hi *= 2;
  for (int i = 0; i < 60; ++i) (count(0.5 * (lo + hi)) > freeNodes ? lo : hi) = 0.5 * (lo + hi);
  return 0.5 * (lo + hi);
}

SeedRadius seedRadius(const Domain& domain, const SizingField& sizing, const GradedCells* cells,
                      std::size_t freeNodes) {
  if (sizing.uniform() || !cells) {
    double r = boundarySeedRadius(domain, freeNodes);
    return {[r](const Vec3&) { return r; }, r};
  }
  double scale = kSeedRadius * surfaceScale(domain, sizing, *cells, static_cast<double>(freeNodes));
  return {[scale, &sizing](const Vec3& p) { return scale * sizing(p); }, scale * sizing.spacing()};
}

GradedCells gradedCells(const Domain& domain, const SizingField& sizing) {
  GradedCells cells;
  serpentineCells(domain.box(), 0.5 * sizing.spacing(), [&](const Vec3& corner, const Vec3& size) {
    addGradedCell(domain, sizing, corner, size, 0, cells);
  });
  return cells;
}

std::vector<Node> distributeNodes(const Domain& domain, const VtmOptions& options, const SizingField& sizing,
                                  const GradedCells& cells) {
  std::vector<Node> nodes;
  for (const Vec3& c : domain.corners()) nodes.push_back({c, NodeKind::Corner, true, UINT32_MAX});
  if (options.nodes <= nodes.size() || !(cells.total > 0)) return nodes;
  SeedRadius radius = seedRadius(domain, sizing, &cells, options.nodes - nodes.size());
  for (const Vec3& p : surfaceSeeds(domain, radius)) {
    if (nodes.size() >= options.nodes) break;
    nodes.push_back({p, NodeKind::Interior, false, UINT32_MAX});
  }
  double perNode = static_cast<double>(options.nodes - nodes.size()) / cells.total;
  UnitRandom unit(options.seed);
  double owed = 0;
  for (std::size_t k = 0; k < cells.corners.size(); ++k) {
    Vec3 size{cells.sizes[3 * k], cells.sizes[3 * k + 1], cells.sizes[3 * k + 2]};
    double depth = kSeedDepth * radius.at(cells.corners[k] + 0.5 * size);
    for (owed += perNode * cells.nodes[k]; owed >= 1; owed -= 1)
      nodes.push_back({pointInCell(domain, cells.corners[k], size, depth, unit), NodeKind::Interior, false, UINT32_MAX});
  }
  return nodes;
}

std::size_t boundaryPhase(const Domain& domain, std::vector<Node>& nodes, bool split) {
  return boundaryPhase(domain, nodes, split, nullptr, {});
}

OptimisedNodes optimiseNodes(const Domain& domain, std::vector<Node> nodes, const VtmOptions& options,
                             const SizingField& sizing, const ProgressFn& progress, const LocalOptimisation& local) {
  OptimisedNodes result;
  std::optional<Weights> graded;
  if (!sizing.uniform()) graded = gradedWeights(domain, sizing);
  const Weights* weights = graded ? &*graded : nullptr;
  for (int iteration = 1; iteration <= options.iterations; ++iteration) {
    auto start = std::chrono::steady_clock::now();
    bool split = std::find(options.splitIterations.begin(), options.splitIterations.end(), iteration) !=
                 options.splitIterations.end();
    IterationStats stats;
    stats.iteration = iteration;
    stats.splits = boundaryPhase(domain, nodes, split, weights, local);
    bool expands = local.expand && std::find(local.expansions.begin(), local.expansions.end(), iteration) !=
                                       local.expansions.end();
    InteriorStep step = moveInterior(domain, nodes, sizing, expands);
    stats.nodes = nodes.size();
    stats.boundaryNodes = countBoundary(nodes);
    stats.qMin = step.cells ? step.qMin : 0;
    stats.qMean = step.cells ? step.qSum / static_cast<double>(step.cells) : 0;
    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    result.splits += stats.splits;
    result.iterations.push_back(stats);
    if (progress) progress(stats);
    if (expands) local.expand(nodes, step.delaunay);
  }
  boundaryPhase(domain, nodes, false, weights, local);
  projectBoundaryNodes(domain, nodes);
  if (anyCoincide(nodes)) triangulateNodes(nodes);  // drops nodes the projection made coincide
  result.nodes = std::move(nodes);
  return result;
}

DelaunayTets delaunayTets(const std::vector<Vec3>& points) {
  Dt dt = triangulate(points);
  std::size_t count = 0;
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c) c->info() = count++;
  DelaunayTets result;
  result.tets.reserve(count);
  result.neighbours.reserve(count);
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c) {
    Tet t{c->vertex(0)->info(), c->vertex(1)->info(), c->vertex(2)->info(), c->vertex(3)->info()};
    std::array<std::int64_t, 4> across;
    for (int k = 0; k < 4; ++k) {
      auto n = c->neighbor(k);
      across[k] = dt.is_infinite(n) ? kNoNeighbour : static_cast<std::int64_t>(n->info());
    }
    if (signedVolume(points[t[0]], points[t[1]], points[t[2]], points[t[3]]) < 0) {
      std::swap(t[0], t[1]);
      std::swap(across[0], across[1]);
    }
    result.tets.push_back(t);
    result.neighbours.push_back(across);
  }
  return result;
}

bool inOrOnCircumsphere(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& p) {
  return CGAL::side_of_bounded_sphere(toPoint(a), toPoint(b), toPoint(c), toPoint(d), toPoint(p)) !=
         CGAL::ON_UNBOUNDED_SIDE;
}

}  // namespace featc::mesh
