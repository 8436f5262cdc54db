#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <random>

#include "mesh/quality.hpp"

using namespace featc;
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

TEST_CASE("the quality report's dihedral extremes and bins are those of each element's angles", "[mesh]") {
  // Random tets, and ones whose angles lie on a bin edge (a right angle: the
  // cube corner) or a hair off it.
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Vec3> p;
  std::vector<Tet> tets;
  auto add = [&](const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
    std::uint32_t i = static_cast<std::uint32_t>(p.size());
    p.insert(p.end(), {a, b, c, d});
    tets.push_back({i, i + 1, i + 2, i + 3});
  };
  for (int k = 0; k < 2000; ++k)
    add({unit(random), unit(random), unit(random)}, {unit(random), unit(random), unit(random)},
        {unit(random), unit(random), unit(random)}, {unit(random), unit(random), unit(random)});
  for (double tilt : {0.0, 1e-12, -1e-12, 1e-9, -1e-9}) add({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {tilt, 0, 1});
  add({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0});  // flat
  std::array<std::size_t, 18> bins{};
  double least = 180, most = 0;
  for (const Tet& t : tets) {
    auto [lo, hi] = dihedralRange(p[t[0]], p[t[1]], p[t[2]], p[t[3]]);
    least = std::min(least, lo);
    most = std::max(most, hi);
    ++bins[std::clamp(static_cast<int>(lo / 10), 0, 17)];
    ++bins[std::clamp(static_cast<int>(hi / 10), 0, 17)];
  }
  QualityReport r = qualityOf(p, tets);
  CHECK(r.dihedralHistogram == bins);
  CHECK(r.dihedralMin == least);
  CHECK(r.dihedralMax == most);
  tets.pop_back();  // without the flat one
  QualityReport solid = qualityOf(p, tets);
  CHECK(solid.dihedralMin > 0);
  CHECK(solid.dihedralMax < 180);
}
