#include "mesh/quality.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace featc::mesh {

double volumeLengthRatio(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  double sum = 0;
  for (const auto& [p, q] : {std::pair{a, b}, {a, c}, {a, d}, {b, c}, {b, d}, {c, d}}) {
    Vec3 e = q - p;
    sum += dot(e, e);
  }
  double lrms = std::sqrt(sum / 6.0);
  if (lrms == 0) return 0;
  return 6.0 * std::numbers::sqrt2 * signedVolume(a, b, c, d) / (lrms * lrms * lrms);
}

std::array<double, 2> dihedralRange(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const std::array<Vec3, 4> p{a, b, c, d};
  // Outward normal of the face opposite vertex k.
  std::array<Vec3, 4> n;
  for (int k = 0; k < 4; ++k) {
    const Vec3& u = p[(k + 1) % 4];
    const Vec3& v = p[(k + 2) % 4];
    const Vec3& w = p[(k + 3) % 4];
    Vec3 m = cross(v - u, w - u);
    double len = norm(m);
    if (len == 0) return {0, 180};
    m = (1 / len) * m;
    if (dot(m, p[k] - u) > 0) m = -1 * m;
    n[k] = m;
  }
  // The angle (180° less the normals' angle) rises with the normals'
  // cosine: two arc cosines per element instead of six.
  double most = -1, least = 1;
  for (int k = 0; k < 4; ++k)
    for (int l = k + 1; l < 4; ++l) {
      double cosine = std::clamp(dot(n[k], n[l]), -1.0, 1.0);
      most = std::max(most, cosine);
      least = std::min(least, cosine);
    }
  auto angle = [](double cosine) { return 180.0 - std::acos(cosine) * 180.0 / std::numbers::pi; };
  return {angle(least), angle(most)};
}

double tetQuality(const std::vector<Vec3>& points, const Tet& t) {
  return volumeLengthRatio(points[t[0]], points[t[1]], points[t[2]], points[t[3]]);
}

double triangleQuality(const Vec3& a, const Vec3& b, const Vec3& c) {
  double lengths2 = dot(b - a, b - a) + dot(c - b, c - b) + dot(a - c, a - c);
  if (lengths2 <= 0) return 0;
  return 4 * std::sqrt(3.0) * (norm(cross(b - a, c - a)) / 2) / lengths2;
}

QualityReport qualityOf(const std::vector<Vec3>& points, const std::vector<Tet>& tets) {
  QualityReport r;
  r.elements = tets.size();
  if (tets.empty()) return r;
  std::vector<double> q;
  q.reserve(tets.size());
  r.dihedralMin = 180;
  r.dihedralMax = 0;
  double sum = 0;
  for (const Tet& t : tets) {
    const Vec3 &a = points[t[0]], &b = points[t[1]], &c = points[t[2]], &d = points[t[3]];
    double value = volumeLengthRatio(a, b, c, d);
    q.push_back(value);
    sum += value;
    r.volume += signedVolume(a, b, c, d);
    if (value < 0.1) ++r.below01;
    int bin = std::clamp(static_cast<int>(value * 20), 0, 19);
    ++r.qHistogram[bin];
    auto [lo, hi] = dihedralRange(a, b, c, d);
    r.dihedralMin = std::min(r.dihedralMin, lo);
    r.dihedralMax = std::max(r.dihedralMax, hi);
    ++r.dihedralHistogram[std::clamp(static_cast<int>(lo / 10), 0, 17)];
    ++r.dihedralHistogram[std::clamp(static_cast<int>(hi / 10), 0, 17)];
  }
  r.qMean = sum / static_cast<double>(q.size());
  std::size_t p1 = q.size() / 100;
  std::nth_element(q.begin(), q.begin() + static_cast<std::ptrdiff_t>(p1), q.end());
  r.qP1 = q[p1];
  r.qMin = *std::min_element(q.begin(), q.begin() + static_cast<std::ptrdiff_t>(p1) + 1);
  return r;
}

}  // namespace featc::mesh
