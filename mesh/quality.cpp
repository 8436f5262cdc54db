#include "mesh/quality.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

namespace featc::mesh {

namespace {

// volumeLengthRatio of the tet whose signed volume is `volume`. The six
// edges are summed in place, the corners never copied: the improvement asks
// for it millions of times.
double ratioOfVolume(double volume, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  auto squared = [](const Vec3& p, const Vec3& q) {
    Vec3 e = q - p;
    return dot(e, e);
  };
  double sum = squared(a, b) + squared(a, c) + squared(a, d) + squared(b, c) + squared(b, d) + squared(c, d);
  double lrms = std::sqrt(sum / 6.0);
  if (lrms == 0) return 0;
  return 6.0 * std::numbers::sqrt2 * volume / (lrms * lrms * lrms);
}

}  // namespace

double volumeLengthRatio(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return ratioOfVolume(signedVolume(a, b, c, d), a, b, c, d);
}

namespace {

// The least and the most cosine of the tet's six pairs of outward face
// normals, or nothing when a face is degenerate (dihedral angles 0 and 180°).
// The dihedral angle (180° less the normals' angle) rises with the cosine.
std::optional<std::array<double, 2>> normalCosineRange(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const std::array<const Vec3*, 4> p{&a, &b, &c, &d};  // not copied: qualityOf asks for every tet
  // Outward normal of the face opposite vertex k.
  std::array<Vec3, 4> n;
  for (int k = 0; k < 4; ++k) {
    const Vec3& u = *p[(k + 1) % 4];
    const Vec3& v = *p[(k + 2) % 4];
    const Vec3& w = *p[(k + 3) % 4];
    Vec3 m = cross(v - u, w - u);
    double len = norm(m);
    if (len == 0) return std::nullopt;
    m = (1 / len) * m;
    if (dot(m, *p[k] - u) > 0) m = -1 * m;
    n[k] = m;
  }
  double most = -1, least = 1;
  for (int k = 0; k < 4; ++k)
    for (int l = k + 1; l < 4; ++l) {
      double cosine = std::clamp(dot(n[k], n[l]), -1.0, 1.0);
      most = std::max(most, cosine);
      least = std::min(least, cosine);
    }
  return std::array<double, 2>{least, most};
}

double dihedralOfCosine(double cosine) { return 180.0 - std::acos(cosine) * 180.0 / std::numbers::pi; }

constexpr int kDihedralBins = 18;  // of 10°

int binOfDihedral(double degrees) { return std::clamp(static_cast<int>(degrees / 10), 0, kDihedralBins - 1); }

// The cosines of the bin edges (10°, 20°, ... 170°), rising.
using BinEdges = std::array<double, kDihedralBins - 1>;
const BinEdges& binEdges() {
  static const BinEdges edges = [] {
    BinEdges e{};
    for (int k = 1; k < kDihedralBins; ++k) e[k - 1] = -std::cos(10.0 * k * std::numbers::pi / 180.0);
    return e;
  }();
  return edges;
}

// binOfDihedral(dihedralOfCosine(cosine)) without an arc cosine: the bin is
// the number of bin edges whose cosine is at most this one. Within 1e-9 of
// an edge's cosine (some 3e-7°) the angle decides, so that the bins are
// those of the angles to the last bit.
int binOfCosineByEdges(double cosine) {
  const BinEdges& edges = binEdges();
  // Counted without branches: a binary search mispredicted most of its
  // steps, on cosines that come in no order.
  int bin = 0;
  for (double edge : edges) bin += edge <= cosine;
  bool nearEdge = (bin < kDihedralBins - 1 && edges[bin] - cosine < 1e-9) || (bin > 0 && cosine - edges[bin - 1] < 1e-9);
  if (nearEdge) return binOfDihedral(dihedralOfCosine(cosine));
  return bin;
}

// binOfCosineByEdges looked up: [-1, 1] in equal slices, each holding its
// cosines' bin, or -1 where an edge lies within a slice of it (so that a
// slice index one off by rounding still holds the same bin). The report
// asks for two bins per element.
constexpr int kCosineSlices = 4096;
int binOfCosine(double cosine) {
  static const std::array<int, kCosineSlices> slices = [] {
    std::array<int, kCosineSlices> bins{};
    double width = 2.0 / kCosineSlices;
    for (int s = 0; s < kCosineSlices; ++s) {
      double lo = -1 + s * width, hi = lo + width;
      bool edgeNear = false;
      for (double edge : binEdges()) edgeNear = edgeNear || (edge >= lo - width && edge <= hi + width);
      bins[s] = edgeNear ? -1 : binOfCosineByEdges(lo + 0.5 * width);
    }
    return bins;
  }();
  int s = std::clamp(static_cast<int>((cosine + 1) * (kCosineSlices / 2)), 0, kCosineSlices - 1);
  return slices[s] >= 0 ? slices[s] : binOfCosineByEdges(cosine);
}

}  // namespace

std::array<double, 2> dihedralRange(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  auto cosines = normalCosineRange(a, b, c, d);
  if (!cosines) return {0, 180};
  return {dihedralOfCosine((*cosines)[0]), dihedralOfCosine((*cosines)[1])};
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
  // The extreme angles come from the extreme cosines: two arc cosines per
  // mesh, not per element.
  double leastCosine = 1, mostCosine = -1;
  bool flat = false;
  double sum = 0;
  for (const Tet& t : tets) {
    const Vec3 &a = points[t[0]], &b = points[t[1]], &c = points[t[2]], &d = points[t[3]];
    double volume = signedVolume(a, b, c, d);
    double value = ratioOfVolume(volume, a, b, c, d);
    q.push_back(value);
    sum += value;
    r.volume += volume;
    if (value < 0.1) ++r.below01;
    int bin = std::clamp(static_cast<int>(value * 20), 0, 19);
    ++r.qHistogram[bin];
    auto cosines = normalCosineRange(a, b, c, d);
    if (!cosines) {
      flat = true;
      ++r.dihedralHistogram[binOfDihedral(0)];
      ++r.dihedralHistogram[binOfDihedral(180)];
      continue;
    }
    auto [least, most] = *cosines;
    leastCosine = std::min(leastCosine, least);
    mostCosine = std::max(mostCosine, most);
    ++r.dihedralHistogram[binOfCosine(least)];
    ++r.dihedralHistogram[binOfCosine(most)];
  }
  r.dihedralMin = flat ? 0 : dihedralOfCosine(leastCosine);
  r.dihedralMax = flat ? 180 : dihedralOfCosine(mostCosine);
  r.qMean = sum / static_cast<double>(q.size());
  std::size_t p1 = q.size() / 100;
  std::nth_element(q.begin(), q.begin() + static_cast<std::ptrdiff_t>(p1), q.end());
  r.qP1 = q[p1];
  r.qMin = *std::min_element(q.begin(), q.begin() + static_cast<std::ptrdiff_t>(p1) + 1);
  return r;
}

}  // namespace featc::mesh
