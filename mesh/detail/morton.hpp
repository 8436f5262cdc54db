// Z-order (Morton) codes of grid cells, for visiting points so that
// consecutive ones lie close: searches that start from the previous answer
// (the face samples' nearest nodes, the boundary patches of BoundarySearch)
// then mostly answer at once. Internal to mesh/.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "mesh/types.hpp"

namespace featc::mesh {

// Every third bit of the low 21 bits of v.
inline std::uint64_t spreadBits(std::uint64_t v) {
  v &= 0x1FFFFF;
  v = (v | v << 32) & 0x1F00000000FFFFULL;
  v = (v | v << 16) & 0x1F0000FF0000FFULL;
  v = (v | v << 8) & 0x100F00F00F00F00FULL;
  v = (v | v << 4) & 0x10C30C30C30C30C3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

// The cell's position on a Z-order curve (21 bits per axis, x highest; it
// wraps beyond 2²⁰ cells from 0).
inline std::uint64_t mortonCode(const std::array<long long, 3>& cell) {
  auto bits = [&](int axis) { return spreadBits(static_cast<std::uint64_t>(cell[axis] + (1LL << 20))); };
  return bits(0) << 2 | bits(1) << 1 | bits(2);
}

// The indices of `points` in the Morton order of their cells of size `cell`
// (ties in index order).
inline std::vector<std::size_t> mortonOrder(const std::vector<Vec3>& points, double cell) {
  std::vector<std::pair<std::uint64_t, std::size_t>> keys;
  keys.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::array<long long, 3> at{};
    for (int j = 0; j < 3; ++j) at[j] = static_cast<long long>(std::floor(points[i][j] / cell));
    keys.push_back({mortonCode(at), i});
  }
  std::sort(keys.begin(), keys.end());
  std::vector<std::size_t> order;
  order.reserve(keys.size());
  for (const auto& k : keys) order.push_back(k.second);
  return order;
}

}  // namespace featc::mesh
