// The domain: boundary samples, the control mesh for inside tests, and a
// CGAL AABB tree over the boundary triangles for closest-point queries.
#include "mesh/domain.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>

#include "mesh/detail/control_mesh.hpp"
#include "mesh/detail/subdomain_query.hpp"
#include "mesh/detail/morton.hpp"

namespace featc::mesh {

namespace {

// The AABB tree's kernel. Its predicates only steer the closest-point
// search (a wrong one in a tie names another of the equally close
// triangles), so plain doubles: exact (filtered) predicates make the
// queries a third slower and give the same mesh.
using K = CGAL::Simple_cartesian<double>;
using Triangles = std::vector<K::Triangle_3>;
using Primitive = CGAL::AABB_triangle_primitive<K, Triangles::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

K::Point_3 toPoint(const Vec3& p) { return {p[0], p[1], p[2]}; }
Vec3 toVec(const K::Point_3& p) { return {p.x(), p.y(), p.z()}; }

// Exactly (a projection onto the triangle needs its plane).
bool collinear(const Vec3& a, const Vec3& b, const Vec3& c) {
  using Exact = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;
  return CGAL::collinear(Exact(a[0], a[1], a[2]), Exact(b[0], b[1], b[2]), Exact(c[0], c[1], c[2]));
}

// Samples of one face falling in the same cell of a grid of the sample
// spacing merge into one, at their area-weighted centroid with their summed
// area: BRepMesh's long thin triangles would otherwise crowd the samples.
// At 100,000 nodes a boundary gives some two million pieces, and finding
// their cells is the domain's costliest step. The cells are found through
// blocks of 4³ of them: a triangle's consecutive pieces mostly fall in the
// block of the piece before, and only a new block is looked up in an
// open-addressed table.
class SampleGrid {
 public:
  // `expected`: about how many cells the pieces will fill (an oblique face
  // fills more). A face fills some 16 of a block's 64 cells, and the table
  // stays at most half full.
  SampleGrid(double cell, std::size_t expected) : cell_(cell), slots_(std::bit_ceil(expected / 8 + 2)) {
    cells_.reserve(2 * expected);
  }

  void add(const Vec3& p, double area, std::uint32_t face) {
    std::array<long long, 3> at{cellIndex(p[0]), cellIndex(p[1]), cellIndex(p[2])};
    Cell& c = cellAt(face, at);
    c.sum = c.sum + area * p;
    c.area += area;
  }

  // In Morton order of the grid cells, so that consecutive samples are
  // close (the nearest-node search starts from the previous answer).
  std::vector<Sample> samples() const {
    // Sorted as keys beside the cells' index: sorting pointers to the cells
    // fetched two cells per comparison.
    struct Key {
      std::uint64_t morton;
      std::uint32_t face, cell;
    };
    std::vector<Key> order;
    order.reserve(cells_.size());
    for (std::uint32_t i = 0; i < cells_.size(); ++i) order.push_back({cells_[i].morton, cells_[i].face, i});
    std::sort(order.begin(), order.end(), [this](const Key& a, const Key& b) {
      if (a.morton != b.morton) return a.morton < b.morton;
      if (a.face != b.face) return a.face < b.face;
      return cells_[a.cell].at < cells_[b.cell].at;  // the Morton code wrapped (beyond 2²⁰ cells from 0)
    });
    std::vector<Sample> out;
    out.reserve(order.size());
    for (const Key& k : order) {
      const Cell& c = cells_[k.cell];
      if (c.area > 0) out.push_back({(1.0 / c.area) * c.sum, c.area, c.face});
    }
    return out;
  }

 private:
  static constexpr std::uint32_t kEmpty = UINT32_MAX;
  struct Cell {
    std::uint64_t morton;
    std::uint32_t face;
    std::array<long long, 3> at;
    Vec3 sum{0, 0, 0};
    double area = 0;
  };
  // A block: the face and the cell coordinates divided by 4.
  struct BlockKey {
    std::uint32_t face = kEmpty;
    std::array<long long, 3> at{};
    bool operator==(const BlockKey&) const = default;
  };
  struct Slot {
    BlockKey key;
    std::uint32_t block = kEmpty;  // index into blocks_
  };
  using Block = std::array<std::uint32_t, 64>;  // per cell of the block its index into cells_, or kEmpty

  Cell& cellAt(std::uint32_t face, const std::array<long long, 3>& at) {
    BlockKey key{face, {at[0] >> 2, at[1] >> 2, at[2] >> 2}};
    if (!(key == lastKey_)) {
      lastBlock_ = blockAt(key);
      lastKey_ = key;
    }
    std::uint32_t& c = blocks_[lastBlock_][(at[0] & 3) << 4 | (at[1] & 3) << 2 | (at[2] & 3)];
    if (c == kEmpty) {
      c = static_cast<std::uint32_t>(cells_.size());
      cells_.push_back({mortonCode(at), face, at});
    }
    return cells_[c];
  }
  std::uint32_t blockAt(const BlockKey& key) {
    std::size_t mask = slots_.size() - 1;
    std::size_t s = slot(key) & mask;
    for (; slots_[s].block != kEmpty; s = (s + 1) & mask)
      if (slots_[s].key == key) return slots_[s].block;
    slots_[s] = {key, static_cast<std::uint32_t>(blocks_.size())};
    blocks_.emplace_back();
    blocks_.back().fill(kEmpty);
    if (2 * blocks_.size() > slots_.size()) rehash();
    return static_cast<std::uint32_t>(blocks_.size() - 1);
  }
  static std::size_t slot(const BlockKey& key) {
    std::uint64_t h = key.face;
    for (long long v : key.at) h = (h ^ static_cast<std::uint64_t>(v)) * 0x9E3779B97F4A7C15ULL;
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
  void rehash() {
    std::vector<Slot> old(2 * slots_.size());
    old.swap(slots_);
    std::size_t mask = slots_.size() - 1;
    for (const Slot& e : old) {
      if (e.block == kEmpty) continue;
      std::size_t s = slot(e.key) & mask;
      while (slots_[s].block != kEmpty) s = (s + 1) & mask;
      slots_[s] = e;
    }
  }

  long long cellIndex(double x) const { return static_cast<long long>(std::floor(x / cell_)); }

  double cell_;
  std::vector<Cell> cells_;
  std::vector<Block> blocks_;
  std::vector<Slot> slots_;
  BlockKey lastKey_;
  std::uint32_t lastBlock_ = kEmpty;
};

// The edges' squares decide most comparisons of their lengths; within a
// relative 1e-12 the lengths themselves do, so that every decision is the
// one the lengths give (the pieces, and so the samples, to the bit) with
// few square roots: the bisection took most of the domain stage.
double squaredDistance(const Vec3& a, const Vec3& b) {
  Vec3 d = a - b;
  return dot(d, d);
}
bool rootAtMost(double squared, double bound) {
  double boundSquared = bound * bound;
  if (squared < boundSquared * (1 - 1e-12)) return true;
  if (squared > boundSquared * (1 + 1e-12)) return false;
  return std::sqrt(squared) <= bound;
}
// sqrt(squared) == sqrt(longest), for squared <= longest.
bool sameRoot(double squared, double longest) {
  return squared == longest || (squared > longest * (1 - 1e-12) && std::sqrt(squared) == std::sqrt(longest));
}

// The sample grids of a boundary: one of the sample spacing, and with a
// local spacing finer ones, each of half the cell of the one before, a piece
// going to the coarsest whose cell is at most the local spacing's there.
class SampleGrids {
 public:
  SampleGrids(const DomainOptions& o, double area) : local_(o.localSpacing) {
    double cell = std::sqrt(sampleArea(o, o.spacing));
    int levels = local_ ? kLevels : 1;
    for (int k = 0; k < levels; ++k, cell *= 0.5) {
      cells_.push_back(cell);
      // The finer grids hold what the field refines, a fraction of the area.
      grids_.emplace_back(cell, k == 0 ? static_cast<std::size_t>(area / (cell * cell)) : 1024);
    }
    if (local_) firstCell_ = std::sqrt(sampleArea(o, 1.0));
  }

  std::size_t levelAt(const Vec3& p) const {
    if (!local_) return 0;
    double cell = firstCell_ * local_(p);
    std::size_t k = 0;
    while (k + 1 < cells_.size() && cells_[k] > cell * (1 + 1e-9)) ++k;
    return k;
  }
  double cell(std::size_t level) const { return cells_[level]; }
  void add(std::size_t level, const Vec3& p, double area, std::uint32_t face) { grids_[level].add(p, area, face); }

  std::vector<Sample> samples() const {
    std::vector<Sample> out;
    for (const SampleGrid& g : grids_) {
      std::vector<Sample> level = g.samples();
      out.insert(out.end(), level.begin(), level.end());
    }
    return out;
  }

  // A boundary node covers about √3/2·h² of surface (two triangles of edge
  // h); its samples share that.
  static double sampleArea(const DomainOptions& o, double spacing) {
    return std::sqrt(3.0) / 2.0 * spacing * spacing / o.samplesPerBoundaryNode;
  }

 private:
  static constexpr int kLevels = 5;  // the finest samples a sixteenth of the spacing's
  std::function<double(const Vec3&)> local_;
  double firstCell_ = 0;  // the sample cell of a unit spacing
  std::vector<double> cells_;
  std::vector<SampleGrid> grids_;
};

// Longest-edge bisection until every edge is at most the cell of the grid at
// the piece's centroid; each piece goes to that grid at its centroid with
// its area. Of edges of one length the first in the order ab, bc, ca is split.
void sampleTriangle(const Vec3& a, const Vec3& b, const Vec3& c, std::uint32_t face, SampleGrids& grids) {
  double ab = squaredDistance(a, b), bc = squaredDistance(b, c), ca = squaredDistance(c, a);
  double longest = std::max({ab, bc, ca});
  Vec3 centroid = (1.0 / 3.0) * (a + b + c);
  std::size_t level = grids.levelAt(centroid);
  if (rootAtMost(longest, grids.cell(level))) {
    grids.add(level, centroid, 0.5 * norm(cross(b - a, c - a)), face);
    return;
  }
  if (sameRoot(ab, longest)) {
    Vec3 m = 0.5 * (a + b);
    sampleTriangle(a, m, c, face, grids);
    sampleTriangle(m, b, c, face, grids);
  } else if (sameRoot(bc, longest)) {
    Vec3 m = 0.5 * (b + c);
    sampleTriangle(a, b, m, face, grids);
    sampleTriangle(a, m, c, face, grids);
  } else {
    Vec3 m = 0.5 * (c + a);
    sampleTriangle(a, b, m, face, grids);
    sampleTriangle(m, b, c, face, grids);
  }
}

std::vector<Sample> faceSamplesOf(const BoundaryTriangulation& b, const DomainOptions& o) {
  double area = 0;
  for (const auto& t : b.triangles)
    area += 0.5 * norm(cross(b.points[t[1]] - b.points[t[0]], b.points[t[2]] - b.points[t[0]]));
  SampleGrids grids(o, area);
  for (std::size_t i = 0; i < b.triangles.size(); ++i) {
    const auto& t = b.triangles[i];
    sampleTriangle(b.points[t[0]], b.points[t[1]], b.points[t[2]], b.triangleFace[i], grids);
  }
  return grids.samples();
}

std::vector<Sample> edgeSamplesOf(const BoundaryTriangulation& b, const DomainOptions& o) {
  std::vector<Sample> samples;
  for (std::size_t c = 0; c < b.curves.size(); ++c) {
    const auto& points = b.curves[c].points;
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      const Vec3& p = b.points[points[i]];
      const Vec3& q = b.points[points[i + 1]];
      double spacing = o.localSpacing ? std::min(o.localSpacing(p), o.localSpacing(q)) : o.spacing;
      double length = distance(p, q);
      int pieces = std::max(1, static_cast<int>(std::ceil(length / (spacing / o.samplesPerBoundaryNode))));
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
  BoundaryTriangulation boundary;
  Subdomains subdomains;
  SubdomainQuery material;  // within a millionth of the spacing
  std::vector<Vec3> corners;
  ControlMesh control;
  Triangles triangles;                   // the boundary, skipping degenerate triangles
  std::vector<std::uint32_t> triangleOf;  // index into boundary.triangles
  Tree tree;
  Box3 box;

  Impl(BoundaryTriangulation b, Subdomains s, double spacing, ControlMesh c)
      : boundary(std::move(b)),
        subdomains(std::move(s)),
        material(subdomains, kMaterialTolerance * spacing),
        control(std::move(c)) {}
};

bool Domain::inside(const Vec3& p) const { return impl_->control.contains(p); }

namespace {

BoundaryPoint boundaryPointOf(const Domain::Impl& impl, const Vec3& p, const K::Point_3& point,
                              Triangles::const_iterator primitive) {
  std::size_t index = static_cast<std::size_t>(primitive - impl.triangles.cbegin());
  std::uint32_t original = impl.triangleOf[index];
  const auto& t = impl.boundary.triangles[original];
  const auto& pts = impl.boundary.points;
  Vec3 normal = cross(pts[t[1]] - pts[t[0]], pts[t[2]] - pts[t[0]]);
  BoundaryPoint b;
  b.point = toVec(point);
  b.normal = (1.0 / norm(normal)) * normal;
  b.face = impl.boundary.triangleFace[original];
  b.distance = distance(p, b.point);
  return b;
}

Box3 boxOf(const K::Triangle_3& t) {
  Box3 b{toVec(t[0]), toVec(t[0])};
  for (int k = 1; k < 3; ++k)
    for (int j = 0; j < 3; ++j) {
      b.min[j] = std::min(b.min[j], t[k][j]);
      b.max[j] = std::max(b.max[j], t[k][j]);
    }
  return b;
}

double squaredDistanceToBox(const Vec3& p, const Box3& b) {
  double sum = 0;
  for (int j = 0; j < 3; ++j) {
    double out = std::max({b.min[j] - p[j], 0.0, p[j] - b.max[j]});
    sum += out * out;
  }
  return sum;
}

}  // namespace

BoundaryPoint Domain::closestBoundaryPoint(const Vec3& p) const {
  auto [point, primitive] = impl_->tree.closest_point_and_primitive(toPoint(p));
  return boundaryPointOf(*impl_, p, point, primitive);
}

BoundaryPatch Domain::patchAround(const Vec3& centre, double halfWidth) const {
  BoundaryPatch patch;
  patch.impl_ = impl_;
  patch.centre_ = centre;
  patch.halfWidth_ = halfWidth;
  // Widened a little: the box test rounds, and the patch must hold every
  // triangle that reaches into the box it answers for.
  double w = halfWidth * (1 + 1e-9);
  CGAL::Bbox_3 box(centre[0] - w, centre[1] - w, centre[2] - w, centre[0] + w, centre[1] + w, centre[2] + w);
  std::vector<Triangles::const_iterator> hits;
  impl_->tree.all_intersected_primitives(box, std::back_inserter(hits));
  for (auto t : hits) patch.triangles_.push_back(static_cast<std::size_t>(t - impl_->triangles.cbegin()));
  std::sort(patch.triangles_.begin(), patch.triangles_.end());
  for (std::size_t i : patch.triangles_) patch.boxes_.push_back(boxOf(impl_->triangles[i]));
  return patch;
}

std::optional<BoundaryPoint> BoundaryPatch::closest(const Vec3& p) const {
  const Domain::Impl& impl = *impl_;
  K::Point_3 q = toPoint(p);
  auto project = K().construct_projected_point_3_object();
  std::optional<std::pair<K::Point_3, std::size_t>> best;
  double bestSquared = std::numeric_limits<double>::infinity();
  std::size_t bestAt = 0;  // best's place in triangles_
  // The projection is most of a search. A triangle whose box lies farther
  // than the best so far (by more than rounding) cannot be nearer, and the
  // one with the nearest box most likely is the nearest. Of equally near
  // triangles the first in triangles_ wins, as in a scan of all of them.
  // The bound is cheap beside a projection and is taken twice rather than
  // kept: a buffer would cost an allocation per search.
  auto lower = [&](std::size_t k) { return squaredDistanceToBox(p, boxes_[k]); };
  auto consider = [&](std::size_t k) {
    if (best && lower(k) > bestSquared * (1 + 1e-6) + 1e-12 * halfWidth_ * halfWidth_) return;
    K::Point_3 point = project(impl.triangles[triangles_[k]], q);
    double d = CGAL::squared_distance(q, point);
    if (!best || d < bestSquared || (d == bestSquared && k < bestAt)) {
      bestSquared = d;
      bestAt = k;
      best.emplace(point, triangles_[k]);
    }
  };
  std::size_t nearest = 0;  // the first of the nearest boxes
  double nearestLower = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < triangles_.size(); ++k)
    if (double l = lower(k); l < nearestLower) {
      nearest = k;
      nearestLower = l;
    }
  if (!triangles_.empty()) consider(nearest);
  for (std::size_t k = 0; k < triangles_.size(); ++k)
    if (k != nearest) consider(k);
  // Every triangle outside the patch lies outside the box, so at least as
  // far from p as the box's nearest side.
  double toSide = halfWidth_;
  for (int j = 0; j < 3; ++j) toSide = std::min(toSide, halfWidth_ - std::abs(p[j] - centre_[j]));
  if (!best || !(std::sqrt(bestSquared) < toSide)) return std::nullopt;
  return boundaryPointOf(impl, p, best->first, impl.triangles.cbegin() + static_cast<std::ptrdiff_t>(best->second));
}

BoundaryPoint BoundarySearch::closest(const Vec3& p) {
  if (patch_)
    if (auto b = patch_->closest(p)) return *b;
  patch_ = domain_->patchAround(p, halfWidth_);
  if (auto b = patch_->closest(p)) return *b;
  return domain_->closestBoundaryPoint(p);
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

const std::vector<Sample>& Domain::faceSamples() const { return samples_->face; }
const std::vector<Sample>& Domain::edgeSamples() const { return samples_->edge; }

Domain Domain::resampled(const DomainOptions& options) const {
  return Domain(impl_, std::make_shared<const Samples>(
                           Samples{faceSamplesOf(impl_->boundary, options), edgeSamplesOf(impl_->boundary, options)}));
}
const std::vector<Vec3>& Domain::corners() const { return impl_->corners; }
const BoundaryTriangulation& Domain::boundary() const { return impl_->boundary; }
SubdomainId Domain::subdomainAt(const Vec3& p) const { return impl_->material.materialAt(p); }
const Subdomains& Domain::subdomains() const { return impl_->subdomains; }
Box3 Domain::box() const { return impl_->box; }
double Domain::controlVolume() const { return impl_->control.volume(); }
std::size_t Domain::controlTets() const { return impl_->control.tetCount(); }

DomainResult makeDomain(BoundaryTriangulation boundary, Subdomains subdomains, const DomainOptions& options) {
  auto failure = [](MeshError code, std::string message) {
    return DomainResult{std::nullopt, MeshFailure{.code = code, .message = std::move(message)}};
  };
  if (!(options.spacing > 0)) return failure(MeshError::SizeNotPositive, "the node spacing must be positive");
  if (boundary.triangles.empty()) return failure(MeshError::BoundaryNotTriangulated, "the boundary has no triangles");
  auto control = buildControlMesh(boundary);
  if (!control.mesh) return failure(MeshError::ControlMeshFailed, control.error);
  auto impl = std::make_shared<Domain::Impl>(std::move(boundary), std::move(subdomains), options.spacing,
                                             std::move(*control.mesh));
  const auto& b = impl->boundary;
  auto samples = std::make_shared<const Domain::Samples>(Domain::Samples{faceSamplesOf(b, options), edgeSamplesOf(b, options)});
  for (std::uint32_t c : b.corners) impl->corners.push_back(b.points[c]);
  for (std::size_t i = 0; i < b.triangles.size(); ++i) {
    const auto& t = b.triangles[i];
    if (collinear(b.points[t[0]], b.points[t[1]], b.points[t[2]])) continue;
    impl->triangles.emplace_back(toPoint(b.points[t[0]]), toPoint(b.points[t[1]]), toPoint(b.points[t[2]]));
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
  return {Domain(std::move(impl), std::move(samples)), std::nullopt};
}

}  // namespace featc::mesh
