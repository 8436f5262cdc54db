// The domain: boundary samples, the control mesh for inside tests, and a
// CGAL AABB tree over the boundary triangles for closest-point queries.
#include "mesh/domain.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <unordered_map>

#include "mesh/control_mesh.hpp"

namespace featc::mesh {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangles = std::vector<K::Triangle_3>;
using Primitive = CGAL::AABB_triangle_primitive<K, Triangles::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

K::Point_3 toPoint(const Vec3& p) { return {p[0], p[1], p[2]}; }
Vec3 toVec(const K::Point_3& p) { return {p.x(), p.y(), p.z()}; }

// Samples of one face falling in the same cell of a grid of the sample
// spacing merge into one, at their area-weighted centroid with their summed
// area: BRepMesh's long thin triangles would otherwise crowd the samples.
class SampleGrid {
 public:
  explicit SampleGrid(double cell) : cell_(cell) {}

  void add(const Vec3& p, double area, std::uint32_t face) {
    Key key{face, cellIndex(p[0]), cellIndex(p[1]), cellIndex(p[2])};
    Cell& c = cells_[key];
    c.sum = c.sum + area * p;
    c.area += area;
  }

  // In Morton order of the grid cells, so that consecutive samples are
  // close (the nearest-node search starts from the previous answer).
  std::vector<Sample> samples() const {
    std::vector<std::pair<std::pair<std::uint64_t, Key>, Cell>> sorted;
    sorted.reserve(cells_.size());
    for (const auto& [key, c] : cells_) sorted.push_back({{morton(key), key}, c});
    std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<Sample> out;
    out.reserve(sorted.size());
    for (const auto& [key, c] : sorted)
      if (c.area > 0) out.push_back({(1.0 / c.area) * c.sum, c.area, std::get<0>(key.second)});
    return out;
  }

 private:
  using Key = std::tuple<std::uint32_t, long long, long long, long long>;
  struct Cell {
    Vec3 sum{0, 0, 0};
    double area = 0;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      std::uint64_t h = std::get<0>(k);
      for (long long v : {std::get<1>(k), std::get<2>(k), std::get<3>(k)})
        h = h * 0x9E3779B97F4A7C15ULL ^ static_cast<std::uint64_t>(v);
      return static_cast<std::size_t>(h ^ (h >> 31));
    }
  };
  long long cellIndex(double x) const { return static_cast<long long>(std::floor(x / cell_)); }
  // The cell's position on a Z-order curve (21 bits per axis).
  static std::uint64_t morton(const Key& k) {
    std::uint64_t code = 0;
    std::array<std::uint64_t, 3> c{static_cast<std::uint64_t>(std::get<1>(k) + (1LL << 20)) & 0x1FFFFF,
                                   static_cast<std::uint64_t>(std::get<2>(k) + (1LL << 20)) & 0x1FFFFF,
                                   static_cast<std::uint64_t>(std::get<3>(k) + (1LL << 20)) & 0x1FFFFF};
    for (int bit = 20; bit >= 0; --bit)
      for (int axis = 0; axis < 3; ++axis) code = (code << 1) | ((c[axis] >> bit) & 1);
    return code;
  }

  double cell_;
  std::unordered_map<Key, Cell, KeyHash> cells_;
};

// Longest-edge bisection until every edge is at most `maxEdge`; each piece
// goes to the grid at its centroid with its area.
void sampleTriangle(const Vec3& a, const Vec3& b, const Vec3& c, double maxEdge, std::uint32_t face,
                    SampleGrid& grid) {
  double ab = distance(a, b), bc = distance(b, c), ca = distance(c, a);
  double longest = std::max({ab, bc, ca});
  if (longest <= maxEdge) {
    grid.add((1.0 / 3.0) * (a + b + c), 0.5 * norm(cross(b - a, c - a)), face);
    return;
  }
  if (longest == ab) {
    Vec3 m = 0.5 * (a + b);
    sampleTriangle(a, m, c, maxEdge, face, grid);
    sampleTriangle(m, b, c, maxEdge, face, grid);
  } else if (longest == bc) {
    Vec3 m = 0.5 * (b + c);
    sampleTriangle(a, b, m, maxEdge, face, grid);
    sampleTriangle(a, m, c, maxEdge, face, grid);
  } else {
    Vec3 m = 0.5 * (c + a);
    sampleTriangle(a, b, m, maxEdge, face, grid);
    sampleTriangle(m, b, c, maxEdge, face, grid);
  }
}

// A boundary node covers about √3/2·h² of surface (two triangles of edge
// h); its samples share that.
std::vector<Sample> faceSamplesOf(const kernel::BoundaryTriangulation& b, const DomainOptions& o) {
  double sampleArea = std::sqrt(3.0) / 2.0 * o.spacing * o.spacing / o.samplesPerBoundaryNode;
  double cell = std::sqrt(sampleArea);
  SampleGrid grid(cell);
  for (std::size_t i = 0; i < b.triangles.size(); ++i) {
    const auto& t = b.triangles[i];
    sampleTriangle(b.points[t[0]], b.points[t[1]], b.points[t[2]], cell, b.triangleFace[i], grid);
  }
  return grid.samples();
}

std::vector<Sample> edgeSamplesOf(const kernel::BoundaryTriangulation& b, const DomainOptions& o) {
  double maxLength = o.spacing / o.samplesPerBoundaryNode;
  std::vector<Sample> samples;
  for (std::size_t c = 0; c < b.curves.size(); ++c) {
    const auto& points = b.curves[c].points;
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      const Vec3& p = b.points[points[i]];
      const Vec3& q = b.points[points[i + 1]];
      double length = distance(p, q);
      int pieces = std::max(1, static_cast<int>(std::ceil(length / maxLength)));
      for (int k = 0; k < pieces; ++k) {
        double t = (k + 0.5) / pieces;
        samples.push_back({p + t * (q - p), length / pieces, static_cast<std::uint32_t>(c)});
      }
    }
  }
  return samples;
}

Vec3 closestOnSegment(const Vec3& a, const Vec3& b, const Vec3& p) {
  Vec3 d = b - a;
  double len2 = dot(d, d);
  if (len2 == 0) return a;
  double t = std::clamp(dot(p - a, d) / len2, 0.0, 1.0);
  return a + t * d;
}

}  // namespace

struct Domain::Impl {
  kernel::BoundaryTriangulation boundary;
  std::vector<Sample> faceSamples, edgeSamples;
  std::vector<Vec3> corners;
  ControlMesh control;
  Triangles triangles;                   // the boundary, skipping degenerate triangles
  std::vector<std::uint32_t> triangleOf;  // index into boundary.triangles
  Tree tree;
  Box box;

  Impl(kernel::BoundaryTriangulation b, ControlMesh c) : boundary(std::move(b)), control(std::move(c)) {}
};

bool Domain::inside(const Vec3& p) const { return impl_->control.contains(p); }

BoundaryPoint Domain::closestBoundaryPoint(const Vec3& p) const {
  auto [point, primitive] = impl_->tree.closest_point_and_primitive(toPoint(p));
  std::size_t index = static_cast<std::size_t>(primitive - impl_->triangles.cbegin());
  std::uint32_t original = impl_->triangleOf[index];
  const auto& t = impl_->boundary.triangles[original];
  const auto& pts = impl_->boundary.points;
  Vec3 normal = cross(pts[t[1]] - pts[t[0]], pts[t[2]] - pts[t[0]]);
  BoundaryPoint b;
  b.point = toVec(point);
  b.normal = (1.0 / norm(normal)) * normal;
  b.face = impl_->boundary.triangleFace[original];
  b.distance = distance(p, b.point);
  return b;
}

Vec3 Domain::closestOnCurve(std::uint32_t curve, const Vec3& p) const {
  const auto& points = impl_->boundary.curves.at(curve).points;
  const auto& pts = impl_->boundary.points;
  Vec3 best = pts[points[0]];
  double bestDistance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    Vec3 q = closestOnSegment(pts[points[i]], pts[points[i + 1]], p);
    double d = distance(p, q);
    if (d < bestDistance) {
      bestDistance = d;
      best = q;
    }
  }
  return best;
}

const std::vector<Sample>& Domain::faceSamples() const { return impl_->faceSamples; }
const std::vector<Sample>& Domain::edgeSamples() const { return impl_->edgeSamples; }
const std::vector<Vec3>& Domain::corners() const { return impl_->corners; }
const kernel::BoundaryTriangulation& Domain::boundary() const { return impl_->boundary; }
Box Domain::box() const { return impl_->box; }
double Domain::controlVolume() const { return impl_->control.volume(); }
std::size_t Domain::controlTets() const { return impl_->control.tetCount(); }

DomainResult makeDomain(kernel::BoundaryTriangulation boundary, const DomainOptions& options) {
  if (!(options.spacing > 0)) return {std::nullopt, "the node spacing must be positive"};
  if (boundary.triangles.empty()) return {std::nullopt, "the boundary has no triangles"};
  auto control = buildControlMesh(boundary);
  if (!control.mesh) return {std::nullopt, control.error};
  auto impl = std::make_shared<Domain::Impl>(std::move(boundary), std::move(*control.mesh));
  const auto& b = impl->boundary;
  impl->faceSamples = faceSamplesOf(b, options);
  impl->edgeSamples = edgeSamplesOf(b, options);
  for (std::uint32_t c : b.corners) impl->corners.push_back(b.points[c]);
  for (std::size_t i = 0; i < b.triangles.size(); ++i) {
    const auto& t = b.triangles[i];
    K::Triangle_3 triangle(toPoint(b.points[t[0]]), toPoint(b.points[t[1]]), toPoint(b.points[t[2]]));
    if (triangle.is_degenerate()) continue;
    impl->triangles.push_back(triangle);
    impl->triangleOf.push_back(static_cast<std::uint32_t>(i));
  }
  impl->tree.insert(impl->triangles.cbegin(), impl->triangles.cend());
  impl->tree.accelerate_distance_queries();
  impl->box.min = impl->box.max = b.points[0];
  for (const Vec3& p : b.points)
    for (int j = 0; j < 3; ++j) {
      impl->box.min[j] = std::min(impl->box.min[j], p[j]);
      impl->box.max[j] = std::max(impl->box.max[j], p[j]);
    }
  return {Domain(std::move(impl)), ""};
}

}  // namespace featc::mesh
