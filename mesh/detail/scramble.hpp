// Random numbers drawn from a hash of an index and the seed: the remesher's
// fill and count matching draw them for points they may never keep, which a
// generator's state would make cost as much as the tests of those points.
// They use integer arithmetic, IEEE division and sqrt alone, so that a seed
// gives the same mesh with every compiler and library (the algorithms of
// std::uniform_real_distribution and of std::cos are the library's to choose).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include "base/geometry.hpp"

namespace featc::mesh {

// Splitmix64 of i and the seed: random bits that need no generator's state.
inline std::uint64_t scrambled(std::uint64_t i, std::uint32_t seed) {
  std::uint64_t z = i + (static_cast<std::uint64_t>(seed) + 1) * 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Three numbers in [0, 1) for grid cell `cell`, scrambled from the cell and
// the seed. Every cell of the box draws its point before the queries tell
// whether it lies in a newcell; a generator's draws cost as much as them.
inline std::array<double, 3> cellFractions(std::uint64_t cell, std::uint32_t seed) {
  std::uint64_t z = scrambled(cell, seed);
  constexpr std::uint64_t kBits = (1ULL << 21) - 1;
  constexpr double kScale = 1.0 / (1ULL << 21);
  return {static_cast<double>(z >> 43) * kScale, static_cast<double>((z >> 22) & kBits) * kScale,
          static_cast<double>((z >> 1) & kBits) * kScale};
}

// A unit vector drawn from a hash of i and `seed`: the first point of the
// cube [-1, 1)^3 that lies in the unit ball (and not at its centre), of
// `scrambled(i, seed)` hashed again, as that orders the nodes it is drawn for.
inline Vec3 randomDirection(std::uint64_t i, std::uint32_t seed) {
  for (std::uint64_t draw = scrambled(i, seed);; draw = scrambled(draw, seed)) {
    std::array<double, 3> f = cellFractions(draw, seed);
    Vec3 v{2 * f[0] - 1, 2 * f[1] - 1, 2 * f[2] - 1};
    double squared = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    if (squared > 1e-6 && squared <= 1) return (1 / std::sqrt(squared)) * v;
  }
}

// A stream of numbers in [0, 1) from a seed: the k-th is the top 53 bits of
// `scrambled(k, seed)`.
class UnitRandom {
 public:
  explicit UnitRandom(std::uint32_t seed) : seed_(seed) {}
  double operator()() { return static_cast<double>(scrambled(next_++, seed_) >> 11) * 0x1.0p-53; }

 private:
  std::uint32_t seed_;
  std::uint64_t next_ = 0;
};

}  // namespace featc::mesh
