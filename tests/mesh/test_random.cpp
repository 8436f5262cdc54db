// The meshers' random numbers are the same on every compiler and library:
// they are checked against splitmix64's published outputs, not against what
// this build happens to draw.
#include <catch2/catch.hpp>

#include <cmath>

#include "mesh/detail/scramble.hpp"

using namespace featc;
using namespace featc::mesh;

TEST_CASE("scrambled numbers are splitmix64's outputs", "[mesh][random]") {
  // splitmix64 from state 0 yields 0xe220a8397b1dcdaf, then 0x6e789e6aa1b965f4:
  // its state grows by the golden ratio before each mix, as (seed + 1) does here.
  CHECK(scrambled(0, 0) == 0xe220a8397b1dcdafULL);
  CHECK(scrambled(0, 1) == 0x6e789e6aa1b965f4ULL);
}

TEST_CASE("a unit random stream draws the top 53 bits of each scrambled index", "[mesh][random]") {
  UnitRandom unit(0);
  CHECK(unit() == static_cast<double>(0xe220a8397b1dcdafULL >> 11) * 0x1.0p-53);
  CHECK(unit() == static_cast<double>(scrambled(1, 0) >> 11) * 0x1.0p-53);
  UnitRandom again(0), other(1);
  CHECK(again() == static_cast<double>(0xe220a8397b1dcdafULL >> 11) * 0x1.0p-53);
  CHECK(other() != again());
}

TEST_CASE("random directions are unit vectors spread over the sphere", "[mesh][random]") {
  Vec3 sum{0, 0, 0};
  constexpr int kCount = 20000;
  for (int i = 0; i < kCount; ++i) {
    Vec3 d = randomDirection(static_cast<std::uint64_t>(i), 7);
    REQUIRE(norm(d) == Approx(1.0).epsilon(1e-12));
    sum = sum + d;
  }
  // The mean of n uniform unit vectors has a standard deviation of 1/sqrt(3n) per axis.
  for (int k = 0; k < 3; ++k) CHECK(std::abs(sum[k] / kCount) < 5 / std::sqrt(3.0 * kCount));
}
