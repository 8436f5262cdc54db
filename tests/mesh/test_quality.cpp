#include <catch2/catch.hpp>
#include <cmath>

#include "mesh/quality.hpp"

using namespace featc::mesh;

TEST_CASE("the regular tetrahedron has volume-length ratio 1 and dihedral angles of 70.53 degrees", "[mesh]") {
  Vec3 a{1, 1, 1}, b{1, -1, -1}, c{-1, 1, -1}, d{-1, -1, 1};
  if (signedVolume(a, b, c, d) < 0) std::swap(a, b);
  CHECK(volumeLengthRatio(a, b, c, d) == Approx(1.0));
  auto [lo, hi] = dihedralRange(a, b, c, d);
  CHECK(lo == Approx(70.5288).epsilon(1e-4));
  CHECK(hi == Approx(70.5288).epsilon(1e-4));
}

TEST_CASE("a cube corner's tetrahedron has dihedral angles from 54.74 to 90 degrees", "[mesh]") {
  // Right angles along the three axes' edges; acos(1/sqrt 3) where the
  // slanted face meets the others.
  auto [lo, hi] = dihedralRange({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1});
  CHECK(lo == Approx(54.7356).epsilon(1e-4));
  CHECK(hi == Approx(90.0).epsilon(1e-9));
}

TEST_CASE("a flat tetrahedron has volume-length ratio 0 and an inverted one a negative ratio", "[mesh]") {
  Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0}, d{1, 1, 0};
  CHECK(volumeLengthRatio(a, b, c, d) == Approx(0.0).margin(1e-12));
  CHECK(volumeLengthRatio(a, b, c, Vec3{0, 0, -1}) < 0);
}

TEST_CASE("the quality report gives min, 1st percentile, mean, volume and histograms", "[mesh]") {
  std::vector<Vec3> p{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  std::vector<Tet> tets{{0, 1, 2, 3}};
  QualityReport r = qualityOf(p, tets);
  CHECK(r.elements == 1);
  CHECK(r.volume == Approx(1.0 / 6));
  CHECK(r.qMin == r.qP1);
  CHECK(r.qMean == Approx(r.qMin));
  std::size_t total = 0;
  for (auto n : r.qHistogram) total += n;
  CHECK(total == 1);
}
