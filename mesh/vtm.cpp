// The VTM loop on a CGAL Delaunay triangulation. The triangulation is
// rebuilt from the nodes after each phase (spatially sorted insertion),
// which keeps the node array the one source of truth.
#include "mesh/vtm.hpp"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <random>

#include "mesh/quality.hpp"

namespace featc::mesh {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_3<std::uint32_t, K>;
using Cb = CGAL::Delaunay_triangulation_cell_base_3<K>;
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
// has no vertex of its own) is dropped.
Dt triangulateNodes(std::vector<Node>& nodes) {
  Dt dt = triangulate(positions(nodes));
  if (dt.number_of_vertices() == nodes.size()) return dt;
  std::vector<bool> present(nodes.size(), false);
  for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v) present[v->info()] = true;
  std::vector<Node> kept;
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (present[i]) kept.push_back(nodes[i]);
  nodes = std::move(kept);
  return triangulate(positions(nodes));
}

struct Pull {
  Vec3 sum{0, 0, 0};
  double weight = 0;
  std::uint32_t entity = 0;
  Vec3 mean() const { return (1.0 / weight) * sum; }
};

// Each sample's nearest node, in sample order (samples are spatially
// coherent, so the previous answer is a good hint).
template <class Visit>
void forNearestNodes(const Dt& dt, const std::vector<Sample>& samples, Visit visit) {
  Dt::Cell_handle hint;
  for (const Sample& s : samples) {
    auto v = dt.nearest_vertex(toPoint(s.p), hint);
    hint = v->cell();
    visit(s, v->info());
  }
}

void pullByFaces(const Dt& dt, const Domain& domain, std::vector<Node>& nodes) {
  std::vector<Pull> pulls(nodes.size());
  forNearestNodes(dt, domain.faceSamples(), [&](const Sample& s, std::uint32_t i) {
    if (nodes[i].fixed) return;
    Pull& pull = pulls[i];
    if (pull.weight == 0 || s.measure > pull.weight) pull.entity = s.entity;
    pull.sum = pull.sum + s.measure * s.p;  // ds / μ⁴ with μ = 1
    pull.weight += s.measure;
  });
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (pulls[i].weight == 0) continue;
    nodes[i].p = pulls[i].mean();
    nodes[i].kind = NodeKind::Face;
    nodes[i].entity = pulls[i].entity;
  }
}

// Per node, the pull of each model edge whose samples reach it.
std::vector<std::vector<Pull>> edgePulls(const Dt& dt, const Domain& domain, const std::vector<Node>& nodes) {
  std::vector<std::vector<Pull>> pulls(nodes.size());
  forNearestNodes(dt, domain.edgeSamples(), [&](const Sample& s, std::uint32_t i) {
    if (nodes[i].fixed) return;
    auto& groups = pulls[i];
    auto group = std::find_if(groups.begin(), groups.end(), [&](const Pull& p) { return p.entity == s.entity; });
    if (group == groups.end()) group = groups.insert(groups.end(), Pull{{0, 0, 0}, 0, s.entity});
    group->sum = group->sum + s.measure * s.p;  // dl / μ³ with μ = 1
    group->weight += s.measure;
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
};

// Equation 4.1 with μ = 1: each free interior node to the volume-weighted
// mean of the circumcentres of its one-ring; a move that would leave the
// domain is not made.
InteriorStep moveInterior(const Domain& domain, std::vector<Node>& nodes) {
  Dt dt = triangulateNodes(nodes);
  std::vector<Vec3> sum(nodes.size(), Vec3{0, 0, 0});
  std::vector<double> weight(nodes.size(), 0);
  InteriorStep step;
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c) {
    const K::Point_3 &a = c->vertex(0)->point(), &b = c->vertex(1)->point(), &cc = c->vertex(2)->point(),
                     &d = c->vertex(3)->point();
    double volume = std::abs(CGAL::volume(a, b, cc, d));
    bool hasInterior = false;
    for (int k = 0; k < 4; ++k) hasInterior = hasInterior || nodes[c->vertex(k)->info()].kind == NodeKind::Interior;
    if (hasInterior) {
      double q = std::abs(volumeLengthRatio(toVec(a), toVec(b), toVec(cc), toVec(d)));
      step.qMin = std::min(step.qMin, q);
      step.qSum += q;
      ++step.cells;
    }
    if (!(volume > 0)) continue;
    Vec3 centre = toVec(CGAL::circumcenter(a, b, cc, d));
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
    if (n.kind == NodeKind::Face) n.p = domain.closestBoundaryPoint(n.p).point;
    if (n.kind == NodeKind::Edge) n.p = domain.closestOnCurve(n.entity, n.p);
  }
}

std::size_t countBoundary(const std::vector<Node>& nodes) {
  return static_cast<std::size_t>(
      std::count_if(nodes.begin(), nodes.end(), [](const Node& n) { return isBoundary(n.kind); }));
}

}  // namespace

bool isBoundary(NodeKind kind) { return kind != NodeKind::Interior; }

double nodeSpacing(double volume, std::size_t nodes) {
  return std::cbrt(6.0 * std::numbers::sqrt2 * volume / (5.5 * static_cast<double>(std::max<std::size_t>(nodes, 1))));
}

std::size_t nodesForSpacing(double volume, double spacing) {
  return static_cast<std::size_t>(std::llround(6.0 * std::numbers::sqrt2 * volume / (5.5 * spacing * spacing * spacing)));
}

std::vector<Node> distributeNodes(const Domain& domain, const VtmOptions& options) {
  std::vector<Node> nodes;
  for (const Vec3& c : domain.corners()) nodes.push_back({c, NodeKind::Corner, true, UINT32_MAX});
  if (options.nodes <= nodes.size()) return nodes;
  std::size_t free = options.nodes - nodes.size();
  Box box = domain.box();
  double cell = std::cbrt(domain.controlVolume() / static_cast<double>(free));
  std::array<std::size_t, 3> n{};
  for (int j = 0; j < 3; ++j) n[j] = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(box.size()[j] / cell)));
  Vec3 size{box.size()[0] / n[0], box.size()[1] / n[1], box.size()[2] / n[2]};
  // The cells with their centre inside, in serpentine order: x runs back
  // and forth along each row, the rows back and forth in each layer.
  std::vector<Vec3> cells;
  for (std::size_t z = 0; z < n[2]; ++z)
    for (std::size_t yy = 0; yy < n[1]; ++yy) {
      std::size_t y = z % 2 == 0 ? yy : n[1] - 1 - yy;
      for (std::size_t xx = 0; xx < n[0]; ++xx) {
        std::size_t x = (y + z) % 2 == 0 ? xx : n[0] - 1 - xx;
        Vec3 corner{box.min[0] + x * size[0], box.min[1] + y * size[1], box.min[2] + z * size[2]};
        if (domain.inside(corner + 0.5 * size)) cells.push_back(corner);
      }
    }
  if (cells.empty()) return nodes;
  std::mt19937 random(options.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double perCell = static_cast<double>(free) / static_cast<double>(cells.size());
  double owed = 0;  // spill-over into the next cell
  for (const Vec3& corner : cells) {
    owed += perCell;
    for (; owed >= 1; owed -= 1) {
      Vec3 p = corner + 0.5 * size;
      for (int attempt = 0; attempt < 8; ++attempt) {
        Vec3 q{corner[0] + unit(random) * size[0], corner[1] + unit(random) * size[1], corner[2] + unit(random) * size[2]};
        if (domain.inside(q)) {
          p = q;
          break;
        }
      }
      nodes.push_back({p, NodeKind::Interior, false, UINT32_MAX});
    }
  }
  return nodes;
}

std::size_t boundaryPhase(const Domain& domain, std::vector<Node>& nodes, bool split) {
  for (Node& n : nodes)
    if (!n.fixed) n.kind = NodeKind::Interior;
  // Both kinds of samples find their nearest node among the same positions;
  // the edges act second, so a node an edge pulls ends on the edge.
  Dt dt = triangulateNodes(nodes);
  auto pulls = edgePulls(dt, domain, nodes);
  pullByFaces(dt, domain, nodes);
  return pullByEdges(std::move(pulls), nodes, split);
}

OptimisedNodes optimiseNodes(const Domain& domain, std::vector<Node> nodes, const VtmOptions& options,
                             const ProgressFn& progress) {
  OptimisedNodes result;
  for (int iteration = 1; iteration <= options.iterations; ++iteration) {
    auto start = std::chrono::steady_clock::now();
    bool split = std::find(options.splitIterations.begin(), options.splitIterations.end(), iteration) !=
                 options.splitIterations.end();
    IterationStats stats;
    stats.iteration = iteration;
    stats.splits = boundaryPhase(domain, nodes, split);
    InteriorStep step = moveInterior(domain, nodes);
    stats.nodes = nodes.size();
    stats.boundaryNodes = countBoundary(nodes);
    stats.qMin = step.cells ? step.qMin : 0;
    stats.qMean = step.cells ? step.qSum / static_cast<double>(step.cells) : 0;
    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    result.splits += stats.splits;
    result.iterations.push_back(stats);
    if (progress) progress(stats);
  }
  boundaryPhase(domain, nodes, false);
  projectBoundaryNodes(domain, nodes);
  triangulateNodes(nodes);  // drops nodes the projection made coincide
  result.nodes = std::move(nodes);
  return result;
}

std::vector<Tet> delaunayTets(const std::vector<Vec3>& points) {
  Dt dt = triangulate(points);
  std::vector<Tet> tets;
  tets.reserve(dt.number_of_finite_cells());
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c) {
    Tet t{c->vertex(0)->info(), c->vertex(1)->info(), c->vertex(2)->info(), c->vertex(3)->info()};
    if (signedVolume(points[t[0]], points[t[1]], points[t[2]], points[t[3]]) < 0) std::swap(t[0], t[1]);
    tets.push_back(t);
  }
  return tets;
}

}  // namespace featc::mesh
