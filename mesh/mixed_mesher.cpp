// The mixed mesher (mesh/mixed_mesher.hpp): edges discretised once, each
// plate face triangulated in its plane by a CGAL constrained Delaunay
// triangulation whose constrained nodes never move, interior nodes moved by
// ODT sweeps, beams as segments over their edges' nodes.
#include "mesh/mixed_mesher.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <map>
#include <numbers>
#include <random>
#include <set>
#include <sstream>
#include <unordered_map>
#include <utility>

#include "mesh/detail/feature_map.hpp"
#include "mesh/quality.hpp"

namespace featc::mesh {
namespace {

using Geometry = AnalysisGeometry;

// Above this many nodes the element size is taken for a mistake.
constexpr double kMaxNodes = 1e7;
// Interior nodes start at least this far from the face's edges (fraction of h),
// on a triangular lattice jittered by up to kJitter·h.
constexpr double kLatticeClearance = 0.6;
constexpr double kJitter = 0.1;
// An ODT move is not made when it would bring a node closer than this to an
// edge of the face (fraction of h): it would make a sliver against the edge.
constexpr double kMoveClearance = 0.15;
// The largest angle an arc's segment spans (radians): 45°, a full circle in
// at least eight segments.
constexpr double kMaxArcAngle = std::numbers::pi / 4;
// Remeshing (fractions of h): a previous interior node mapped into a face is
// copied when it lands farther than kCopyClearance from the face's edges
// (nearer, the fresh edge nodes may crowd it); a copy stays fixed unless it
// lies within kFreeRadius of an edge or of a new node, where the ODT sweeps
// must be free to even out the spacing (within 1.5h the band between the
// edge nodes and the fixed copies was too narrow for them: the remeshes'
// worst triangle 0.077 below the full meshes' on average, 0.013 within 2h;
// docs/mesh.md); new lattice nodes keep kFillClearance from every copy.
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

// --- sizes ---------------------------------------------------------------

double facesArea(const Geometry& g) {
  double area = 0;
  for (const auto& face : g.faces) area += face.area;
  return area;
}

// Of the free edges (beams off every plate), which add nodes of their own.
double freeEdgesLength(const Geometry& g) {
  double length = 0;
  for (const auto& edge : g.edges)
    if (edge.faces.empty()) length += edge.curve.length;
  return length;
}

double beamsLength(const Geometry& g) {
  double length = 0;
  for (const auto& edge : g.edges)
    if (edge.feature != Geometry::kNone) length += edge.curve.length;
  return length;
}

double solidsVolume(const Geometry& g) {
  double volume = 0;
  for (const auto& solid : g.solids) volume += solid.volume;
  return volume;
}

// About 2/√3·A/h² nodes cover an area A with equilateral triangles of side h,
// L/h a beam of length L, and VTM's nodesForSpacing a volume V.
double nodesForSpacing(const Geometry& g, double h) {
  return 2 * facesArea(g) / (std::sqrt(3.0) * h * h) + freeEdgesLength(g) / h +
         6 * std::numbers::sqrt2 * solidsVolume(g) / (5.5 * h * h * h);
}

// The h for which they add up to `nodes` (they fall as h grows): bisection.
double spacingForNodes(const Geometry& g, std::size_t nodes) {
  double n = static_cast<double>(nodes), lo = 1, hi = 1;
  while (nodesForSpacing(g, hi) > n) hi *= 2;
  while (nodesForSpacing(g, lo) < n) lo /= 2;
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    double mid = (lo + hi) / 2;
    (nodesForSpacing(g, mid) > n ? lo : hi) = mid;
  }
  return hi;
}

std::string featureName(const Geometry& g, std::uint32_t feature) {
  return feature < g.featureNames.size() ? g.featureNames[feature] : "feature " + std::to_string(feature);
}

// --- edges ---------------------------------------------------------------

// Segments of about h, and on an arc at most kMaxArcAngle each, so that a
// small hole stays round (a triangle would lose 60 % of its area).
std::size_t segmentsOf(const Geometry::Edge& edge, double h) {
  auto n = static_cast<std::size_t>(std::llround(edge.curve.length / h));
  if (edge.curve.kind == AnalysisCurve::Kind::Arc) {
    double angle = std::abs(edge.curve.angle1 - edge.curve.angle0);
    n = std::max(n, static_cast<std::size_t>(std::ceil(angle / kMaxArcAngle - 1e-9)));
  }
  return std::max<std::size_t>(n, edge.closed() ? 3 : 1);
}

// The boundary nodes of the solids' tet mesh along a straight edge, in order
// from its start, within `tolerance` of it.
std::vector<std::uint32_t> solidNodesAlong(const TetMesh& tets, const AnalysisCurve& line, double tolerance) {
  Vec3 d = line.end - line.start;
  double length2 = dot(d, d);
  std::vector<std::pair<double, std::uint32_t>> along;
  for (std::size_t i = 0; i < tets.points.size(); ++i) {
    if (tets.nodeKind[i] != NodeKind::Edge && tets.nodeKind[i] != NodeKind::Corner) continue;
    double t = dot(tets.points[i] - line.start, d) / length2;
    if (t < -1e-9 || t > 1 + 1e-9 || distance(tets.points[i], line.start + t * d) > tolerance) continue;
    along.emplace_back(t, static_cast<std::uint32_t>(i));
  }
  std::sort(along.begin(), along.end());
  std::vector<std::uint32_t> nodes;
  for (const auto& [t, node] : along) nodes.push_back(node);
  return nodes;
}

std::uint32_t solidNodeAt(const TetMesh& tets, const Vec3& p, double tolerance) {
  for (std::size_t i = 0; i < tets.points.size(); ++i)
    if (tets.nodeKind[i] != NodeKind::Interior && distance(tets.points[i], p) <= tolerance)
      return static_cast<std::uint32_t>(i);
  return Geometry::kNone;
}

bool onSolid(const Geometry& g, std::size_t vertex) {
  return vertex < g.vertexOnSolid.size() && g.vertexOnSolid[vertex];
}

std::string pointText(const Vec3& p) {
  std::ostringstream text;
  text << "(" << p[0] << ", " << p[1] << ", " << p[2] << ")";
  return text.str();
}

// The nodes of every edge, from its first vertex to its last: each edge
// discretised once at equal arc length, so every face and beam using it gets
// exactly these nodes; an edge on a solid takes the nodes the solids' tet
// mesh (`tets`, whose points `points` starts with) has along it. Throws
// std::runtime_error when the tet mesh lacks a junction node.
std::vector<std::vector<std::uint32_t>> discretiseEdges(const Geometry& g, double h, const TetMesh* tets,
                                                        std::vector<Vec3>& points) {
  double tolerance = 1e-6 * h;
  std::vector<std::uint32_t> vertexNode;
  for (std::size_t v = 0; v < g.vertices.size(); ++v) {
    if (tets && onSolid(g, v)) {
      vertexNode.push_back(solidNodeAt(*tets, g.vertices[v], tolerance));
      if (vertexNode.back() == Geometry::kNone)
        throw std::runtime_error("the junction at " + pointText(g.vertices[v]) +
                                 " is not a node of the solids' tet mesh");
      continue;
    }
    vertexNode.push_back(static_cast<std::uint32_t>(points.size()));
    points.push_back(g.vertices[v]);
  }
  std::vector<std::vector<std::uint32_t>> edgeNodes;
  for (const auto& edge : g.edges) {
    if (tets && edge.onSolid) {
      auto nodes = solidNodesAlong(*tets, edge.curve, tolerance);
      if (nodes.size() < 2 || nodes.front() != vertexNode[edge.first] || nodes.back() != vertexNode[edge.last])
        throw std::runtime_error("the junction from " + pointText(g.vertices[edge.first]) + " to " +
                                 pointText(g.vertices[edge.last]) + " is not an edge of the solids' tet mesh");
      edgeNodes.push_back(std::move(nodes));
      continue;
    }
    std::size_t n = segmentsOf(edge, h);
    std::vector<std::uint32_t> nodes{vertexNode[edge.first]};
    for (std::size_t k = 1; k < n; ++k) {
      nodes.push_back(static_cast<std::uint32_t>(points.size()));
      points.push_back(edge.curve.pointAt(static_cast<double>(k) / static_cast<double>(n)));
    }
    nodes.push_back(vertexNode[edge.last]);
    edgeNodes.push_back(std::move(nodes));
  }
  return edgeNodes;
}

// --- one face in its plane -------------------------------------------------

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
                                 std::mt19937& random, const PointGrid& occupied) {
  double xMin = planar.points[0].x(), xMax = xMin, yMin = planar.points[0].y(), yMax = yMin;
  for (const Point2& p : planar.points) {
    xMin = std::min(xMin, p.x()), xMax = std::max(xMax, p.x());
    yMin = std::min(yMin, p.y()), yMax = std::max(yMax, p.y());
  }
  std::uniform_real_distribution<double> jitter(-kJitter * h, kJitter * h);
  double rowStep = h * std::sqrt(3.0) / 2;
  std::vector<Point2> nodes;
  Cdt::Face_handle hint;  // the last node's face: the lattice walks row by row
  int row = 0;
  for (double y = yMin + rowStep / 2; y < yMax; y += rowStep, ++row)
    for (double x = xMin + (row % 2 == 0 ? h / 2 : h); x < xMax; x += h) {
      Point2 p(x + jitter(random), y + jitter(random));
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

double triangleArea(const Vec3& a, const Vec3& b, const Vec3& c) { return norm(cross(b - a, c - a)) / 2; }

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
  std::mt19937 random(options.seed);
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

// --- checks before meshing -------------------------------------------------

// Why the geometry cannot be meshed; empty when it can.
std::optional<MeshFailure> refusal(const Geometry& g, bool meshesSolids) {
  bool platesOrBeams = !g.faces.empty() || !g.edges.empty();
  if (!platesOrBeams && g.solids.empty())
    return MeshFailure{.code = MeshError::NothingToMesh,
                       .message = "the analysis view has nothing to mesh",
                       .advice = "check that not every feature is omitted"};
  if (!platesOrBeams)
    return MeshFailure{.code = MeshError::OnlySolids,
                       .message = "the analysis view has only solids, which the tet mesher meshes"};
  if (g.solids.empty()) return std::nullopt;
  SubdomainId solid{g.solids.front().feature};
  std::string name = featureName(g, solid.v);
  if (!meshesSolids)
    return MeshFailure{.code = MeshError::SolidsWithoutMesher,
                       .message = "feature '" + name + "' stays a solid in an analysis view with plates or beams, "
                                  "and no mesher of the view's solids was given",
                       .feature = solid};
  for (const auto& edge : g.edges) {
    bool endsOnSolid = onSolid(g, edge.first) || onSolid(g, edge.last);
    if (edge.feature != Geometry::kNone && endsOnSolid && !edge.onSolid) {
      std::string beam = featureName(g, edge.feature);
      return MeshFailure{.code = MeshError::BeamMeetsSolid,
                         .message = "beam '" + beam + "' meets solid '" + name +
                                    "': beams meeting solids are not meshed yet",
                         .feature = SubdomainId{edge.feature},
                         .advice = "make '" + beam + "' a solid, or the solid a plate or a beam"};
    }
    if (edge.onSolid && edge.curve.kind != AnalysisCurve::Kind::Line)
      return MeshFailure{.code = MeshError::CurvedJunction,
                         .message = "a curved junction of a plate with solid '" + name + "' is not meshed yet",
                         .feature = solid,
                         .advice = "make the plate meet the solid along straight edges, or make the solid a plate"};
  }
  return std::nullopt;
}

// The element size `options` asks for `g`, or none with why in `result`.
std::optional<double> spacingOf(const Geometry& g, const MixedMeshOptions& options, bool meshesSolids,
                                MixedMeshResult& result) {
  auto fail = [&](MeshFailure failure) -> std::optional<double> {
    result.failure = std::move(failure);
    return std::nullopt;
  };
  if (options.size && !(*options.size > 0 && std::isfinite(*options.size)))
    return fail({.code = MeshError::SizeNotPositive, .message = "the element size must be a positive number"});
  if (!options.size && options.nodes == 0)
    return fail({.code = MeshError::NodeCountNotPositive, .message = "the node count must be positive"});
  if (auto refused = refusal(g, meshesSolids)) return fail(std::move(*refused));
  double h = options.size ? *options.size : spacingForNodes(g, options.nodes);
  double expected = nodesForSpacing(g, h);
  if (expected > kMaxNodes)
    return fail({.code = MeshError::TooManyNodes,
                 .message = "element size " + std::to_string(h) + " gives about " +
                            std::to_string(std::llround(expected)) + " nodes, more than " +
                            std::to_string(std::llround(kMaxNodes))});
  return h;
}

// The mesh of `g` at element size h, each plate face starting from the
// copies of its plate's `candidates` (indexed by feature; empty when
// meshing from scratch) and the solids from `previousSolids` (null: from
// scratch), which `remesh` counts.
MixedMeshResult meshAtSpacing(const Geometry& g, const MixedMeshOptions& options, double h,
                              const SolidMesher& meshSolids, const std::vector<std::vector<Vec3>>& candidates,
                              const TetMesh* previousSolids, RemeshStats& remesh) {
  MixedMeshResult result;
  auto fail = [&](MeshFailure failure) {
    result.failure = std::move(failure);
    return result;
  };
  MixedMeshStats& stats = result.stats;
  stats.spacing = h;
  stats.faces = g.faces.size();
  stats.modelArea = facesArea(g);
  stats.modelLength = beamsLength(g);

  MixedMesh mesh;
  mesh.featureNames = g.featureNames;
  std::optional<TetMesh> solids;
  if (!g.solids.empty()) {
    RemeshResult tets = meshSolids(h, previousSolids);
    if (!tets.mesh) {
      MeshFailure failure = std::move(*tets.failure);
      failure.message = "the solids of the analysis view could not be meshed: " + failure.message;
      return fail(std::move(failure));
    }
    remesh.reused += tets.remesh.reused;
    remesh.moved += tets.remesh.moved;
    solids = std::move(tets.mesh);
    mesh.points = solids->points;
    mesh.tets = solids->tets;
    mesh.tetFeature = solids->tetFeature;
  }
  try {
    result.edgeNodes = discretiseEdges(g, h, solids ? &*solids : nullptr, mesh.points);
  } catch (const std::runtime_error& error) {
    return fail({.code = MeshError::EdgesNotDiscretised, .message = error.what()});
  }
  const std::vector<Vec3> none;
  for (const auto& face : g.faces) {
    try {
      const std::vector<Vec3>& copies = face.feature < candidates.size() ? candidates[face.feature] : none;
      meshFace(face, planarFace(face, result.edgeNodes, mesh.points), options, h, copies, mesh, remesh);
    } catch (const Cdt::Intersection_of_constraints_exception&) {
      return fail({.code = MeshError::FaceEdgesCross,
                   .message = "the edges of a face of feature '" + featureName(g, face.feature) + "' cross each other",
                   .feature = SubdomainId{face.feature}});
    } catch (const std::runtime_error& error) {
      return fail({.code = MeshError::FaceNotMeshed,
                   .message = "a face of feature '" + featureName(g, face.feature) + "' cannot be meshed: " +
                              error.what(),
                   .feature = SubdomainId{face.feature}});
    }
  }
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    const auto& edge = g.edges[e];
    if (edge.faces.size() >= 2) ++stats.junctionEdges;
    if (edge.faces.empty()) ++stats.freeEdges;
    if (edge.feature == Geometry::kNone) continue;
    const auto& nodes = result.edgeNodes[e];
    for (std::size_t i = 0; i + 1 < nodes.size(); ++i) {
      mesh.segments.push_back({nodes[i], nodes[i + 1]});
      mesh.segmentFeature.push_back(edge.feature);
      stats.length += distance(mesh.points[nodes[i]], mesh.points[nodes[i + 1]]);
    }
  }
  double qSum = 0;
  stats.triangleQMin = mesh.triangles.empty() ? 0 : 1;
  for (const Triangle& t : mesh.triangles) {
    const Vec3 &a = mesh.points[t[0]], &b = mesh.points[t[1]], &c = mesh.points[t[2]];
    double q = triangleQuality(a, b, c);
    stats.triangleQMin = std::min(stats.triangleQMin, q);
    qSum += q;
    stats.area += triangleArea(a, b, c);
  }
  stats.triangleQMean = mesh.triangles.empty() ? 0 : qSum / static_cast<double>(mesh.triangles.size());
  result.mesh = std::move(mesh);
  result.solids = std::move(solids);
  return result;
}

// Per feature of the modified model: the interior nodes of the previous
// mesh's triangles of the same plate (neither an edge's node nor a solid's),
// mapped through the plate's feature map.
std::vector<std::vector<Vec3>> mappedInteriorNodes(const MixedMeshResult& previous, const std::vector<FeatureMap>& maps,
                                                   std::size_t features) {
  const MixedMesh& m = *previous.mesh;
  std::vector<bool> bounding(m.points.size(), false);
  for (const auto& nodes : previous.edgeNodes)
    for (std::uint32_t n : nodes) bounding[n] = true;
  for (const Tet& t : m.tets)
    for (std::uint32_t n : t) bounding[n] = true;
  std::vector<std::uint32_t> plateOf(m.points.size(), Geometry::kNone);
  for (std::size_t i = 0; i < m.triangles.size(); ++i)
    for (std::uint32_t n : m.triangles[i])
      if (!bounding[n]) plateOf[n] = m.triangleFeature[i];
  std::unordered_map<std::uint32_t, const FeatureMap*> mapOf;  // by previous feature
  for (const FeatureMap& map : maps) mapOf[map.before.v] = &map;
  std::vector<std::vector<Vec3>> mapped(features);
  for (std::size_t n = 0; n < m.points.size(); ++n) {
    auto found = plateOf[n] == Geometry::kNone ? mapOf.end() : mapOf.find(plateOf[n]);
    if (found != mapOf.end()) mapped[found->second->after.v].push_back(found->second->forward(m.points[n]));
  }
  return mapped;
}

bool sameCurve(const AnalysisCurve& a, const AnalysisCurve& b) {
  return a.kind == b.kind && a.start == b.start && a.end == b.end && a.center == b.center && a.xAxis == b.xAxis &&
         a.yAxis == b.yAxis && a.radius == b.radius && a.angle0 == b.angle0 && a.angle1 == b.angle1 &&
         a.points == b.points;
}

// The same analysis geometry, to the last bit: the same mesh follows.
bool sameGeometry(const Geometry& a, const Geometry& b) {
  if (a.vertices != b.vertices || a.vertexOnSolid != b.vertexOnSolid || a.edges.size() != b.edges.size() ||
      a.faces.size() != b.faces.size() || a.solids.size() != b.solids.size() || a.featureNames != b.featureNames)
    return false;
  for (std::size_t i = 0; i < a.edges.size(); ++i) {
    const auto &e = a.edges[i], &f = b.edges[i];
    if (e.first != f.first || e.last != f.last || e.faces != f.faces || e.feature != f.feature ||
        e.onSolid != f.onSolid || !sameCurve(e.curve, f.curve))
      return false;
  }
  for (std::size_t i = 0; i < a.faces.size(); ++i) {
    const auto &e = a.faces[i], &f = b.faces[i];
    if (e.feature != f.feature || e.origin != f.origin || e.normal != f.normal || e.u != f.u || e.outer != f.outer ||
        e.inner != f.inner || e.internalEdges != f.internalEdges || e.internalVertices != f.internalVertices)
      return false;
  }
  for (std::size_t i = 0; i < a.solids.size(); ++i)
    if (a.solids[i].feature != b.solids[i].feature || a.solids[i].volume != b.solids[i].volume) return false;
  return true;
}

double secondsSince(std::chrono::steady_clock::time_point started) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
}

}  // namespace

MixedMeshResult meshAnalysisView(const Geometry& g, const MixedMeshOptions& options, const SolidMesher& meshSolids) {
  auto started = std::chrono::steady_clock::now();
  MixedMeshResult result;
  auto h = spacingOf(g, options, static_cast<bool>(meshSolids), result);
  if (!h) return result;
  RemeshStats unused;
  result = meshAtSpacing(g, options, *h, meshSolids, {}, nullptr, unused);
  result.stats.seconds = secondsSince(started);
  return result;
}

MixedRemeshResult remeshAnalysisView(const Geometry& previousGeometry, const MixedMeshResult& previous,
                                     const Geometry& g, const DomainChange& change, const MixedMeshOptions& options,
                                     const SolidMesher& meshSolids) {
  auto started = std::chrono::steady_clock::now();
  MixedRemeshResult result;
  if (!previous.mesh || previous.mesh->points.empty()) {
    result.failure = MeshFailure{.code = MeshError::PreviousMeshEmpty, .message = "the previous mesh has no nodes"};
    return result;
  }
  auto h = spacingOf(g, options, static_cast<bool>(meshSolids), result);
  if (!h) return result;
  double previousSpacing = previous.stats.spacing;
  auto meshFromScratch = [&](std::string why) {
    return fromScratch<MixedRemeshResult>(meshAnalysisView(g, options, meshSolids), std::move(why));
  };
  if (!(previousSpacing > 0) || std::abs(*h / previousSpacing - 1) > kDensityTolerance) {
    // Another density changes every node: a mesh from scratch.
    result = meshFromScratch("the node density changed");
  } else if (change.unchanged && sameGeometry(previousGeometry, g)) {
    static_cast<MixedMeshResult&>(result) = previous;
    result.remesh.unchanged = true;
    result.remesh.reused = previous.mesh->points.size();
  } else {
    auto maps = featureMaps(change);
    auto candidates = mappedInteriorNodes(previous, maps, g.featureNames.size());
    const TetMesh* previousSolids = previous.solids ? &*previous.solids : nullptr;
    static_cast<MixedMeshResult&>(result) =
        meshAtSpacing(g, options, previousSpacing, meshSolids, candidates, previousSolids, result.remesh);
    if (result.mesh) {
      result.remesh.created = result.mesh->points.size() - result.remesh.reused - result.remesh.moved;
    } else {
      // Nodes the remesh could not mesh: the mesher from scratch may still mesh the view.
      result = meshFromScratch("the remesh failed: " + result.failure->message);
    }
  }
  result.remesh.seconds = result.stats.seconds = secondsSince(started);
  return result;
}

}  // namespace featc::mesh
