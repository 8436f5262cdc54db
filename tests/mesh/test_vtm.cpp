// Node distribution and the node split (thesis 4.1, 4.3) on small domains.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <stdexcept>

#include "mesh/detail/control_mesh.hpp"
#include "mesh/domain.hpp"
#include "mesh/detail/topology.hpp"
#include "mesh/detail/morton.hpp"
#include "mesh/detail/node_grid.hpp"
#include "mesh/detail/vtm.hpp"
#include "tests/mesh/analytic.hpp"

using namespace featc;
using namespace featc::mesh;

namespace {

Domain boxDomain(double w, double l, double h, double spacing) { return test::boxDomain({w, l, h}, spacing); }

double distanceToLine(const Vec3& p, const Vec3& a, const Vec3& b) {
  Vec3 d = b - a;
  Vec3 q = a + (dot(p - a, d) / dot(d, d)) * d;
  return distance(p, q);
}

}  // namespace

// The uniform field at the spacing of o.nodes.
SizingField uniformOf(const Domain& d, const VtmOptions& o) { return SizingField(nodeSpacing(d.controlVolume(), o.nodes)); }

TEST_CASE("the domain of a box: inside test, closest boundary point, samples and corners", "[mesh]") {
  Domain d = boxDomain(10, 20, 30, 2);
  CHECK(d.inside({5, 10, 15}));
  CHECK_FALSE(d.inside({5, 10, 31}));
  CHECK(d.controlVolume() == Approx(6000));
  auto b = d.closestBoundaryPoint({5, 10, 29});
  CHECK(b.distance == Approx(1));
  CHECK(b.normal[2] == Approx(1));
  CHECK(d.corners().size() == 8);
  CHECK(d.boundary().curves.size() == 12);
  double area = 0, length = 0;
  for (const auto& s : d.faceSamples()) area += s.measure;
  for (const auto& s : d.edgeSamples()) length += s.measure;
  CHECK(area == Approx(2 * (10 * 20 + 20 * 30 + 10 * 30)));
  CHECK(length == Approx(4 * (10 + 20 + 30)));
}

TEST_CASE("points in Morton order visit each block of 2×2×2 cells before the next", "[mesh]") {
  // The cells of a 4×4×4 grid, one point each, in shuffled order.
  std::vector<Vec3> points;
  for (int z = 0; z < 4; ++z)
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x) points.push_back({x + 0.5, y + 0.5, z + 0.5});
  std::shuffle(points.begin(), points.end(), std::mt19937(3));
  std::vector<std::size_t> order = mortonOrder(points, 1.0);
  REQUIRE(order.size() == points.size());
  auto block = [&](std::size_t k) {
    const Vec3& p = points[order[k]];
    return std::array<int, 3>{static_cast<int>(p[0]) / 2, static_cast<int>(p[1]) / 2, static_cast<int>(p[2]) / 2};
  };
  for (std::size_t k = 0; k < order.size(); ++k) CHECK(block(k) == block(k - k % 8));
  // Within a block, z changes fastest, then y, then x.
  CHECK(points[order[0]] == Vec3{0.5, 0.5, 0.5});
  CHECK(points[order[1]] == Vec3{0.5, 0.5, 1.5});
  CHECK(points[order[2]] == Vec3{0.5, 1.5, 0.5});
  CHECK(points[order[4]] == Vec3{1.5, 0.5, 0.5});
}

TEST_CASE("the nearest node searched from a hint is the one the shells find", "[mesh]") {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Node> nodes;
  for (int i = 0; i < 2000; ++i) nodes.push_back({{10 * unit(random), 10 * unit(random), 10 * unit(random)}});
  NodeGrid grid(nodes, 0.8);
  // A run of close points, each searched from the answer before, and
  // points far from their hint (the shells then decide).
  std::uint32_t last = grid.nearest({0, 0, 0});
  for (int i = 0; i < 500; ++i) {
    Vec3 p{0.02 * i, 5 + 2 * std::sin(0.1 * i), 5 + 2 * std::cos(0.1 * i)};
    std::uint32_t fromHint = grid.nearest(p, last);
    CHECK(fromHint == grid.nearest(p));
    last = fromHint;
    Vec3 q{10 * unit(random), 10 * unit(random), 10 * unit(random)};
    CHECK(grid.nearest(q, static_cast<std::uint32_t>(i)) == grid.nearest(q));
  }
}

TEST_CASE("the Delaunay tets come with the neighbours their faces give", "[mesh]") {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Vec3> points;
  for (int i = 0; i < 500; ++i) points.push_back({unit(random), unit(random), unit(random)});
  DelaunayTets delaunay = delaunayTets(points);
  REQUIRE(delaunay.tets.size() > 2000);
  for (const Tet& t : delaunay.tets)
    CHECK(signedVolume(points[t[0]], points[t[1]], points[t[2]], points[t[3]]) > 0);
  CHECK(delaunay.neighbours == tetNeighbours(delaunay.tets));
}

TEST_CASE("nodes are distributed with the corners fixed, the same for the same seed", "[mesh]") {
  Domain d = boxDomain(10, 20, 30, 2);
  VtmOptions o;
  o.nodes = 500;
  auto a = distributeNodes(d, o);
  auto b = distributeNodes(d, o);
  o.seed = 2;
  auto c = distributeNodes(d, o);
  CHECK(a.size() == Approx(500).margin(2));
  CHECK(std::count_if(a.begin(), a.end(), [](const Node& n) { return n.fixed && n.kind == NodeKind::Corner; }) == 8);
  // The free nodes: seeds on the boundary (boundary samples, no two closer
  // than about the spacing), the rest inside, most of them away from it.
  std::vector<Vec3> seeds;
  std::size_t deep = 0, inner = 0;
  for (const Node& n : a) {
    if (n.fixed) continue;
    double depth = d.closestBoundaryPoint(n.p).distance;
    if (depth < 1e-9) {
      seeds.push_back(n.p);
      continue;
    }
    CHECK(d.inside(n.p));
    ++inner;
    if (depth > 1) ++deep;
  }
  double closest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < seeds.size(); ++i)
    for (std::size_t j = i + 1; j < seeds.size(); ++j) closest = std::min(closest, distance(seeds[i], seeds[j]));
  CHECK(seeds.size() > 150);
  CHECK(seeds.size() < 350);
  CHECK(closest > 0.5 * nodeSpacing(6000, 500));
  CHECK(deep > inner / 2);
  REQUIRE(a.size() == b.size());
  bool same = true, differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) same = same && a[i].p == b[i].p;
  for (std::size_t i = 0; i < std::min(a.size(), c.size()); ++i) differs = differs || a[i].p != c[i].p;
  CHECK(same);
  CHECK(differs);
}

TEST_CASE("a plate under two spacings thick keeps a layer of interior nodes", "[mesh]") {
  // 1.8 spacings thick (the bed's boards at 73,000 nodes): without boundary
  // seeds the sample pulls would make most nodes boundary nodes and leave
  // the middle layer nearly empty; the ideal is three equal layers
  // (docs/decisions/0001).
  Domain d = boxDomain(300, 300, 20, 11);
  VtmOptions o;
  o.nodes = 2700;
  auto optimised = optimiseNodes(d, distributeNodes(d, o), o, uniformOf(d, o));
  std::size_t interior = 0, middle = 0;
  for (const Node& n : optimised.nodes) {
    if (n.kind != NodeKind::Interior) continue;
    ++interior;
    if (std::abs(n.p[2] - 10) < 3) ++middle;
  }
  CHECK(static_cast<double>(interior) > 0.25 * static_cast<double>(optimised.nodes.size()));
  CHECK(static_cast<double>(middle) > 0.9 * static_cast<double>(interior));
}

TEST_CASE("a node pulled by samples of several model edges is split, one node per edge", "[mesh]") {
  // A long thin bar: the one free node in its middle is the nearest node of
  // the samples of all four long edges there.
  Domain d = boxDomain(20, 2, 2, 1);
  std::vector<Node> nodes;
  for (const Vec3& c : d.corners()) nodes.push_back({c, NodeKind::Corner, true});
  nodes.push_back({{10, 1, 1}});

  auto hanging = nodes;
  CHECK(boundaryPhase(d, hanging, false) == 0);
  CHECK(hanging.size() == 9);
  CHECK(hanging.back().kind == NodeKind::Edge);

  CHECK(boundaryPhase(d, nodes, true) == 3);
  REQUIRE(nodes.size() == 12);
  std::set<std::uint32_t> edges;
  for (std::size_t i = 8; i < nodes.size(); ++i) {
    const Node& n = nodes[i];
    CHECK(n.kind == NodeKind::Edge);
    edges.insert(n.entity);
    const auto& curve = d.boundary().curves[n.entity];
    const auto& pts = d.boundary().points;
    CHECK(distanceToLine(n.p, pts[curve.points.front()], pts[curve.points.back()]) == Approx(0).margin(1e-9));
  }
  CHECK(edges.size() == 4);
}

TEST_CASE("the node spacing and the node count are inverse", "[mesh]") {
  double h = nodeSpacing(1e6, 15000);
  CHECK(nodesForSpacing(1e6, h) == 15000);
}

TEST_CASE("a nearly flat control tet does not contain points far from it", "[mesh]") {
  // A large tet sets the box (and so the volume tolerance); the second is the
  // nearly flat, nearly collinear tet TetGen left along the table's leg.
  std::vector<Vec3> points{{0, 0, 0},           {120, 0, 0},          {0, 80, 0},          {0, 0, 78},
                           {113.021, 5.28445, 21.1272}, {113.118, 5.67543, 21.1248}, {113.05, 5.4417, 21.1273},
                           {113.071, 5.52284, 21.1273}};
  std::vector<Tet> tets{{0, 1, 2, 3}, {4, 5, 6, 7}};
  for (Tet& t : tets)
    if (signedVolume(points[t[0]], points[t[1]], points[t[2]], points[t[3]]) < 0) std::swap(t[0], t[1]);
  ControlMesh control(points, tets);
  CHECK(control.contains({10, 10, 10}));
  CHECK_FALSE(control.contains({114, 9, 21.1}));   // in the air, 3.5 from the flat tet
  CHECK_FALSE(control.contains({113.6, 5.6, 21.1}));
  CHECK(control.contains({113.05, 5.4417, 21.1273}));  // its own vertex
}

TEST_CASE("of a fixed and a free node at the same place the fixed one stays", "[mesh][remesh]") {
  Domain d = boxDomain(10, 20, 30, 2);
  VtmOptions o;
  o.nodes = 500;
  o.iterations = 1;
  auto nodes = distributeNodes(d, o);
  // An interior node fixed, and a free node at the same place before and
  // after it in the array: whichever CGAL keeps, the fixed one must stay.
  std::size_t k = nodes.size() / 2;
  nodes[k].fixed = true;
  Vec3 at = nodes[k].p;
  nodes.insert(nodes.begin() + static_cast<long>(k), Node{at, NodeKind::Interior, false, UINT32_MAX});
  nodes.push_back(Node{at, NodeKind::Interior, false, UINT32_MAX});
  auto optimised = optimiseNodes(d, nodes, o, uniformOf(d, o));
  std::size_t fixedThere = 0, freeThere = 0;
  for (const Node& n : optimised.nodes) {
    if (n.p != at) continue;
    (n.fixed ? fixedThere : freeThere)++;
  }
  CHECK(fixedThere == 1);
  CHECK(freeThere == 0);
}

TEST_CASE("nodes at the same place after the last boundary phase are kept once", "[mesh]") {
  Domain d = boxDomain(10, 20, 30, 2);
  VtmOptions o;
  o.nodes = 500;
  o.iterations = 0;  // only the last boundary phase and projection
  auto nodes = distributeNodes(d, o);
  Vec3 centre{5, 10, 15};
  nodes.push_back(Node{centre, NodeKind::Interior, false, UINT32_MAX});
  nodes.push_back(Node{centre, NodeKind::Interior, false, UINT32_MAX});
  auto optimised = optimiseNodes(d, nodes, o, uniformOf(d, o));
  CHECK(optimised.nodes.size() == nodes.size() - 1);
  CHECK(std::count_if(optimised.nodes.begin(), optimised.nodes.end(), [&](const Node& n) { return n.p == centre; }) == 1);
}

TEST_CASE("only the samples a local optimisation marks pull, and its expansion runs after the iterations it names",
          "[mesh][remesh]") {
  Domain d = boxDomain(10, 20, 30, 2);
  VtmOptions o;
  o.nodes = 500;
  o.iterations = 3;
  auto nodes = distributeNodes(d, o);
  auto boundaryCount = [](const std::vector<Node>& ns) {
    return std::count_if(ns.begin(), ns.end(), [](const Node& n) { return !n.fixed && isBoundary(n.kind); });
  };
  CHECK(boundaryCount(optimiseNodes(d, nodes, o, uniformOf(d, o)).nodes) > 100);

  LocalOptimisation none;
  none.faceSamples.assign(d.faceSamples().size(), false);
  none.edgeSamples.assign(d.edgeSamples().size(), false);
  int calls = 0;
  bool tetsOfTheNodes = true;  // the interior step's Delaunay tets, over the nodes given
  none.expansions = {1, 3};
  none.expand = [&](std::vector<Node>& current, const std::vector<Tet>& delaunay) {
    ++calls;
    std::vector<bool> used(current.size(), false);
    for (const Tet& t : delaunay)
      for (std::uint32_t v : t) {
        tetsOfTheNodes = tetsOfTheNodes && v < current.size();
        if (v < current.size()) used[v] = true;
      }
    tetsOfTheNodes = tetsOfTheNodes && std::count(used.begin(), used.end(), true) == static_cast<long>(current.size());
  };
  CHECK(boundaryCount(optimiseNodes(d, nodes, o, uniformOf(d, o), {}, none).nodes) == 0);
  CHECK(calls == 2);
  CHECK(tetsOfTheNodes);
}
