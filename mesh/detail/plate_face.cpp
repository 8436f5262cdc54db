#include "mesh/detail/plate_face.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <set>
#include <stdexcept>
#include <unordered_map>
#include <utility>

#include "mesh/detail/scramble.hpp"

namespace featc::mesh {

namespace {

using Geometry = AnalysisGeometry;

// Interior nodes start at least this far from the face's edges (fraction of h),
// on a triangular lattice jittered by up to kJitter·h.
constexpr double kLatticeClearance = 0.6;
constexpr double kJitter = 0.1;
// An ODT move is not made when it would bring a node closer than this to an
// edge of the face (fraction of h): it would make a sliver against the edge.
constexpr double kMoveClearance = 0.15;
// Remeshing (fractions of h): a previous interior node mapped into a face is
// copied when it lands farther than kCopyClearance from the face's edges
// (nearer, the fresh edge nodes may crowd it); a copy stays fixed unless it
// lies within kFreeRadius of an edge or of a new node, where the ODT sweeps
// must be free to even out the spacing (docs/decisions/0022); new lattice
// nodes keep kFillClearance from every copy.
constexpr double kCopyClearance = 1.0;
constexpr double kFreeRadius = 2.0;
constexpr double kFillClearance = 0.7;

struct FaceInfo {
  int nesting = -1;  // loops crossed from outside; odd inside the face
  bool inDomain() const { return nesting % 2 == 1; }
};

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K, CGAL::Triangulation_face_base_with_info_2<FaceInfo, K>>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
// Constraints may meet at their nodes but never cross: the analysis shape's
// fuse has split every edge where another one meets it.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::No_constraint_intersection_requiring_constructions_tag>;
using Point2 = K::Point_2;

// The fixed part of a face's triangulation in plane coordinates: the nodes of
// its edges and internal vertices, and the constrained segments between them.
struct PlanarFace {
  std::vector<Point2> points;
  std::vector<std::uint32_t> nodes;  // the mesh node of each point
  std::vector<std::array<std::uint32_t, 2>> segments;
  std::set<std::pair<std::uint32_t, std::uint32_t>> bounding;  // segments of loops, as sorted pairs
  std::vector<std::uint32_t> isolated;  // internal vertices no segment reaches
};

Point2 project(const Geometry::Face& face, const Vec3& p) {
  Vec3 d = p - face.origin;
  return {dot(d, face.u), dot(d, face.v)};
}

Vec3 lift(const Geometry::Face& face, const Point2& p) {
  return face.origin + p.x() * face.u + p.y() * face.v;
}

PlanarFace planarFace(const Geometry::Face& face, const std::vector<std::vector<std::uint32_t>>& edgeNodes,
                      const std::vector<Vec3>& points) {
  PlanarFace planar;
  std::unordered_map<std::uint32_t, std::uint32_t> local;
  auto localOf = [&](std::uint32_t node) {
    auto [it, added] = local.try_emplace(node, static_cast<std::uint32_t>(planar.points.size()));
    if (added) {
      Vec3 d = points[node] - face.origin;
      if (std::abs(dot(d, face.normal)) > 1e-9 * (1 + norm(d))) throw std::runtime_error("its edges leave its plane");
      planar.points.push_back(project(face, points[node]));
      planar.nodes.push_back(node);
    }
    return it->second;
  };
  auto addEdge = [&](std::uint32_t edge, bool bounding) {
    const auto& nodes = edgeNodes[edge];
    for (std::size_t i = 0; i + 1 < nodes.size(); ++i) {
      std::uint32_t a = localOf(nodes[i]), b = localOf(nodes[i + 1]);
      planar.segments.push_back({a, b});
      if (bounding) planar.bounding.insert(std::minmax(a, b));
    }
  };
  for (std::uint32_t edge : face.outer) addEdge(edge, true);
  for (const auto& loop : face.inner)
    for (std::uint32_t edge : loop) addEdge(edge, true);
  for (std::uint32_t edge : face.internalEdges) addEdge(edge, false);
  for (std::uint32_t vertex : face.internalVertices) {
    std::size_t before = planar.points.size();
    std::uint32_t point = localOf(vertex);
    if (planar.points.size() > before) planar.isolated.push_back(point);
  }
  return planar;
}

// The segments (and isolated points) of a face in a grid of cells of h, to
// ask whether a point comes within a distance below h of any of them.
class SegmentGrid {
 public:
  SegmentGrid(const PlanarFace& planar, double cell) : planar_(planar), cell_(cell) {
    for (std::size_t s = 0; s < planar.segments.size(); ++s)
      add(planar.segments[s][0], planar.segments[s][1]);
    for (std::uint32_t p : planar.isolated) add(p, p);
  }

  bool near(const Point2& p, double radius) const {
    auto [cx, cy] = cellOf(p);
    for (long long i = cx - 1; i <= cx + 1; ++i)
      for (long long j = cy - 1; j <= cy + 1; ++j) {
        auto found = cells_.find(key(i, j));
        if (found == cells_.end()) continue;
        for (auto [a, b] : found->second)
          if (distance(p, planar_.points[a], planar_.points[b]) < radius) return true;
      }
    return false;
  }

 private:
  const PlanarFace& planar_;
  double cell_;
  std::unordered_map<long long, std::vector<std::pair<std::uint32_t, std::uint32_t>>> cells_;

  std::pair<long long, long long> cellOf(const Point2& p) const {
    return {static_cast<long long>(std::floor(p.x() / cell_)), static_cast<long long>(std::floor(p.y() / cell_))};
  }
  static long long key(long long i, long long j) { return i * 73856093LL ^ j * 19349663LL; }

  void add(std::uint32_t a, std::uint32_t b) {
    auto [ax, ay] = cellOf(planar_.points[a]);
    auto [bx, by] = cellOf(planar_.points[b]);
    for (long long i = std::min(ax, bx); i <= std::max(ax, bx); ++i)
      for (long long j = std::min(ay, by); j <= std::max(ay, by); ++j) {
        auto& list = cells_[key(i, j)];
        if (std::find(list.begin(), list.end(), std::make_pair(a, b)) == list.end()) list.emplace_back(a, b);
      }
  }

  static double distance(const Point2& p, const Point2& a, const Point2& b) {
    double dx = b.x() - a.x(), dy = b.y() - a.y(), px = p.x() - a.x(), py = p.y() - a.y();
    double length2 = dx * dx + dy * dy;
    double t = length2 > 0 ? std::clamp((px * dx + py * dy) / length2, 0.0, 1.0) : 0.0;
    return std::hypot(px - t * dx, py - t * dy);
  }
};

// Points of a face in a grid of cells of `radius`, to ask whether a point
// comes within `radius` of any of them.
class PointGrid {
 public:
  PointGrid(const std::vector<Point2>& points, double radius) : points_(points), radius_(radius) {
    for (std::size_t i = 0; i < points.size(); ++i) cells_[key(cellOf(points[i]))].push_back(i);
  }

  bool near(const Point2& p) const {
    auto [cx, cy] = cellOf(p);
    for (long long i = cx - 1; i <= cx + 1; ++i)
      for (long long j = cy - 1; j <= cy + 1; ++j) {
        auto found = cells_.find(key({i, j}));
        if (found == cells_.end()) continue;
        for (std::size_t k : found->second)
          if (std::hypot(p.x() - points_[k].x(), p.y() - points_[k].y()) < radius_) return true;
      }
    return false;
  }

 private:
  const std::vector<Point2>& points_;
  double radius_;
  std::unordered_map<long long, std::vector<std::size_t>> cells_;

  std::pair<long long, long long> cellOf(const Point2& p) const {
    return {static_cast<long long>(std::floor(p.x() / radius_)), static_cast<long long>(std::floor(p.y() / radius_))};
  }
  static long long key(std::pair<long long, long long> c) { return c.first * 73856093LL ^ c.second * 19349663LL; }
};

bool isBounding(const PlanarFace& planar, const Cdt::Face_handle& f, int i) {
  if (!f->is_constrained(i)) return false;
  std::uint32_t a = f->vertex(Cdt::cw(i))->info(), b = f->vertex(Cdt::ccw(i))->info();
  return planar.bounding.count(std::minmax(a, b)) > 0;
}

// Flood fill from outside: crossing a segment of a loop enters or leaves the
// face; internal edges are crossed freely.
void markDomain(Cdt& cdt, const PlanarFace& planar) {
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info().nesting = -1;
  std::deque<std::pair<Cdt::Face_handle, int>> starts{{cdt.infinite_face(), 0}};
  while (!starts.empty()) {
    auto [start, level] = starts.front();
    starts.pop_front();
    if (start->info().nesting != -1) continue;
    std::vector<Cdt::Face_handle> stack{start};
    start->info().nesting = level;
    while (!stack.empty()) {
      Cdt::Face_handle f = stack.back();
      stack.pop_back();
      for (int i = 0; i < 3; ++i) {
        Cdt::Face_handle n = f->neighbor(i);
        if (n->info().nesting != -1) continue;
        if (isBounding(planar, f, i)) {
          starts.emplace_back(n, level + 1);
        } else {
          n->info().nesting = level;
          stack.push_back(n);
        }
      }
    }
  }
}

bool inDomain(const Cdt& cdt, const Point2& p, Cdt::Face_handle hint = {}) {
  Cdt::Face_handle f = cdt.locate(p, hint);
  return f != nullptr && !cdt.is_infinite(f) && f->info().inDomain();
}

// The triangulation of the fixed points, their segments and the free points
// (info: fixed point index, then planar.points.size() + free index), its
// faces marked; returns the free points' vertices. Throws CGAL's exception
// when segments cross, std::runtime_error when two fixed points coincide.
std::vector<Cdt::Vertex_handle> triangulate(Cdt& cdt, const PlanarFace& planar, const std::vector<Point2>& free) {
  cdt.clear();
  std::vector<Cdt::Vertex_handle> handles;
  for (std::size_t i = 0; i < planar.points.size(); ++i) {
    handles.push_back(cdt.insert(planar.points[i]));
    if (cdt.number_of_vertices() != i + 1) throw std::runtime_error("two nodes of the face coincide");
    handles.back()->info() = static_cast<std::uint32_t>(i);
  }
  for (auto [a, b] : planar.segments) cdt.insert_constraint(handles[a], handles[b]);
  std::vector<Cdt::Vertex_handle> freeVertices;
  Cdt::Face_handle hint;
  for (std::size_t i = 0; i < free.size(); ++i) {
    Cdt::Vertex_handle v = cdt.insert(free[i], hint);
    v->info() = static_cast<std::uint32_t>(planar.points.size() + i);
    freeVertices.push_back(v);
    hint = v->face();
  }
  markDomain(cdt, planar);
  return freeVertices;
}

// Moves the free vertices to `targets` (one per vertex) and marks the faces
// again. Each is taken out and put back in at its target: the triangulation
// changes only around the free vertices, and a face's fixed points (most of
// a remeshed face's) are not inserted again. A target on a vertex already
// there leaves the free vertex where it was.
void moveFreeVertices(Cdt& cdt, const PlanarFace& planar, std::vector<Cdt::Vertex_handle>& freeVertices,
                      const std::vector<Point2>& targets) {
  for (std::size_t i = 0; i < freeVertices.size(); ++i) {
    Cdt::Vertex_handle& v = freeVertices[i];
    if (v->point() == targets[i]) continue;
    Point2 from = v->point();
    Cdt::Face_handle hint = v->face()->neighbor(v->face()->index(v));  // not v's: it outlives the removal
    std::size_t count = cdt.number_of_vertices();
    cdt.remove(v);
    v = cdt.insert(targets[i], hint);
    // Back to its old place, which no other vertex took: one aiming there met this one.
    if (cdt.number_of_vertices() != count) v = cdt.insert(from, v->face());
    v->info() = static_cast<std::uint32_t>(planar.points.size() + i);
  }
  markDomain(cdt, planar);
}

// Nodes on a triangular lattice of spacing h over the face, jittered, kept
// where they lie inside the face, clear of its edges and of `occupied`
// (the copies of a remesh).
std::vector<Point2> latticeNodes(const Cdt& cdt, const PlanarFace& planar, const SegmentGrid& grid, double h,
                                 UnitRandom& random, const PointGrid& occupied) {
  double xMin = planar.points[0].x(), xMax = xMin, yMin = planar.points[0].y(), yMax = yMin;
  for (const Point2& p : planar.points) {
    xMin = std::min(xMin, p.x()), xMax = std::max(xMax, p.x());
    yMin = std::min(yMin, p.y()), yMax = std::max(yMax, p.y());
  }
  auto jitter = [&random, h] { return (2 * random() - 1) * kJitter * h; };
  double rowStep = h * std::sqrt(3.0) / 2;
  std::vector<Point2> nodes;
  Cdt::Face_handle hint;  // the last node's face: the lattice walks row by row
  int row = 0;
  for (double y = yMin + rowStep / 2; y < yMax; y += rowStep, ++row)
    for (double x = xMin + (row % 2 == 0 ? h / 2 : h); x < xMax; x += h) {
      double dx = jitter(), dy = jitter();  // in this order: a call's arguments have none
      Point2 p(x + dx, y + dy);
      if (grid.near(p, kLatticeClearance * h) || occupied.near(p)) continue;
      hint = cdt.locate(p, hint);
      if (!cdt.is_infinite(hint) && hint->info().inDomain()) nodes.push_back(p);
    }
  return nodes;
}

// One ODT sweep (thesis eq. 4.1 in the plane): where each free node moves,
// the area-weighted mean of the circumcentres of its triangles inside the
// face, unless that leaves the face or comes too close to an edge.
std::vector<Point2> odtTargets(const Cdt& cdt, const std::vector<Cdt::Vertex_handle>& freeVertices,
                               const SegmentGrid& grid, double h) {
  std::vector<Point2> moved;
  for (const Cdt::Vertex_handle& v : freeVertices) {
    double weight = 0, x = 0, y = 0;
    auto f = cdt.incident_faces(v), done = f;
    do {
      if (!cdt.is_infinite(f) && f->info().inDomain()) {
        const Point2 &a = f->vertex(0)->point(), &b = f->vertex(1)->point(), &c = f->vertex(2)->point();
        double area = CGAL::area(a, b, c);
        Point2 centre = CGAL::circumcenter(a, b, c);
        weight += area, x += area * centre.x(), y += area * centre.y();
      }
    } while (++f != done);
    Point2 target = weight > 0 ? Point2(x / weight, y / weight) : v->point();
    bool keep = weight > 0 && !grid.near(target, kMoveClearance * h) && inDomain(cdt, target, v->face());
    moved.push_back(keep ? target : v->point());
  }
  return moved;
}

// A previous node copied into a face: in its plane, and in space (the
// mapped point itself when it lies in the plane, so an unmoved node stays
// bit for bit where it was).
struct Copy {
  Point2 at;
  Vec3 point;
};

// Of the previous nodes of a face's plate mapped into the modified model
// (`candidates`): those within h of its plane (a thickness change moves the
// mid-plane) that land inside the face clear of its edges.
std::vector<Copy> copiesInFace(const Cdt& cdt, const Geometry::Face& face, const SegmentGrid& grid,
                               const std::vector<Vec3>& candidates, double h) {
  std::vector<Copy> copies;
  Cdt::Face_handle hint;
  for (const Vec3& p : candidates) {
    double offPlane = dot(p - face.origin, face.normal);
    if (std::abs(offPlane) > h) continue;
    Point2 q = project(face, p);
    if (grid.near(q, kCopyClearance * h)) continue;
    hint = cdt.locate(q, hint);
    if (cdt.is_infinite(hint) || !hint->info().inDomain()) continue;
    copies.push_back({q, std::abs(offPlane) <= 1e-9 * h ? p : p - offPlane * face.normal});
  }
  return copies;
}

std::vector<Point2> planePoints(const std::vector<Copy>& copies) {
  std::vector<Point2> points;
  for (const Copy& c : copies) points.push_back(c.at);
  return points;
}

// The copies within kFreeRadius·h of an edge or of a new node, moved by
// the sweeps, and the others, kept fixed: {fixed, freed}.
std::pair<std::vector<Copy>, std::vector<Point2>> splitCopies(const PlanarFace& planar, const std::vector<Copy>& copies,
                                                              const std::vector<Point2>& fresh, double h) {
  SegmentGrid edges(planar, kFreeRadius * h);
  PointGrid freshNodes(fresh, kFreeRadius * h);
  std::pair<std::vector<Copy>, std::vector<Point2>> split;
  for (const Copy& c : copies) {
    if (edges.near(c.at, kFreeRadius * h) || freshNodes.near(c.at)) split.second.push_back(c.at);
    else split.first.push_back(c);
  }
  return split;
}

// Meshes one face into `mesh` (free nodes appended to its points), starting
// from the copies of `candidates` (none when meshing from scratch), which
// `remesh` counts.
void meshFace(const Geometry::Face& face, PlanarFace planar, const MixedMeshOptions& options, double h,
              const std::vector<Vec3>& candidates, MixedMesh& mesh, RemeshStats& remesh) {
  SegmentGrid grid(planar, h);
  UnitRandom random(options.seed);
  Cdt cdt;
  triangulate(cdt, planar, {});
  std::vector<Copy> copies = copiesInFace(cdt, face, grid, candidates, h);
  std::vector<Point2> copied = planePoints(copies);
  std::vector<Point2> free = latticeNodes(cdt, planar, grid, h, random, PointGrid(copied, kFillClearance * h));
  auto [fixed, freed] = splitCopies(planar, copies, free, h);
  remesh.reused += fixed.size();
  remesh.moved += freed.size();
  // Fixed copies join the edge nodes as points the sweeps never move.
  for (const Copy& c : fixed) {
    planar.points.push_back(c.at);
    planar.nodes.push_back(static_cast<std::uint32_t>(mesh.points.size()));
    mesh.points.push_back(c.point);
  }
  free.insert(free.end(), freed.begin(), freed.end());
  std::vector<Cdt::Vertex_handle> freeVertices = triangulate(cdt, planar, free);
  // Without free nodes (a remeshed face whose copies all stay) there is nothing to sweep.
  for (int sweep = 0; sweep < options.iterations && !free.empty(); ++sweep)
    moveFreeVertices(cdt, planar, freeVertices, odtTargets(cdt, freeVertices, grid, h));
  std::unordered_map<std::uint32_t, std::uint32_t> freeNode;  // vertex info -> mesh node
  auto nodeOf = [&](const Cdt::Vertex_handle& v) {
    if (v->info() < planar.points.size()) return planar.nodes[v->info()];
    auto [it, added] = freeNode.try_emplace(v->info(), static_cast<std::uint32_t>(mesh.points.size()));
    if (added) mesh.points.push_back(lift(face, v->point()));
    return it->second;
  };
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->info().inDomain()) continue;
    // Counter-clockwise in (u, v), so along the plate's normal u × v.
    mesh.triangles.push_back({nodeOf(f->vertex(0)), nodeOf(f->vertex(1)), nodeOf(f->vertex(2))});
    mesh.triangleFeature.push_back(face.feature);
  }
}

}  // namespace

void meshPlateFace(const Geometry::Face& face, const std::vector<std::vector<std::uint32_t>>& edgeNodes,
                   const MixedMeshOptions& options, double h, const std::vector<Vec3>& candidates, MixedMesh& mesh,
                   RemeshStats& remesh) {
  try {
    meshFace(face, planarFace(face, edgeNodes, mesh.points), options, h, candidates, mesh, remesh);
  } catch (const Cdt::Intersection_of_constraints_exception&) {
    throw CrossingEdges();
  }
}

}  // namespace featc::mesh
