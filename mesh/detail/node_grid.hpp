// Uniform bucket grids of points, shared by the optimisation loop
// (mesh/detail/vtm.cpp) and remeshing (mesh/remesh.cpp and its stages in
// mesh/detail/). Internal to mesh/.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

#include "mesh/detail/vtm.hpp"
#include "mesh/types.hpp"

namespace featc::mesh {

// A uniform grid of buckets over a box (cells clamped at its sides).
struct Buckets {
  Vec3 origin{0, 0, 0};
  double cell = 1;
  std::array<std::size_t, 3> n{1, 1, 1};
  std::array<std::size_t, 3> at(const Vec3& p) const {
    std::array<std::size_t, 3> c{};
    for (int j = 0; j < 3; ++j) {
      double k = std::floor((p[j] - origin[j]) / cell);
      c[j] = static_cast<std::size_t>(std::clamp(k, 0.0, static_cast<double>(n[j] - 1)));
    }
    return c;
  }
  std::size_t index(const std::array<std::size_t, 3>& c) const { return (c[2] * n[1] + c[1]) * n[0] + c[0]; }
  std::size_t count() const { return n[0] * n[1] * n[2]; }
  // Visits the buckets of the 3×3×3 block around p's cell.
  template <class Visit>
  void around(const Vec3& p, Visit visit) const {
    auto c = at(p);
    for (std::size_t z = c[2] ? c[2] - 1 : 0; z <= std::min(c[2] + 1, n[2] - 1); ++z)
      for (std::size_t y = c[1] ? c[1] - 1 : 0; y <= std::min(c[1] + 1, n[1] - 1); ++y)
        for (std::size_t x = c[0] ? c[0] - 1 : 0; x <= std::min(c[0] + 1, n[0] - 1); ++x) visit(index({x, y, z}));
  }
};

inline Buckets bucketsOver(const Box3& box, double cell) {
  Buckets b;
  b.origin = box.min;
  b.cell = cell;
  for (int j = 0; j < 3; ++j) b.n[j] = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(box.size()[j] / cell)));
  return b;
}

// A growing set of points, by the buckets of a grid over a box: only the
// buckets that hold points are stored (a layer along the boundary of a large
// box holds few). Asked about radii up to the bucket size.
class SparsePoints {
 public:
  SparsePoints(const Box3& box, double cell) : grid_(bucketsOver(box, cell)) {}
  void add(const Vec3& p) { buckets_[grid_.index(grid_.at(p))].push_back(p); }
  // Whether a point of the set lies closer than r to p.
  bool anyCloser(const Vec3& p, double r) const {
    bool found = false;
    grid_.around(p, [&](std::size_t b) {
      auto bucket = buckets_.find(b);
      if (bucket == buckets_.end()) return;
      for (const Vec3& q : bucket->second) found = found || distance(p, q) < r;
    });
    return found;
  }

 private:
  Buckets grid_;
  std::unordered_map<std::size_t, std::vector<Vec3>> buckets_;
};

// The nodes in a uniform grid of cells about the node spacing, for nearest
// node and radius queries: exact, and much cheaper than CGAL's
// nearest_vertex walk, which is what the boundary phase spent its time in
// (thin boards put 14 samples on each node). Bucket b holds
// members_[start_[b] .. start_[b + 1]), in index order.
class NodeGrid {
 public:
  // Cells of `cell` over the nodes and, when given, `box`.
  NodeGrid(const std::vector<Node>& nodes, double cell, const std::optional<Box3>& box = std::nullopt)
      : nodes_(nodes) {
    std::optional<Box3> over = box;
    for (const Node& n : nodes) {
      if (!over) over = Box3{n.p, n.p};
      for (int j = 0; j < 3; ++j) {
        over->min[j] = std::min(over->min[j], n.p[j]);
        over->max[j] = std::max(over->max[j], n.p[j]);
      }
    }
    grid_ = bucketsOver(over.value_or(Box3{}), cell);
    start_.assign(grid_.count() + 1, 0);
    std::vector<std::size_t> cellOf(nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i) ++start_[(cellOf[i] = grid_.index(grid_.at(nodes[i].p))) + 1];
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    members_.resize(nodes.size());
    std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < nodes.size(); ++i) members_[fill[cellOf[i]]++] = static_cast<std::uint32_t>(i);
  }

  // The nearest node to p (the first in index order among equally near).
  // The cells search outwards in shells until the nearest node found is
  // closer than any unsearched cell.
  std::uint32_t nearest(const Vec3& p) const {
    auto c = grid_.at(p);
    std::uint32_t best = 0;
    double bestDistance = std::numeric_limits<double>::infinity();
    std::size_t reach = *std::max_element(grid_.n.begin(), grid_.n.end());
    for (std::size_t r = 0; r <= reach; ++r) {
      forShell(c, r, [&](std::size_t cell) { nearestIn(cell, p, best, bestDistance); });
      // Every node in a farther shell is at least r cells away from p.
      double bound = static_cast<double>(r) * grid_.cell;
      if (bestDistance <= bound * bound) break;
    }
    return best;
  }

  // The same, searched among the nodes no farther from p than `hint`, a
  // node likely near it (the answer for the point before, in a run of close
  // points): a box of a few cells instead of the shells' 27 or more.
  std::uint32_t nearest(const Vec3& p, std::uint32_t hint) const {
    double r = distance(nodes_[hint].p, p) * (1 + 1e-9);
    if (!(r < grid_.cell)) return nearest(p);
    std::uint32_t best = hint;
    Vec3 toHint = nodes_[hint].p - p;
    double bestDistance = dot(toHint, toHint);
    forCellsAround(p, r, [&](std::size_t cell) {
      nearestIn(cell, p, best, bestDistance);
      return false;
    });
    return best;
  }

  // Visits each of `samples` (those `pulling` marks, when it is not empty)
  // with its nearest node. Consecutive samples lie close (they are in Morton
  // order): each search starts from the answer before.
  template <class Visit>
  void forNearest(const std::vector<Sample>& samples, const std::vector<bool>& pulling, Visit visit) const {
    std::optional<std::uint32_t> last;
    for (std::size_t k = 0; k < samples.size(); ++k) {
      if (!pulling.empty() && !pulling[k]) continue;
      last = last ? nearest(samples[k].p, *last) : nearest(samples[k].p);
      visit(samples[k], *last);
    }
  }

  // Visits every node within r of p.
  template <class Visit>
  void within(const Vec3& p, double r, Visit visit) const {
    any(p, r, [&visit](std::uint32_t i) {
      visit(i);
      return false;
    });
  }

  // The cell of node i, and how many cells there are: for what a caller
  // keeps per cell.
  std::size_t cellOf(std::uint32_t i) const { return grid_.index(grid_.at(nodes_[i].p)); }
  std::size_t cellCount() const { return grid_.count(); }

  // Whether a cell a query within r of p visits satisfies `test` (given
  // the cell's index).
  template <class Test>
  bool anyCellAround(const Vec3& p, double r, Test test) const {
    return forCellsAround(p, r, test);
  }

  // Whether a node within r of p satisfies `test` (stops at the first).
  template <class Test>
  bool any(const Vec3& p, double r, Test test) const {
    return forCellsAround(p, r, [&](std::size_t cell) {
      for (std::uint32_t i : bucket(cell))
        if (distance(nodes_[i].p, p) <= r && test(i)) return true;
      return false;
    });
  }

 private:
  std::span<const std::uint32_t> bucket(std::size_t b) const {
    return {members_.data() + start_[b], members_.data() + start_[b + 1]};
  }

  // Visits the cells meeting the cube of half-width r about p until `visit`
  // returns true; returns whether it did.
  template <class Visit>
  bool forCellsAround(const Vec3& p, double r, Visit visit) const {
    auto lo = grid_.at(p - Vec3{r, r, r}), hi = grid_.at(p + Vec3{r, r, r});
    for (std::size_t z = lo[2]; z <= hi[2]; ++z)
      for (std::size_t y = lo[1]; y <= hi[1]; ++y)
        for (std::size_t x = lo[0]; x <= hi[0]; ++x)
          if (visit(grid_.index({x, y, z}))) return true;
    return false;
  }

  // The node of `cell` nearer to p than `best`, if any, becomes `best` (of
  // equally near nodes the first in index order).
  void nearestIn(std::size_t cell, const Vec3& p, std::uint32_t& best, double& bestDistance) const {
    for (std::uint32_t i : bucket(cell)) {
      Vec3 d = nodes_[i].p - p;
      double d2 = dot(d, d);
      if (d2 < bestDistance || (d2 == bestDistance && i < best)) {
        bestDistance = d2;
        best = i;
      }
    }
  }

  // Visits the cells at Chebyshev distance exactly r from cell c.
  template <class Visit>
  void forShell(const std::array<std::size_t, 3>& c, std::size_t r, Visit visit) const {
    auto lo = [&](int j) { return c[j] >= r ? c[j] - r : 0; };
    auto hi = [&](int j) { return std::min(c[j] + r, grid_.n[j] - 1); };
    for (std::size_t z = lo(2); z <= hi(2); ++z)
      for (std::size_t y = lo(1); y <= hi(1); ++y)
        for (std::size_t x = lo(0); x <= hi(0); ++x) {
          std::size_t d = std::max({x > c[0] ? x - c[0] : c[0] - x, y > c[1] ? y - c[1] : c[1] - y,
                                    z > c[2] ? z - c[2] : c[2] - z});
          if (d == r) visit(grid_.index({x, y, z}));
        }
  }

  const std::vector<Node>& nodes_;
  Buckets grid_;
  std::vector<std::size_t> start_;
  std::vector<std::uint32_t> members_;
};

}  // namespace featc::mesh
