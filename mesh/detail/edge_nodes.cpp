#include "mesh/detail/edge_nodes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

#include "base/number.hpp"

namespace featc::mesh {

namespace {

using Geometry = AnalysisGeometry;

// The largest angle an arc's segment spans (radians): 45°, a full circle in
// at least eight segments.
constexpr double kMaxArcAngle = std::numbers::pi / 4;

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

std::string pointText(const Vec3& p) {
  std::ostringstream text;
  text << "(" << p[0] << ", " << p[1] << ", " << p[2] << ")";
  return text.str();
}

}  // namespace

bool onSolid(const Geometry& g, std::size_t vertex) {
  return vertex < g.vertexOnSolid.size() && g.vertexOnSolid[vertex];
}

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

}  // namespace featc::mesh
