// The expansion of the free set of a remesh's local optimisation (thesis
// 6.6) on hand-made tets.
#include <catch2/catch.hpp>

#include <set>
#include <vector>

#include "mesh/detail/free_set.hpp"

using namespace featc;
using namespace featc::mesh;

namespace {

// Nodes 0..n-1 of the given kinds, fixed unless listed free.
std::vector<Node> nodesOf(const std::vector<NodeKind>& kinds, const std::set<std::uint32_t>& free) {
  std::vector<Node> nodes;
  for (std::uint32_t i = 0; i < kinds.size(); ++i)
    nodes.push_back({{static_cast<double>(i), 0, 0}, kinds[i], !free.count(i), UINT32_MAX});
  return nodes;
}

std::set<std::uint32_t> freeOf(const std::vector<Node>& nodes) {
  std::set<std::uint32_t> free;
  for (std::uint32_t i = 0; i < nodes.size(); ++i)
    if (!nodes[i].fixed) free.insert(i);
  return free;
}

constexpr NodeKind I = NodeKind::Interior, F = NodeKind::Face, C = NodeKind::Corner;

}  // namespace

TEST_CASE("expanding the free set frees one layer of neighbours, never a corner", "[mesh][remesh]") {
  // Two tets sharing the face 1-2-3; node 0 free; node 4 only in the second.
  auto nodes = nodesOf({I, I, I, C, I}, {0});
  std::vector<Tet> tets{{0, 1, 2, 3}, {1, 2, 3, 4}};
  CHECK(expandFreeSet(nodes, tets) == 2);
  CHECK(freeOf(nodes) == std::set<std::uint32_t>{0, 1, 2});
  // The next layer: node 4 (the corner 3 stays fixed).
  CHECK(expandFreeSet(nodes, tets) == 1);
  CHECK(freeOf(nodes) == std::set<std::uint32_t>{0, 1, 2, 4});
  CHECK(expandFreeSet(nodes, tets) == 0);
}

TEST_CASE("a boundary-to-boundary step needs a common interior neighbour", "[mesh][remesh]") {
  // Face nodes 0 (free) and 1 (fixed) share only boundary neighbours in the
  // first tet set: the step 0-1 may cross the outside, so it is not taken.
  {
    auto nodes = nodesOf({F, F, F, F}, {0});
    std::vector<Tet> tets{{0, 1, 2, 3}};
    CHECK(expandFreeSet(nodes, tets) == 0);
    CHECK(freeOf(nodes) == std::set<std::uint32_t>{0});
  }
  // With interior node 4 joined to both, it is.
  {
    auto nodes = nodesOf({F, F, F, F, I}, {0});
    std::vector<Tet> tets{{0, 1, 2, 3}, {0, 1, 2, 4}};
    CHECK(expandFreeSet(nodes, tets) == 3);  // 1 and 2 through 4, and 4 itself
    CHECK(freeOf(nodes) == std::set<std::uint32_t>{0, 1, 2, 4});
  }
}
